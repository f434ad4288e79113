// SPDX-License-Identifier: MIT
// The glossary (issue 13, Lessons): every symbol the app shows, with its meaning and unit, in one table. The
// form's fields, the charts and the status bar take their tooltips from it (glossaryTip), Help ▸ Glossary
// shows it whole, and docs/GUI.md's "Glossary" section lists the same entries (tests/ui/form_test.cpp checks
// both).
#pragma once

#include <QString>

#include <vector>

namespace ui {

struct GlossaryEntry {
  const char* key;      ///< how the code names it ("gamma_N")
  const char* symbol;   ///< as shown (UTF-8: "γ_N")
  const char* meaning;  ///< one or two sentences, with the model's equation where there is one
  const char* unit;     ///< SI unit, "–" for a pure number
};

/// The glossary, in the order of Help ▸ Glossary.
const std::vector<GlossaryEntry>& glossary();
/// The entry named `key`, or nullptr.
const GlossaryEntry* glossaryEntry(const QString& key);
/// A tooltip: "<b>symbol</b> [unit]: meaning", then `action` (what the control does) on its own line.
/// An unknown key is a programming error (qFatal): every tooltip names a real entry.
QString glossaryTip(const char* key, const QString& action = {});
/// Several entries in one tooltip (a chart of E_tr and E_rot).
QString glossaryTip(std::initializer_list<const char*> keys, const QString& action = {});
/// The whole glossary as an HTML table (Help ▸ Glossary).
QString glossaryHtml();

}  // namespace ui
