#include "ui/wizard/Language.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>
#include <vector>

namespace wirecal::ui {

namespace {

QStringList translationDirs() {
  QStringList dirs;
  const QString env = qEnvironmentVariable("WIRECAL_TRANSLATIONS_DIR");
  if (!env.isEmpty()) dirs << env;
  const QDir exe(QCoreApplication::applicationDirPath());
  dirs << QDir::cleanPath(exe.filePath(QStringLiteral("../share/wirecal/translations")))
       << QDir::cleanPath(exe.filePath(QStringLiteral("../translations")))
       << QStringLiteral(WIRECAL_BUILD_TRANSLATIONS_DIR);
  return dirs;
}

}  // namespace

QStringList availableLanguages() {
  return {QStringLiteral("en"), QStringLiteral("de"), QStringLiteral("zh_CN")};
}

QString languageName(const QString& code) {
  if (code == QStringLiteral("de")) return QStringLiteral("Deutsch");
  if (code == QStringLiteral("zh_CN")) return QString::fromUtf8("\xe4\xb8\xad\xe6\x96\x87");  // 中文
  return QStringLiteral("English");
}

QString languageSetting() {
  return QSettings().value(QStringLiteral("language")).toString();
}

void setLanguageSetting(const QString& code) {
  QSettings().setValue(QStringLiteral("language"), code);
}

QString installLanguage(QCoreApplication* app, const QString& requested, QString* loaded_from) {
  // A second call replaces the first language (the wizard's tests switch languages).
  static std::vector<QTranslator*> installed;
  for (QTranslator* t : installed) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
  installed.clear();
  QString code = requested.isEmpty() ? languageSetting() : requested;
  if (code.isEmpty()) {
    // The system's language, if the wizard speaks it.
    const QString sys = QLocale::system().name();  // e.g. "de_AT", "zh_CN"
    for (const QString& l : availableLanguages())
      if (sys == l || sys.section(QLatin1Char('_'), 0, 0) == l) code = l;
    if (code.isEmpty()) code = QStringLiteral("en");
  }
  QLocale locale = code == QStringLiteral("en") ? QLocale::system() : QLocale(code);
  if (code == QStringLiteral("en") && locale.language() != QLocale::English)
    locale = QLocale(QLocale::English);
  locale.setNumberOptions(QLocale::OmitGroupSeparator);  // coordinates read badly with separators
  QLocale::setDefault(locale);
  auto* wizard = new QTranslator(app);
  bool found = false;
  for (const QString& dir : translationDirs())
    if (wizard->load(QStringLiteral("wirecal_") + code, dir)) {
      found = true;
      if (loaded_from) *loaded_from = wizard->filePath();
      break;
    }
  if (!found) {
    delete wizard;
    return QStringLiteral("en");
  }
  // English: the catalogue holds only the plurals of the texts with %n.
  if (code == QStringLiteral("en")) {
    QCoreApplication::installTranslator(wizard);
    installed.push_back(wizard);
    return code;
  }
  QCoreApplication::installTranslator(wizard);
  installed.push_back(wizard);
  auto* qt = new QTranslator(app);  // Qt's own strings (standard buttons), when installed
  if (qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
    installed.push_back(qt);
  } else {
    delete qt;
  }
  return code;
}

}  // namespace wirecal::ui
