#include "reid/metric_gallery.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace mvreid {

MetricGallery::MetricGallery(std::shared_ptr<const LearnedMetric> metric) : metric_(std::move(metric)) {
  if (!metric_ || metric_->dimension() == 0) throw std::invalid_argument("MetricGallery: no metric");
}

void MetricGallery::reserve(std::size_t models, std::size_t viewsPerModel) {
  entries_.reserve(models);
  viewBegin_.reserve(models + 1);
  data_.reserve(models * viewsPerModel * static_cast<std::size_t>(dimension()));
}

Eigen::MatrixXf MetricGallery::project(const Eigen::MatrixXf& views) const {
  if (views.cols() != inputDimension())
    throw std::invalid_argument("MetricGallery: descriptors of length " + std::to_string(views.cols()) +
                                ", the metric takes " + std::to_string(inputDimension()));
  return (views.rowwise() - metric_->mean.transpose()) * metric_->projection;
}

int MetricGallery::add(int identity, const Eigen::MatrixXf& views, std::string label) {
  return addProjected(identity, project(views), std::move(label));
}

int MetricGallery::addProjected(int identity, const Eigen::MatrixXf& projected, std::string label) {
  if (projected.rows() == 0) throw std::invalid_argument("MetricGallery: a model without views");
  if (projected.cols() != dimension()) throw std::invalid_argument("MetricGallery: projected views of another dimension");
  for (Eigen::Index v = 0; v < projected.rows(); ++v)
    for (Eigen::Index c = 0; c < projected.cols(); ++c) data_.push_back(projected(v, c));
  viewBegin_.push_back(viewBegin_.back() + static_cast<std::size_t>(projected.rows()));
  entries_.push_back({identity, std::move(label)});
  return static_cast<int>(entries_.size() - 1);
}

std::vector<double> MetricGallery::distances(const Eigen::MatrixXf& queryViews, int threads) const {
  return projectedDistances(project(queryViews), threads);
}

std::vector<double> MetricGallery::projectedDistances(const Eigen::MatrixXf& projectedQuery, int threads) const {
  const std::size_t dim = static_cast<std::size_t>(dimension());
  if (projectedQuery.cols() != dimension()) throw std::invalid_argument("MetricGallery: a query of another dimension");
  // The query's views contiguous, one after the other.
  std::vector<float> q(static_cast<std::size_t>(projectedQuery.size()));
  for (Eigen::Index v = 0; v < projectedQuery.rows(); ++v)
    for (Eigen::Index c = 0; c < projectedQuery.cols(); ++c) q[static_cast<std::size_t>(v) * dim + static_cast<std::size_t>(c)] = projectedQuery(v, c);
  const std::size_t qViews = static_cast<std::size_t>(projectedQuery.rows());
  std::vector<double> out(entries_.size(), std::numeric_limits<double>::infinity());
  auto range = [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) {
      float best = std::numeric_limits<float>::infinity();
      for (std::size_t g = viewBegin_[m]; g < viewBegin_[m + 1]; ++g) {
        const float* gv = &data_[g * dim];
        for (std::size_t v = 0; v < qViews; ++v) {
          const float* qv = &q[v * dim];
          float s = 0.f;
          for (std::size_t c = 0; c < dim; ++c) {
            const float diff = qv[c] - gv[c];
            s += diff * diff;
          }
          best = std::min(best, s);
        }
      }
      out[m] = best;
    }
  };
  const std::size_t n = entries_.size();
  const std::size_t t = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), 1, std::max<std::size_t>(1, n / 256));
  if (t <= 1 || qViews == 0) {
    if (qViews) range(0, n);
    return out;
  }
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < t; ++k) pool.emplace_back(range, n * k / t, n * (k + 1) / t);
  range(0, n / t);
  for (auto& th : pool) th.join();
  return out;
}

std::vector<GalleryMatch> MetricGallery::rank(const Eigen::MatrixXf& queryViews, int threads) const {
  const std::vector<double> d = distances(queryViews, threads);
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  std::vector<GalleryMatch> out;
  out.reserve(order.size());
  for (std::size_t i : order) out.push_back({static_cast<int>(i), entries_[i].identity, d[i]});
  return out;
}

}  // namespace mvreid
