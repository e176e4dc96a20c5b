#pragma once
// A splitter that lays its parts side by side when it is wide and one above the other when it
// is tall, so a panel reads well in a narrow side dock and in a wide bottom dock alike; the
// parts share the room by fixed weights until the user drags the handle.

#include <QList>
#include <QSplitter>

namespace mvreid {

class AdaptiveSplitter : public QSplitter {
public:
  // Side by side when width > `ratio` x height.
  explicit AdaptiveSplitter(QWidget* parent = nullptr, double ratio = 1.3) : QSplitter(parent), ratio_(ratio) {
    setChildrenCollapsible(false);
    connect(this, &QSplitter::splitterMoved, this, [this] { moved_ = true; });
  }
  // Relative shares of the parts (e.g. {1, 2}: the second gets twice the first's room).
  void setWeights(QList<int> weights) { weights_ = std::move(weights); }

protected:
  void resizeEvent(QResizeEvent* event) override {
    const Qt::Orientation want = width() > ratio_ * height() ? Qt::Horizontal : Qt::Vertical;
    const bool flipped = orientation() != want;
    if (flipped) setOrientation(want);
    QSplitter::resizeEvent(event);
    if (!weights_.isEmpty() && (flipped || !moved_) && weights_.size() == count()) {
      const int total = orientation() == Qt::Horizontal ? width() : height();
      int sum = 0;
      for (int w : weights_) sum += w;
      QList<int> sizes;
      for (int w : weights_) sizes << total * w / sum;
      setSizes(sizes);
    }
  }

private:
  double ratio_;
  QList<int> weights_;
  bool moved_ = false;
};

}  // namespace mvreid
