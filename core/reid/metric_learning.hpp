#pragma once
// Metrics learned from identity-labelled descriptors: KISSME (Koestinger et al., "Large scale
// metric learning from equivalence constraints", CVPR 2012) and XQDA (Liao et al., CVPR 2015).
//
// Both model the difference of two descriptors of one person and of two different people as
// zero-mean Gaussians: Sigma_I over every ordered pair of examples of one identity, Sigma_E over
// every pair of different identities (computed in closed form from per-identity sums, not pair
// by pair). Their log-likelihood ratio is the Mahalanobis form d(x, z) = (x - z)^T M (x - z) with
// M = Sigma_I^-1 - Sigma_E^-1.
//
// Descriptors longer than there are examples live in the examples' span: both first express
// the centred examples in an orthonormal basis of it (the eigenvectors of their Gram matrix), so
// a 27,000-long descriptor of 1,000 images costs a 1,000 x 1,000 problem.
//  - KISSME keeps the `dimension` leading principal components (0: as many as hold
//    `pcaEnergy` of the variance), computes M there (Sigma_I and Sigma_E with a ridge of
//    `regularisation` times their mean eigenvalue where needed) and clips M's negative
//    eigenvalues to zero (the nearest positive semi-definite matrix).
//  - XQDA solves the generalised eigenproblem Sigma_E w = lambda (Sigma_I + r I) w, r =
//    `regularisation` times the mean eigenvalue of Sigma_I, and keeps the directions whose
//    lambda exceeds `minEigenvalue` (1 in the paper: there the extrapersonal variance exceeds the
//    intrapersonal one), at most `dimension` of them; in them M = I - diag(1 / lambda).
// Either way the result is a projection L (M = L L^T restricted to the kept directions) and the
// distance is the squared Euclidean distance of projected descriptors, so matching a gallery is
// one projection per descriptor and then plain dot products.

#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "util/progress.hpp"

namespace mvreid {

enum class MetricKind { Xqda, Kissme };
std::string_view metricKindName(MetricKind kind);  // "xqda", "kissme"
std::optional<MetricKind> parseMetricKind(std::string_view name);

struct MetricTrainingOptions {
  MetricKind kind = MetricKind::Xqda;
  // Ridge added to the intrapersonal covariance, relative to its mean eigenvalue (XQDA: always;
  // KISSME: only when a covariance is singular in the kept components).
  double regularisation = 1e-3;
  double minEigenvalue = 1.0;  // XQDA: generalised eigenvalues kept above this
  int dimension = 0;           // XQDA: at most this many directions (0 = no cap); KISSME: PCA dimension
  double pcaEnergy = 0.95;     // KISSME with dimension 0: components holding this share of the variance
  int threads = 2;
};

// Throws Error naming the field of options no training can use.
void checkMetricTrainingOptions(const MetricTrainingOptions& options);

struct LearnedMetric {
  MetricKind kind = MetricKind::Xqda;
  Eigen::VectorXf mean;        // subtracted before projecting (input dimension)
  Eigen::MatrixXf projection;  // input dimension x output dimension: y = P^T (x - mean)
  // Training facts (reported and stored with the metric).
  std::vector<double> eigenvalues;  // XQDA: the kept generalised eigenvalues, descending; KISSME: M's kept eigenvalues
  int subspaceDimension = 0;        // rank of the examples' span the problem was solved in
  double ridge = 0.0;               // the ridge actually added to Sigma_I (absolute)
  bool intraSingular = false;       // Sigma_I was singular (rank-deficient) before the ridge
  int examples = 0, identities = 0;
  long long intraPairs = 0, extraPairs = 0;  // ordered pairs

  int inputDimension() const { return static_cast<int>(projection.rows()); }
  int dimension() const { return static_cast<int>(projection.cols()); }
  Eigen::VectorXf project(const Eigen::Ref<const Eigen::VectorXf>& x) const;
  // Squared Mahalanobis distance (x - z)^T M (x - z) = |P^T x - P^T z|^2.
  double distance(const Eigen::Ref<const Eigen::VectorXf>& x, const Eigen::Ref<const Eigen::VectorXf>& z) const;
  Eigen::MatrixXd metricMatrix() const;  // M = P P^T (input dimension squared; for tests)
};

// Learns a metric from `examples` (one descriptor a row) labelled by `identities` (one per row,
// any integers). Throws Error (field "identities") for fewer than two identities or no identity
// with two examples (no intrapersonal pair), and (field "examples") for rows of non-finite values
// or a count that does not match. Reports progress (steps) and honours cancel.
LearnedMetric trainMetric(const Eigen::MatrixXf& examples, const std::vector<int>& identities,
                          const MetricTrainingOptions& options, const Progress& progress = {});

}  // namespace mvreid
