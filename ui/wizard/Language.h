#pragma once
// The wizard's language: the system's by default, or the operator's choice (a setting that takes
// effect at the next start). Translations are Qt Linguist files (wirecal_<lang>.qm) found beside the
// installed program (share/wirecal/translations) or in the build tree. Numbers on screen follow the
// language's locale; files and exports never do (core writes them in the C locale).

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace wirecal::ui {

// The languages the wizard speaks: "en", "de", "zh_CN".
QStringList availableLanguages();
// A language's own name ("Deutsch", "中文").
QString languageName(const QString& code);

// The operator's setting ("" = follow the system).
QString languageSetting();
void setLanguageSetting(const QString& code);

// Installs the translations (the wizard's and Qt's own, for standard dialogs) for `code`, "" = the
// setting, else the system's language. Sets the default locale to match (numbers without thousands
// separators). Returns the language in use ("en" when no translation was found).
// `loaded_from`, when given, receives the translation file that was loaded (empty for English).
QString installLanguage(QCoreApplication* app, const QString& code = {}, QString* loaded_from = nullptr);

}  // namespace wirecal::ui
