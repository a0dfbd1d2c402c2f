#include "ui/scene/VtkWidget.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QEnterEvent>
#include <QEventLoop>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace wirecal::ui {

namespace {

constexpr int kMinMajor = 3, kMinMinor = 2;

bool g_simulate_old_gl = false;

QString versionText(const QSurfaceFormat& f) {
  return QStringLiteral("%1.%2").arg(f.majorVersion()).arg(f.minorVersion());
}

QString tooOldText(const QString& found) {
  return VtkWidget::tr("3D view unavailable: this PC's OpenGL is older than 3.2") + QStringLiteral("\n") +
         VtkWidget::tr("(found: %1)").arg(found);
}

}  // namespace

struct VtkWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  std::vector<unsigned long> window_observers;
  unsigned long render_observer = 0;
  QMetaObject::Connection context_connection;
  VtkWidget* q = nullptr;
  bool gl_ok = true;
  bool initialized = false;  // VTK knows the current context
  bool needs_render = true;
  bool in_paint = false;
  int painted = 0;
  QString info;

  void onWindowEvent(vtkObject*, unsigned long event, void* call_data) {
    QOpenGLContext* ctx = q->context();
    switch (event) {
      case vtkCommand::WindowMakeCurrentEvent:
        // Only the context: QOpenGLWidget::makeCurrent() would also rebind Qt's framebuffer in the
        // middle of VTK's framebuffer setup (GL error 0x506, white or black frames).
        if (ctx && ctx->surface()) ctx->makeCurrent(ctx->surface());
        break;
      case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(call_data) = ctx && QOpenGLContext::currentContext() == ctx;
        break;
      case vtkCommand::WindowSupportsOpenGLEvent:
        *static_cast<int*>(call_data) = gl_ok ? 1 : 0;
        break;
      case vtkCommand::WindowIsDirectEvent:
        *static_cast<int*>(call_data) = 1;
        break;
      case vtkCommand::WindowFrameEvent:
        // A render that did not come from paintGL (someone called Render()): present it.
        if (!in_paint) q->update();
        break;
      default:
        break;
    }
  }

  // The interactor does not render by itself (EnableRender off): a camera move becomes a paint, so
  // that every VTK render happens inside paintGL with Qt's context and framebuffer set up, and a burst
  // of mouse moves costs one frame.
  void onInteractorRender(vtkObject*, unsigned long, void*) { q->requestRender(); }

  void forwardMouse(QMouseEvent* e, unsigned long vtk_event, int repeat = 0) {
    const qreal dpr = q->devicePixelRatioF();
    const QPointF p = e->position() * dpr;
    const auto mods = e->modifiers();
    interactor->SetEventInformationFlipY(static_cast<int>(p.x() + 0.5), static_cast<int>(p.y() + 0.5),
                                         (mods & Qt::ControlModifier) ? 1 : 0,
                                         (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
    interactor->InvokeEvent(vtk_event, e);
  }

  void forwardKey(QKeyEvent* e, unsigned long vtk_event) {
    const QString text = e->text();
    const char ascii =
        text.size() == 1 && text.at(0).unicode() < 128 ? static_cast<char>(text.at(0).unicode()) : 0;
    const auto mods = e->modifiers();
    const char* keysym = nullptr;
    switch (e->key()) {
      case Qt::Key_Left:
        keysym = "Left";
        break;
      case Qt::Key_Right:
        keysym = "Right";
        break;
      case Qt::Key_Up:
        keysym = "Up";
        break;
      case Qt::Key_Down:
        keysym = "Down";
        break;
      case Qt::Key_Home:
        keysym = "Home";
        break;
      case Qt::Key_Escape:
        keysym = "Escape";
        break;
      case Qt::Key_Shift:
        keysym = "Shift_L";
        break;
      case Qt::Key_Control:
        keysym = "Control_L";
        break;
      case Qt::Key_Alt:
        keysym = "Alt_L";
        break;
      default:
        keysym = nullptr;
        break;
    }
    const std::string sym = keysym ? std::string(keysym) : ascii ? std::string(1, ascii) : std::string();
    interactor->SetKeyEventInformation((mods & Qt::ControlModifier) ? 1 : 0,
                                       (mods & Qt::ShiftModifier) ? 1 : 0, ascii, e->isAutoRepeat() ? 1 : 0,
                                       sym.empty() ? nullptr : sym.c_str());
    interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
    // Key press and release only, never CharEvent: the trackball style's character commands ('3'
    // stereo, 'e'/'q' exit, 'w' wireframe, 'p' pick, 'j' joystick...) are traps on a shop-floor PC.
    interactor->InvokeEvent(vtk_event, e);
  }
};

VtkWidget::VtkWidget(QWidget* parent) : QOpenGLWidget(parent), d_(std::make_unique<Impl>()) {
  d_->q = this;
  setFocusPolicy(Qt::StrongFocus);
  setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
  setMinimumSize(160, 120);

  auto& w = *d_->window;
  // VTK renders into its own framebuffer; paintGL blits it. Its multisampling is about 5x slower on
  // software GL, so off (the default format asks Qt for none either).
  w.SetMultiSamples(0);
  w.SetFrameBlitModeToNoBlit();
  w.SetReadyForRendering(false);
  for (const unsigned long ev :
       {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
        vtkCommand::WindowSupportsOpenGLEvent, vtkCommand::WindowIsDirectEvent, vtkCommand::WindowFrameEvent})
    d_->window_observers.push_back(w.AddObserver(ev, d_.get(), &Impl::onWindowEvent));

  d_->interactor->SetRenderWindow(&w);
  d_->interactor->SetInteractorStyle(d_->style);
  d_->interactor->EnableRenderOff();
  d_->render_observer =
      d_->interactor->AddObserver(vtkCommand::RenderEvent, d_.get(), &Impl::onInteractorRender);
  d_->interactor->Initialize();
}

VtkWidget::~VtkWidget() {
  // Disconnect first: QOpenGLWidget's destructor destroys the context, whose aboutToBeDestroyed would
  // otherwise call releaseVtkGraphics() on this already destroyed subclass.
  if (d_->context_connection) disconnect(d_->context_connection);
  if (d_->initialized) {
    makeCurrent();  // outside VTK's framebuffer setup, the widget's makeCurrent is the right one here
    releaseVtkGraphics();
    doneCurrent();
  }
  d_->interactor->RemoveObserver(d_->render_observer);
  for (const unsigned long id : d_->window_observers)
    d_->window->RemoveObserver(id);
  d_->window_observers.clear();
}

void VtkWidget::setDefaultFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(kMinMajor, kMinMinor);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);
  f.setStereo(false);
  QSurfaceFormat::setDefaultFormat(f);
}

bool VtkWidget::probeOpenGL(QString* reason) {
  // The probe's finding is cached, its words are not: the operator may switch the language later.
  struct Probe {
    bool ok = false;
    bool context = false;  // an OpenGL context could be created
    QString version;       // of that context
  };
  static std::optional<Probe> cached;
  if (!cached) {
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
      // No cache: the application may exist later.
      if (reason) *reason = tr("3D view unavailable: no GUI application");
      return false;
    }
    QOffscreenSurface surface;
    surface.setFormat(QSurfaceFormat::defaultFormat());
    surface.create();
    QOpenGLContext ctx;
    ctx.setFormat(QSurfaceFormat::defaultFormat());
    Probe p;
    if (ctx.create() && surface.isValid()) {
      const QSurfaceFormat f = ctx.format();
      p.context = true;
      p.ok = f.version() >= qMakePair(kMinMajor, kMinMinor);
      p.version = versionText(f);
    }
    cached = p;
  }
  if (g_simulate_old_gl) {
    if (reason) *reason = tooOldText(QStringLiteral("OpenGL 2.1 (simulated)"));
    return false;
  }
  if (reason)
    *reason = cached->ok        ? QString()
              : cached->context ? tooOldText(QStringLiteral("OpenGL ") + cached->version)
                                : tooOldText(tr("no OpenGL context could be created"));
  return cached->ok;
}

void VtkWidget::simulateOldOpenGLForTesting(bool old) {
  g_simulate_old_gl = old;
}

vtkGenericOpenGLRenderWindow* VtkWidget::renderWindow() const {
  return d_->window;
}
vtkRenderWindowInteractor* VtkWidget::interactor() const {
  return d_->interactor;
}
bool VtkWidget::glOk() const {
  return d_->gl_ok;
}
QString VtkWidget::glInfo() const {
  return d_->info;
}
int VtkWidget::paintedFrames() const {
  return d_->painted;
}

void VtkWidget::requestRender() {
  d_->needs_render = true;
  update();
}

bool VtkWidget::renderNow(bool finish) {
  if (!d_->gl_ok || !d_->initialized || !isVisible()) return false;
  // Through the event loop, as every frame the operator sees: QWidget::repaint() does not paint a
  // QOpenGLWidget synchronously (its window composes it on its own schedule).
  QEventLoop loop;
  const int before = d_->painted;
  const auto done = connect(this, &QOpenGLWidget::frameSwapped, &loop, [&] {
    if (d_->painted != before) loop.quit();  // swapped a composition that holds the new frame
  });
  QTimer timeout;
  timeout.setSingleShot(true);
  connect(&timeout, &QTimer::timeout, &loop, &QEventLoop::quit);
  requestRender();
  timeout.start(5000);
  loop.exec(QEventLoop::ExcludeUserInputEvents);
  disconnect(done);
  if (d_->painted == before) return false;
  if (finish) {
    makeCurrent();
    context()->functions()->glFinish();
    doneCurrent();
  }
  return true;
}

void VtkWidget::initializeGL() {
  QOpenGLContext* ctx = context();
  const QSurfaceFormat f = ctx->format();
  auto* gl = ctx->functions();
  auto str = [gl](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(gl->glGetString(name));
    return s ? QString::fromLatin1(s) : QString();
  };
  d_->info = QStringLiteral("OpenGL %1 (%2), %3")
                 .arg(str(GL_VERSION),
                      f.profile() == QSurfaceFormat::CoreProfile ? QStringLiteral("core profile")
                                                                 : QStringLiteral("compatibility profile"),
                      str(GL_RENDERER));
  if (f.version() < qMakePair(kMinMajor, kMinMinor) || g_simulate_old_gl) {
    // VTK 9.1 crashes on these contexts: never hand it one.
    d_->gl_ok = false;
    Q_EMIT glUnavailable(tooOldText(QStringLiteral("OpenGL ") + versionText(f)));
    return;
  }
  d_->gl_ok = true;
  // This runs again when the widget moves to another top-level window (a new context): the old
  // context's resources are released when it goes.
  if (d_->context_connection) disconnect(d_->context_connection);
  d_->context_connection = connect(
      ctx, &QOpenGLContext::aboutToBeDestroyed, this,
      [this] {
        makeCurrent();
        releaseVtkGraphics();
        doneCurrent();
      },
      Qt::DirectConnection);

  auto& w = *d_->window;
  // VTK draws wide lines with its geometry shader when the hardware limit is 1 (core profile).
  w.SetForceMaximumHardwareLineWidth(1);
  w.SetReadyForRendering(true);
  w.SetOwnContext(0);
  w.OpenGLInitContext();
  d_->initialized = true;
  d_->needs_render = true;
}

void VtkWidget::releaseVtkGraphics() {
  if (!d_->initialized) return;
  d_->window->Finalize();  // releases every renderer's and mapper's GL resources
  d_->window->SetReadyForRendering(false);
  d_->initialized = false;
}

void VtkWidget::resizeGL(int, int) {
  const qreal dpr = devicePixelRatioF();
  const int w = qRound(width() * dpr), h = qRound(height() * dpr);
  d_->interactor->UpdateSize(w, h);
  d_->window->SetSize(w, h);
  if (const QScreen* s = screen()) {
    const QSize ss = s->size() * dpr;
    d_->window->SetScreenSize(ss.width(), ss.height());
  }
  d_->window->SetDPI(qRound(72 * dpr));  // VTK font sizes are points at this DPI
  d_->needs_render = true;
}

void VtkWidget::paintGL() {
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  if (!d_->gl_ok || !d_->initialized) {
    f->glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    f->glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  d_->in_paint = true;
  if (d_->needs_render) {
    d_->needs_render = false;
    d_->window->Render();  // into VTK's own framebuffer
  }
  // Present: VTK's display framebuffer into Qt's, all of it.
  const qreal dpr = devicePixelRatioF();
  const int w = qRound(width() * dpr), h = qRound(height() * dpr);
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffer = GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &buffer);
  const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) f->glDisable(GL_SCISSOR_TEST);
  if (auto* fbo = d_->window->GetRenderFramebuffer()) {
    const int* size = fbo->GetLastSize();
    d_->window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
  // Alpha to 1: otherwise the compositor blends the view with what is behind the window (Mesa).
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glViewport(0, 0, w, h);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (scissor) f->glEnable(GL_SCISSOR_TEST);
  d_->in_paint = false;
  ++d_->painted;
  Q_EMIT framePainted();
}

void VtkWidget::mousePressEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      d_->forwardMouse(e, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      d_->forwardMouse(e, vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      d_->forwardMouse(e, vtkCommand::RightButtonPressEvent);
      break;
    default:
      QOpenGLWidget::mousePressEvent(e);
      return;
  }
  e->accept();
}

void VtkWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      d_->forwardMouse(e, vtkCommand::LeftButtonPressEvent, 1);
      break;
    case Qt::MiddleButton:
      d_->forwardMouse(e, vtkCommand::MiddleButtonPressEvent, 1);
      break;
    case Qt::RightButton:
      d_->forwardMouse(e, vtkCommand::RightButtonPressEvent, 1);
      break;
    default:
      QOpenGLWidget::mouseDoubleClickEvent(e);
      return;
  }
  e->accept();
}

void VtkWidget::mouseReleaseEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      d_->forwardMouse(e, vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      d_->forwardMouse(e, vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      d_->forwardMouse(e, vtkCommand::RightButtonReleaseEvent);
      break;
    default:
      QOpenGLWidget::mouseReleaseEvent(e);
      return;
  }
  e->accept();
}

void VtkWidget::mouseMoveEvent(QMouseEvent* e) {
  d_->forwardMouse(e, vtkCommand::MouseMoveEvent);
  e->accept();
}

void VtkWidget::wheelEvent(QWheelEvent* e) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = e->position() * dpr;
  const auto mods = e->modifiers();
  d_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() + 0.5), static_cast<int>(p.y() + 0.5),
                                           (mods & Qt::ControlModifier) ? 1 : 0,
                                           (mods & Qt::ShiftModifier) ? 1 : 0);
  const QPoint delta = e->angleDelta();
  if (delta.y() > 0)
    d_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
  else if (delta.y() < 0)
    d_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
  else if (delta.x() > 0)
    d_->interactor->InvokeEvent(vtkCommand::MouseWheelRightEvent, e);
  else if (delta.x() < 0)
    d_->interactor->InvokeEvent(vtkCommand::MouseWheelLeftEvent, e);
  e->accept();
}

void VtkWidget::keyPressEvent(QKeyEvent* e) {
  d_->forwardKey(e, vtkCommand::KeyPressEvent);
  QOpenGLWidget::keyPressEvent(e);  // ignored: a parent may still act on it
}

void VtkWidget::keyReleaseEvent(QKeyEvent* e) {
  d_->forwardKey(e, vtkCommand::KeyReleaseEvent);
  QOpenGLWidget::keyReleaseEvent(e);
}

void VtkWidget::enterEvent(QEnterEvent* e) {
  const QPointF p = e->position() * devicePixelRatioF();
  d_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() + 0.5), static_cast<int>(p.y() + 0.5));
  d_->interactor->InvokeEvent(vtkCommand::EnterEvent, e);
  QOpenGLWidget::enterEvent(e);
}

void VtkWidget::leaveEvent(QEvent* e) {
  d_->interactor->InvokeEvent(vtkCommand::LeaveEvent, e);
  QOpenGLWidget::leaveEvent(e);
}

}  // namespace wirecal::ui
