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
#include "dataset/dataset.hpp"
#include "fusion/mre_search.hpp"
#include "pipeline/fusion_run.hpp"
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


// Issue 28's table, whole `mvreid fuse` processes on the real recordings (../shared/data), wall
// clock per frame-set with the process's CPU per frame-set beside it (the machine is shared):
// - Live/pose2sim_imported: Pose2Sim's single-person recording, 4 views, every one of its 100
//   video frames a frame-set, with the OpenPose keypoints its authors shipped
//   (`import detections --format openpose --layout body_25b`), fused with `--detector imported
//   --method mre --flip --robust-joints`, results written.
// - Live/panoptic_pbd_single: the Panoptic demo (5 HD views, 5 frame-sets), the parts detector
//   with the README's HD options (426x240, NMS 0.1, 10 candidates, flip, robust joints).
// - Live/panoptic_pbd_best: the same with the README's best options (`--scales 1,1.5,2
//   --floor-pass --up -y`).
// FuseFrameSet/pose2sim_imported: the association and triangulation of one frame-set of the
// first row in process (no files), one frame-set after another.
namespace {

std::string shared(const std::string& relative) { return test::sharedFile(relative).string(); }

// The imported Pose2Sim dataset (the import decodes the videos: about 20 s, once).
const std::string& pose2simImported() {
  static test::TempDir dir;
  static const std::string path = [] {
    const std::string source = shared("data/pose2sim-demo/single-person");
    if (source.empty()) return std::string();
    const std::string p = (dir / "p2s").string();
    if (test::runCli({"import", "pose2sim", source, "--every", "1", "--output", p, "--quiet"}).exitCode != 0 ||
        test::runCli({"import", "detections", "--dataset", p, "--format", "openpose", "--layout", "body_25b",
                      source + "/pose", "--quiet"})
                .exitCode != 0)
      return std::string();
    return p;
  }();
  return path;
}

const std::string& panopticImported() {
  static test::TempDir dir;
  static const std::string path = [] {
    const std::string source = shared("data/panoptic-demo");
    if (source.empty()) return std::string();
    const std::string p = (dir / "pan").string();
    if (test::runCli({"import", "panoptic", source, "--cameras", "00_03,00_06,00_12,00_13,00_23", "--output", p,
                      "--quiet"})
            .exitCode != 0)
      return std::string();
    return p;
  }();
  return path;
}

// `dataset` imports the recording on first use (not at start-up: a filtered run skips it).
void fuseProcess(benchmark::State& state, const std::string& cli, const std::string& (*datasetOf)(),
                 const std::vector<std::string>& options, int framesets) {
  const std::string& dataset = datasetOf();
  if (dataset.empty()) {
    state.SkipWithError("shared recording not found or not imported");
    return;
  }
  static test::TempDir out;
  std::vector<std::string> args = {"fuse", "--dataset", dataset, "--quiet", "--output", (out / "fused.json").string()};
  for (auto& o : options) args.push_back(o == "MODEL" ? shared("models/PARSE_model.mat") : o);
  double cpu = 0.0, wall = 0.0;
  for (auto _ : state) {
    const double before = childrenCpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = test::runProgram(cli, args);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += childrenCpuSeconds() - before;
    if (r.exitCode != 0) {
      state.SkipWithError(r.err.c_str());
      return;
    }
  }
  const double n = static_cast<double>(state.iterations()) * framesets;
  state.counters["ms_per_frameset"] = 1e3 * wall / n;
  state.counters["cpu_ms_per_frameset"] = 1e3 * cpu / n;
}

const std::vector<std::string> kPanopticHd = {"--method", "mre", "--detector", "pbd", "--model", "MODEL",
                                              "--target-width", "426", "--target-height", "240", "--nms", "0.1",
                                              "--candidates", "10", "--flip", "--robust-joints"};

void fuseFrameSetInProcess(benchmark::State& state) {
  if (pose2simImported().empty()) {
    state.SkipWithError("shared recording not found or not imported");
    return;
  }
  const Dataset dataset = loadDataset(pose2simImported());
  DetectorSpec spec;
  spec.detector = FusionDetector::Imported;
  const FrameSetDetector detector(dataset, spec);
  FrameSetFusionOptions fusion;
  fusion.fusion.method = FusionMethod::MinimumReprojectionError;
  fusion.fusion.flipAware = true;
  fusion.fusion.robustJoints = true;
  fusion.grouping = separateDetectionsGrouping();
  std::vector<FrameSetDetections> detections;
  for (const FrameSet& f : dataset.framesets) detections.push_back(detectFrameSet(dataset, f, detector));
  std::size_t i = 0, people = 0;
  for (auto _ : state) {
    const FrameSetFusionRecord r = fuseDetectedFrameSet(dataset, dataset.framesets[i], detections[i], fusion);
    people += r.people.size();
    i = (i + 1) % dataset.framesets.size();
  }
  state.counters["people_per_frameset"] = static_cast<double>(people) / static_cast<double>(state.iterations());
}

// Each Live row runs the mvreid built with this binary; with MVREID_BASELINE_CLI=/path/to/mvreid
// (a build of another commit, its plugins beside it) every row runs that one too
// (".../baseline"), so before and after come from one run on the same load.
const bool liveRegistered = [] {
  std::vector<std::pair<std::string, std::string>> clis = {{"", test::cliPath().string()}};
  if (const char* b = std::getenv("MVREID_BASELINE_CLI"); b && *b) clis.push_back({"/baseline", b});
  auto best = kPanopticHd;
  for (const char* a : {"--scales", "1,1.5,2", "--floor-pass", "--up", "-y"}) best.push_back(a);
  const std::vector<std::string> imported = {"--detector", "imported", "--method", "mre", "--flip", "--robust-joints"};
  for (const auto& entry : clis) {
    const std::string suffix = entry.first, cli = entry.second;
    benchmark::RegisterBenchmark(("Live/pose2sim_imported" + suffix).c_str(), [=](benchmark::State& st) { fuseProcess(st, cli, &pose2simImported, imported, 100); })
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
    benchmark::RegisterBenchmark(("Live/panoptic_pbd_single" + suffix).c_str(), [=](benchmark::State& st) { fuseProcess(st, cli, &panopticImported, kPanopticHd, 5); })
        ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
    benchmark::RegisterBenchmark(("Live/panoptic_pbd_best" + suffix).c_str(), [=](benchmark::State& st) { fuseProcess(st, cli, &panopticImported, best, 5); })
        ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
  }
  return true;
}();

}  // namespace

BENCHMARK(fuseFrameSetInProcess)->Name("FuseFrameSet/pose2sim_imported")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
