#include "ui/wizard/SceneWidget.h"

#include <QLabel>
#include <QVBoxLayout>

#if __has_include("ui/scene/SceneView.h")
#include "ui/scene/SceneView.h"
#define WIRECAL_HAVE_SCENE 1
#endif

namespace wirecal::ui {

SceneWidget::SceneWidget(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
#ifdef WIRECAL_HAVE_SCENE
  view_ = new SceneView(this);
  view_->setObjectName(QStringLiteral("sceneView"));
  lay->addWidget(view_);
#else
  lay->addWidget(new QLabel(tr("3D view not built"), this));
#endif
  setMinimumHeight(220);
}

void SceneWidget::setScene(const session::SceneData& scene) {
#ifdef WIRECAL_HAVE_SCENE
  view_->setScene(scene);
#else
  (void)scene;
#endif
}

}  // namespace wirecal::ui
