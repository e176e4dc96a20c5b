// Matching with a learned metric (reid/metric_gallery.hpp): one query against galleries of 100,
// 1,000 and 10,000 identities, with the stripe descriptor's length (26,960) and a projection to
// 61 dimensions (what XQDA keeps on the crops' 62 training identities) or 200; one view per
// model and query (crops) or three (a fused person seen by three cameras). The time includes
// projecting the query and sorting the ranking. Target (issue 29): under 50 ms a query for
// 10,000 identities on 2 cores.

#include <map>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>

#include "features/stripe_descriptor.hpp"
#include "reid/metric_gallery.hpp"

namespace mvreid {
namespace {

std::shared_ptr<const LearnedMetric> randomMetric(int input, int dimension) {
  auto m = std::make_shared<LearnedMetric>();
  m->mean = Eigen::VectorXf::Random(input);
  m->projection = Eigen::MatrixXf::Random(input, dimension) * (1.0f / static_cast<float>(input));
  return m;
}

const MetricGallery& gallery(int identities, int dimension, int views) {
  static std::map<std::tuple<int, int, int>, std::unique_ptr<MetricGallery>> cache;
  auto& g = cache[{identities, dimension, views}];
  if (!g) {
    const int input = stripeDescriptorLength(StripeDescriptorOptions{});
    g = std::make_unique<MetricGallery>(randomMetric(input, dimension));
    g->reserve(static_cast<std::size_t>(identities), static_cast<std::size_t>(views));
    // Projected directly: describing and projecting 30,000 views is the gallery's set-up, not a query.
    std::mt19937 rng(static_cast<unsigned>(identities));
    std::normal_distribution<float> n;
    Eigen::MatrixXf p(views, dimension);
    for (int i = 0; i < identities; ++i) {
      for (Eigen::Index k = 0; k < p.size(); ++k) p.data()[k] = n(rng);
      g->addProjected(i, p);
    }
  }
  return *g;
}

void args(benchmark::internal::Benchmark* b) {
  for (int views : {1, 3})
    for (int dimension : {61, 200})
      for (int threads : {1, 2})
        for (int n : {100, 1000, 10000}) b->Args({n, dimension, views, threads});
  b->Unit(benchmark::kMillisecond);
}

void BM_MetricRank(benchmark::State& state) {
  const int identities = static_cast<int>(state.range(0)), dimension = static_cast<int>(state.range(1));
  const int views = static_cast<int>(state.range(2)), threads = static_cast<int>(state.range(3));
  const MetricGallery& g = gallery(identities, dimension, views);
  const Eigen::MatrixXf query = Eigen::MatrixXf::Random(views, g.inputDimension()).cwiseAbs();
  for (auto _ : state) benchmark::DoNotOptimize(g.rank(query, threads));
  state.counters["identities"] = identities;
  state.counters["dimension"] = dimension;
  state.counters["views"] = views;
  state.counters["threads"] = threads;
}
BENCHMARK(BM_MetricRank)->Apply(args)->Name("MetricRank");

// Describing one 48 x 128 crop with the stripe descriptor.
void BM_StripeDescriptor(benchmark::State& state) {
  cv::Mat image(128, 48, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  StripeDescriptorOptions o;
  o.illumination = state.range(0) ? Illumination::Retinex : Illumination::None;
  for (auto _ : state) benchmark::DoNotOptimize(stripeDescriptor(image, {}, o));
  state.SetLabel(std::string(illuminationName(o.illumination)));
}
BENCHMARK(BM_StripeDescriptor)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mvreid

BENCHMARK_MAIN();
