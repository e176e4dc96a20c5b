#include "view_grid.hpp"

#include <algorithm>

#include "widgets/camera_view.hpp"

namespace mvreid {
namespace {

constexpr int kSpacing = 2;

std::vector<int> splitIntoRows(int n, int rows) {
  std::vector<int> out(static_cast<std::size_t>(rows), n / rows);
  for (int r = 0; r < n % rows; ++r) ++out[static_cast<std::size_t>(r)];
  return out;
}

}  // namespace

std::vector<int> viewRows(const std::vector<QSize>& images, QSize area) {
  const int n = static_cast<int>(images.size());
  if (n == 0) return {};
  std::vector<int> best;
  double bestCover = -1.0;
  for (int rows = 1; rows <= n; ++rows) {
    const std::vector<int> split = splitIntoRows(n, rows);
    const double h = (area.height() - kSpacing * (rows - 1)) / double(rows);
    double cover = 0.0;
    int i = 0;
    for (int count : split) {
      const double w = (area.width() - kSpacing * (count - 1)) / double(count);
      for (int c = 0; c < count; ++c, ++i) {
        const QSize s = images[static_cast<std::size_t>(i)].isValid() ? images[static_cast<std::size_t>(i)] : QSize(640, 480);
        const double scale = std::min(w / s.width(), h / s.height());
        cover += scale * scale * s.width() * s.height();
      }
    }
    // Fewer rows win ties, so equal covers keep the wider layout.
    if (cover > bestCover * (1.0 + 1e-9)) {
      bestCover = cover;
      best = split;
    }
  }
  return best;
}

ViewGrid::ViewGrid(QWidget* parent) : QWidget(parent) { setObjectName(QStringLiteral("views")); }

void ViewGrid::setViews(std::vector<CameraView*> views) {
  for (CameraView* v : views_)
    if (std::find(views.begin(), views.end(), v) == views.end()) v->deleteLater();
  views_ = std::move(views);
  for (CameraView* v : views_) {
    v->setParent(this);
    v->show();
  }
  maximised_ = -1;
  arrange();
}

void ViewGrid::setMaximised(int index) {
  maximised_ = index >= 0 && index < static_cast<int>(views_.size()) ? index : -1;
  arrange();
}

QSize ViewGrid::minimumSizeHint() const { return {200, 150}; }

void ViewGrid::resizeEvent(QResizeEvent*) { arrange(); }

void ViewGrid::arrange() {
  const QRect area = rect().adjusted(kSpacing, kSpacing, -kSpacing, -kSpacing);
  if (maximised_ >= 0) {
    for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
      views_[static_cast<std::size_t>(i)]->setVisible(i == maximised_);
      if (i == maximised_) views_[static_cast<std::size_t>(i)]->setGeometry(area);
    }
    return;
  }
  std::vector<QSize> sizes;
  for (const CameraView* v : views_) sizes.push_back(v->imageSize());
  rows_ = viewRows(sizes, area.size());
  const int nRows = static_cast<int>(rows_.size());
  std::size_t i = 0;
  for (int r = 0; r < nRows; ++r) {
    const int top = area.top() + r * (area.height() + kSpacing) / nRows;
    const int bottom = area.top() + (r + 1) * (area.height() + kSpacing) / nRows - kSpacing;
    const int count = rows_[static_cast<std::size_t>(r)];
    for (int c = 0; c < count; ++c, ++i) {
      const int left = area.left() + c * (area.width() + kSpacing) / count;
      const int right = area.left() + (c + 1) * (area.width() + kSpacing) / count - kSpacing;
      views_[i]->setGeometry(QRect(QPoint(left, top), QPoint(right - 1, bottom - 1)));
      views_[i]->show();
    }
  }
}

}  // namespace mvreid
