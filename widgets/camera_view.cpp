#include "camera_view.hpp"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QWheelEvent>

namespace mvreid {

namespace {
constexpr double kPickRadiusPx = 8.0;  // widget pixels
}

CameraView::CameraView(int cameraIndex, const QString& name, QWidget* parent)
    : QWidget(parent), camera_(cameraIndex), name_(name) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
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
  annotation_ = annotation;
  annotationColor_ = color;
  update();
}

void CameraView::setProposals(std::vector<JointProposal> proposals) {
  proposals_ = std::move(proposals);
  update();
}

void CameraView::setLegend(const QString& legend) {
  if (legend == legend_) return;
  legend_ = legend;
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

QPointF CameraView::imageToWidget(QPointF pixel) const {
  return offset_ + (pixel + QPointF(0.5, 0.5)) * scale_;
}

QPointF CameraView::widgetToImage(QPointF point) const {
  return (point - offset_) / scale_ - QPointF(0.5, 0.5);
}

void CameraView::resizeEvent(QResizeEvent*) {
  if (fitted_) fit();
}

void CameraView::drawSkeleton(QPainter& p, const Skeleton2D& s, const QColor& color, bool dashed,
                              const std::optional<PerJoint<QColor>>& jointColors, double radius,
                              const std::optional<PerJoint<bool>>& jointFar) const {
  // Small discs (candidates) get thin bones.
  QPen bone(color, radius > 0.0 && radius < 3.0 ? 1.0 : 2.0);
  if (dashed) bone.setStyle(Qt::DashLine);
  p.setPen(bone);
  for (const auto& [a, b] : skeletonBones()) {
    if (s.valid[static_cast<std::size_t>(a)] && s.valid[static_cast<std::size_t>(b)]) {
      const auto& ja = s.joints[static_cast<std::size_t>(a)];
      const auto& jb = s.joints[static_cast<std::size_t>(b)];
      p.drawLine(imageToWidget({ja.x(), ja.y()}), imageToWidget({jb.x(), jb.y()}));
    }
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (!s.valid[static_cast<std::size_t>(j)]) continue;
    const QColor c = jointColors ? (*jointColors)[static_cast<std::size_t>(j)] : color;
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
    p.setPen(jointFar ? QPen(Qt::white, 1.2) : QPen(Qt::NoPen));
    p.setBrush(c);
    p.drawEllipse(at, radius, radius);
  }
  p.setBrush(Qt::NoBrush);
}

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(28, 30, 34));
  const QSize s = contentSize();
  const QRectF target(imageToWidget({-0.5, -0.5}), QSizeF(s.width() * scale_, s.height() * scale_));
  if (!image_.isNull()) {
    p.setRenderHint(QPainter::SmoothPixmapTransform, scale_ < 1.0);
    p.drawImage(target, image_);
  } else {
    p.fillRect(target, QColor(45, 47, 52));
    p.setPen(QColor(150, 150, 150));
    p.drawText(target, Qt::AlignCenter, tr("loading..."));
  }
  p.setRenderHint(QPainter::Antialiasing, true);

  for (const auto& o : overlays_) {
    if (!visible_[static_cast<int>(o.kind)]) continue;
    drawSkeleton(p, o.skeleton, o.color, o.dashed, o.jointColors, o.kind == OverlayKind::Candidates ? 2.0 : 3.5, o.jointFar);
  }

  if (picked_ >= 0 && picked_ < static_cast<int>(overlays_.size())) {
    const OverlaySkeleton& o = overlays_[static_cast<std::size_t>(picked_)];
    drawSkeleton(p, o.skeleton, QColor(255, 255, 255), false, std::nullopt, 4.5);
    drawSkeleton(p, o.skeleton, o.color, false, o.jointColors, 3.0, o.jointFar);
  }

  if (annotation_) {
    const Skeleton2D sk = annotation_->skeleton();
    drawSkeleton(p, sk, annotationColor_, false, std::nullopt, 0.0);
    for (int j = 0; j < kJointCount; ++j) {
      const auto& ja = annotation_->joints[static_cast<std::size_t>(j)];
      if (!ja.labelled()) continue;
      const QPointF w = imageToWidget({ja.x, ja.y});
      p.setPen(QPen(Qt::black, 1.0));
      p.setBrush(ja.visibility == Visibility::Visible ? annotationColor_ : QColor(Qt::transparent));
      if (ja.visibility == Visibility::Occluded) p.setPen(QPen(annotationColor_, 2.0));
      p.drawEllipse(w, 5.0, 5.0);
    }
    p.setBrush(Qt::NoBrush);
  }

  for (const auto& prop : proposals_) {
    const QPointF w = imageToWidget(prop.pixel);
    QPen pen(QColor(255, 255, 255), 1.5, Qt::DashLine);
    p.setPen(pen);
    p.drawEllipse(w, 7.0, 7.0);
    p.drawText(w + QPointF(9, -6), tr("%1 (%2 px)").arg(QCoreApplication::translate("joints", jointLabel(prop.joint).data()))
                                        .arg(prop.errorPx, 0, 'f', 1));
  }

  if (!legend_.isEmpty()) {
    const QRectF box(6, height() - 24, std::min<double>(width() - 12, p.fontMetrics().horizontalAdvance(legend_) + 12), 18);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 150));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, legend_);
    p.setBrush(Qt::NoBrush);
  }

  p.setPen(selected_ ? QColor(255, 200, 60) : QColor(90, 90, 90));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
  p.setPen(Qt::white);
  QString label = name_;
  if (armed_ >= 0) label += QStringLiteral("  \u2022  ") + QCoreApplication::translate("joints", jointLabel(armed_).data());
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

void CameraView::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position().toPoint();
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
    if (dragJoint_ >= 0) {
      const auto& ja = annotation_->joints[static_cast<std::size_t>(dragJoint_)];
      dragFrom_ = QPointF(ja.x, ja.y);
    }
  }
  event->accept();
}

void CameraView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (button_ == Qt::RightButton || button_ == Qt::MiddleButton) {
    offset_ += pos - lastMouse_;
    fitted_ = false;
    update();
  } else if (button_ == Qt::LeftButton && dragJoint_ >= 0 && annotation_) {
    const QPointF px = widgetToImage(event->position());
    auto& ja = annotation_->joints[static_cast<std::size_t>(dragJoint_)];
    ja.x = px.x();
    ja.y = px.y();
    update();
  } else if (button_ == Qt::NoButton) {
    const int j = jointNear(event->position());
    if (j >= 0) {
      QToolTip::showText(event->globalPosition().toPoint(), QCoreApplication::translate("joints", jointLabel(j).data()), this);
    } else {
      QToolTip::hideText();
    }
  }
  lastMouse_ = pos;
  event->accept();
}

void CameraView::mouseReleaseEvent(QMouseEvent* event) {
  if (button_ == Qt::LeftButton && event->button() == Qt::LeftButton) {
    const QPointF px = widgetToImage(event->position());
    if (dragJoint_ >= 0) {
      if (px != dragFrom_) emit jointMoved(camera_, dragJoint_, dragFrom_, px);
    } else if (armed_ >= 0) {
      emit jointPlaced(camera_, armed_, px);
    }
  }
  dragJoint_ = -1;
  button_ = Qt::NoButton;
  event->accept();
}

void CameraView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    emit enlargeRequested(camera_);
  } else {
    fit();
  }
  event->accept();
}

}  // namespace mvreid
