#pragma once
// The dataset's frame-sets with timestamps and their state (annotated, fused, matched), a text
// filter and multi-selection. Page Up/Down and the arrow keys move the current frame-set.

#include <map>
#include <set>
#include <vector>

#include <QWidget>

#include "dataset/dataset.hpp"

class QLineEdit;
class QTableWidget;

namespace mvreid {

struct FrameSetState {
  int annotatedViews = 0;
  bool fused = false;
  bool matched = false;
};

class FrameSetBrowser : public QWidget {
  Q_OBJECT
public:
  explicit FrameSetBrowser(QWidget* parent = nullptr);

  void setDataset(const Dataset* dataset);
  void setStates(const std::map<int, FrameSetState>& states);
  void setCurrentFrameSet(int index);
  int currentFrameSet() const;
  // Selected frame-set indices (the current one if nothing else is selected).
  std::vector<int> selectedFrameSets() const;
  void selectFrameSets(const std::vector<int>& indices);
  // Moves the current frame-set by `delta` rows among the visible ones.
  void step(int delta);

signals:
  void currentFrameSetChanged(int index);

private:
  void applyFilter();

  const Dataset* dataset_ = nullptr;
  QLineEdit* filter_;
  QTableWidget* table_;
  std::map<int, FrameSetState> states_;
};

}  // namespace mvreid
