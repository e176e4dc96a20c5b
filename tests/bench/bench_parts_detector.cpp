// Speed of the parts-based detector: the shared reference images, a 320x240 and a 640x480
// image (a PARSE reference image resized), with 1 and 2 threads. Per-stage milliseconds are
// reported as counters (pyramid, filters, messages, backtrack; wall clock) with the process
// CPU time (cpu_ms, all threads).
//
// Start-up: the model read from the .mat and from the cache (DetectorStartup), and what a user
// waits for, whole `mvreid detect` processes on one 320x240 image with a cold and a warm cache,
// beside `mvreid --version` (the program's own start-up) (DetectProcess, wall clock).
//
// Kernel variants (pose/kernel_variant.hpp): PartsDetector/320x240 and DetectProcess/320x240
// run once per variant this CPU supports (a second argument, the variant's index, portable
// first; MVREID_KERNELS for the process), so their ratios come from one run. The label names
// the variant. FeaturePyramid/320x240 and /427x240 (a Panoptic frame at the HD options' size)
// time the pyramid alone per variant, in CPU time.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include <sys/resource.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pose/filter_responses.hpp"
#include "pose/kernel_variant.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "support/test_support.hpp"

namespace {

using namespace mvreid;

const PartsDetector* detector() {
  static std::unique_ptr<PartsDetector> d = [] {
    const auto path = test::sharedFile("models/PARSE_model.mat");
    if (path.empty()) return std::unique_ptr<PartsDetector>();
    return std::make_unique<PartsDetector>(readPartsModel(path));
  }();
  return d.get();
}

cv::Mat image(const std::string& name) {
  static std::map<std::string, cv::Mat> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  cv::Mat im;
  if (name == "427x240") {
    // A Panoptic HD frame as the HD options detect it (426x240 target, INTER_AREA).
    const auto p = test::sharedFile("data/panoptic-demo/00_03/00_03_00004500.jpg");
    if (!p.empty()) cv::resize(cv::imread(p.string(), cv::IMREAD_COLOR), im, cv::Size(), 240.0 / 1080, 240.0 / 1080, cv::INTER_AREA);
  } else if (name == "320x240" || name == "640x480") {
    const auto p = test::sharedFile("pbd-reference/im0124.png");
    if (!p.empty()) {
      const cv::Mat src = cv::imread(p.string(), cv::IMREAD_COLOR);
      const cv::Size size = name == "320x240" ? cv::Size(320, 240) : cv::Size(640, 480);
      cv::resize(src, im, size, 0, 0, cv::INTER_LINEAR);
    }
  } else {
    const auto p = test::sharedFile("pbd-reference/" + name + ".png");
    if (!p.empty()) im = cv::imread(p.string(), cv::IMREAD_COLOR);
  }
  cache[name] = im;
  return im;
}

// variant: an index into supportedKernelVariants(), or -1 for the default.
void detect(benchmark::State& state, const std::string& name, int variant) {
  const PartsDetector* det = detector();
  const cv::Mat im = image(name);
  if (!det || im.empty()) {
    state.SkipWithError("shared model or image not found");
    return;
  }
  DetectOptions opt;
  opt.downscale = false;  // time the detector on the image as given
  opt.threads = static_cast<int>(state.range(0));
  if (variant >= 0) useKernelVariant(supportedKernelVariants().at(static_cast<std::size_t>(variant)));
  {
    // Warm-up: worker threads and their buffers are created on first use.
    auto c = det->detect(im, opt);
    benchmark::DoNotOptimize(c);
  }
  DetectionTimings sum;
  double cpu = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    DetectionTimings t;
    auto c = det->detect(im, opt, &t);
    benchmark::DoNotOptimize(c);
    sum.pyramid += t.pyramid;
    sum.filters += t.filters;
    sum.messages += t.messages;
    sum.backtrack += t.backtrack;
    sum.total += t.total;
    cpu += 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["pyramid_ms"] = sum.pyramid / n;
  state.counters["filters_ms"] = sum.filters / n;
  state.counters["messages_ms"] = sum.messages / n;
  state.counters["backtrack_ms"] = sum.backtrack / n;
  // CPU time of the whole process (all threads): on a shared machine the wall clock also
  // counts time spent waiting for a core; cpu_ms is what the detection itself costs.
  state.counters["cpu_ms"] = cpu / n;
  state.SetLabel(std::to_string(im.cols) + "x" + std::to_string(im.rows) + " " + responseKernelName());
  useDefaultKernelVariant();
}

// The feature pyramid alone (resize, reduce, HOG; one thread) under one kernel variant, in CPU
// time: before the pyramid had variants every variant ran the portable code.
void pyramid(benchmark::State& state, const std::string& name, int variant) {
  const PartsDetector* det = detector();
  const cv::Mat im = image(name);
  if (!det || im.empty()) {
    state.SkipWithError("shared model or image not found");
    return;
  }
  useKernelVariant(supportedKernelVariants().at(static_cast<std::size_t>(variant)));
  const RgbImage rgb = rgbImageFromMat(im);
  for (auto _ : state) {
    FeaturePyramid p = buildFeaturePyramid(rgb, det->model(), 1);
    benchmark::DoNotOptimize(p.levels.data());
  }
  state.SetLabel(std::to_string(im.cols) + "x" + std::to_string(im.rows) + " " + kernelVariantName(activeKernelVariant()));
  useDefaultKernelVariant();
}

void startup(benchmark::State& state, bool cached) {
  const auto path = test::sharedFile("models/PARSE_model.mat");
  if (path.empty()) {
    state.SkipWithError("shared model not found");
    return;
  }
  test::TempDir cache;
  loadPartsModel(path, cache.path());  // warm
  for (auto _ : state) {
    const PartsDetector d(cached ? loadPartsModel(path, cache.path()) : readPartsModel(path));
    benchmark::DoNotOptimize(d.model().filters.data());
  }
}

double childrenCpuMs() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return 1e3 * static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-3 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// One whole process of `cli`; `cold` empties the cache first; `kernels` (if not empty) is its
// MVREID_KERNELS.
void process(benchmark::State& state, const std::string& cli, const std::vector<std::string>& args, bool cold,
             const std::string& kernels = "") {
  const auto model = test::sharedFile("models/PARSE_model.mat");
  const cv::Mat im = image("320x240");
  if (model.empty() || im.empty()) {
    state.SkipWithError("shared model or image not found");
    return;
  }
  static test::TempDir dir;
  const std::string png = (dir / "320x240.png").string();
  cv::imwrite(png, im);
  ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  if (kernels.empty())
    ::unsetenv("MVREID_KERNELS");
  else
    ::setenv("MVREID_KERNELS", kernels.c_str(), 1);
  std::vector<std::string> command;
  for (const auto& a : args) command.push_back(a == "MODEL" ? model.string() : a == "IMAGE" ? png : a);
  test::runProgram(cli, command);  // warm: page cache, model cache
  double childCpu = 0.0;
  for (auto _ : state) {
    if (cold) {
      state.PauseTiming();
      std::filesystem::remove_all(dir / "cache");
      state.ResumeTiming();
    }
    const double before = childrenCpuMs();
    const auto r = test::runProgram(cli, command);
    childCpu += childrenCpuMs() - before;
    if (r.exitCode != 0) state.SkipWithError(r.err.c_str());
  }
  // The CPU the process itself used (all its threads): on a shared machine the wall clock also
  // counts waiting for a core.
  state.counters["process_cpu_ms"] = childCpu / static_cast<double>(state.iterations());
  if (!kernels.empty()) state.SetLabel(kernels);
  ::unsetenv("MVREID_KERNELS");
}

const bool registered = [] {
  benchmark::RegisterBenchmark("DetectorStartup/mat", [](benchmark::State& s) { startup(s, false); })
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("DetectorStartup/cache", [](benchmark::State& s) { startup(s, true); })
      ->Unit(benchmark::kMillisecond);
  const std::vector<std::string> detectArgs{"detect", "--model", "MODEL", "IMAGE"};
  const std::string cli = test::cliPath().string();
  benchmark::RegisterBenchmark("DetectProcess/version", [cli](benchmark::State& s) { process(s, cli, {"--version"}, false); })
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
  benchmark::RegisterBenchmark("DetectProcess/320x240_cold_cache", [cli, detectArgs](benchmark::State& s) {
    process(s, cli, detectArgs, true);
  })->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
  benchmark::RegisterBenchmark("DetectProcess/320x240", [cli, detectArgs](benchmark::State& s) { process(s, cli, detectArgs, false); })
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
  // With MVREID_BASELINE_CLI=/path/to/mvreid (a build of another commit, its plugins beside it):
  // the warm process of that build too, for before and after in one run.
  if (const char* baseline = std::getenv("MVREID_BASELINE_CLI"); baseline && *baseline) {
    const std::string other = baseline;
    benchmark::RegisterBenchmark("DetectProcess/320x240/baseline", [other, detectArgs](benchmark::State& s) {
      process(s, other, detectArgs, false);
    })->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
  }
  const auto& variants = supportedKernelVariants();
  for (std::size_t v = 0; v + 1 < variants.size(); ++v) {
    const std::string kernels = kernelVariantName(variants[v]);
    benchmark::RegisterBenchmark(("DetectProcess/320x240_kernels_" + kernels).c_str(),
                                 [cli, detectArgs, kernels](benchmark::State& s) { process(s, cli, detectArgs, false, kernels); })
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);
  }
  for (const char* name : {"320x240", "427x240"}) {
    auto* b = benchmark::RegisterBenchmark((std::string("FeaturePyramid/") + name).c_str(), [name](benchmark::State& s) {
      pyramid(s, name, static_cast<int>(s.range(0)));
    });
    for (std::size_t v = 0; v < variants.size(); ++v) b->Arg(static_cast<int>(v));
    b->Unit(benchmark::kMillisecond);
  }
  for (const char* name : {"320x240", "640x480", "im0110", "im0111", "im0117", "im0124", "im0125"}) {
    const bool perVariant = std::string(name) == "320x240";
    auto* b = benchmark::RegisterBenchmark((std::string("PartsDetector/") + name).c_str(), [name, perVariant](benchmark::State& s) {
      detect(s, name, perVariant ? static_cast<int>(s.range(1)) : -1);
    });
    // Threads, and for 320x240 the kernel variant's index.
    for (int threads : {1, 2}) {
      if (perVariant)
        for (std::size_t v = 0; v < variants.size(); ++v) b->Args({threads, static_cast<int>(v)});
      else
        b->Arg(threads);
    }
    b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
