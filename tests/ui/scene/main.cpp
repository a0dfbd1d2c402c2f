// The 3D view's tests need a QApplication, created after the default surface format is set.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <QApplication>

#include "ui/scene/VtkWidget.h"

int main(int argc, char** argv) {
  wirecal::ui::VtkWidget::setDefaultFormat();
  QApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}
