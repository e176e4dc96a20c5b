// KISSME and XQDA on synthetic Gaussian people, where the optimal metric is known in closed
// form: identity means mu_c ~ N(0, Sigma_B), images x = mu_c + e with e ~ N(0, Sigma_W). The
// difference of two images of one person is N(0, 2 Sigma_W), of two people N(0, 2 (Sigma_W +
// Sigma_B)), so the likelihood-ratio metric is M* = (2 Sigma_W)^-1 - (2 (Sigma_W + Sigma_B))^-1.
// With Sigma_W = R diag(w) R^T and Sigma_B = R diag(b) R^T, M* = R diag(b / (2 w (w + b))) R^T
// and XQDA's generalised eigenvalues are 1 + b_i / w_i along the columns of R.

#include "reid/metric_learning.hpp"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

struct Population {
  Eigen::MatrixXd rotation;
  Eigen::VectorXd within, between;
  Eigen::MatrixXd optimal() const {
    Eigen::VectorXd m(within.size());
    for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = between(i) / (2.0 * within(i) * (within(i) + between(i)));
    return rotation * m.asDiagonal() * rotation.transpose();
  }
};

Eigen::MatrixXd randomRotation(std::mt19937& rng, int d) {
  std::normal_distribution<double> n;
  Eigen::MatrixXd a(d, d);
  for (int i = 0; i < d * d; ++i) a.data()[i] = n(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.householderQ();
}

struct Sample {
  Eigen::MatrixXf x;
  std::vector<int> ids;
};

Sample draw(std::mt19937& rng, const Population& p, int identities, int perIdentity) {
  const int d = static_cast<int>(p.within.size());
  std::normal_distribution<double> n;
  Sample s;
  s.x.resize(identities * perIdentity, d);
  for (int c = 0; c < identities; ++c) {
    Eigen::VectorXd mu(d);
    for (int i = 0; i < d; ++i) mu(i) = std::sqrt(p.between(i)) * n(rng);
    for (int k = 0; k < perIdentity; ++k) {
      Eigen::VectorXd e(d);
      for (int i = 0; i < d; ++i) e(i) = std::sqrt(p.within(i)) * n(rng);
      s.x.row(c * perIdentity + k) = (p.rotation * (mu + e)).cast<float>().transpose();
      s.ids.push_back(1000 + 7 * c);  // any integers name identities
    }
  }
  return s;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

TEST(MetricLearning, KissmeFindsTheLikelihoodRatioMetric) {
  std::mt19937 rng(3);
  Population p;
  p.rotation = randomRotation(rng, 5);
  p.within = (Eigen::VectorXd(5) << 1.0, 2.0, 0.5, 1.5, 3.0).finished();
  p.between = (Eigen::VectorXd(5) << 8.0, 3.0, 2.0, 0.5, 1.0).finished();
  const Sample s = draw(rng, p, 3000, 4);
  MetricTrainingOptions o;
  o.kind = MetricKind::Kissme;
  o.dimension = 5;
  const LearnedMetric m = trainMetric(s.x, s.ids, o);
  EXPECT_EQ(m.inputDimension(), 5);
  EXPECT_EQ(m.identities, 3000);
  EXPECT_EQ(m.intraPairs, 3000LL * 4 * 3);
  EXPECT_EQ(m.extraPairs, 12000LL * 11999 - 3000LL * 12);
  EXPECT_FALSE(m.intraSingular);
  EXPECT_LT(relativeError(m.metricMatrix(), p.optimal()), 0.05);
}

TEST(MetricLearning, XqdaKeepsTheDiscriminativeSubspaceAndItsMetric) {
  std::mt19937 rng(8);
  Population p;
  p.rotation = randomRotation(rng, 6);
  p.within = (Eigen::VectorXd(6) << 1.0, 2.0, 0.5, 1.5, 3.0, 1.0).finished();
  p.between = (Eigen::VectorXd(6) << 8.0, 3.0, 0.0, 0.0, 0.0, 0.0).finished();  // eigenvalues 9, 2.5, 1, 1, 1, 1
  const Sample s = draw(rng, p, 10000, 4);
  MetricTrainingOptions o;
  o.kind = MetricKind::Xqda;
  o.regularisation = 0.0;
  o.minEigenvalue = 1.5;  // above the sampling noise around 1
  const LearnedMetric m = trainMetric(s.x, s.ids, o);
  ASSERT_EQ(m.dimension(), 2);
  ASSERT_EQ(m.eigenvalues.size(), 2u);
  EXPECT_NEAR(m.eigenvalues[0], 9.0, 0.4);
  EXPECT_NEAR(m.eigenvalues[1], 2.5, 0.15);
  // In the kept directions M = I - diag(1 / lambda) for W^T Sigma_I W = I: the population's
  // metric restricted to the two discriminative axes, which is M* (zero elsewhere).
  EXPECT_LT(relativeError(m.metricMatrix(), p.optimal()), 0.05);
  // The paper's rule (eigenvalues above 1) also keeps some of the noise directions, never fewer.
  o.minEigenvalue = 1.0;
  EXPECT_GE(trainMetric(s.x, s.ids, o).dimension(), 2);
  // A cap on the dimension keeps the leading directions.
  o.dimension = 1;
  const LearnedMetric one = trainMetric(s.x, s.ids, o);
  ASSERT_EQ(one.dimension(), 1);
  EXPECT_NEAR(one.eigenvalues[0], m.eigenvalues[0], 1e-6);
}

TEST(MetricLearning, KissmeMatchesPairsCountedOneByOne) {
  // The closed-form pair covariances against explicit loops over every ordered pair.
  std::mt19937 rng(4);
  std::normal_distribution<float> n;
  const int d = 3;
  Eigen::MatrixXf x(11, d);
  for (int i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  const std::vector<int> ids = {1, 1, 1, 2, 2, 3, 3, 3, 3, 4, 5};
  Eigen::MatrixXd si = Eigen::MatrixXd::Zero(d, d), se = Eigen::MatrixXd::Zero(d, d);
  int ni = 0, ne = 0;
  for (int i = 0; i < x.rows(); ++i)
    for (int j = 0; j < x.rows(); ++j) {
      if (i == j) continue;
      const Eigen::VectorXd diff = (x.row(i) - x.row(j)).cast<double>().transpose();
      if (ids[static_cast<std::size_t>(i)] == ids[static_cast<std::size_t>(j)]) {
        si += diff * diff.transpose();
        ++ni;
      } else {
        se += diff * diff.transpose();
        ++ne;
      }
    }
  si /= ni;
  se /= ne;
  Eigen::MatrixXd expected = si.inverse() - se.inverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(expected);
  expected = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
  MetricTrainingOptions o;
  o.kind = MetricKind::Kissme;
  o.dimension = d;
  const LearnedMetric m = trainMetric(x, ids, o);
  EXPECT_EQ(m.intraPairs, ni);
  EXPECT_EQ(m.extraPairs, ne);
  EXPECT_LT(relativeError(m.metricMatrix(), expected), 1e-4);
}

TEST(MetricLearning, DescriptorsLongerThanTheExamplesAreRegularisedAndFinite) {
  // 40 examples of 500 values: Sigma_I is singular in the examples' span (rank 40 - 10 identities).
  std::mt19937 rng(9);
  std::normal_distribution<float> n;
  Eigen::MatrixXf x(40, 500);
  std::vector<int> ids;
  Eigen::MatrixXf means(10, 500);
  for (int i = 0; i < means.size(); ++i) means.data()[i] = 2.f * n(rng);
  for (int i = 0; i < 40; ++i) {
    ids.push_back(i % 10);
    for (int k = 0; k < 500; ++k) x(i, k) = means(i % 10, k) + n(rng);
  }
  for (MetricKind kind : {MetricKind::Xqda, MetricKind::Kissme}) {
    MetricTrainingOptions o;
    o.kind = kind;
    o.dimension = kind == MetricKind::Kissme ? 39 : 0;
    const LearnedMetric m = trainMetric(x, ids, o);
    EXPECT_TRUE(m.intraSingular) << metricKindName(kind);
    EXPECT_GT(m.ridge, 0.0);
    EXPECT_LE(m.subspaceDimension, 39);
    EXPECT_TRUE(m.projection.allFinite());
    EXPECT_GT(m.dimension(), 0);
    // Images of one identity are closer than images of two, on average over the set.
    double same = 0, other = 0;
    int ns = 0, no = 0;
    for (int i = 0; i < 40; ++i)
      for (int j = i + 1; j < 40; ++j) {
        const double dist = m.distance(x.row(i).transpose(), x.row(j).transpose());
        ASSERT_TRUE(std::isfinite(dist));
        (ids[static_cast<std::size_t>(i)] == ids[static_cast<std::size_t>(j)] ? same : other) += dist;
        (ids[static_cast<std::size_t>(i)] == ids[static_cast<std::size_t>(j)] ? ns : no) += 1;
      }
    EXPECT_LT(same / ns, 0.5 * other / no) << metricKindName(kind);
  }
}

TEST(MetricLearning, RefusesWhatCannotBeLearned) {
  Eigen::MatrixXf x = Eigen::MatrixXf::Random(6, 4);
  const MetricTrainingOptions o;
  EXPECT_EQ(test::errorText([&] { trainMetric(x, {1, 1, 1, 1, 1, 1}, o); }).rfind("identities: training needs at least two", 0), 0u);
  EXPECT_EQ(test::errorText([&] { trainMetric(x, {1, 2, 3, 4, 5, 6}, o); }).rfind("identities: every identity has one example", 0), 0u);
  EXPECT_EQ(test::errorText([&] { trainMetric(x, {1, 2}, o); }).rfind("examples:", 0), 0u);
  Eigen::MatrixXf bad = x;
  bad(2, 1) = std::nanf("");
  EXPECT_EQ(test::errorText([&] { trainMetric(bad, {1, 1, 2, 2, 3, 3}, o); }).rfind("examples:", 0), 0u);
  EXPECT_EQ(test::errorText([&] { trainMetric(Eigen::MatrixXf::Ones(6, 4), {1, 1, 2, 2, 3, 3}, o); }).rfind("examples:", 0), 0u);
  MetricTrainingOptions wrong;
  wrong.regularisation = -1;
  EXPECT_EQ(test::errorText([&] { trainMetric(x, {1, 1, 2, 2, 3, 3}, wrong); }).rfind("regularisation:", 0), 0u);
  wrong = {};
  wrong.minEigenvalue = 1e9;  // no direction separates people that much
  EXPECT_EQ(test::errorText([&] { trainMetric(x, {1, 1, 2, 2, 3, 3}, wrong); }).rfind("min_eigenvalue:", 0), 0u);
}

}  // namespace
}  // namespace mvreid
