#pragma once
// The wizard's 3D panel: the scene view with the session's latest scene.

#include <QWidget>

#include "session/SceneModel.h"

namespace wirecal::ui {

class SceneView;

class SceneWidget : public QWidget {
  Q_OBJECT
 public:
  explicit SceneWidget(QWidget* parent = nullptr);
  void setScene(const session::SceneData& scene);
  SceneView* view() const { return view_; }

 private:
  SceneView* view_ = nullptr;
  size_t located_ = 0, points_ = 0;  // what the camera was last fitted to
};

}  // namespace wirecal::ui
