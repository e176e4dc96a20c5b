// MRE search: brute force (k^n tuples, where feasible) against the exact pruned search, over
// n = 2..8 views and k = 5, 10, 20 candidates per view. Candidates follow the simulated
// detector's defaults (4 px noise, 10% left/right swaps, 5% outlier joints).

#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "../fusion/synthetic_rig.hpp"
#include "fusion/mre_search.hpp"

namespace {

using namespace mvreid;

struct Instance {
  Rig rig;
  std::vector<std::vector<Skeleton2D>> perView;
};

Instance makeInstance(int n, int k, unsigned seed) {
  std::mt19937 rng(seed);
  Instance in;
  in.rig = test::circleRig(n, 4.0, 0.2);
  const Skeleton3D truth = test::standingPerson(Eigen::Vector3d(0.2, -0.1, 0));
  in.perView.resize(n);
  for (int v = 0; v < n; ++v)
    for (const auto& c : test::noisyCandidates(test::projectSkeleton(in.rig.cameras[v], truth), k, 4.0, 0.1, 0.05, rng))
      in.perView[v].push_back(c.skeleton);
  return in;
}

void run(benchmark::State& state, MreSearchMode mode, int threads = 1) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const Instance in = makeInstance(n, k, 17 + n * 31 + k);
  std::size_t evaluated = 0, total = 0;
  for (auto _ : state) {
    const auto r = searchMinimumReprojectionError(in.rig, in.perView, mode, threads);
    benchmark::DoNotOptimize(r.objectivePx);
    evaluated = r.evaluated;
    total = r.total;
  }
  state.counters["tuples"] = static_cast<double>(total);
  state.counters["evaluated"] = static_cast<double>(evaluated);
}

void BM_MreBruteForce(benchmark::State& state) { run(state, MreSearchMode::BruteForce); }
void BM_MrePruned(benchmark::State& state) { run(state, MreSearchMode::Pruned); }
// Wall time is what a user waits for: compare "Time", not "CPU", of the two-thread rows.
void BM_MrePruned2Threads(benchmark::State& state) { run(state, MreSearchMode::Pruned, 2); }

void bruteArgs(benchmark::internal::Benchmark* b) {
  for (int n = 2; n <= 8; ++n)
    for (int k : {5, 10, 20})
      if (std::pow(k, n) <= 2e5) b->Args({n, k});
}
// The pruned search still visits a large share of the tuples on these instances (its pair bound
// is about half the true error, see mre_search.hpp), so the largest spaces are left out.
void prunedArgs(benchmark::internal::Benchmark* b) {
  for (int n = 2; n <= 8; ++n)
    for (int k : {5, 10, 20})
      if (std::pow(k, n) <= 2e6) b->Args({n, k});
}

// The target cells, n = 7 and 8 at k = 10 (1e7 and 1e8 tuples): one timed run each,
// since a run takes tens of seconds.
void targetArgs(benchmark::internal::Benchmark* b) {
  for (int n : {7, 8}) b->Args({n, 10});
}

}  // namespace

BENCHMARK(BM_MreBruteForce)->Apply(bruteArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrePruned)->Apply(prunedArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrePruned2Threads)->Apply(prunedArgs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MrePruned2Threads)->Name("BM_MrePruned2ThreadsTarget")->Apply(targetArgs)->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
