#include "scene_view.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <pcl/visualization/pcl_visualizer.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "vtk_context_bridge.hpp"

namespace mvreid {

QSurfaceFormat SceneView::defaultFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setSamples(0);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return format;
}

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
  setFormat(defaultFormat());
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);

  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetReadyForRendering(false);  // until the Qt context exists
  window_->SetMultiSamples(0);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();

  vtkSmartPointer<vtkRenderWindow> window = window_.Get();
  visualizer_ = std::make_unique<pcl::visualization::PCLVisualizer>(renderer_, window, "mvreid", false);
  visualizer_->setShowFPS(false);
  visualizer_->setBackgroundColor(0.11, 0.12, 0.14);
  // Opaque, or Qt composites the widget with VTK's zero background alpha.
  renderer_->SetBackgroundAlpha(1.0);
  if (!window_->HasRenderer(renderer_)) {
    window_->AddRenderer(renderer_);
  }

  scene_ = std::make_unique<scene::SceneBuilder>(renderer_);

  observers_.push_back(window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &SceneView::onMakeCurrent));
  observers_.push_back(window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &SceneView::onIsCurrent));
  observers_.push_back(window_->AddObserver(vtkCommand::WindowFrameEvent, this, &SceneView::onFrame));
}

SceneView::~SceneView() {
  for (unsigned long tag : observers_) {
    window_->RemoveObserver(tag);
  }
  if (context()) {
    disconnect(context(), nullptr, this, nullptr);
  }
  if (glReady_ && context()) {
    makeCurrent();
    scene_.reset();
    vtkbridge::releaseGraphics(window_);
    glReady_ = false;
    doneCurrent();
  }
  scene_.reset();
  visualizer_.reset();
}

vtkRenderer* SceneView::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* SceneView::renderWindow() const { return window_; }

QSize SceneView::deviceSize() const {
  const double dpr = devicePixelRatioF();
  return {static_cast<int>(std::lround(width() * dpr)), static_cast<int>(std::lround(height() * dpr))};
}

void SceneView::setRig(const Rig& rig) {
  scene_->setRig(rig);
  scene_->resetView();
  update();
}

void SceneView::setSkeletons(const std::vector<scene::SceneSkeleton>& skeletons) {
  scene_->setSkeletons(skeletons);
  update();
}

void SceneView::setPeopleFloor(const std::optional<FloorPlane>& plane) {
  scene_->setPeopleFloor(plane);
  update();
}

void SceneView::setSelectedCamera(int index) {
  scene_->setSelectedCamera(index);
  update();
}

void SceneView::resetView() {
  scene_->resetView();
  update();
}

QPoint SceneView::displayToWidget(double x, double y) const {
  const double dpr = devicePixelRatioF();
  const QSize size = deviceSize();
  return {static_cast<int>(std::floor(x / dpr)), static_cast<int>(std::floor((size.height() - 1 - y) / dpr))};
}

void SceneView::initializeGL() {
  vtkbridge::initializeFromCurrentContext(window_);
  glReady_ = true;
  // Qt destroys the context before the widget when the window closes: free VTK's objects first.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    if (glReady_) {
      makeCurrent();
      vtkbridge::releaseGraphics(window_);
      glReady_ = false;
      doneCurrent();
    }
  });
}

void SceneView::resizeGL(int, int) {
  const QSize size = deviceSize();
  window_->SetSize(size.width(), size.height());
  renderer_->ResetCameraClippingRange();
}

void SceneView::paintGL() {
  if (!glReady_) {
    vtkbridge::initializeFromCurrentContext(window_);
    glReady_ = true;
  }
  const QSize size = deviceSize();
  if (window_->GetSize()[0] != size.width() || window_->GetSize()[1] != size.height()) {
    window_->SetSize(size.width(), size.height());
  }
  renderer_->ResetCameraClippingRange();
  vtkbridge::renderInto(window_, defaultFramebufferObject(), size.width(), size.height());
}

void SceneView::onMakeCurrent(vtkObject*, unsigned long, void*) {
  if (context() && QOpenGLContext::currentContext() != context()) {
    makeCurrent();
  }
}

void SceneView::onIsCurrent(vtkObject*, unsigned long, void* callData) {
  *static_cast<bool*>(callData) = context() && QOpenGLContext::currentContext() == context();
}

void SceneView::onFrame(vtkObject*, unsigned long, void*) {}

void SceneView::mousePressEvent(QMouseEvent* event) {
  pressPos_ = lastPos_ = event->position().toPoint();
  dragButton_ = event->button();
  dragged_ = false;
  event->accept();
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (dragButton_ == Qt::NoButton) {
    return;
  }
  const QPoint pos = event->position().toPoint();
  const QPoint delta = pos - lastPos_;
  lastPos_ = pos;
  if ((pos - pressPos_).manhattanLength() > 3) {
    dragged_ = true;
  }
  if (dragButton_ == Qt::LeftButton) {
    orbit(delta);
  } else {
    pan(delta);
  }
  event->accept();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && !dragged_) {
    const double dpr = devicePixelRatioF();
    const QSize size = deviceSize();
    const QPointF p = event->position() * dpr;
    const auto hit = scene_->cameraAtDisplay(p.x(), size.height() - 1 - p.y(), size.width(), size.height());
    if (hit) {
      scene_->setSelectedCamera(static_cast<int>(*hit));
      update();
      emit cameraClicked(static_cast<int>(*hit));
    }
  }
  dragButton_ = Qt::NoButton;
  event->accept();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* event) {
  resetView();
  event->accept();
}

void SceneView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  zoom(std::pow(1.15, steps));
  event->accept();
}

void SceneView::orbit(const QPoint& delta) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->Azimuth(-0.4 * delta.x());
  cam->Elevation(0.4 * delta.y());
  cam->OrthogonalizeViewUp();
  update();
}

void SceneView::pan(const QPoint& delta) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  double fp[3], pos[3], up[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->GetViewUp(up);
  const Eigen::Vector3d f(fp), p(pos), u(up);
  const Eigen::Vector3d forward = (f - p).normalized();
  const Eigen::Vector3d right = forward.cross(u).normalized();
  // One pixel moves the focal plane by its size in the view.
  const double distance = (f - p).norm();
  const double perPixel = 2.0 * distance * std::tan(cam->GetViewAngle() * M_PI / 360.0) / std::max(1, height());
  const Eigen::Vector3d shift = (-delta.x() * right + delta.y() * u.normalized()) * perPixel;
  const Eigen::Vector3d newFocus = f + shift;
  const Eigen::Vector3d newPosition = p + shift;
  cam->SetFocalPoint(newFocus.data());
  cam->SetPosition(newPosition.data());
  update();
}

void SceneView::zoom(double factor) {
  renderer_->GetActiveCamera()->Dolly(factor);
  update();
}

}  // namespace mvreid
