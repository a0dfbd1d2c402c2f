#include "ui/wizard/SceneWidget.h"

#include <QVBoxLayout>

#include "ui/scene/SceneView.h"

namespace wirecal::ui {

SceneWidget::SceneWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  view_ = new SceneView(this);
  view_->setObjectName(QStringLiteral("sceneView"));
  lay->addWidget(view_);
  setMinimumHeight(220);
}

void SceneWidget::setScene(const session::SceneData& scene) {
  view_->setScene(scene);
  // Refit the camera when the cell grows: another robot located or another calibration point found.
  size_t located = 0;
  for (const auto& r : scene.robots)
    located += r.located;
  if (located != located_ || scene.points.size() != points_) {
    located_ = located;
    points_ = scene.points.size();
    view_->resetView();
  }
}

}  // namespace wirecal::ui
