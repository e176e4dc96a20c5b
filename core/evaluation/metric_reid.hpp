#pragma once
// The re-identification experiment of §4.2.2 (reid_evaluation.hpp) with a learned metric: every
// view of every observation as a vector (view_descriptors.hpp: the stripe descriptor of the
// person's pixels, or the joint vector of its signature), a person's model the views of its
// gallery observations, matched with MetricGallery (the closest pair of views). The metric is
// either fixed (a metric file, e.g. trained on the crops) or trained for each evaluation on the
// views of its gallery observations alone (leave-one-out: on the other frame-sets' people), so no
// query is ever seen by the metric it is ranked with.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "features/descriptor.hpp"
#include "features/stripe_descriptor.hpp"
#include "reid/metric_file.hpp"
#include "reid/metric_learning.hpp"
#include "evaluation/reid_evaluation.hpp"
#include "reid/view_descriptors.hpp"

namespace mvreid {

// One matrix per observation, a row per view that has a descriptor (none: zero rows).
std::vector<Eigen::MatrixXf> observationVectors(const std::vector<PersonObservation>& observations,
                                                const ViewVectorOptions& options);

// A metric from the views of the given observations (each view an example of its person).
LearnedMetric trainOnObservations(const std::vector<PersonObservation>& observations,
                                  const std::vector<Eigen::MatrixXf>& vectors, const std::vector<int>& which,
                                  const MetricTrainingOptions& options);

// The metric of one evaluation from its gallery models (person -> observations).
using MetricForGallery = std::function<std::shared_ptr<const LearnedMetric>(const GalleryModelsOf& models)>;

// A fixed metric, whatever the gallery.
MetricForGallery fixedMetric(std::shared_ptr<const LearnedMetric> metric);
// A metric trained on the gallery's observations (an Error of training, e.g. a gallery with one
// person, propagates naming its field).
MetricForGallery metricTrainedOnGallery(const std::vector<PersonObservation>& observations,
                                        const std::vector<Eigen::MatrixXf>& vectors, MetricTrainingOptions options);

ReidEvaluation evaluateReidWithMetric(const std::vector<PersonObservation>& observations,
                                      const std::vector<Eigen::MatrixXf>& vectors, const GallerySelection& gallery,
                                      const MetricForGallery& metric, int threads = 2);

}  // namespace mvreid
