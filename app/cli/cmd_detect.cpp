// mvreid detect: run the parts-based pose detector on images.

#include <chrono>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <opencv2/core.hpp>

#include "cli/command.hpp"
#include "cli/mpi_work_sharing.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "skeleton/skeleton.hpp"
#include "util/error.hpp"
#include "util/image_file.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct DetectCliOptions {
  std::string model;
  double threshold = -1.0;
  std::optional<double> nms;  // none: no suppression
  bool all = false;
  int top = 10;
  std::string format = "csv";
  bool timing = false;
  bool downscale = false;
  double targetWidth = 320, targetHeight = 240;
  std::vector<double> scales = {1.0};
  int threads = 2;
  std::vector<std::string> images;
};

nlohmann::json timingJson(const DetectionTimings& t) {
  return {{"resize", t.resize},   {"pyramid", t.pyramid}, {"filters", t.filters}, {"messages", t.messages},
          {"backtrack", t.backtrack}, {"nms", t.nms},      {"total", t.total}};
}

void runDetect(const DetectCliOptions& o) {
  if (o.format != "csv" && o.format != "json")
    throw Error("", "", "--format", "expected csv or json, got \"" + o.format + "\"");
  DetectOptions opt;
  opt.threshold = o.threshold;
  opt.downscale = o.downscale;
  opt.targetWidth = o.targetWidth;
  opt.targetHeight = o.targetHeight;
  opt.scales = o.scales;
  opt.threads = o.threads;
  opt.nms = o.nms.has_value();
  if (o.nms) opt.nmsOverlap = *o.nms;
  opt.topK = o.all ? 0 : o.top;
  if (o.all && o.nms) throw Error("", "", "--all", "cannot be combined with --nms");
  if (o.top < 0) throw Error("", "", "--top", "expected 0 (no limit) or more candidates");
  checkDetectOptions(opt);
  const PartsDetector detector(loadPartsModel(o.model));

  // One image's output as bytes, so that the images can be shared among the ranks of an MPI
  // job and written in order by rank 0: csv, the rows' length (8 bytes), the rows and the
  // timing line; json, the image's JSON.
  const auto detectImage = [&](std::size_t i) -> std::string {
    const std::string& path = o.images[i];
    // Checked reading: a truncated or corrupt image fails with the reason instead of being
    // decoded into something the detector would silently run on (grey and 16-bit are converted).
    const cv::Mat image = readColourImage(path);
    DetectionTimings t;
    std::vector<PartsDetection> dets;
    if (o.all && !o.downscale) {
      // Every candidate above the threshold in the original's order (no sorting, no cap).
      const auto t0 = std::chrono::steady_clock::now();
      dets = detector.detectAll(rgbImageFromMat(image), opt.threshold, opt.threads, &t);
      t.total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    } else {
      dets = detector.detectParts(image, opt, &t);
    }
    if (o.format == "csv") {
      std::string rows;
      if (o.images.size() > 1) rows += "# image: " + path + "\n";
      for (const auto& d : dets) {
        std::string line;
        char buf[64];
        for (const auto& b : d.parts) {
          std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.6f,%d,", b.x1, b.y1, b.x2, b.y2, b.mixture);
          line += buf;
        }
        std::snprintf(buf, sizeof buf, "%d,%.6f", d.component, d.score);
        line += buf;
        rows += line + "\n";
      }
      std::string timing;
      if (o.timing) {
        char buf[256];
        std::snprintf(buf, sizeof buf, ": pyramid %.1f ms, filters %.1f ms, messages %.1f ms, backtrack %.1f ms, total %.1f ms\n",
                      t.pyramid, t.filters, t.messages, t.backtrack, t.total);
        timing = path + buf;
      }
      const std::uint64_t length = rows.size();
      return std::string(reinterpret_cast<const char*>(&length), sizeof length) + rows + timing;
    } else {
      nlohmann::json img = {{"image", path}, {"width", image.cols}, {"height", image.rows}};
      nlohmann::json cands = nlohmann::json::array();
      for (const auto& d : dets) {
        const PoseCandidate c = detector.toCandidate(d);
        nlohmann::json parts = nlohmann::json::array();
        for (const auto& b : d.parts)
          parts.push_back({{"x1", b.x1}, {"y1", b.y1}, {"x2", b.x2}, {"y2", b.y2}, {"mixture", b.mixture}});
        nlohmann::json joints = nlohmann::json::array();
        for (int j = 0; j < kJointCount; ++j) {
          if (!c.skeleton.valid[j]) continue;
          joints.push_back({{"name", std::string(jointName(j))},
                            {"x", c.skeleton.joints[j].x()},
                            {"y", c.skeleton.joints[j].y()}});
        }
        cands.push_back({{"score", d.score}, {"component", d.component}, {"level", d.level}, {"parts", parts},
                         {"joints", joints}});
      }
      img["candidates"] = cands;
      if (o.timing) img["timing_ms"] = timingJson(t);
      return dumpJson(img, -1);
    }
  };

  // Written in image order as soon as every image before has arrived.
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::optional<std::string>> arrived(o.images.size());
  std::size_t inOrder = 0;
  const auto imageArrived = [&](std::size_t i, std::string&& bytes) {
    arrived[i] = std::move(bytes);
    for (; inOrder < arrived.size() && arrived[inOrder]; ++inOrder) {
      const std::string r = std::move(*arrived[inOrder]);
      arrived[inOrder] = std::string();
      if (o.format == "json") {
        out.push_back(nlohmann::json::parse(r));
        continue;
      }
      std::uint64_t length = 0;
      std::memcpy(&length, r.data(), sizeof length);
      std::cout << r.substr(sizeof length, length);
      std::cerr << r.substr(sizeof length + length) << std::flush;
    }
  };
  WorkSharing& sharing = workSharing();
  const auto imageName = [&](std::size_t i) { return "image " + o.images[i]; };
  if (!sharing.share(o.images.size(), detectImage, imageArrived, imageName, interruptFlag())) throw Cancelled();
  if (sharing.rank() != 0) return;
  if (o.format == "json") emitJson(out, "");
}

void setupDetect(CLI::App& app) {
  auto o = std::make_shared<DetectCliOptions>();
  auto* cmd = app.add_subcommand(
      "detect",
      "Detect 2D poses with the parts-based detector (Yang & Ramanan's flexible mixtures of parts).\n"
      "Default: the --top best candidates by score, no suppression. csv: one row per candidate,\n"
      "132 columns for the 26-part model: for each part x1,y1,x2,y2,mixture (pixels 0-based, box\n"
      "corners inclusive, mixture 0-based), then component (0-based) and score; with several\n"
      "images each image's rows follow a line \"# image: PATH\". json: per image the candidates\n"
      "with part boxes, the 14 joints (project order, part box centres) and score.");
  cmd->add_option("--model", o->model, "Model .mat of the original release (e.g. PARSE_model.mat)")->required();
  cmd->add_option("--threshold", o->threshold, "Root score threshold")->capture_default_str();
  auto* nms = cmd->add_option("--nms", o->nms, "Non-maximum suppression with this overlap (the original uses 0.1)");
  auto* all = cmd->add_flag("--all", o->all, "Every candidate above the threshold, in the original's order");
  nms->excludes(all);
  cmd->add_option("--top", o->top, "Keep at most K candidates per detection scale (0: no limit)")->capture_default_str();
  cmd->add_option("--format", o->format, "csv or json")->capture_default_str();
  cmd->add_flag("--timing", o->timing, "Per-stage milliseconds (json: timing_ms; csv: on stderr)");
  cmd->add_flag("--downscale", o->downscale, "Downscale by f = max(320/w, 240/h) first (the pipeline step)");
  cmd->add_option("--target-width", o->targetWidth, "Downscale target width")->capture_default_str();
  cmd->add_option("--target-height", o->targetHeight, "Downscale target height")->capture_default_str();
  cmd->add_option("--scales", o->scales,
                  "With --downscale: detection sizes relative to the target, e.g. 1,1.5 (people too small at the "
                  "target are found at 1.5 times it); candidates of all sizes, best first")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads")->capture_default_str();
  cmd->add_option("images", o->images, "Images")->required();
  cmd->callback([o] { runDetect(*o); });
}

MVREID_CLI_COMMAND(setupDetect);

}  // namespace
}  // namespace mvreid::cli
