#pragma once
// A QOpenGLWidget that hosts a VTK render window (vtkGenericOpenGLRenderWindow) and forwards the
// widget's input to a VTK interactor with a trackball camera style.
//
// Why not VTK's own QVTKOpenGLNativeWidget: Debian's VTK 9.1 builds its Qt module against Qt 5, which
// cannot be linked into this Qt 6 application. This class does what that widget does, with the
// points of shared/docs/qt6-vtk.md: OpenGL >= 3.2 or an "unavailable" state (VTK 9.1 crashes on older
// contexts), VTK renders into its own framebuffer which paintGL blits into Qt's, VTK's make-current
// requests switch only the context, input is scaled by the device pixel ratio with Y flipped.
//
// Call VtkWidget::setDefaultFormat() before constructing QApplication.

#include <memory>

#include <QOpenGLWidget>
#include <QString>

class vtkGenericOpenGLRenderWindow;
class vtkRenderWindowInteractor;

namespace wirecal::ui {

class VtkWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkWidget(QWidget* parent = nullptr);
  ~VtkWidget() override;

  VtkWidget(const VtkWidget&) = delete;
  VtkWidget& operator=(const VtkWidget&) = delete;

  // Sets QSurfaceFormat::defaultFormat() to what VTK needs: OpenGL 3.2 core profile, 24-bit depth,
  // 8-bit stencil, no multisampling (VTK's default 8x multisampling is about 5x slower on software
  // GL). Must run before QApplication is constructed so that every context shares the format.
  static void setDefaultFormat();

  // Whether this PC can create an OpenGL >= 3.2 context with the default format, checked once per
  // process with an offscreen context (cheap; needs a QGuiApplication). `reason` gets a sentence for
  // the operator when it cannot.
  static bool probeOpenGL(QString* reason = nullptr);

  // For tests of the unavailable state: makes probeOpenGL() report an old OpenGL.
  static void simulateOldOpenGLForTesting(bool old);

  // The render window and interactor; owned by this widget, valid for its whole life. Add renderers to
  // the render window; do not call its Render() from outside a paint: use requestRender().
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkRenderWindowInteractor* interactor() const;

  // False after initializeGL found an OpenGL context older than 3.2 (then nothing is rendered and
  // glUnavailable() has been emitted); true before the first initializeGL.
  bool glOk() const;
  QString glInfo() const;  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe", once initialised

  // Marks the VTK scene as changed and schedules a paint that renders and blits it.
  void requestRender();

  // Renders the VTK scene and waits until the window has presented it (runs the event loop, user
  // input excluded), for benchmarks. False when the widget is not shown, OpenGL is unavailable or no
  // frame came within 5 s. finish: also wait until the GPU is done.
  bool renderNow(bool finish);

  int paintedFrames() const;  // paintGL calls that presented a VTK frame

 Q_SIGNALS:
  void glUnavailable(const QString& reason);
  void framePainted();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  void releaseVtkGraphics();  // on the context's aboutToBeDestroyed and in the destructor

  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace wirecal::ui
