// SPDX-License-Identifier: MIT
// The parameter form's teaching aids (issue 13, Lessons), on the real window (needs a display: the GL view):
// "Revert to preset" puts the loaded preset's values back, every field and chart has a glossary tooltip with
// the symbol's meaning and unit (and the user guide's glossary lists the same symbols), and each chart
// quantity keeps its colour when the theme changes.
#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QChartView>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>

#include "charts_panel.hpp"
#include "control_panel.hpp"
#include "glossary.hpp"
#include "gran/io/presets.hpp"
#include "main_window.hpp"
#include "sim_controller.hpp"
#include "theme.hpp"
#include "user_guide.hpp"
#include "window_fixture.hpp"

using namespace ui;

using test::button;

namespace {

template <class W>
W* named(QWidget& root, const QString& name) {
  for (W* w : root.findChildren<W*>())
    if (w->accessibleName() == name) return w;
  return nullptr;
}

void typeInto(QWidget* field, const QString& text) {
  field->setFocus(Qt::TabFocusReason);
  QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(field, text);
}

double runningGammaN(SimController* c) {
  return c->call<double>([](gran::Simulation& s) { return s.params().contact.gammaN; }).get();
}

}  // namespace

class FormTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w;

  void open(const QString& preset) { test::openWindow(w, test::pausedPreset(preset), QSize(1400, 900)); }

private slots:
  void initTestCase() { test::isolateSettings("form_test"); }
  void cleanup() { w.reset(); }

  void revertToPresetRestoresTheLoadedValues() {
    open("smoke");
    const gran::SimParams preset = gran::preset("smoke");
    ControlPanel* form = w->controls();
    QLineEdit* gammaN = named<QLineEdit>(*form, "gamma_N");
    QLineEdit* mu = named<QLineEdit>(*form, "mu");
    QSpinBox* n = named<QSpinBox>(*form, "N");
    QVERIFY(gammaN && mu && n);
    QPushButton* revert = button(*form, "Revert to preset");
    QVERIFY2(revert, "no Revert to preset button");
    QVERIFY(revert->isEnabled());
    QVERIFY(revert->toolTip().contains("smoke"));
    // gamma_N applied live, mu typed but not applied, N changed through Apply & reset.
    typeInto(gammaN, "50");
    QTest::keyClick(gammaN, Qt::Key_Return);
    QTRY_COMPARE(runningGammaN(w->controller()), 50.0);
    n->setValue(80);
    QPushButton* reset = button(*form, "Apply & reset");
    QVERIFY(reset && reset->isEnabled());
    QTest::mouseClick(reset, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w->controller()->latestFrame()->x.size() == 80u, 20000);
    typeInto(mu, "0.1");
    QCOMPARE(mu->text(), QString("0.1"));
    // Revert: the form shows the preset's values again; nothing is applied until asked.
    QTest::mouseClick(revert, Qt::LeftButton);
    QCOMPARE(gammaN->text().toDouble(), preset.contact.gammaN);
    QCOMPARE(mu->text().toDouble(), preset.contact.mu);
    QCOMPARE(n->value(), preset.n);
    QCOMPARE(runningGammaN(w->controller()), 50.0);
    QPushButton* live = button(*form, "Apply live");
    QVERIFY(live && live->isEnabled());
    QTest::mouseClick(live, Qt::LeftButton);
    QTRY_COMPARE(runningGammaN(w->controller()), preset.contact.gammaN);
    // Loading another preset makes it the one to revert to.
    w->loadPreset("bouncy");
    QTRY_VERIFY(revert->toolTip().contains("bouncy"));
    typeInto(gammaN, "77");
    QTest::mouseClick(revert, Qt::LeftButton);
    QCOMPARE(gammaN->text().toDouble(), gran::preset("bouncy").contact.gammaN);
  }

  void everyFieldAndChartHasAGlossaryTooltip() {
    open("smoke");
    // Every input of the Controls dock: spin boxes, line edits, sliders, combo boxes, check and radio buttons.
    int inputs = 0;
    QStringList missing;
    auto check = [&](QWidget* x, const QString& what) {
      ++inputs;
      if (x->toolTip().trimmed().isEmpty()) missing << what;
    };
    for (auto* e : w->controls()->findChildren<QLineEdit*>())
      if (!qobject_cast<QAbstractSpinBox*>(e->parentWidget())) check(e, "line edit " + e->accessibleName());
    for (auto* x : w->controls()->findChildren<QAbstractSpinBox*>()) check(x, "spin box " + x->accessibleName());
    for (auto* x : w->controls()->findChildren<QAbstractSlider*>()) check(x, "slider " + x->accessibleName());
    for (auto* x : w->controls()->findChildren<QComboBox*>()) check(x, "combo box");
    for (auto* x : w->controls()->findChildren<QAbstractButton*>()) check(x, "button " + x->text());
    QVERIFY2(missing.isEmpty(), qPrintable("no tooltip: " + missing.join(", ")));
    QVERIFY(inputs >= 20);
    // The parameter fields' tooltips are their glossary entries: symbol, unit and meaning.
    const struct {
      const char* field;
      const char* key;
    } fields[] = {{"R", "R"},
                  {"k_N", "k_N"},
                  {"gamma_N", "gamma_N"},
                  {"e", "e"},
                  {"gamma_S", "gamma_S"},
                  {"mu", "mu"},
                  {"dt", "dt"},
                  {"Cluster \xce\xbb", "lambda"},
                  {"Persistence", "persistence"},
                  {"Profile window", "window"},
                  {"Seed", "seed"}};
    for (const auto& f : fields) {
      QLineEdit* e = named<QLineEdit>(*w->controls(), QString::fromUtf8(f.field));
      QVERIFY2(e, f.field);
      const GlossaryEntry* g = glossaryEntry(f.key);
      QVERIFY(g);
      const QString tip = e->toolTip();
      QVERIFY2(tip.contains(QString::fromUtf8(g->symbol).toHtmlEscaped()), f.field);
      QVERIFY2(tip.contains("[" + QString::fromUtf8(g->unit).toHtmlEscaped() + "]"), f.field);
    }
    // The charts: each names its quantities with their units.
    const std::vector<ChartsPanel::Plot>& plots = w->charts()->plots();
    QCOMPARE(int(plots.size()), 4);
    const QStringList want[] = {{"E_tr", "E_rot"}, {"\xcf\x81(h)"}, {"v_x"}, {"c(h)"}};
    for (int i = 0; i < 4; ++i) {
      const QString tip = plots[std::size_t(i)].view->toolTip();
      for (const QString& s : want[i])
        QVERIFY2(tip.contains(s.toHtmlEscaped()), qPrintable(plots[std::size_t(i)].name));
      QVERIFY(tip.contains("[J]") || tip.contains("[m/s]") || tip.contains("[\xe2\x80\x93]"));
    }
  }

  void theGlossaryIsCompleteAndTheGuideListsIt() {
    QSet<QString> keys;
    for (const GlossaryEntry& e : glossary()) {
      QVERIFY2(!QString(e.meaning).isEmpty() && !QString(e.unit).isEmpty() && !QString(e.symbol).isEmpty(), e.key);
      QVERIFY2(!keys.contains(e.key), e.key);
      keys.insert(e.key);
    }
    for (const char* k : {"gamma_N", "gamma_S", "mu", "lambda", "persistence", "e", "dt", "dt_max", "R", "N", "angle",
                          "roughness", "E_tr", "E_rot", "E_pot", "W_diss", "c", "rho", "v_x"})
      QVERIFY2(keys.contains(k), k);
    // docs/GUI.md (Help > User guide) has a Glossary section with every symbol, so the two cannot drift apart.
    const QString guide = userGuideMarkdown();
    const qsizetype at = guide.indexOf("## Glossary");
    QVERIFY(at >= 0);
    const QString section = guide.mid(at, guide.indexOf("\n## ", at + 5) - at);
    for (const GlossaryEntry& e : glossary())
      QVERIFY2(section.contains("| " + QString::fromUtf8(e.symbol) + " |"), e.symbol);
  }

  void chartColoursStayWithTheirQuantityInBothThemes() {
    open("smoke");
    w->setTheme(Theme::Light);
    const QColor tr = w->charts()->energyColor(0), rot = w->charts()->energyColor(1);
    QVERIFY(tr != rot);
    w->setTheme(Theme::Dark);
    QCOMPARE(w->charts()->energyColor(0), tr);
    QCOMPARE(w->charts()->energyColor(1), rot);
    w->setTheme(Theme::Light);
    QCOMPARE(w->charts()->energyColor(0), tr);
  }
};

QTEST_MAIN(FormTest)
#include "form_test.moc"
