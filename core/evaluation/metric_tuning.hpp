#pragma once
// Training a metric with its settings chosen on held-out people of the training set: the
// training identities are split (seeded) into a fitting part and a tuning part; every candidate
// setting is trained on the fitting part and ranks the tuning part (each tuning image a query
// against the other tuning images); the setting of the best mAP (then rank-1) is trained again
// on the whole training set. Nothing of the evaluation split is seen.

#include <vector>

#include <Eigen/Core>

#include "evaluation/cmc.hpp"
#include "evaluation/crop_reid.hpp"
#include "reid/metric_learning.hpp"
#include "util/progress.hpp"

namespace mvreid {

struct MetricTuningOptions {
  MetricTrainingOptions base;
  // Candidates (each list empty = the base option alone): every combination is tried.
  std::vector<double> regularisations;
  std::vector<int> dimensions;
  double tuneFraction = 0.25;  // of the identities, at least 2 on each side
  unsigned seed = 1;
  bool crossCamera = false;    // tuning queries look only at the other cameras
};

// Throws Error naming --tune-fraction, --regularisation or --dimension for candidates no
// training can use.
void checkMetricTuningOptions(const MetricTuningOptions& options);

struct MetricTuningRow {
  double regularisation = 0.0;
  int dimension = 0;           // asked (0 = automatic)
  int learnedDimension = 0;    // that the metric ended up with
  ReidMetrics metrics;         // on the tuning identities
};

struct TunedMetric {
  LearnedMetric metric;             // trained on everything with the chosen setting
  MetricTrainingOptions chosen;
  std::vector<MetricTuningRow> tuning;
  std::vector<std::string> tuningIdentities;
  int fitIdentities = 0;
};

// `descriptors` one row per item. With a single candidate no tuning split is made (the metric is
// trained on everything at once). Reports and honours cancel.
TunedMetric tuneAndTrainMetric(const Eigen::MatrixXf& descriptors, const std::vector<CropItem>& items,
                               const MetricTuningOptions& options, const Progress& progress = {});

}  // namespace mvreid
