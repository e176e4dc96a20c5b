#include "camera_view.hpp"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QCoreApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QStyleHints>
#include <QToolTip>
#include <QWheelEvent>

#include "evaluation/pose_evaluation.hpp"
#include "widgets/scene_builder.hpp"

namespace mvreid {

namespace {
constexpr double kPickRadiusPx = 8.0;  // widget pixels

// The view whose click waits for a possible double click: a press anywhere reports it first.
QPointer<CameraView>& pendingView() {
  static QPointer<CameraView> view;
  return view;
}

// A press on any other widget (the joint list, a button) happens after the waiting click.
class PendingClickFlusher : public QObject {
public:
  bool eventFilter(QObject* watched, QEvent* event) override {
    // Widgets only: the window system's press reaches the top-level window first.
    if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::KeyPress) {
      CameraView* waiting = pendingView();
      if (waiting && watched != waiting && qobject_cast<QWidget*>(watched)) waiting->flushPendingClick();
    }
    return false;
  }
};

void watchPresses() {
  static PendingClickFlusher* flusher = [] {
    auto* f = new PendingClickFlusher;
    QCoreApplication::instance()->installEventFilter(f);
    return f;
  }();
  (void)flusher;
}

bool leftSide(int joint) { return jointName(joint).starts_with("left_"); }
bool rightSide(int joint) { return jointName(joint).starts_with("right_"); }

// Left joints and bones in a lighter tint of the person's colour.
QColor leftTint(const QColor& c) { return c.lighter(160); }

QColor identityColor(int identity) {
  if (identity == kNoIdentity) return QColor(210, 230, 255);
  const scene::Rgb c = scene::identityColor(identity);
  return QColor(c.r, c.g, c.b);
}

// A skeleton in its identity's colour: best detections lighter, candidates faint.
QColor overlayColor(const OverlaySkeleton& o) {
  QColor c = identityColor(o.identity);
  if (o.kind == OverlayKind::Detection) c = c.lighter(140);
  if (o.kind == OverlayKind::Candidates) c.setAlpha(110);
  return c;
}

// Per joint its label (the core's, skeleton.cpp, shown through QCoreApplication::translate(
// "joints", jointLabel(j)); marked here so lupdate collects them) and the initials drawn beside it.
struct JointTexts {
  const char* label;
  const char* initials;
};
constexpr JointTexts kJointTexts[kJointCount] = {
    {QT_TRANSLATE_NOOP("joints", "Head"), QT_TRANSLATE_NOOP("joint initials", "H")},
    {QT_TRANSLATE_NOOP("joints", "Neck"), QT_TRANSLATE_NOOP("joint initials", "N")},
    {QT_TRANSLATE_NOOP("joints", "Right shoulder"), QT_TRANSLATE_NOOP("joint initials", "RS")},
    {QT_TRANSLATE_NOOP("joints", "Right elbow"), QT_TRANSLATE_NOOP("joint initials", "RE")},
    {QT_TRANSLATE_NOOP("joints", "Right wrist"), QT_TRANSLATE_NOOP("joint initials", "RW")},
    {QT_TRANSLATE_NOOP("joints", "Left shoulder"), QT_TRANSLATE_NOOP("joint initials", "LS")},
    {QT_TRANSLATE_NOOP("joints", "Left elbow"), QT_TRANSLATE_NOOP("joint initials", "LE")},
    {QT_TRANSLATE_NOOP("joints", "Left wrist"), QT_TRANSLATE_NOOP("joint initials", "LW")},
    {QT_TRANSLATE_NOOP("joints", "Right hip"), QT_TRANSLATE_NOOP("joint initials", "RH")},
    {QT_TRANSLATE_NOOP("joints", "Right knee"), QT_TRANSLATE_NOOP("joint initials", "RK")},
    {QT_TRANSLATE_NOOP("joints", "Right ankle"), QT_TRANSLATE_NOOP("joint initials", "RA")},
    {QT_TRANSLATE_NOOP("joints", "Left hip"), QT_TRANSLATE_NOOP("joint initials", "LH")},
    {QT_TRANSLATE_NOOP("joints", "Left knee"), QT_TRANSLATE_NOOP("joint initials", "LK")},
    {QT_TRANSLATE_NOOP("joints", "Left ankle"), QT_TRANSLATE_NOOP("joint initials", "LA")},
};

QString jointText(int joint) { return QCoreApplication::translate("joints", jointLabel(joint).data()); }

}  // namespace

QString jointInitials(int joint) { return QCoreApplication::translate("joint initials", kJointTexts[joint].initials); }

CameraView::CameraView(int cameraIndex, const QString& name, QWidget* parent)
    : QWidget(parent), camera_(cameraIndex), name_(name) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  pendingTimer_.setSingleShot(true);
  connect(&pendingTimer_, &QTimer::timeout, this, &CameraView::flushPendingClick);
}

void CameraView::setImageSize(QSize size) {
  if (size.isValid() && size != imageSize_) {
    imageSize_ = size;
    if (fitted_) fit();
  }
  update();
}

void CameraView::setImage(const QImage& image) {
  image_ = image;
  if (!image_.isNull()) setImageSize(image_.size());
  update();
}

void CameraView::setImageProblem(const QString& problem) {
  problem_ = problem;
  setToolTip(problem);
  update();
}

void CameraView::showOverlays(const ViewOverlays& o) {
  setOverlays(o.skeletons);
  jointsCompared_ = o.jointsCompared;
  setAnnotation(o.annotation, identityColor(o.annotationIdentity));
  setProposals(o.proposals);
}

void CameraView::setOverlays(std::vector<OverlaySkeleton> overlays) {
  // Keep the picked detection if the new list still holds it.
  std::optional<Skeleton2D> picked;
  if (picked_ >= 0 && picked_ < static_cast<int>(overlays_.size())) picked = overlays_[static_cast<std::size_t>(picked_)].skeleton;
  overlays_ = std::move(overlays);
  picked_ = -1;
  if (picked) {
    for (std::size_t i = 0; i < overlays_.size() && picked_ < 0; ++i) {
      const Skeleton2D& s = overlays_[i].skeleton;
      bool same = true;
      for (int j = 0; j < kJointCount && same; ++j)
        same = s.valid[static_cast<std::size_t>(j)] == picked->valid[static_cast<std::size_t>(j)] &&
               (!s.valid[static_cast<std::size_t>(j)] || s.joints[static_cast<std::size_t>(j)] == picked->joints[static_cast<std::size_t>(j)]);
      if (same) picked_ = static_cast<int>(i);
    }
  }
  update();
}

void CameraView::clearPickedOverlay() {
  picked_ = -1;
  update();
}

int CameraView::overlayNear(QPointF widgetPoint) const {
  int best = -1;
  double bestD = kPickRadiusPx;
  for (std::size_t i = 0; i < overlays_.size(); ++i) {
    const OverlaySkeleton& o = overlays_[i];
    if (!visible_[static_cast<int>(o.kind)] || o.kind == OverlayKind::GroundTruth) continue;
    for (int j = 0; j < kJointCount; ++j) {
      if (!o.skeleton.valid[static_cast<std::size_t>(j)]) continue;
      const auto& q = o.skeleton.joints[static_cast<std::size_t>(j)];
      const QPointF d = imageToWidget({q.x(), q.y()}) - widgetPoint;
      // Later overlays are drawn on top: they win ties.
      if (const double dist = std::hypot(d.x(), d.y()); dist <= bestD) {
        bestD = dist;
        best = static_cast<int>(i);
      }
    }
  }
  return best;
}

void CameraView::setOverlayVisible(OverlayKind kind, bool visible) {
  visible_[static_cast<int>(kind)] = visible;
  update();
}

void CameraView::setAnnotation(const std::optional<PersonAnnotation>& annotation, QColor color) {
  if (dragging_) return;  // the drag shows its own position until it is dropped
  annotation_ = annotation;
  annotationColor_ = color;
  update();
}

void CameraView::setProposals(std::vector<JointProposal> proposals) {
  proposals_ = std::move(proposals);
  update();
}

void CameraView::setArmedJoint(int joint) {
  armed_ = joint;
  update();
}

void CameraView::setShowInitials(bool always) {
  initials_ = always;
  update();
}

void CameraView::setSelected(bool selected) {
  selected_ = selected;
  update();
}

QSize CameraView::contentSize() const { return imageSize_.isValid() ? imageSize_ : QSize(640, 480); }

void CameraView::fit() {
  const QSize s = contentSize();
  scale_ = std::min(width() / double(s.width()), height() / double(s.height()));
  offset_ = QPointF((width() - s.width() * scale_) / 2.0, (height() - s.height() * scale_) / 2.0);
  fitted_ = true;
  update();
}

QPointF CameraView::imageToWidget(QPointF pixel) const { return offset_ + (pixel + QPointF(0.5, 0.5)) * scale_; }

QPointF CameraView::widgetToImage(QPointF point) const { return (point - offset_) / scale_ - QPointF(0.5, 0.5); }

void CameraView::resizeEvent(QResizeEvent*) {
  if (fitted_) fit();
}

void CameraView::drawSkeleton(QPainter& p, const Skeleton2D& s, const QColor& color, bool dashed, double radius,
                              const std::optional<PerJoint<bool>>& jointFar) const {
  // Small discs (candidates) get thin bones.
  for (const auto& [a, b] : skeletonBones()) {
    if (!s.valid[static_cast<std::size_t>(a)] || !s.valid[static_cast<std::size_t>(b)]) continue;
    QPen bone(leftSide(b) ? leftTint(color) : color, radius > 0.0 && radius < 3.0 ? 1.0 : 2.0);
    if (dashed) bone.setStyle(Qt::DashLine);
    p.setPen(bone);
    const auto& ja = s.joints[static_cast<std::size_t>(a)];
    const auto& jb = s.joints[static_cast<std::size_t>(b)];
    p.drawLine(imageToWidget({ja.x(), ja.y()}), imageToWidget({jb.x(), jb.y()}));
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (!s.valid[static_cast<std::size_t>(j)]) continue;
    const QColor& c = color;
    const auto& q = s.joints[static_cast<std::size_t>(j)];
    const QPointF at = imageToWidget({q.x(), q.y()});
    if (jointFar && (*jointFar)[static_cast<std::size_t>(j)]) {
      // Beyond the radius: a cross, dark under the colour so it reads on any image.
      const double r = radius * 1.6;
      for (const auto& [width, pen] : {std::pair{4.0, QColor(0, 0, 0, 200)}, std::pair{2.0, c}}) {
        p.setPen(QPen(pen, width, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(at + QPointF(-r, -r), at + QPointF(r, r));
        p.drawLine(at + QPointF(-r, r), at + QPointF(r, -r));
      }
      continue;
    }
    if (leftSide(j) && radius >= 3.0) {
      // Left joints are hollow: a ring of the same colour that hides nothing under its centre.
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(c, radius * 0.6));
      p.drawEllipse(at, radius * 0.7, radius * 0.7);
      if (jointFar) {
        p.setPen(QPen(Qt::white, 1.2));
        p.drawEllipse(at, radius, radius);
      }
      continue;
    }
    p.setPen(jointFar ? QPen(Qt::white, 1.2) : QPen(Qt::NoPen));
    p.setBrush(c);
    p.drawEllipse(at, radius, radius);
  }
  p.setBrush(Qt::NoBrush);
}

QString CameraView::label(const OverlaySkeleton& o) {
  if (!o.track) return {};
  return o.filled ? tr("T%1 (filled)").arg(*o.track) : tr("T%1").arg(*o.track);
}

void CameraView::drawLabel(QPainter& p, const OverlaySkeleton& o) const {
  const QString text = label(o);
  std::optional<QPointF> top;
  for (int j = 0; j < kJointCount; ++j) {
    if (!o.skeleton.valid[static_cast<std::size_t>(j)]) continue;
    const auto& q = o.skeleton.joints[static_cast<std::size_t>(j)];
    const QPointF at = imageToWidget({q.x(), q.y()});
    if (!top || at.y() < top->y()) top = at;
  }
  if (!top) return;
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  const QFontMetricsF m(bold);
  const QRectF box(top->x() - m.horizontalAdvance(text) / 2.0 - 4.0, top->y() - m.height() - 12.0,
                   m.horizontalAdvance(text) + 8.0, m.height() + 2.0);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0, 0, 0, 160));
  p.drawRoundedRect(box, 3, 3);
  p.setPen(overlayColor(o));
  p.drawText(box, Qt::AlignCenter, text);
  p.setBrush(Qt::NoBrush);
  p.setFont(font());
}

void CameraView::drawAnnotation(QPainter& p) const {
  const Skeleton2D sk = annotation_->skeleton();
  drawSkeleton(p, sk, annotationColor_, false, 0.0);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  small.setBold(true);
  for (int j = 0; j < kJointCount; ++j) {
    const auto& ja = annotation_->joints[static_cast<std::size_t>(j)];
    if (!ja.labelled()) continue;
    const QPointF w = imageToWidget({ja.x, ja.y});
    const bool occluded = ja.visibility == Visibility::Occluded;
    QColor fill = annotationColor_;
    if (occluded) fill.setAlpha(110);
    // Right (and centre) joints solid, left joints hollow rings: the convention of the field.
    if (leftSide(j)) {
      p.setPen(QPen(Qt::black, 1.0));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(w, 6.5, 6.5);
      p.setPen(QPen(occluded ? fill : leftTint(annotationColor_), 3.0));
      p.drawEllipse(w, 5.0, 5.0);
    } else {
      p.setPen(QPen(Qt::black, 1.0));
      p.setBrush(fill);
      p.drawEllipse(w, 5.5, 5.5);
    }
    if (occluded) {
      QPen ring(Qt::white, 1.2, Qt::DotLine);
      p.setPen(ring);
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(w, 8.5, 8.5);
    }
    if (j == armed_) {
      p.setPen(QPen(QColor(255, 230, 80), 1.5));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(w, 10.5, 10.5);
    }
    if (initials_ || j == hoveredJoint_) {
      p.setFont(small);
      const QString text = j == hoveredJoint_ ? jointText(j) : jointInitials(j);
      const QPointF at = w + QPointF(rightSide(j) ? -9.0 - QFontMetricsF(small).horizontalAdvance(text) : 9.0, 4.0);
      p.setPen(Qt::black);
      p.drawText(at + QPointF(1, 1), text);
      p.setPen(rightSide(j) || !leftSide(j) ? annotationColor_.lighter(130) : leftTint(annotationColor_));
      p.drawText(at, text);
    }
  }
  p.setBrush(Qt::NoBrush);
  p.setFont(font());
}

void CameraView::drawProposals(QPainter& p) const {
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  p.setFont(small);
  for (const auto& prop : proposals_) {
    const QPointF w = imageToWidget({prop.pixel.x(), prop.pixel.y()});
    // A proposal whose marks disagree is drawn as a warning.
    const QColor color = prop.warning ? QColor(255, 120, 40) : QColor(255, 255, 255);
    const bool hovered = prop.joint == hoveredProposal_;
    p.setPen(QPen(color, hovered || prop.joint == armed_ ? 2.5 : 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(w, 7.0, 7.0);
    const QString what = hovered || prop.joint == armed_ ? jointText(prop.joint) : jointInitials(prop.joint);
    const QString text = prop.warning ? tr("%1 (%2 px)!").arg(what).arg(prop.errorPx, 0, 'f', 1)
                                      : tr("%1 (%2 px)").arg(what).arg(prop.errorPx, 0, 'f', 1);
    p.setPen(Qt::black);
    p.drawText(w + QPointF(10, -5), text);
    p.setPen(color);
    p.drawText(w + QPointF(9, -6), text);
  }
  p.setFont(font());
}

void CameraView::drawPlaceholder(QPainter& p, const QRectF& target) const {
  p.fillRect(target, QColor(45, 47, 52));
  if (problem_.isEmpty()) {
    p.setPen(QColor(150, 150, 150));
    p.drawText(target, Qt::AlignCenter, tr("loading..."));
    return;
  }
  // A missing or unreadable image: hatched, with the reason.
  p.fillRect(target, QBrush(QColor(110, 70, 20), Qt::BDiagPattern));
  p.setPen(QColor(255, 190, 90));
  p.drawText(target.adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, tr("\u26a0 %1").arg(problem_));
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(28, 30, 34));
  const QSize s = contentSize();
  const QRectF target(imageToWidget({-0.5, -0.5}), QSizeF(s.width() * scale_, s.height() * scale_));
  if (!image_.isNull() && problem_.isEmpty()) {
    p.setRenderHint(QPainter::SmoothPixmapTransform, scale_ < 1.0);
    p.drawImage(target, image_);
  } else {
    drawPlaceholder(p, target);
  }
  p.setRenderHint(QPainter::Antialiasing, true);

  // Skeletons only inside the image: a person reprojected beside this camera's image is not in
  // it, and drawn in the letterbox it would look like part of the picture.
  p.setClipRect(target.intersected(QRectF(rect())));
  for (const auto& o : overlays_) {
    if (!visible_[static_cast<int>(o.kind)]) continue;
    drawSkeleton(p, o.skeleton, overlayColor(o), o.dashed, o.kind == OverlayKind::Candidates ? 2.0 : 3.5, o.jointFar);
  }

  if (picked_ >= 0 && picked_ < static_cast<int>(overlays_.size())) {
    const OverlaySkeleton& o = overlays_[static_cast<std::size_t>(picked_)];
    drawSkeleton(p, o.skeleton, QColor(255, 255, 255), false, 4.5);
    drawSkeleton(p, o.skeleton, overlayColor(o), false, 3.0, o.jointFar);
  }
  for (const auto& o : overlays_)
    if (o.track && visible_[static_cast<int>(o.kind)]) drawLabel(p, o);
  p.setClipping(false);

  if (annotation_) drawAnnotation(p);
  drawProposals(p);
  if (pendingClick_) {
    const QPointF w = imageToWidget(pendingClick_->pixel);
    p.setPen(QPen(annotationColor_, 1.5));
    p.drawLine(w - QPointF(6, 0), w + QPointF(6, 0));
    p.drawLine(w - QPointF(0, 6), w + QPointF(0, 6));
  }

  if (jointsCompared_ && visible_[static_cast<int>(OverlayKind::Fused)]) {
    const QString legend = tr("fused joint: \u25cf within %1 px of the annotation, \u2715 beyond").arg(kDetectionRadiusPx);
    const QRectF box(6, height() - 24, std::min<double>(width() - 12, p.fontMetrics().horizontalAdvance(legend) + 12), 18);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 150));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, legend);
    p.setBrush(Qt::NoBrush);
  }

  p.setPen(selected_ ? QColor(255, 200, 60) : QColor(90, 90, 90));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
  p.setPen(problem_.isEmpty() ? QColor(Qt::white) : QColor(255, 190, 90));
  QString label = problem_.isEmpty() ? name_ : tr("%1 (no image)").arg(name_);
  if (armed_ >= 0) label += QStringLiteral("  \u2022  ") + jointText(armed_);
  p.drawText(QRectF(6, 4, width() - 12, 20), Qt::AlignLeft | Qt::AlignVCenter, label);
}

int CameraView::jointNear(QPointF widgetPoint) const {
  if (!annotation_) return -1;
  int best = -1;
  double bestD = kPickRadiusPx;
  for (int j = 0; j < kJointCount; ++j) {
    const auto& ja = annotation_->joints[static_cast<std::size_t>(j)];
    if (!ja.labelled()) continue;
    const QPointF d = imageToWidget({ja.x, ja.y}) - widgetPoint;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= bestD) {
      bestD = dist;
      best = j;
    }
  }
  return best;
}

int CameraView::proposalNear(QPointF widgetPoint) const {
  int best = -1;
  double bestD = kPickRadiusPx;
  for (const JointProposal& prop : proposals_) {
    const QPointF d = imageToWidget({prop.pixel.x(), prop.pixel.y()}) - widgetPoint;
    if (const double dist = std::hypot(d.x(), d.y()); dist <= bestD) {
      bestD = dist;
      best = prop.joint;
    }
  }
  return best;
}

void CameraView::updateHover(QPointF widgetPoint) {
  const int joint = jointNear(widgetPoint);
  const int proposal = joint >= 0 ? -1 : proposalNear(widgetPoint);
  if (joint != hoveredJoint_ || proposal != hoveredProposal_) {
    hoveredJoint_ = joint;
    hoveredProposal_ = proposal;
    update();
  }
}

void CameraView::flushPendingClick() {
  pendingTimer_.stop();
  if (pendingView() == this) pendingView() = nullptr;
  if (!pendingClick_) return;
  const PendingClick click = *pendingClick_;
  pendingClick_.reset();
  update();
  emit jointPlaced(camera_, click.joint, click.pixel);
}

void CameraView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.2, event->angleDelta().y() / 120.0);
  const QPointF anchor = event->position();
  const QPointF pixel = widgetToImage(anchor);
  scale_ = std::clamp(scale_ * factor, 0.05, 40.0);
  offset_ = anchor - (pixel + QPointF(0.5, 0.5)) * scale_;
  fitted_ = false;
  update();
  event->accept();
}

void CameraView::enterEvent(QEnterEvent* event) {
  emit hovered(camera_);
  QWidget::enterEvent(event);
}

void CameraView::leaveEvent(QEvent* event) {
  hoveredJoint_ = hoveredProposal_ = -1;
  update();
  QWidget::leaveEvent(event);
}

void CameraView::mousePressEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  // The second press of a double click comes before the double-click event: wait for it.
  if (pendingClick_ && event->button() == Qt::LeftButton && pendingTimer_.isActive() &&
      (pos - pendingClick_->at).manhattanLength() <= QGuiApplication::styleHints()->mouseDoubleClickDistance()) {
    secondPress_ = true;
    button_ = Qt::NoButton;
    event->accept();
    return;
  }
  // A press elsewhere (or here, too late for a double click) reports a waiting click first.
  if (CameraView* waiting = pendingView()) waiting->flushPendingClick();
  lastMouse_ = pressAt_ = pos;
  button_ = event->button();
  emit activated(camera_);
  if (button_ == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier)) {
    // Shift+click picks a detection instead of placing or moving a joint.
    button_ = Qt::NoButton;
    picked_ = overlayNear(event->position());
    update();
    if (picked_ >= 0) emit detectionPicked(camera_, overlays_[static_cast<std::size_t>(picked_)].skeleton);
    event->accept();
    return;
  }
  if (button_ == Qt::LeftButton) {
    dragJoint_ = jointNear(event->position());
    dragging_ = false;
    if (dragJoint_ >= 0) {
      const auto& ja = annotation_->joints[static_cast<std::size_t>(dragJoint_)];
      dragFrom_ = QPointF(ja.x, ja.y);
    }
  }
  event->accept();
}

void CameraView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  emit hovered(camera_);
  if (button_ == Qt::RightButton || button_ == Qt::MiddleButton) {
    offset_ += pos - lastMouse_;
    fitted_ = false;
    update();
  } else if (button_ == Qt::LeftButton && dragJoint_ >= 0 && annotation_) {
    // A drag starts beyond the platform's drag distance: a click on a joint is still a click.
    if (!dragging_ && (pos - pressAt_).manhattanLength() >= QApplication::startDragDistance()) dragging_ = true;
    if (dragging_) {
      const QPointF px = widgetToImage(event->position());
      auto& ja = annotation_->joints[static_cast<std::size_t>(dragJoint_)];
      ja.x = px.x();
      ja.y = px.y();
      update();
    }
  } else if (button_ == Qt::NoButton) {
    updateHover(event->position());
  }
  lastMouse_ = pos;
  event->accept();
}

void CameraView::mouseReleaseEvent(QMouseEvent* event) {
  if (secondPress_) {
    // No double click followed: the first click counts, and this one is a click of its own.
    secondPress_ = false;
    flushPendingClick();
    button_ = Qt::LeftButton;
    dragJoint_ = -1;
  }
  if (button_ == Qt::LeftButton && event->button() == Qt::LeftButton) {
    const QPointF px = widgetToImage(event->position());
    if (dragging_) {
      dragging_ = false;
      emit jointMoved(camera_, dragJoint_, dragFrom_, px);
    } else if (armed_ >= 0) {
      pendingClick_ = PendingClick{armed_, px, event->position().toPoint()};
      pendingView() = this;
      watchPresses();
      pendingTimer_.start(QGuiApplication::styleHints()->mouseDoubleClickInterval());
      update();
    }
  }
  dragJoint_ = -1;
  dragging_ = false;
  button_ = Qt::NoButton;
  event->accept();
}

void CameraView::mouseDoubleClickEvent(QMouseEvent* event) {
  // The first click of the pair placed nothing yet; the pair only enlarges.
  pendingTimer_.stop();
  pendingClick_.reset();
  secondPress_ = false;
  if (pendingView() == this) pendingView() = nullptr;
  button_ = Qt::NoButton;
  if (event->button() == Qt::LeftButton) {
    emit enlargeRequested(camera_);
  } else {
    fit();
  }
  update();
  event->accept();
}

}  // namespace mvreid
