#include "reid/metric_learning.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <thread>

#include <Eigen/Eigenvalues>

#include "util/error.hpp"

namespace mvreid {

std::string_view metricKindName(MetricKind kind) { return kind == MetricKind::Kissme ? "kissme" : "xqda"; }

std::optional<MetricKind> parseMetricKind(std::string_view name) {
  if (name == "xqda") return MetricKind::Xqda;
  if (name == "kissme") return MetricKind::Kissme;
  return std::nullopt;
}

void checkMetricTrainingOptions(const MetricTrainingOptions& o) {
  if (!(o.regularisation >= 0.0 && o.regularisation <= 10.0))
    throw Error("", "", "regularisation", "expected 0 to 10 (a fraction of Sigma_I's mean eigenvalue)");
  if (!(o.minEigenvalue >= 0.0 && std::isfinite(o.minEigenvalue)))
    throw Error("", "", "min_eigenvalue", "expected a finite value >= 0");
  if (o.dimension < 0 || o.dimension > 100000) throw Error("", "", "dimension", "expected 0 (automatic) to 100000");
  if (!(o.pcaEnergy > 0.0 && o.pcaEnergy <= 1.0)) throw Error("", "", "pca_energy", "expected a fraction in (0, 1]");
  if (o.threads < 1 || o.threads > 256) throw Error("", "", "threads", "expected 1 to 256");
}

Eigen::VectorXf LearnedMetric::project(const Eigen::Ref<const Eigen::VectorXf>& x) const {
  return projection.transpose() * (x - mean);
}

double LearnedMetric::distance(const Eigen::Ref<const Eigen::VectorXf>& x, const Eigen::Ref<const Eigen::VectorXf>& z) const {
  return static_cast<double>((projection.transpose() * (x - z)).squaredNorm());
}

Eigen::MatrixXd LearnedMetric::metricMatrix() const {
  const Eigen::MatrixXd p = projection.cast<double>();
  return p * p.transpose();
}

namespace {

// Runs f(block, begin, end) over [0, n) split into at most `threads` contiguous blocks; returns
// the number of blocks.
template <typename F>
int parallelBlocks(Eigen::Index n, int threads, F f) {
  const int t = static_cast<int>(std::max<Eigen::Index>(1, std::min<Eigen::Index>(threads, n / 64 + 1)));
  if (t == 1) {
    f(0, Eigen::Index{0}, n);
    return 1;
  }
  std::vector<std::thread> pool;
  for (int k = 0; k < t; ++k) pool.emplace_back([&, k] { f(k, n * k / t, n * (k + 1) / t); });
  for (auto& th : pool) th.join();
  return t;
}

// G = Xc Xc^T (examples x examples): float products over chunks of dimensions, summed in double.
Eigen::MatrixXd gramMatrix(const Eigen::MatrixXf& xc, int threads) {
  const Eigen::Index n = xc.rows();
  std::vector<Eigen::MatrixXd> parts(static_cast<std::size_t>(std::max(1, threads)));
  const int blocks = parallelBlocks(xc.cols(), threads, [&](int block, Eigen::Index b, Eigen::Index e) {
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(n, n);
    constexpr Eigen::Index kChunk = 2048;
    for (Eigen::Index c = b; c < e; c += kChunk) {
      Eigen::MatrixXf g = Eigen::MatrixXf::Zero(n, n);
      g.selfadjointView<Eigen::Lower>().rankUpdate(xc.middleCols(c, std::min(kChunk, e - c)));
      acc += g.cast<double>();
    }
    parts[static_cast<std::size_t>(block)] = std::move(acc);
  });
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
  for (int b = 0; b < blocks; ++b) g += parts[static_cast<std::size_t>(b)];
  return g.selfadjointView<Eigen::Lower>();
}

struct PairCovariances {
  Eigen::MatrixXd intra, extra;  // Sigma_I, Sigma_E
  long long intraPairs = 0, extraPairs = 0;
};

// Sigma_I and Sigma_E over ordered pairs from the examples' coordinates z (one a row, centred):
// the sum over pairs of one identity c of (z_i - z_j)(z_i - z_j)^T is 2 (n_c S_c - s_c s_c^T), over
// all pairs 2 (n S - s s^T), with S the sum of z z^T and s the sum of z.
PairCovariances pairCovariances(const Eigen::MatrixXd& z, const std::vector<int>& label, int classes) {
  const Eigen::Index n = z.rows(), k = z.cols();
  std::vector<long long> count(static_cast<std::size_t>(classes), 0);
  for (int c : label) ++count[static_cast<std::size_t>(c)];
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(classes, k);
  Eigen::MatrixXd weighted(n, k);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int c = label[static_cast<std::size_t>(i)];
    sums.row(c) += z.row(i);
    weighted.row(i) = z.row(i) * std::sqrt(static_cast<double>(count[static_cast<std::size_t>(c)]));
  }
  const Eigen::MatrixXd s = z.transpose() * z;
  const Eigen::VectorXd total = z.colwise().sum().transpose();
  const Eigen::MatrixXd intraSum = 2.0 * (weighted.transpose() * weighted - sums.transpose() * sums);
  const Eigen::MatrixXd allSum = 2.0 * (static_cast<double>(n) * s - total * total.transpose());
  PairCovariances out;
  for (long long c : count) out.intraPairs += c * (c - 1);
  out.extraPairs = static_cast<long long>(n) * (n - 1) - out.intraPairs;
  out.intra = intraSum / static_cast<double>(out.intraPairs);
  out.extra = (allSum - intraSum) / static_cast<double>(out.extraPairs);
  // Symmetric by construction; rounding is not.
  out.intra = 0.5 * (out.intra + out.intra.transpose());
  out.extra = 0.5 * (out.extra + out.extra.transpose());
  return out;
}

bool singular(const Eigen::MatrixXd& c) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c, Eigen::EigenvaluesOnly).eigenvalues();
  return ev.size() == 0 || ev(0) <= 1e-10 * std::max(1e-300, ev(ev.size() - 1));
}

}  // namespace

LearnedMetric trainMetric(const Eigen::MatrixXf& examples, const std::vector<int>& identities,
                          const MetricTrainingOptions& o, const Progress& progress) {
  checkMetricTrainingOptions(o);
  const Eigen::Index n = examples.rows(), d = examples.cols();
  if (static_cast<std::size_t>(n) != identities.size())
    throw Error("", "", "examples", std::to_string(n) + " examples for " + std::to_string(identities.size()) + " labels");
  if (d == 0) throw Error("", "", "examples", "descriptors of length 0");
  if (!examples.allFinite()) throw Error("", "", "examples", "a descriptor holds a value that is not finite");
  std::map<int, int> index;
  for (int id : identities) index.emplace(id, 0);
  if (index.size() < 2)
    throw Error("", "", "identities", "training needs at least two identities (got " + std::to_string(index.size()) + ")");
  int next = 0;
  for (auto& [id, k] : index) k = next++;
  std::vector<int> label(identities.size());
  std::vector<int> perClass(index.size(), 0);
  for (std::size_t i = 0; i < identities.size(); ++i) ++perClass[static_cast<std::size_t>(label[i] = index[identities[i]])];
  if (*std::max_element(perClass.begin(), perClass.end()) < 2)
    throw Error("", "", "identities", "every identity has one example: no pair of one person to learn from");

  const int steps = 5;
  progress(0, steps, "centring");
  progress.throwIfCancelled();
  LearnedMetric m;
  m.kind = o.kind;
  m.examples = static_cast<int>(n);
  m.identities = static_cast<int>(index.size());
  m.mean = examples.colwise().mean().transpose();
  const Eigen::MatrixXf xc = examples.rowwise() - m.mean.transpose();

  // The examples' principal components, lambda descending, and their coordinates z (n x k) in an
  // orthonormal basis U (d x k) of the span: from the d x d scatter Xc^T Xc = U Lambda U^T when
  // there are more examples than dimensions, else from the n x n Gram matrix Xc Xc^T = V Lambda V^T
  // (U = Xc^T V Lambda^-1/2, z = V Lambda^1/2), the cheaper of the two.
  progress(1, steps, "principal components");
  progress.throwIfCancelled();
  const bool fromGram = d > n;
  const Eigen::MatrixXd scatter = fromGram ? gramMatrix(xc, o.threads) : gramMatrix(xc.transpose(), o.threads);
  progress(2, steps, "principal components");
  progress.throwIfCancelled();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> pca(scatter);
  if (pca.info() != Eigen::Success) throw Error("", "", "examples", "the principal components did not converge");
  const Eigen::VectorXd lambda = pca.eigenvalues().reverse();
  const Eigen::MatrixXd vectors = pca.eigenvectors().rowwise().reverse();
  const double top = lambda.size() ? std::max(0.0, lambda(0)) : 0.0;
  Eigen::Index k = 0;
  while (k < lambda.size() && top > 0 && lambda(k) > 1e-6 * top) ++k;
  if (k == 0) throw Error("", "", "examples", "all descriptors are equal: nothing to learn");
  if (o.kind == MetricKind::Kissme) {
    Eigen::Index keep = 0;
    if (o.dimension > 0) {
      keep = std::min<Eigen::Index>(o.dimension, k);
    } else {
      const double energy = lambda.head(k).sum();
      double acc = 0;
      while (keep < k && acc < o.pcaEnergy * energy) acc += lambda(keep++);
    }
    k = std::max<Eigen::Index>(1, keep);
  }
  m.subspaceDimension = static_cast<int>(k);
  const Eigen::VectorXd sqrtLambda = lambda.head(k).cwiseSqrt();
  const Eigen::MatrixXd z = fromGram ? Eigen::MatrixXd(vectors.leftCols(k) * sqrtLambda.asDiagonal())
                                     : Eigen::MatrixXd(xc.cast<double>() * vectors.leftCols(k));

  progress(3, steps, "pair covariances");
  progress.throwIfCancelled();
  const PairCovariances cov = pairCovariances(z, label, static_cast<int>(index.size()));
  m.intraPairs = cov.intraPairs;
  m.extraPairs = cov.extraPairs;
  m.intraSingular = singular(cov.intra);
  const double meanIntra = cov.intra.trace() / static_cast<double>(k);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(k, k);

  Eigen::MatrixXd l;  // k x r: M = L L^T in z coordinates
  progress(4, steps, o.kind == MetricKind::Xqda ? "generalised eigenproblem" : "metric");
  progress.throwIfCancelled();
  if (o.kind == MetricKind::Xqda) {
    m.ridge = o.regularisation * meanIntra;
    if (m.ridge <= 0 && m.intraSingular) m.ridge = 1e-6 * std::max(meanIntra, 1e-300);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(cov.extra, cov.intra + m.ridge * identity);
    if (ge.info() != Eigen::Success)
      throw Error("", "", "regularisation", "the generalised eigenproblem did not converge; raise the regularisation");
    const Eigen::VectorXd ev = ge.eigenvalues();  // ascending, eigenvectors with W^T B W = I
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = ev.size() - 1; i >= 0; --i) {
      if (!(ev(i) > o.minEigenvalue) || !(ev(i) > 1.0)) break;
      if (o.dimension > 0 && static_cast<int>(kept.size()) >= o.dimension) break;
      kept.push_back(i);
    }
    if (kept.empty())
      throw Error("", "", "min_eigenvalue",
                  "no direction where people differ more than one person does (largest eigenvalue " +
                      std::to_string(ev.size() ? ev(ev.size() - 1) : 0.0) + ")");
    l.resize(k, static_cast<Eigen::Index>(kept.size()));
    for (std::size_t c = 0; c < kept.size(); ++c) {
      const double e = ev(kept[c]);
      m.eigenvalues.push_back(e);
      l.col(static_cast<Eigen::Index>(c)) = ge.eigenvectors().col(kept[c]) * std::sqrt(1.0 - 1.0 / e);
    }
  } else {
    Eigen::MatrixXd intra = cov.intra, extra = cov.extra;
    if (m.intraSingular || singular(extra)) {
      m.ridge = std::max(o.regularisation, 1e-6) * meanIntra;
      intra += m.ridge * identity;
      extra += m.ridge * identity;
    }
    Eigen::MatrixXd metric = intra.ldlt().solve(identity) - extra.ldlt().solve(identity);
    metric = 0.5 * (metric + metric.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(metric);
    const Eigen::VectorXd ev = es.eigenvalues();
    const double largest = ev.size() ? ev(ev.size() - 1) : 0.0;
    std::vector<Eigen::Index> kept;
    for (Eigen::Index i = ev.size() - 1; i >= 0 && ev(i) > 1e-12 * largest && largest > 0; --i) kept.push_back(i);
    if (kept.empty()) throw Error("", "", "dimension", "the learned metric has no positive direction");
    l.resize(k, static_cast<Eigen::Index>(kept.size()));
    for (std::size_t c = 0; c < kept.size(); ++c) {
      m.eigenvalues.push_back(ev(kept[c]));
      l.col(static_cast<Eigen::Index>(c)) = es.eigenvectors().col(kept[c]) * std::sqrt(ev(kept[c]));
    }
  }
  if (!l.allFinite()) throw Error("", "", "regularisation", "the metric is not finite; raise the regularisation");

  // P = U L: with the Gram matrix U = Xc^T V Lambda^-1/2, computed over blocks of dimensions.
  if (fromGram) {
    const Eigen::MatrixXf a = (vectors.leftCols(k) * sqrtLambda.cwiseInverse().asDiagonal() * l).cast<float>();
    m.projection.resize(d, a.cols());
    parallelBlocks(d, o.threads, [&](int, Eigen::Index b, Eigen::Index e) {
      m.projection.middleRows(b, e - b).noalias() = xc.middleCols(b, e - b).transpose() * a;
    });
  } else {
    m.projection = (vectors.leftCols(k) * l).cast<float>();
  }
  progress(5, steps, "done");
  return m;
}

}  // namespace mvreid
