// Speed of the parts-based detector: the shared reference images, a 320x240 and a 640x480
// image (a PARSE reference image resized), with 1 and 2 threads. Per-stage milliseconds are
// reported as counters (pyramid, filters, messages, backtrack; wall clock) with the process
// CPU time (cpu_ms, all threads).

#include <benchmark/benchmark.h>

#include <ctime>
#include <iostream>
#include <map>
#include <memory>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pose/filter_responses.hpp"
#include "pose/parts_detector.hpp"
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
  if (name == "320x240" || name == "640x480") {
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

void detect(benchmark::State& state, const std::string& name) {
  const PartsDetector* det = detector();
  const cv::Mat im = image(name);
  if (!det || im.empty()) {
    state.SkipWithError("shared model or image not found");
    return;
  }
  DetectOptions opt;
  opt.downscale = false;  // time the detector on the image as given
  opt.threads = static_cast<int>(state.range(0));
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
}

const bool registered = [] {
  for (const char* name : {"320x240", "640x480", "im0110", "im0111", "im0117", "im0124", "im0125"}) {
    benchmark::RegisterBenchmark((std::string("PartsDetector/") + name).c_str(),
                                 [name](benchmark::State& s) { detect(s, name); })
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(3);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
