#include "candidate_source.hpp"

#include <QtConcurrent>

#include "dataset/simulated_detector.hpp"
#include "pipeline/fusion_run.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model.hpp"

namespace mvreid {

CandidateSource::CandidateSource(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<Result>::finished, this, [this] {
    Result r = watcher_.result();
    pending_ = -1;
    error_ = r.error;
    if (r.detector) {
      detector_ = r.detector;
      detectorPath_ = r.path;
    }
    if (r.error.isEmpty()) {
      cache_[r.frameset] = std::move(r.views);
      emit ready(r.frameset);
    }
  });
}

CandidateSource::~CandidateSource() { watcher_.waitForFinished(); }

void CandidateSource::clear() {
  watcher_.waitForFinished();
  cache_.clear();
  pending_ = -1;
}

std::optional<std::vector<ViewCandidateSet>> CandidateSource::candidates(const Dataset& dataset,
                                                                         const Annotations& annotations, int frameset,
                                                                         const CandidateSpec& spec) {
  if (!dataset.findFrameSet(frameset)) return std::nullopt;
  if (spec.simulated) {
    // The fusion panel's simulated detector: the same options, so the same candidates.
    SimulatedDetectorOptions options;
    options.k = spec.k;
    std::vector<ViewCandidateSet> views(dataset.cameras.size());
    for (std::size_t v = 0; v < dataset.cameras.size(); ++v) {
      for (auto& pc : simulateViewCandidatesByPerson(annotations, frameset, dataset.cameras[v], options)) {
        for (auto& c : pc.candidates) {
          views[v].candidates.push_back(std::move(c));
          views[v].owner.push_back(pc.person);
        }
      }
    }
    return views;
  }
  if (!(spec == cachedSpec_)) {
    watcher_.waitForFinished();
    cache_.clear();
    cachedSpec_ = spec;
  }
  if (const auto it = cache_.find(frameset); it != cache_.end()) return it->second;
  if (pending_ >= 0 || spec.modelPath.isEmpty()) return std::nullopt;
  pending_ = frameset;
  auto ds = std::make_shared<Dataset>(dataset);
  std::shared_ptr<const PartsDetector> detector = detectorPath_ == spec.modelPath ? detector_ : nullptr;
  const QString path = spec.modelPath;
  const DetectOptions detect = spec.pbd;
  watcher_.setFuture(QtConcurrent::run([ds, detector, path, frameset, detect]() mutable {
    Result r;
    r.frameset = frameset;
    r.path = path;
    try {
      if (!detector) detector = std::make_shared<PartsDetector>(readPartsModel(path.toStdString()));
      r.detector = detector;
      const FrameSet* fs = ds->findFrameSet(frameset);
      for (const std::string& cam : ds->cameras) {
        ViewCandidateSet set;
        set.candidates = detector->detect(loadDatasetImage(*ds, *fs, cam), detect);
        r.views.push_back(std::move(set));
      }
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
  return std::nullopt;
}

}  // namespace mvreid
