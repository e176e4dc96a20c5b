#include "evaluation/metric_tuning.hpp"

#include <algorithm>
#include <random>
#include <set>

#include "evaluation/crop_descriptors.hpp"
#include "util/error.hpp"

namespace mvreid {

void checkMetricTuningOptions(const MetricTuningOptions& o) {
  checkMetricTrainingOptions(o.base);
  if (!(o.tuneFraction > 0.0 && o.tuneFraction < 1.0))
    throw Error("", "", "tune_fraction", "expected a fraction of the identities in (0, 1)");
  for (double r : o.regularisations) {
    MetricTrainingOptions t = o.base;
    t.regularisation = r;
    try {
      checkMetricTrainingOptions(t);
    } catch (const Error& e) {
      throw Error("", "", "regularisation", e.reason());
    }
  }
  for (int d : o.dimensions)
    if (d < 0 || d > 100000) throw Error("", "", "dimension", "expected 0 (automatic) to 100000");
}

namespace {

Eigen::MatrixXf rows(const Eigen::MatrixXf& m, const std::vector<std::size_t>& index) {
  Eigen::MatrixXf out(static_cast<Eigen::Index>(index.size()), m.cols());
  for (std::size_t i = 0; i < index.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = m.row(static_cast<Eigen::Index>(index[i]));
  return out;
}

template <typename T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& index) {
  std::vector<T> out;
  out.reserve(index.size());
  for (std::size_t i : index) out.push_back(v[i]);
  return out;
}

bool better(const ReidMetrics& a, const ReidMetrics& b) {
  if (a.mAP != b.mAP) return a.mAP > b.mAP;
  return a.rank1 > b.rank1;
}

}  // namespace

TunedMetric tuneAndTrainMetric(const Eigen::MatrixXf& descriptors, const std::vector<CropItem>& items,
                               const MetricTuningOptions& o, const Progress& progress) {
  checkMetricTuningOptions(o);
  if (static_cast<std::size_t>(descriptors.rows()) != items.size())
    throw Error("", "", "examples", "one descriptor per image expected");
  const std::vector<int> labels = cropIdentityIndices(items);
  std::vector<double> regs = o.regularisations.empty() ? std::vector<double>{o.base.regularisation} : o.regularisations;
  std::vector<int> dims = o.dimensions.empty() ? std::vector<int>{o.base.dimension} : o.dimensions;
  TunedMetric out;
  out.chosen = o.base;
  out.chosen.regularisation = regs.front();
  out.chosen.dimension = dims.front();
  const std::size_t candidates = regs.size() * dims.size();

  if (candidates > 1) {
    std::vector<std::string> names;
    for (const CropItem& c : items) names.push_back(c.identity);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    if (names.size() < 4)
      throw Error("", "", "identities", "tuning needs at least 4 identities (2 to fit, 2 to tune); give one candidate");
    const std::size_t tuneCount = std::clamp<std::size_t>(
        static_cast<std::size_t>(o.tuneFraction * static_cast<double>(names.size()) + 0.5), 2, names.size() - 2);
    std::mt19937 rng(o.seed);
    std::shuffle(names.begin(), names.end(), rng);
    const std::set<std::string> tune(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(tuneCount));
    out.tuningIdentities.assign(tune.begin(), tune.end());
    out.fitIdentities = static_cast<int>(names.size() - tuneCount);
    std::vector<std::size_t> fitIndex, tuneIndex;
    for (std::size_t i = 0; i < items.size(); ++i) (tune.count(items[i].identity) ? tuneIndex : fitIndex).push_back(i);
    const Eigen::MatrixXf fitX = rows(descriptors, fitIndex), tuneX = rows(descriptors, tuneIndex);
    const std::vector<int> fitLabels = pick(labels, fitIndex);
    const std::vector<CropItem> tuneItems = pick(items, tuneIndex);
    std::size_t step = 0;
    bool any = false;
    MetricTuningRow best;
    for (double r : regs)
      for (int d : dims) {
        progress(step++, candidates + 1, "tuning");
        progress.throwIfCancelled();
        MetricTrainingOptions t = o.base;
        t.regularisation = r;
        t.dimension = d;
        MetricTuningRow row;
        row.regularisation = r;
        row.dimension = d;
        try {
          const auto m = std::make_shared<const LearnedMetric>(trainMetric(fitX, fitLabels, t));
          row.learnedDimension = m->dimension();
          CropRankingOptions ro;
          ro.metric = m;
          ro.crossCamera = o.crossCamera;
          row.metrics = rankCrops(tuneX, tuneItems, tuneX, tuneItems, ro);
        } catch (const Error&) {
          row.learnedDimension = 0;  // this setting learns nothing here: never chosen
        }
        if (row.learnedDimension > 0 && (!any || better(row.metrics, best.metrics))) {
          best = row;
          any = true;
          out.chosen = t;
        }
        out.tuning.push_back(row);
      }
    if (!any) throw Error("", "", "regularisation", "no candidate setting learned a metric on the tuning split");
    progress(candidates, candidates + 1, "training");
  }
  progress.throwIfCancelled();
  out.metric = trainMetric(descriptors, labels, out.chosen);
  progress(candidates + 1, candidates + 1, "trained");
  return out;
}

}  // namespace mvreid
