// Dataset costs: generating the built-in demo (target: a few seconds), loading and validating
// a dataset (image headers only), saving annotations atomically, synchronising long streams.

#include <benchmark/benchmark.h>

#include "dataset/annotations.hpp"
#include "dataset/synchronisation.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "support/test_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace mvreid;

void BM_GenerateDemoScene(benchmark::State& state) {
  DemoOptions o;
  o.framesets = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(generateDemoScene(o));
  state.SetItemsProcessed(state.iterations() * o.framesets * 3);  // images
}
BENCHMARK(BM_GenerateDemoScene)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_WriteDemoDataset(benchmark::State& state) {
  test::TempDir tmp;
  for (auto _ : state) writeDemoDataset(tmp / "demo", {});
}
BENCHMARK(BM_WriteDemoDataset)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LoadDataset(benchmark::State& state) {
  test::TempDir tmp;
  writeDemoDataset(tmp / "demo", {});
  for (auto _ : state) benchmark::DoNotOptimize(loadDataset(tmp / "demo"));
}
BENCHMARK(BM_LoadDataset)->Unit(benchmark::kMillisecond);

void BM_SaveAnnotations(benchmark::State& state) {
  test::TempDir tmp;
  const DemoScene s = generateDemoScene({});
  for (auto _ : state) saveAnnotations(s.annotations, tmp / "annotations.json");
}
BENCHMARK(BM_SaveAnnotations)->Unit(benchmark::kMillisecond);

void BM_Synchronise(benchmark::State& state) {
  // Four cameras, an hour at 30 fps each.
  std::vector<CameraStream> streams(4);
  for (int c = 0; c < 4; ++c) {
    streams[c].camera = "cam" + std::to_string(c);
    for (int i = 0; i < 30 * 3600; ++i) streams[c].frames.push_back({i / 30.0 + 0.002 * c, "x"});
  }
  for (auto _ : state) benchmark::DoNotOptimize(synchroniseStreams(streams, {}));
}
BENCHMARK(BM_Synchronise)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
