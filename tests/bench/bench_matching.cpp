// Re-identification speed: one query against galleries of 100, 1,000 and 10,000 identities
// (3 views, 14 joints, 512-bin RGB histograms), and signature extraction per view.
// Targets (issue 5): <= 50 ms for 10,000 identities with 2 threads (SPM); <= 5 ms per view.

#include <map>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "reid/gallery.hpp"
#include "reid/skeleton_signature.hpp"

namespace mvreid {
namespace {

SkeletonSignature randomSignature(std::mt19937& rng, int views, int bins) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  SkeletonSignature s;
  for (int v = 0; v < views; ++v) {
    for (int j = 0; j < kJointCount; ++j) {
      std::vector<float> h(static_cast<std::size_t>(bins), 0.f);
      // Sparse like a real patch histogram: a few dozen occupied bins.
      for (int k = 0; k < 40; ++k) h[rng() % static_cast<unsigned>(bins)] += u(rng);
      float sum = 0;
      for (float x : h) sum += x;
      for (float& x : h) x /= sum;
      s.add(j, v, v, std::move(h));
    }
  }
  return s;
}

const Gallery& gallery(int identities, DistanceKind distance) {
  static std::map<std::pair<int, int>, std::unique_ptr<Gallery>> cache;
  auto& g = cache[{identities, static_cast<int>(distance)}];
  if (!g) {
    cache.clear();  // keep one large gallery in memory at a time
    auto& fresh = cache[{identities, static_cast<int>(distance)}];
    fresh = std::make_unique<Gallery>(distance);
    fresh->reserve(static_cast<std::size_t>(identities), 3 * kJointCount, 512);
    std::mt19937 rng(static_cast<unsigned>(identities));
    for (int i = 0; i < identities; ++i) fresh->add(i, randomSignature(rng, 3, 512));
    return *fresh;
  }
  return *g;
}

void matchArgs(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int n : {100, 1000, 10000}) b->Args({n, threads});
  b->Unit(benchmark::kMillisecond);
}

template <MatchingStrategy S, DistanceKind D>
void BM_Match(benchmark::State& state) {
  const Gallery& g = gallery(static_cast<int>(state.range(0)), D);
  std::mt19937 rng(99);
  const SkeletonSignature q = randomSignature(rng, 3, 512);
  const JointTheta theta = defaultJointTheta();
  for (auto _ : state) benchmark::DoNotOptimize(g.rank(q, S, theta, static_cast<int>(state.range(1))));
  state.counters["identities"] = static_cast<double>(state.range(0));
  state.counters["threads"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_Match<MatchingStrategy::Spm, DistanceKind::Correlation>)->Apply(matchArgs)->Name("SPM/correlation");
BENCHMARK(BM_Match<MatchingStrategy::Fsm, DistanceKind::Correlation>)->Apply(matchArgs)->Name("FSM/correlation");
BENCHMARK(BM_Match<MatchingStrategy::Spm, DistanceKind::Intersection>)->Apply(matchArgs)->Name("SPM/intersection");

// One 640x480 view with a 300 px person: keypoints + 14 descriptors.
void BM_ExtractView(benchmark::State& state) {
  const DescriptorKind kind = allDescriptors()[static_cast<std::size_t>(state.range(0))];
  cv::Mat image(480, 640, CV_8UC3);
  cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::GaussianBlur(image, image, cv::Size(7, 7), 2.0);
  Skeleton2D sk;
  for (int j = 0; j < kJointCount; ++j) {
    sk.joints[j] = Eigen::Vector2d(320 + 30 * ((j % 3) - 1), 90 + 300.0 * j / 13.0);
    sk.valid[j] = true;
  }
  PersonView view{0, image, sk};
  DescriptorOptions o;
  o.kind = kind;
  for (auto _ : state) benchmark::DoNotOptimize(extractSignature({view}, o));
  state.SetLabel(std::string(descriptorName(kind)));
}
BENCHMARK(BM_ExtractView)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mvreid

BENCHMARK_MAIN();
