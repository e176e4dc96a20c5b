// MRE search over n = 2..16 views and k = 5, 10, 20 candidates per view: brute force (k^n tuples,
// where feasible), the exact pruned search, and the fast search, with its agreement with the exact
// search. Candidates follow the simulated detector's defaults (4 px noise, 10% left/right swaps,
// 5% outlier joints) around a person standing somewhere near the middle of a circle of cameras.
//
// Counters: tuples (the space), evaluated (tuples whose error was computed, partial ones
// included for the fast search), certified (the fast answer proven optimal within its budget)
// and gap_pct (the fast answer's distance to its proven lower bound, in % of its error). The
// agreement rows (BM_MreFastAgreement) run both searches on many instances per cell where the
// exact search can run and count those where the fast search finds the exact search's tuple.
//
// FuseThroughput: end-to-end `mvreid fuse` (simulated detector, MRE k = 10, --search auto) on the
// 8-camera demo (`mvreid demo --cameras 8 --people 6`, 8 frame-sets) as whole processes, on one
// process and on 2 and 3 ranks of `mpirun --oversubscribe` (rank 0 only hands out frame-sets, so
// 3 ranks are 2 workers). Counter framesets_per_s, on the wall clock.

#include <algorithm>
#include <cmath>
#include <chrono>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include "../fusion/synthetic_rig.hpp"
#include "fusion/mre_search.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace {

using namespace mvreid;

struct Instance {
  Rig rig;
  std::vector<std::vector<Skeleton2D>> perView;
};

// Instance `index` of cell (n, k); index 0 is the one the timing rows use.
Instance makeInstance(int n, int k, int index = 0) {
  std::mt19937 rng(17 + n * 31 + k + 7919 * index);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Instance in;
  in.rig = test::circleRig(n, 4.0, 0.2);
  const Eigen::Vector3d base = index == 0 ? Eigen::Vector3d(0.2, -0.1, 0) : Eigen::Vector3d(2 * u(rng), 2 * u(rng), 0);
  const Skeleton3D truth = test::standingPerson(base, index == 0 ? 1.0 : 1.0 + 0.2 * u(rng));
  in.perView.resize(n);
  for (int v = 0; v < n; ++v)
    for (const auto& c : test::noisyCandidates(test::projectSkeleton(in.rig.cameras[v], truth), k, 4.0, 0.1, 0.05, rng))
      in.perView[v].push_back(c.skeleton);
  return in;
}

void run(benchmark::State& state, MreSearchMode mode, int threads = 1) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const Instance in = makeInstance(n, k);
  MreSearchResult r;
  for (auto _ : state) {
    r = searchMinimumReprojectionError(in.rig, in.perView, mode, threads);
    benchmark::DoNotOptimize(r.objectivePx);
  }
  state.counters["tuples"] = static_cast<double>(r.total);
  state.counters["evaluated"] = static_cast<double>(r.evaluated);
  if (mode == MreSearchMode::Fast) {
    state.counters["certified"] = r.certified;
    state.counters["gap_pct"] = 100.0 * r.gapPx() / r.objectivePx;
  }
}

void BM_MreBruteForce(benchmark::State& state) { run(state, MreSearchMode::BruteForce); }
void BM_MrePruned(benchmark::State& state) { run(state, MreSearchMode::Pruned); }
// Wall time is what a user waits for: compare "Time", not "CPU", of the two-thread rows.
void BM_MrePruned2Threads(benchmark::State& state) { run(state, MreSearchMode::Pruned, 2); }
void BM_MreFast2Threads(benchmark::State& state) { run(state, MreSearchMode::Fast, 2); }

// Cells where the exact search can run on many instances in a benchmark's time.
bool exactFeasible(int n, int k) { return n <= 7 && std::pow(k, n) <= 1e7; }

// Both searches on many instances of a cell (fewer where the exact search takes seconds).
void BM_MreFastAgreement(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const int instances = static_cast<int>(std::clamp(4e7 / std::pow(k, n), 10.0, 200.0));
  int same = 0, certified = 0;
  double gapPct = 0.0;
  for (auto _ : state) {
    same = certified = 0;
    gapPct = 0.0;
    for (int i = 0; i < instances; ++i) {
      const Instance in = makeInstance(n, k, i);
      const auto exact = searchMinimumReprojectionError(in.rig, in.perView, MreSearchMode::Pruned, 2);
      const auto fast = searchMinimumReprojectionError(in.rig, in.perView, MreSearchMode::Fast, 2);
      same += fast.choice == exact.choice;
      certified += fast.certified;
      gapPct += 100.0 * fast.gapPx() / fast.objectivePx;
    }
  }
  state.counters["instances"] = instances;
  state.counters["same_tuple"] = same;
  state.counters["agreement_pct"] = 100.0 * same / instances;
  state.counters["certified_pct"] = 100.0 * certified / instances;
  state.counters["mean_gap_pct"] = gapPct / instances;
}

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
// since a run takes seconds.
void targetArgs(benchmark::internal::Benchmark* b) {
  for (int n : {7, 8}) b->Args({n, 10});
}
void fastArgs(benchmark::internal::Benchmark* b) {
  for (int n = 2; n <= 16; ++n)
    for (int k : {5, 10, 20}) b->Args({n, k});
}
void agreementArgs(benchmark::internal::Benchmark* b) {
  for (int n = 2; n <= 7; ++n)
    for (int k : {5, 10, 20})
      if (exactFeasible(n, k)) b->Args({n, k});
}

}  // namespace

BENCHMARK(BM_MreBruteForce)->Apply(bruteArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrePruned)->Apply(prunedArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrePruned2Threads)->Apply(prunedArgs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MrePruned2Threads)->Name("BM_MrePruned2ThreadsTarget")->Apply(targetArgs)->Iterations(1)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MreFast2Threads)->Apply(fastArgs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MreFastAgreement)->Apply(agreementArgs)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
namespace {

constexpr int kThroughputFrameSets = 8;

double childrenCpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

const std::string& rig8() {
  static test::TempDir dir;
  static const std::string demo = [] {
    const std::string path = (dir / "rig8").string();
    test::runCli({"demo", "--output", path, "--cameras", "8", "--people", "6", "--framesets",
                  std::to_string(kThroughputFrameSets), "--quiet"});
    return path;
  }();
  return demo;
}

void fuseThroughput(benchmark::State& state) {
  const int ranks = static_cast<int>(state.range(0));
  static test::TempDir out;
  std::vector<std::string> fuse = {"fuse", "--dataset", rig8(), "--quiet", "--output", (out / "fused.json").string()};
  double cpu = 0.0;
  for (auto _ : state) {
    const double before = childrenCpuSeconds();
    test::CommandResult r;
    if (ranks == 1) {
      r = test::runCli(fuse);
    } else {
      std::vector<std::string> args = {"mpirun", "--oversubscribe", "--allow-run-as-root", "-np", std::to_string(ranks),
                                       test::cliPath().string()};
      args.insert(args.end(), fuse.begin(), fuse.end());
      r = test::runProgram("/usr/bin/env", args);
    }
    cpu += childrenCpuSeconds() - before;
    if (r.exitCode != 0) {
      state.SkipWithError(r.err.c_str());
      return;
    }
    const Json summary = Json::parse(r.out);
    if (summary.value("ranks", 1) != ranks) {
      state.SkipWithError("mvreid was not shared among the ranks (built without MVREID_MPI?)");
      return;
    }
  }
  state.counters["framesets_per_s"] =
      benchmark::Counter(static_cast<double>(kThroughputFrameSets) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  // The CPU of every rank (mpirun waits for them): on a shared machine the wall clock also counts
  // waiting for a core.
  state.counters["process_cpu_s"] = cpu / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(fuseThroughput)->Name("FuseThroughput/rig8")->ArgName("ranks")->Arg(1)->Arg(2)->Arg(3)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
