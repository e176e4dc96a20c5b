#pragma once
// A gallery matched with a learned metric (metric_learning.hpp): every view of every model is
// projected once, y = P^T (x - mean), and stored contiguously; the distance of a query to a model
// is the smallest squared Euclidean distance between a projected query view and a projected model
// view (the closest pair of images, as Full Skeleton Matching pairs views, §3.3.1). A query costs
// one projection per view and then dimension() multiply-adds per view pair.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reid/gallery.hpp"
#include "reid/metric_learning.hpp"

namespace mvreid {

class MetricGallery {
public:
  explicit MetricGallery(std::shared_ptr<const LearnedMetric> metric);

  int dimension() const { return metric_->dimension(); }
  int inputDimension() const { return metric_->inputDimension(); }
  std::size_t size() const { return entries_.size(); }
  const GalleryEntry& entry(std::size_t i) const { return entries_[i]; }

  void reserve(std::size_t models, std::size_t viewsPerModel);
  // Adds a model from its views' descriptors (one a row, inputDimension() long); returns its entry
  // index. Throws std::invalid_argument for another length or no view.
  int add(int identity, const Eigen::MatrixXf& views, std::string label = {});
  // The same with views already projected (one a row, dimension() long).
  int addProjected(int identity, const Eigen::MatrixXf& projectedViews, std::string label = {});

  // Projected descriptors (one a row).
  Eigen::MatrixXf project(const Eigen::MatrixXf& views) const;

  // Distance of the query (its views' descriptors, one a row) to every model, in entry order.
  std::vector<double> distances(const Eigen::MatrixXf& queryViews, int threads = 1) const;
  // The same from projected query views.
  std::vector<double> projectedDistances(const Eigen::MatrixXf& projectedQuery, int threads = 1) const;
  // Models by increasing distance (ties by entry index).
  std::vector<GalleryMatch> rank(const Eigen::MatrixXf& queryViews, int threads = 1) const;

private:
  std::shared_ptr<const LearnedMetric> metric_;
  std::vector<GalleryEntry> entries_;
  std::vector<std::size_t> viewBegin_{0};  // model i's views are [viewBegin_[i], viewBegin_[i + 1])
  std::vector<float> data_;                // projected views, dimension() floats each
};

}  // namespace mvreid
