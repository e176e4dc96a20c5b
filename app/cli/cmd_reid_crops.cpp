// mvreid reid-crops: single-view re-identification on a set of pedestrian crops
// (<dir>/<identity>/<camera>_<angle>.png): the parts detector on each crop scaled so the
// person is ~150 px tall, a signature at the detected joints, ranking against the gallery.

#include <chrono>
#include <cstdlib>
#include <optional>

#include "cli/command.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "evaluation/crop_reid.hpp"
#include "evaluation/crop_descriptors.hpp"
#include "reid/metric_file.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct CropCliOptions {
  std::string query, gallery, model, output, metric;
  std::string descriptor;  // hist-rgb by default; a metric's own with --metric
  std::string distance;
  std::string strategy = "spm";
  std::string theta = "default";
  bool crossCamera = false;
  int threads = 2;
  // The stripe descriptor's settings, when given (a metric file brings its own).
  std::optional<std::string> illumination;
  std::optional<int> hsvBins, scales;
  double personHeight = 150.0;
};

std::filesystem::path defaultModel() {
  const char* shared = std::getenv("MVREID_SHARED");
  return std::filesystem::path(shared ? shared : "../shared") / "models" / "PARSE_model.mat";
}

// The stripe descriptor of whole crops, ranked by a learned metric or a plain distance; no
// detector runs.
// The stripe descriptor's options of the command line over `base`.
StripeDescriptorOptions stripeOptions(const CropCliOptions& o, StripeDescriptorOptions base) {
  if (o.illumination) {
    const auto ill = parseIllumination(*o.illumination);
    if (!ill) throw Error("", "", "--illumination", "expected retinex or none");
    base.illumination = *ill;
  }
  if (o.hsvBins) base.hsvBins = *o.hsvBins;
  if (o.scales) base.scales = *o.scales;
  try {
    checkStripeDescriptorOptions(base);
  } catch (const Error& e) {
    throw Error("", "", "--" + e.field(), e.reason());
  }
  return base;
}

void runStripeCrops(const CropCliOptions& o) {
  StripeDescriptorOptions stripe = stripeOptions(o, {});
  std::optional<MetricFile> metric;
  if (!o.metric.empty()) {
    metric = readMetricFile(o.metric);
    if (!o.descriptor.empty() && o.descriptor != metric->descriptor.name)
      throw Error(o.metric, "", "descriptor.name",
                  "the metric was trained on \"" + metric->descriptor.name + "\", --descriptor asks for \"" + o.descriptor + "\"");
    // The metric's own descriptor, with what the command line changes refused where it differs.
    stripe = stripeOptions(o, stripeOptionsFromMetric(metric->descriptor, o.metric));
    checkMetricDescriptor(*metric, stripeMetricDescriptor(stripe), o.metric);
    if (!o.distance.empty()) throw Error("", "", "--distance", "a metric file is its own distance; give one or the other");
  }
  CropRankingOptions ro;
  ro.crossCamera = o.crossCamera;
  if (!o.distance.empty()) {
    const auto d = parseDistance(o.distance);
    if (!d) throw Error("", "", "--distance", "unknown distance \"" + o.distance + "\"");
    ro.distance = *d;
  }
  if (metric) ro.metric = std::make_shared<const LearnedMetric>(metric->metric);
  const Progress progress = interruptibleProgress(true);
  const auto query = listCropSet(o.query), gallery = listCropSet(o.gallery);
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::MatrixXf qd = describeCrops(query, stripe, o.threads, progress);
  const Eigen::MatrixXf gd = describeCrops(gallery, stripe, o.threads, progress);
  const ReidMetrics m = rankCrops(qd, query, gd, gallery, ro);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json out = {
      {"query", o.query},
      {"gallery", o.gallery},
      {"descriptor", "stripe"},
      {"descriptor_length", stripeDescriptorLength(stripe)},
      {"distance", metric ? std::string(metricKindName(metric->metric.kind)) : std::string(distanceName(ro.distance))},
      {"excluded_from_ranking", o.crossCamera ? "same image; same identity and camera" : "same image"},
      {"query_images", query.size()},
      {"gallery_images", gallery.size()},
      {"gallery_identities", m.galleryIdentities},
      {"queries", m.queries},
      {"cmc", m.cmc.rate},
      {"rank1", m.rank1},
      {"rank5", m.cmc.rate.size() >= 5 ? m.cmc.rate[4] : 1.0},
      {"nauc", m.nAuc},
      {"mAP", m.mAP},
      {"chance_rank1", m.galleryIdentities ? 1.0 / m.galleryIdentities : 0.0},
      {"reference", {{"method", "deep transformer model (published on this validation split)"},
                     {"rank1", 0.929},
                     {"mAP", 0.915}}},
      {"seconds", seconds}};
  if (metric) {
    out["metric"] = {{"file", o.metric},
                     {"kind", std::string(metricKindName(metric->metric.kind))},
                     {"dimension", metric->metric.dimension()},
                     {"training_set", metric->trainingSet},
                     {"training_images", metric->metric.examples}};
  }
  emitJson(out, o.output);
}

void runCrops(const CropCliOptions& o) {
  if (!o.metric.empty() || o.descriptor == "stripe") {
    runStripeCrops(o);
    return;
  }
  if (o.illumination || o.hsvBins || o.scales)
    throw Error("", "", o.illumination ? "--illumination" : o.hsvBins ? "--hsv-bins" : "--scales",
                "a setting of the stripe descriptor (--descriptor stripe or a --metric file)");
  const std::string descriptor = o.descriptor.empty() ? "hist-rgb" : o.descriptor;
  const auto kind = parseDescriptor(descriptor);
  if (!kind) throw Error("", "", "--descriptor", "unknown descriptor \"" + descriptor + "\"");
  DistanceKind dist = defaultDistance(*kind);
  if (!o.distance.empty()) {
    const auto d = parseDistance(o.distance);
    if (!d) throw Error("", "", "--distance", "unknown distance \"" + o.distance + "\"");
    dist = *d;
  }
  if (!distanceApplies(*kind, dist))
    throw Error("", "", "--distance", std::string(distanceName(dist)) + " does not apply to " + descriptor);
  const auto strategy = parseStrategy(o.strategy);
  if (!strategy) throw Error("", "", "--strategy", "expected spm, fsm or fsm-same-camera");

  const std::filesystem::path modelPath = o.model.empty() ? defaultModel() : std::filesystem::path(o.model);
  if (!std::filesystem::exists(modelPath))
    throw Error(modelPath.string(), "", "--model", "parts model not found (give the PARSE_model.mat path)");
  const PartsDetector detector(loadPartsModel(modelPath));

  CropReidOptions ro;
  ro.crop.personHeight = o.personHeight;
  ro.descriptor.kind = *kind;
  ro.matching = {*strategy, dist, parseTheta(o.theta, "--theta")};
  ro.crossCamera = o.crossCamera;
  ro.threads = o.threads;
  const auto query = listCropSet(o.query), gallery = listCropSet(o.gallery);
  const auto t0 = std::chrono::steady_clock::now();
  const CropReidResult r = evaluateCropReid(detector, query, gallery, ro);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json out = {
      {"query", o.query},
      {"gallery", o.gallery},
      {"model", modelPath.string()},
      {"joints_source", "parts detector on each crop scaled to " + std::to_string(static_cast<int>(o.personHeight)) +
                            " px height (best candidate)"},
      {"descriptor", descriptorName(*kind)},
      {"distance", distanceName(dist)},
      {"strategy", strategyName(*strategy)},
      {"excluded_from_ranking", o.crossCamera ? "same image; same identity and camera" : "same image"},
      {"query_images", r.queryImages},
      {"gallery_images", r.galleryImages},
      {"gallery_identities", r.metrics.galleryIdentities},
      {"undetected_crops", r.undetected},
      {"queries", r.metrics.queries},
      {"cmc", r.metrics.cmc.rate},
      {"rank1", r.metrics.rank1},
      {"nauc", r.metrics.nAuc},
      {"mAP", r.metrics.mAP},
      {"chance_rank1", r.metrics.galleryIdentities ? 1.0 / r.metrics.galleryIdentities : 0.0},
      {"reference", {{"method", "deep transformer model (published on this validation split)"},
                     {"rank1", 0.929},
                     {"mAP", 0.915}}},
      {"seconds", seconds}};
  emitJson(out, o.output);
}

void setupReidCrops(CLI::App& app) {
  auto o = std::make_shared<CropCliOptions>();
  CLI::App* cmd = app.add_subcommand("reid-crops", "Single-view re-identification on pedestrian crops (CMC, mAP)");
  cmd->add_option("--query", o->query, "Query folder: <identity>/<camera>_<angle>.png")->required();
  cmd->add_option("--gallery", o->gallery, "Gallery folder, same layout")->required();
  cmd->add_option("--model", o->model, "Parts model (default $MVREID_SHARED/models/PARSE_model.mat)");
  cmd->add_option("--descriptor", o->descriptor, "hist-rgb | hist-hsv | hist-rg | sift | surf | surf128 | stripe (whole crop)");
  cmd->add_option("--metric", o->metric, "Metric file of reid-train: its descriptor of the whole crop, its distance");
  cmd->add_option("--distance", o->distance, "correlation | chi-square | intersection | bhattacharyya | euclidean");
  cmd->add_option("--strategy", o->strategy, "spm | fsm | fsm-same-camera");
  cmd->add_option("--theta", o->theta, "Joint weights: 14 values, 7 per joint group, or default");
  cmd->add_option("--illumination", o->illumination, "stripe: retinex | none");
  cmd->add_option("--hsv-bins", o->hsvBins, "stripe: HSV bins per channel");
  cmd->add_option("--scales", o->scales, "stripe: scales (the image and its halvings)");
  cmd->add_flag("--cross-camera", o->crossCamera, "Leave out gallery images of the query's identity and camera");
  cmd->add_option("--person-height", o->personHeight, "Height the crops are scaled to before detection")
      ->check(CLI::Range(40.0, 600.0));
  cmd->add_option("--threads", o->threads, "Threads")->check(CLI::Range(1, 64));
  cmd->add_option("--output,-o", o->output, "Write the JSON here instead of stdout")->check(outputFile());
  cmd->callback([o] { runCrops(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupReidCrops);
}  // namespace mvreid::cli
