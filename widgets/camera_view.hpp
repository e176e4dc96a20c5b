#pragma once
// One camera's image with switchable overlays (skeletons of several kinds, annotated joints,
// reprojection proposals). Zoom with the wheel, pan with the right or middle button, fit on
// double click. A left click places the armed joint, a left drag moves a placed one.

#include <optional>
#include <vector>

#include <QColor>
#include <QImage>
#include <QString>
#include <QWidget>

#include "dataset/annotations.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

enum class OverlayKind { Detection = 0, Fused, Candidates, GroundTruth, Count };

struct OverlaySkeleton {
  OverlayKind kind = OverlayKind::GroundTruth;
  Skeleton2D skeleton;
  QColor color;
  bool dashed = false;
  // Optional per-joint colours (e.g. error within/beyond the detection radius).
  std::optional<PerJoint<QColor>> jointColors;
  // Per joint, whether it lies beyond the detection radius of the annotation: such joints are
  // drawn as crosses, the others as discs ringed in white (shape, not colour, so the identity
  // colour stays readable).
  std::optional<PerJoint<bool>> jointFar;
};

// A proposed joint position from triangulation of the other views.
struct JointProposal {
  int joint = 0;
  QPointF pixel;
  double errorPx = 0.0;  // mean reprojection error in the views that were marked
};

class CameraView : public QWidget {
  Q_OBJECT
public:
  explicit CameraView(int cameraIndex, const QString& name, QWidget* parent = nullptr);

  int cameraIndex() const { return camera_; }
  void setImageSize(QSize size);  // the calibrated size, used until the image arrives
  QSize imageSize() const { return imageSize_; }
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }

  void setOverlays(std::vector<OverlaySkeleton> overlays);
  const std::vector<OverlaySkeleton>& overlays() const { return overlays_; }
  void setOverlayVisible(OverlayKind kind, bool visible);
  bool overlayVisible(OverlayKind kind) const { return visible_[static_cast<int>(kind)]; }
  // The editable annotation of the current person in this view (drawn on top, draggable).
  void setAnnotation(const std::optional<PersonAnnotation>& annotation, QColor color);
  void setProposals(std::vector<JointProposal> proposals);
  void setArmedJoint(int joint) { armed_ = joint; }
  void setSelected(bool selected);
  // A line explaining the overlay's marks, drawn in the bottom left corner (empty: none).
  void setLegend(const QString& legend);
  // The detection (overlay index) picked with Shift+click, drawn highlighted; -1 for none.
  int pickedOverlay() const { return picked_; }
  void clearPickedOverlay();

  // Image pixel (0-based, pixel centres at integers) <-> widget coordinates.
  QPointF imageToWidget(QPointF pixel) const;
  QPointF widgetToImage(QPointF point) const;
  void fit();
  double zoom() const { return scale_; }

signals:
  void jointPlaced(int camera, int joint, QPointF pixel);
  void jointMoved(int camera, int joint, QPointF from, QPointF to);
  void activated(int camera);
  void enlargeRequested(int camera);
  // Shift+click near a joint of a shown detection, candidate or fused skeleton.
  void detectionPicked(int camera, const Skeleton2D& skeleton);

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  void drawSkeleton(QPainter& p, const Skeleton2D& s, const QColor& color, bool dashed,
                    const std::optional<PerJoint<QColor>>& jointColors, double radius,
                    const std::optional<PerJoint<bool>>& jointFar = std::nullopt) const;
  int jointNear(QPointF widgetPoint) const;
  int overlayNear(QPointF widgetPoint) const;
  QSize contentSize() const;

  int camera_;
  QString name_;
  QImage image_;
  QSize imageSize_{640, 480};
  std::vector<OverlaySkeleton> overlays_;
  bool visible_[static_cast<int>(OverlayKind::Count)] = {true, true, false, true};
  std::optional<PersonAnnotation> annotation_;
  QColor annotationColor_ = Qt::white;
  std::vector<JointProposal> proposals_;
  QString legend_;
  int armed_ = -1;
  int picked_ = -1;
  bool selected_ = false;
  bool fitted_ = true;
  double scale_ = 1.0;
  QPointF offset_;  // widget position of image pixel (-0.5, -0.5)
  QPoint lastMouse_;
  Qt::MouseButton button_ = Qt::NoButton;
  int dragJoint_ = -1;
  QPointF dragFrom_;
};

}  // namespace mvreid
