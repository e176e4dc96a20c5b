#pragma once
// The dataset's frame-sets with timestamps and their state (how far annotated, fused, matched),
// a text filter, an "incomplete only" filter and multi-selection. Page Up/Down and the arrow
// keys move the current frame-set; Play steps through the visible frame-sets at a chosen rate
// (the list scrolls along).

#include <map>
#include <set>
#include <vector>

#include <QWidget>

#include "annotation/annotation_progress.hpp"
#include "dataset/dataset.hpp"

class QDoubleSpinBox;
class QCheckBox;
class QLineEdit;
class QTableWidget;
class QTimer;
class QToolButton;

namespace mvreid {

struct FrameSetState {
  FrameSetProgress annotation;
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
  // Moves the current frame-set by `delta` rows among the visible ones; false at the end.
  bool step(int delta);

  // Playback: the next visible frame-set every 1/rate seconds until the last one.
  void setPlaying(bool on);
  bool playing() const;
  void setRate(double framesetsPerSecond);
  double rate() const;
  QTableWidget* table() const { return table_; }

signals:
  void currentFrameSetChanged(int index);
  void playingChanged(bool playing);

private:
  void applyFilter();

  const Dataset* dataset_ = nullptr;
  QLineEdit* filter_;
  QCheckBox* incomplete_;
  QTableWidget* table_;
  QToolButton* play_;
  QDoubleSpinBox* rate_;
  QTimer* timer_;
  std::map<int, FrameSetState> states_;
};

}  // namespace mvreid
