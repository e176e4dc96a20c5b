#include "ranking_browser.hpp"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

namespace mvreid {

namespace {

constexpr int kMargin = 6;
constexpr int kTitle = 18;
constexpr int kThumb = 80;     // thumbnail and crop height
constexpr int kColumn = 64;    // entry column width
constexpr int kGap = 8;
constexpr int kText = 32;  // two lines: rank and identity, distance

// A front view of the 14 joints in a unit box (the person's right on the viewer's left).
constexpr double kTemplate[kJointCount][2] = {
    {0.50, 0.06}, {0.50, 0.19}, {0.33, 0.22}, {0.26, 0.40}, {0.22, 0.57}, {0.67, 0.22}, {0.74, 0.40},
    {0.78, 0.57}, {0.41, 0.56}, {0.40, 0.76}, {0.39, 0.95}, {0.59, 0.56}, {0.60, 0.76}, {0.61, 0.95}};

QRect fitted(const QImage& image, const QRect& box) {
  if (image.isNull()) return box;
  const QSize s = image.size().scaled(box.size(), Qt::KeepAspectRatio);
  return QRect(box.x() + (box.width() - s.width()) / 2, box.y() + (box.height() - s.height()) / 2, s.width(), s.height());
}

QString jointText(int j) { return QCoreApplication::translate("joints", jointLabel(j).data()); }

}  // namespace

RankingBrowser::RankingBrowser(QWidget* parent) : QWidget(parent) {
  setObjectName("rankingBrowser");
  setMouseTracking(true);
}

void RankingBrowser::setQuery(std::optional<RankingBrowserQuery> query) {
  query_ = std::move(query);
  updateGeometry();
  resize(sizeHint());
  update();
}

int RankingBrowser::cropsWidth() const {
  if (!query_) return 0;
  int w = 0;
  for (const QImage& c : query_->crops) {
    if (c.isNull() || c.height() == 0) continue;
    w += static_cast<int>(std::lround(c.width() * double(kThumb) / c.height())) + 4;
  }
  return std::max(w, kColumn);
}

QRect RankingBrowser::entryFrame(int i) const {
  const int x0 = kMargin + cropsWidth() + 2 * kGap;
  return QRect(x0 + i * (kColumn + kGap), kMargin + kTitle, kColumn, kThumb);
}

QRect RankingBrowser::skeletonRect(int i) const {
  const QRect f = entryFrame(i);
  return QRect(f.x(), f.bottom() + 1 + kText, kColumn, kThumb);
}

QSize RankingBrowser::sizeHint() const {
  const int k = std::max(entryCount(), 1);
  return QSize(entryFrame(k - 1).right() + 1 + kMargin, skeletonRect(0).bottom() + 1 + kMargin);
}

void RankingBrowser::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (!query_) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect().adjusted(kMargin, kMargin, -kMargin, -kMargin), Qt::AlignLeft | Qt::AlignTop,
               tr("Select a query to see its ranking."));
    return;
  }
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.setPen(palette().color(QPalette::WindowText));
  p.drawText(QRect(kMargin, kMargin, width() - 2 * kMargin, kTitle), Qt::AlignLeft | Qt::AlignVCenter, query_->title);

  // The query's crops, one per view.
  int x = kMargin;
  for (const QImage& c : query_->crops) {
    if (c.isNull() || c.height() == 0) continue;
    const int w = static_cast<int>(std::lround(c.width() * double(kThumb) / c.height()));
    p.drawImage(QRect(x, kMargin + kTitle, w, kThumb), c);
    x += w + 4;
  }

  // One scale for every skeleton of the query, so the discs compare across entries.
  double maxShare = 0;
  for (const auto& e : query_->entries)
    for (double c : e.contribution)
      if (std::isfinite(c)) maxShare = std::max(maxShare, c);

  for (int i = 0; i < entryCount(); ++i) {
    const RankingBrowserEntry& e = query_->entries[static_cast<std::size_t>(i)];
    const QRect frame = entryFrame(i);
    p.fillRect(frame, e.right ? rightColor() : wrongColor());
    const QRect inner = frame.adjusted(kFrameWidth, kFrameWidth, -kFrameWidth, -kFrameWidth);
    p.fillRect(inner, QColor(30, 30, 30));
    if (!e.thumbnail.isNull()) p.drawImage(fitted(e.thumbnail, inner), e.thumbnail);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(frame.x() - kGap / 2, frame.bottom() + 1, kColumn + kGap, kText), Qt::AlignHCenter | Qt::AlignVCenter,
               QStringLiteral("%1. %2\n%3").arg(i + 1).arg(e.identity).arg(e.distance, 0, 'f', 3));

    const QRect box = skeletonRect(i).adjusted(6, 6, -6, -6);
    auto at = [&box](int j) {
      return QPointF(box.x() + kTemplate[j][0] * box.width(), box.y() + kTemplate[j][1] * box.height());
    };
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(QColor(150, 150, 150), 1.5));
    for (const auto& [a, b] : skeletonBones()) p.drawLine(at(a), at(b));
    for (int j = 0; j < kJointCount; ++j) {
      const double c = e.contribution[static_cast<std::size_t>(j)];
      if (!std::isfinite(c)) {
        p.setPen(QPen(QColor(150, 150, 150), 1.0));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at(j), 2.0, 2.0);
        continue;
      }
      // Disc area proportional to the joint's share of the distance.
      const double r = maxShare > 0 ? 1.5 + 4.5 * std::sqrt(c / maxShare) : 1.5;
      p.setPen(Qt::NoPen);
      p.setBrush(QColor(245, 150, 30));
      p.drawEllipse(at(j), r, r);
    }
    p.setBrush(Qt::NoBrush);
    p.setRenderHint(QPainter::Antialiasing, false);
  }
}

QString RankingBrowser::entryTooltip(int i) const {
  const RankingBrowserEntry& e = query_->entries[static_cast<std::size_t>(i)];
  QString text = QStringLiteral("<b>%1</b>: %2<table>").arg(e.identity.toHtmlEscaped()).arg(e.distance, 0, 'f', 4);
  text += tr("<tr><th>Joint</th><th>distance</th><th>share</th></tr>");
  for (int j = 0; j < kJointCount; ++j) {
    const double c = e.contribution[static_cast<std::size_t>(j)];
    if (!std::isfinite(c)) continue;
    text += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
                .arg(jointText(j))
                .arg(e.jointDistance[static_cast<std::size_t>(j)], 0, 'f', 4)
                .arg(c, 0, 'f', 4);
  }
  return text + QStringLiteral("</table>");
}

bool RankingBrowser::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip && query_) {
    auto* help = static_cast<QHelpEvent*>(event);
    for (int i = 0; i < entryCount(); ++i) {
      if (entryFrame(i).contains(help->pos()) || skeletonRect(i).contains(help->pos())) {
        QToolTip::showText(help->globalPos(), entryTooltip(i), this);
        return true;
      }
    }
    QToolTip::hideText();
    event->ignore();
    return true;
  }
  return QWidget::event(event);
}

}  // namespace mvreid
