// wirecal-scene-bench: how fast the 3D view is on this PC. Opens a 900x680 SceneView with the paper's
// two-robot cell (60 teach points and wires), prints the time to the first presented frame and the
// frames per second over 200 frames with the camera orbiting the cell. Run it on the shop-floor PC,
// or under Xvfb: xvfb-run -a -s "-screen 0 1280x800x24" wirecal-scene-bench
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include "support/SyntheticScene.h"
#include "ui/scene/SceneView.h"
#include "ui/scene/VtkWidget.h"

int main(int argc, char** argv) {
  using wirecal::ui::SceneView;
  using wirecal::ui::VtkWidget;
  QElapsedTimer since_start;
  since_start.start();
  VtkWidget::setDefaultFormat();
  QApplication app(argc, argv);
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;

  const wirecal::session::SceneData scene = wirecal::testing::paperScene(1, true);
  QElapsedTimer timer;
  timer.start();
  QString why;
  VtkWidget::probeOpenGL(&why);  // the view does this first (once per process); timed on its own here
  const double probe_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  SceneView view;
  view.setWindowTitle(QStringLiteral("wirecal-scene-bench"));
  view.resize(900, 680);
  view.setScene(scene);
  view.show();
  if (view.paintedFrames() == 0) {
    QEventLoop loop;
    QObject::connect(&view, &SceneView::framePainted, &loop, &QEventLoop::quit);
    QTimer::singleShot(20000, &loop, &QEventLoop::quit);
    loop.exec();
  }
  const double first_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  const double first_since_start_ms = static_cast<double>(since_start.nsecsElapsed()) * 1e-6;
  if (!view.available() || view.paintedFrames() == 0) {
    std::fprintf(stderr, "wirecal-scene-bench: the 3D view is unavailable on this display\n");
    return 1;
  }
  const auto* vtk = view.findChild<VtkWidget*>(QStringLiteral("vtk"));
  const QSize size = vtk ? vtk->size() * vtk->devicePixelRatioF() : QSize();
  std::printf("GL: %s\n", vtk ? vtk->glInfo().toUtf8().constData() : "?");
  std::printf(
      "scene: %zu robots, %zu points, %zu teach points, %zu wires; window 900x680, 3D view %dx%d px\n",
      scene.robots.size(), scene.points.size(), scene.teach_points.size(), scene.wires.size(), size.width(),
      size.height());
  std::printf(
      "time to first frame: %.1f ms from SceneView construction, of which %.1f ms OpenGL probe "
      "(%.1f ms from process start)\n",
      first_ms, probe_ms, first_since_start_ms);
  const double fps = view.measureFps(frames);
  std::printf("orbit: %d frames, %.1f frames/s (%.2f ms/frame)\n", frames, fps, fps > 0 ? 1000.0 / fps : 0.0);
  return 0;
}
