#pragma once
// The camera views, arranged in rows that fill the whole area (3 cameras: two above, one wide
// below, no empty cell). The number of rows is the one that shows the images largest for the
// area's shape; one view can be maximised to the whole area and back.

#include <vector>

#include <QSize>
#include <QWidget>

namespace mvreid {

class CameraView;

// How many views go in each row (top first) for `images` shown in `area`: the rows' counts
// differ by at most one (the longer rows on top), every row spans the full width, and the
// count of rows is the one whose fitted images cover the most pixels.
std::vector<int> viewRows(const std::vector<QSize>& images, QSize area);

class ViewGrid : public QWidget {
  Q_OBJECT
public:
  explicit ViewGrid(QWidget* parent = nullptr);

  // The views (children of the grid), in camera order; replaces the previous ones.
  void setViews(std::vector<CameraView*> views);
  const std::vector<CameraView*>& views() const { return views_; }
  // Shows only view `index` (-1: all of them).
  void setMaximised(int index);
  int maximised() const { return maximised_; }
  void toggleMaximised(int index) { setMaximised(maximised_ == index ? -1 : index); }
  // The rows of the current arrangement.
  const std::vector<int>& rows() const { return rows_; }

  QSize minimumSizeHint() const override;
  QSize sizeHint() const override { return {960, 640}; }

protected:
  void resizeEvent(QResizeEvent* event) override;

private:
  void arrange();

  std::vector<CameraView*> views_;
  std::vector<int> rows_;
  int maximised_ = -1;
};

}  // namespace mvreid
