#include "candidate_source.hpp"

namespace mvreid {
namespace {

std::vector<ViewCandidateSet> toSets(FrameSetDetections d) {
  std::vector<ViewCandidateSet> views(d.views.size());
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    views[v].candidates = std::move(d.views[v]);
    if (v < d.owner.size()) views[v].owner = std::move(d.owner[v]);
  }
  return views;
}

}  // namespace

CandidateSource::CandidateSource(QObject* parent) : QObject(parent) {}

CandidateSource::~CandidateSource() = default;

void CandidateSource::clear() {
  job_.abandon();
  cache_.clear();
  detector_.reset();
  pending_ = -1;
}

std::optional<std::vector<ViewCandidateSet>> CandidateSource::candidates(const Dataset& dataset,
                                                                         const Annotations& annotations, int frameset,
                                                                         const DetectorSpec& spec) {
  const FrameSet* fs = dataset.findFrameSet(frameset);
  if (!fs) return std::nullopt;
  if (spec.detector == FusionDetector::Simulated) {
    // From the annotations as they are now, so edits show at once; nothing to load.
    try {
      const FrameSetDetector detector(dataset, spec, &annotations);
      error_.clear();
      return toSets(detectFrameSet(dataset, *fs, detector));
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
      return std::nullopt;
    }
  }
  if (!(spec == cachedSpec_)) {
    job_.abandon();
    pending_ = -1;
    cache_.clear();
    detector_.reset();
    cachedSpec_ = spec;
  }
  if (const auto it = cache_.find(frameset); it != cache_.end()) return it->second;
  if (pending_ >= 0) return std::nullopt;
  if (spec.detector == FusionDetector::Pbd && spec.model.empty()) return std::nullopt;
  pending_ = frameset;
  auto ds = std::make_shared<Dataset>(dataset);
  std::shared_ptr<const FrameSetDetector> detector = detector_;
  job_.run<Result>(
      [ds, detector, spec, frameset](const Progress& progress) mutable {
        Result r;
        r.frameset = frameset;
        if (!detector) detector = std::make_shared<const FrameSetDetector>(*ds, spec);
        r.detector = detector;
        r.views = toSets(detectFrameSet(*ds, *ds->findFrameSet(frameset), *detector, progress));
        return r;
      },
      [this](JobOutcome<Result> done) {
        pending_ = -1;
        error_ = done.message();
        if (!done.result) return;
        detector_ = done.result->detector;
        cache_[done.result->frameset] = std::move(done.result->views);
        emit ready(done.result->frameset);
      });
  return std::nullopt;
}

}  // namespace mvreid
