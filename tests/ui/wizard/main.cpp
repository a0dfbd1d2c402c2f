// Catch2 runner for the GUI tests: one QApplication for all cases (run under xvfb-run).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <QApplication>
#include <QLocale>

#if __has_include("ui/scene/VtkWidget.h")
#include "ui/scene/VtkWidget.h"
#endif

int main(int argc, char** argv) {
#if __has_include("ui/scene/VtkWidget.h")
  wirecal::ui::VtkWidget::setDefaultFormat();
#endif
  QApplication app(argc, argv);
  // Numbers on screen follow the locale, without thousands separators (coordinates read badly with them).
  QLocale locale;
  locale.setNumberOptions(QLocale::OmitGroupSeparator);
  QLocale::setDefault(locale);
  return Catch::Session().run(argc, argv);
}
