#pragma once
// Every detector candidate of the views of a frame-set, for the "all candidates" overlay: the
// detector the fusion panel is set to, through core's detectFrameSet (the simulated one from the
// live annotations, computed on the spot; the parts-based detector and imported detections in
// the background, loaded once per detector and cached per frame-set).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "overlay/view_overlays.hpp"
#include "pipeline/frameset_detection.hpp"
#include "pose/pose_candidate.hpp"
#include "widgets/background_job.hpp"

namespace mvreid {

class CandidateSource : public QObject {
  Q_OBJECT
public:
  explicit CandidateSource(QObject* parent = nullptr);
  ~CandidateSource() override;

  // Per dataset camera; nullopt while the detector is still running (ready() follows) or failed.
  std::optional<std::vector<ViewCandidateSet>> candidates(const Dataset& dataset, const Annotations& annotations,
                                                          int frameset, const DetectorSpec& spec);
  void clear();
  QString lastError() const { return error_; }

signals:
  void ready(int frameset);

private:
  struct Result {
    int frameset = -1;
    std::vector<ViewCandidateSet> views;
    std::shared_ptr<const FrameSetDetector> detector;  // loaded once per spec
  };
  DetectorSpec cachedSpec_;
  std::map<int, std::vector<ViewCandidateSet>> cache_;
  std::shared_ptr<const FrameSetDetector> detector_;
  BackgroundJob job_;
  int pending_ = -1;
  QString error_;
};

}  // namespace mvreid
