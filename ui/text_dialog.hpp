// SPDX-License-Identifier: MIT
// A modal, read-only text window with a Close button: the user guide (Markdown) and the Reproduce menu's
// "About these figures" (HTML) share it.
#pragma once

#include <QDialog>
#include <QDialogButtonBox>
#include <QSize>
#include <QString>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace ui {

enum class TextFormat { Html, Markdown };

inline void showTextDialog(QWidget* parent, const QString& title, const QString& text, TextFormat format, QSize size) {
  QDialog d(parent);
  d.setWindowTitle(title);
  auto* l = new QVBoxLayout(&d);
  auto* b = new QTextBrowser(&d);
  if (format == TextFormat::Markdown)
    b->setMarkdown(text);
  else
    b->setHtml(text);
  l->addWidget(b);
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, &d);
  QObject::connect(bb, &QDialogButtonBox::rejected, &d, &QDialog::reject);
  l->addWidget(bb);
  d.resize(size);
  d.exec();
}

}  // namespace ui
