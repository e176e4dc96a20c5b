#pragma once
// One camera's image with switchable overlays (skeletons of several kinds, the annotation being
// edited, proposals), as core computes them (overlay/view_overlays.hpp); the view draws them in
// their identity's colour. Zoom with the wheel, pan with the right or middle button, a double click
// enlarges the view (and never places anything). A left click reports the armed joint's pixel
// once it cannot be the start of a double click; a left drag moves a placed joint. The view only
// reports: what a click does is the annotation tool's rule.

#include <optional>
#include <vector>

#include <QColor>
#include <QImage>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "annotation/joint_proposals.hpp"
#include "dataset/annotations.hpp"
#include "overlay/view_overlays.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

// The joint's initials as drawn beside it ("H", "RW", ...), translated.
QString jointInitials(int joint);

class CameraView : public QWidget {
  Q_OBJECT
public:
  explicit CameraView(int cameraIndex, const QString& name, QWidget* parent = nullptr);

  int cameraIndex() const { return camera_; }
  void setImageSize(QSize size);  // the calibrated size, used until the image arrives
  QSize imageSize() const { return imageSize_; }
  void setImage(const QImage& image);
  const QImage& image() const { return image_; }
  // Why the image cannot be shown (missing, unreadable); drawn as a placeholder. Empty: none.
  void setImageProblem(const QString& problem);
  const QString& imageProblem() const { return problem_; }

  // Everything core computed for this view: skeletons, the annotation and its proposals.
  void showOverlays(const ViewOverlays& overlays);
  void setOverlays(std::vector<OverlaySkeleton> overlays);
  const std::vector<OverlaySkeleton>& overlays() const { return overlays_; }
  // What is written above a skeleton: a fused person's track ("T2", "T2 (filled)"), or nothing.
  static QString label(const OverlaySkeleton& overlay);
  void setOverlayVisible(OverlayKind kind, bool visible);
  bool overlayVisible(OverlayKind kind) const { return visible_[static_cast<int>(kind)]; }
  // The editable annotation of the current person in this view (drawn on top, draggable): right
  // joints solid, left joints hollow, bones of the left side lighter.
  void setAnnotation(const std::optional<PersonAnnotation>& annotation, QColor color);
  // The proposals in this view (their camera field is ignored).
  void setProposals(std::vector<JointProposal> proposals);
  const std::vector<JointProposal>& proposals() const { return proposals_; }
  void setArmedJoint(int joint);
  void setShowInitials(bool always);
  void setSelected(bool selected);
  // The detection (overlay index) picked with Shift+click, drawn highlighted; -1 for none.
  int pickedOverlay() const { return picked_; }
  void clearPickedOverlay();
  // Under the mouse: a joint of the annotation, or a proposal's joint; -1 for none.
  int hoveredJoint() const { return hoveredJoint_; }
  int hoveredProposal() const { return hoveredProposal_; }

  // Image pixel (0-based, pixel centres at integers) <-> widget coordinates.
  QPointF imageToWidget(QPointF pixel) const;
  QPointF widgetToImage(QPointF point) const;
  void fit();
  double zoom() const { return scale_; }
  // A click waiting to tell whether a second one makes it a double click; reported now.
  void flushPendingClick();
  bool hasPendingClick() const { return pendingClick_.has_value(); }

signals:
  void jointPlaced(int camera, int joint, QPointF pixel);
  void jointMoved(int camera, int joint, QPointF from, QPointF to);
  void activated(int camera);
  // The mouse entered the view or moved in it: keys now act here.
  void hovered(int camera);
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
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  void drawSkeleton(QPainter& p, const Skeleton2D& s, const QColor& color, bool dashed, double radius,
                    const std::optional<PerJoint<bool>>& jointFar = std::nullopt) const;
  void drawLabel(QPainter& p, const OverlaySkeleton& o) const;
  void drawAnnotation(QPainter& p) const;
  void drawProposals(QPainter& p) const;
  void drawPlaceholder(QPainter& p, const QRectF& target) const;
  int jointNear(QPointF widgetPoint) const;
  int proposalNear(QPointF widgetPoint) const;
  int overlayNear(QPointF widgetPoint) const;
  void updateHover(QPointF widgetPoint);
  QSize contentSize() const;

  int camera_;
  QString name_;
  QImage image_;
  QString problem_;
  QSize imageSize_{640, 480};
  std::vector<OverlaySkeleton> overlays_;
  bool visible_[static_cast<int>(OverlayKind::Count)] = {true, true, false, true};
  std::optional<PersonAnnotation> annotation_;
  QColor annotationColor_ = Qt::white;
  std::vector<JointProposal> proposals_;
  bool jointsCompared_ = false;  // fused joints marked against the annotation: the legend says how
  int armed_ = -1;
  int picked_ = -1;
  int hoveredJoint_ = -1;
  int hoveredProposal_ = -1;
  bool initials_ = false;
  bool selected_ = false;
  bool fitted_ = true;
  double scale_ = 1.0;
  QPointF offset_;  // widget position of image pixel (-0.5, -0.5)
  QPoint lastMouse_;
  QPoint pressAt_;
  Qt::MouseButton button_ = Qt::NoButton;
  int dragJoint_ = -1;
  bool dragging_ = false;
  QPointF dragFrom_;
  // A click on the image waits for the double-click interval: a second click enlarges instead.
  struct PendingClick {
    int joint;
    QPointF pixel;
    QPoint at;  // widget position
  };
  bool secondPress_ = false;  // a press that may turn into a double click
  std::optional<PendingClick> pendingClick_;
  QTimer pendingTimer_;
};

}  // namespace mvreid
