#pragma once
// The 3D view: a QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow, with a PCL visualizer
// built on that renderer and window (DESIGN.md: never QVTKOpenGLNativeWidget, whose Debian
// build links Qt5). The camera is driven directly from Qt's mouse and wheel events:
// left drag orbits, right or middle drag pans, the wheel zooms, a click selects a camera.

#include <memory>
#include <optional>
#include <vector>

#include <QOpenGLWidget>
#include <QPoint>
#include <vtkSmartPointer.h>

#include "scene_builder.hpp"

class vtkGenericOpenGLRenderWindow;
class vtkObject;
class vtkRenderer;
namespace pcl::visualization {
class PCLVisualizer;
}

namespace mvreid {

class SceneView : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  // The OpenGL format VTK needs (3.2 core, no multisampling); set it as the application
  // default before the QApplication is created.
  static QSurfaceFormat defaultFormat();

  void setRig(const Rig& rig);
  void setSkeletons(const std::vector<scene::SceneSkeleton>& skeletons);
  void setSelectedCamera(int index);
  void setPeopleFloor(const std::optional<FloorPlane>& plane);
  void resetView();

  scene::SceneBuilder& scene() { return *scene_; }
  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  pcl::visualization::PCLVisualizer& visualizer() { return *visualizer_; }

  // Display pixel (VTK convention, origin bottom-left, device pixels) -> widget point.
  QPoint displayToWidget(double x, double y) const;

signals:
  void cameraClicked(int index);

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  void onMakeCurrent(vtkObject*, unsigned long, void*);
  void onIsCurrent(vtkObject*, unsigned long, void* callData);
  void onFrame(vtkObject*, unsigned long, void*);
  void orbit(const QPoint& delta);
  void pan(const QPoint& delta);
  void zoom(double factor);
  QSize deviceSize() const;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<pcl::visualization::PCLVisualizer> visualizer_;
  std::unique_ptr<scene::SceneBuilder> scene_;
  std::vector<unsigned long> observers_;
  bool glReady_ = false;
  QPoint pressPos_;
  QPoint lastPos_;
  Qt::MouseButton dragButton_ = Qt::NoButton;
  bool dragged_ = false;
};

}  // namespace mvreid
