// The wizard in German and Chinese: every page is visited once in English and once in the language,
// and every visible text (labels, buttons, tabs, headers, list and combo items, placeholders, tool
// tips) is compared: a text that is still the English one, and is more than names, numbers and units,
// is an untranslated string. Numbers on screen follow the language's locale.

#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>
#include <map>
#include <set>

#include "ui/wizard/Language.h"
#include "ui/wizard/WizardWindow.h"

using namespace wirecal;
using namespace wirecal::ui;

namespace {

QString plain(const QString& text) {
  if (!Qt::mightBeRichText(text)) return text;
  QTextDocument d;
  d.setHtml(text);
  return d.toPlainText();
}

// Where a widget is: the page, then the chain of object names and classes down to it.
QString pathOf(const QWidget* w, const QWidget* page) {
  QStringList parts;
  for (const QObject* o = w; o && o != page; o = o->parent()) {
    const int index =
        o->parent() ? static_cast<int>(o->parent()->children().indexOf(const_cast<QObject*>(o))) : 0;
    parts.prepend(QStringLiteral("%1:%2#%3")
                      .arg(QLatin1String(o->metaObject()->className()), o->objectName())
                      .arg(index));
  }
  return parts.join(QLatin1Char('/'));
}

using Texts = std::map<QString, QString>;

void collect(QWidget* page, const QString& page_name, Texts& out) {
  for (QWidget* w : page->findChildren<QWidget*>()) {
    if (!w->isVisibleTo(page)) continue;
    const QString at = page_name + QLatin1Char('/') + pathOf(w, page);
    auto add = [&](const QString& what, const QString& text) {
      if (!text.trimmed().isEmpty()) out[at + QLatin1Char('.') + what] = plain(text).trimmed();
    };
    add(QStringLiteral("tip"), w->toolTip());
    if (auto* l = qobject_cast<QLabel*>(w)) add(QStringLiteral("text"), l->text());
    if (auto* b = qobject_cast<QAbstractButton*>(w)) add(QStringLiteral("text"), b->text());
    if (auto* g = qobject_cast<QGroupBox*>(w)) add(QStringLiteral("title"), g->title());
    if (auto* e = qobject_cast<QLineEdit*>(w)) add(QStringLiteral("placeholder"), e->placeholderText());
    if (auto* t = qobject_cast<QTabBar*>(w))
      for (int i = 0; i < t->count(); ++i)
        add(QStringLiteral("tab%1").arg(i), t->tabText(i));
    if (auto* c = qobject_cast<QComboBox*>(w))
      for (int i = 0; i < c->count(); ++i)
        add(QStringLiteral("item%1").arg(i), c->itemText(i));
    if (auto* lw = qobject_cast<QListWidget*>(w))
      for (int i = 0; i < lw->count(); ++i)
        add(QStringLiteral("item%1").arg(i), lw->item(i)->text());
    if (auto* tw = qobject_cast<QTableWidget*>(w))
      for (int i = 0; i < tw->columnCount(); ++i)
        if (auto* h = tw->horizontalHeaderItem(i)) add(QStringLiteral("header%1").arg(i), h->text());
  }
}

// Every page of a fresh wizard: Start, then a new session through Setup, Teach, Review, Export, History.
Texts visitPages(const QString& data_dir, const QString& language) {
  SessionController c(data_dir);
  WizardWindow w(&c);
  w.resize(1366, 768);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  Texts texts;
  auto page = [&](int step, const char* name) {
    w.goTo(step);
    QApplication::processEvents();
    REQUIRE(w.step() == step);
    collect(&w, QLatin1String(name), texts);
    // Longer words must not push the window beyond a 1366 x 768 screen.
    INFO(language.toStdString() << " " << name << ": the window needs " << w.minimumSizeHint().width()
                                << " px");
    CHECK(w.width() <= 1366);
    if (step == WizardWindow::Teach || step == WizardWindow::Setup) {  // for a look by eye
      QDir().mkpath(QStringLiteral(WIRECAL_ARTIFACT_DIR));
      w.grab().save(QDir(QStringLiteral(WIRECAL_ARTIFACT_DIR))
                        .filePath(QStringLiteral("lang-%1-%2.png").arg(language, QLatin1String(name))));
    }
  };
  page(WizardWindow::Start, "start");
  c.newSession();
  page(WizardWindow::Setup, "setup");
  page(WizardWindow::Teach, "teach");
  page(WizardWindow::Review, "review");
  page(WizardWindow::Export, "export");
  page(WizardWindow::History, "history");
  return texts;
}

// True when the text holds a word that needs translating: three or more letters, not a name,
// abbreviation or unit that every language writes the same way.
bool needsTranslation(const QString& text) {
  static const std::set<QString> same = {
      QStringLiteral("WireCal"), QStringLiteral("ABB"), QStringLiteral("KUKA"), QStringLiteral("FANUC"),
      QStringLiteral("Staubli"), QStringLiteral("Yaskawa"), QStringLiteral("Universal"),
      QStringLiteral("Robots"), QStringLiteral("TCP"), QStringLiteral("RTU"), QStringLiteral("Modbus"),
      QStringLiteral("PDF"), QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("RAPID"),
      QStringLiteral("KRL"), QStringLiteral("VAL3"), QStringLiteral("Enter"), QStringLiteral("rms"),
      QStringLiteral("RMS"), QStringLiteral("r95"), QStringLiteral("Deutsch"), QStringLiteral("English"),
      QStringLiteral("float32"), QStringLiteral("u32"), QStringLiteral("generic"), QStringLiteral("briter"),
      QStringLiteral("sim"), QStringLiteral("counts"), QStringLiteral("wirecal"), QStringLiteral("moc"),
      QStringLiteral("abb"), QStringLiteral("kuka"), QStringLiteral("fanuc"), QStringLiteral("staubli"),
      QStringLiteral("yaskawa"), QStringLiteral("json"), QStringLiteral("csv"), QStringLiteral("matrix"),
      QStringLiteral("rapid"),
      // register word orders and the names of sensor presets (identifiers, not words)
      QStringLiteral("ABCD"), QStringLiteral("CDAB"), QStringLiteral("BADC"), QStringLiteral("DCBA"),
      QStringLiteral("float"), QStringLiteral("rtu")};
  static const QRegularExpression word(QStringLiteral("[A-Za-z]{3,}"));
  for (auto it = word.globalMatch(text); it.hasNext();)
    if (!same.count(it.next().captured())) return true;
  return false;
}

}  // namespace

TEST_CASE("The wizard in German and Chinese: no untranslated text on the main pages", "[gui][language]") {
  installLanguage(qApp, QStringLiteral("en"));
  QTemporaryDir english_data;  // each language starts with no sessions: stored names stay as typed
  const Texts english = visitPages(english_data.path(), QStringLiteral("en"));
  REQUIRE(english.size() > 100);  // the pages were really visited
  for (const char* code : {"de", "zh_CN"}) {
    INFO("language " << code);
    QString file;
    REQUIRE(installLanguage(qApp, QLatin1String(code), &file) == QLatin1String(code));
    CHECK(file.endsWith(QStringLiteral("wirecal_%1.qm").arg(QLatin1String(code))));
    QTemporaryDir data;
    const Texts translated = visitPages(data.path(), QLatin1String(code));
    QStringList untranslated;
    int compared = 0;
    for (const auto& [where, text] : translated) {
      const auto en = english.find(where);
      if (en == english.end()) continue;
      ++compared;
      if (text == en->second && needsTranslation(text)) untranslated << where + QStringLiteral(": ") + text;
    }
    INFO("untranslated:\n" << untranslated.join(QLatin1Char('\n')).toStdString());
    CHECK(compared > 100);
    CHECK(untranslated.isEmpty());
    // Numbers on screen follow the language's locale; files never do (core writes the C locale).
    if (QLatin1String(code) == QLatin1String("de"))
      CHECK(QLocale().toString(1.5, 'f', 1) == QStringLiteral("1,5"));
  }
  installLanguage(qApp, QStringLiteral("en"));
  CHECK(QLocale().toString(1.5, 'f', 1) == QStringLiteral("1.5"));
}
