#pragma once
// Every detector candidate of the views of a frame-set, for the "all candidates" overlay: the
// detector the fusion panel is set to (simulated from the annotations, computed on the spot,
// or the parts-based detector, run in the background and cached per frame-set).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "pipeline/fusion_run.hpp"
#include "pose/pose_candidate.hpp"

namespace mvreid {

class PartsDetector;

struct CandidateSpec {
  bool simulated = true;
  int k = 10;          // simulated: candidates per person and view
  QString modelPath;   // parts-based detector
  DetectOptions pbd = defaultFusionDetectOptions();
  bool operator==(const CandidateSpec&) const = default;
};

struct ViewCandidateSet {
  ViewCandidates candidates;
  std::vector<std::string> owner;  // simulated: whose annotation each candidate came from
};

class CandidateSource : public QObject {
  Q_OBJECT
public:
  explicit CandidateSource(QObject* parent = nullptr);
  ~CandidateSource() override;

  // Per dataset camera; nullopt while the detector is still running (ready() follows) or failed.
  std::optional<std::vector<ViewCandidateSet>> candidates(const Dataset& dataset, const Annotations& annotations,
                                                          int frameset, const CandidateSpec& spec);
  void clear();
  QString lastError() const { return error_; }

signals:
  void ready(int frameset);

private:
  struct Result {
    int frameset = -1;
    std::vector<ViewCandidateSet> views;
    QString error;
    std::shared_ptr<const PartsDetector> detector;  // loaded once per model path
    QString path;
  };
  CandidateSpec cachedSpec_;
  std::map<int, std::vector<ViewCandidateSet>> cache_;
  std::shared_ptr<const PartsDetector> detector_;
  QString detectorPath_;
  QFutureWatcher<Result> watcher_;
  int pending_ = -1;
  QString error_;
};

}  // namespace mvreid
