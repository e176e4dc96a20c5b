// mvreid reid-crops: single-view re-identification on a set of pedestrian crops
// (<dir>/<identity>/<camera>_<angle>.png). The thesis's descriptors: the parts detector on each
// crop scaled so the person is ~150 px tall, a signature at the detected joints, ranking against
// the gallery (SPM/FSM and a histogram distance). The stripe descriptor of the whole crop, with a
// plain distance; or a learned metric (--metric, of mvreid reid-train) on the vectors it was
// trained on. --all-methods: every descriptor x strategy x distance at once (one detection).

#include <chrono>
#include <optional>

#include "cli/command.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "evaluation/crop_reid.hpp"
#include "evaluation/crop_descriptors.hpp"
#include "reid/metric_file.hpp"
#include "evaluation/reid_evaluation.hpp"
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
  bool allMethods = false;
  int threads = 2;
  // The stripe descriptor's settings, when given (a metric file brings its own).
  std::optional<std::string> illumination;
  std::optional<int> hsvBins, scales;
  double personHeight = 150.0;
};

nlohmann::json metricsJson(const ReidMetrics& m) {
  return {{"gallery_identities", m.galleryIdentities},
          {"queries", m.queries},
          {"cmc", m.cmc.rate},
          {"rank1", m.rank1},
          {"rank5", m.cmc.rate.size() >= 5 ? m.cmc.rate[4] : 1.0},
          {"nauc", m.nAuc},
          {"mAP", m.mAP},
          {"chance_rank1", m.galleryIdentities ? 1.0 / m.galleryIdentities : 0.0}};
}

nlohmann::json runJson(const CropCliOptions& o, std::size_t queries, std::size_t gallery) {
  return {{"query", o.query},
          {"gallery", o.gallery},
          {"excluded_from_ranking", o.crossCamera ? "same image; same identity and camera" : "same image"},
          {"query_images", queries},
          {"gallery_images", gallery},
          {"reference", {{"method", "deep transformer model (published on this validation split)"},
                         {"rank1", 0.929},
                         {"mAP", 0.915}}}};
}

PartsDetector loadDetector(const CropCliOptions& o, std::filesystem::path& path) {
  path = o.model.empty() ? defaultCropPartsModel() : std::filesystem::path(o.model);
  if (!std::filesystem::exists(path))
    throw Error(path.string(), "", "--model", "parts model not found (give the PARSE_model.mat path)");
  return PartsDetector(loadPartsModel(path));
}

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

std::optional<DistanceKind> distanceOption(const CropCliOptions& o) {
  if (o.distance.empty()) return std::nullopt;
  const auto d = parseDistance(o.distance);
  if (!d) throw Error("", "", "--distance", "unknown distance \"" + o.distance + "\"");
  return d;
}

// Whole-crop vectors (the stripe descriptor, or the joint vectors a metric was trained on), ranked
// by a learned metric or a plain distance.
void runVectorCrops(const CropCliOptions& o) {
  CropVectorOptions vectors;
  vectors.stripeOptions = stripeOptions(o, {});
  std::optional<MetricFile> metric;
  if (!o.metric.empty()) {
    metric = readMetricFile(o.metric);
    if (!o.descriptor.empty() && o.descriptor != metric->descriptor.name)
      throw Error(o.metric, "", "descriptor.name",
                  "the metric was trained on \"" + metric->descriptor.name + "\", --descriptor asks for \"" +
                      o.descriptor + "\"");
    // The metric's own descriptor, with what the command line changes refused where it differs.
    vectors = cropVectorOptionsFromMetric(metric->descriptor, o.metric);
    if (vectors.stripe) vectors.stripeOptions = stripeOptions(o, vectors.stripeOptions);
    checkMetricDescriptor(*metric, cropMetricDescriptor(vectors), o.metric);
    if (!o.distance.empty()) throw Error("", "", "--distance", "a metric file is its own distance; give one or the other");
  }
  CropRankingOptions ro;
  ro.crossCamera = o.crossCamera;
  if (const auto d = distanceOption(o)) ro.distance = *d;
  if (metric) ro.metric = std::make_shared<const LearnedMetric>(metric->metric);
  std::optional<PartsDetector> detector;
  std::filesystem::path modelPath;
  if (!vectors.stripe) detector.emplace(loadDetector(o, modelPath));
  const Progress progress = interruptibleProgress(true);
  const auto query = listCropSet(o.query), gallery = listCropSet(o.gallery);
  const auto t0 = std::chrono::steady_clock::now();
  const CropVectors qd = describeCropVectors(query, vectors, detector ? &*detector : nullptr, o.threads, progress);
  const CropVectors gd = describeCropVectors(gallery, vectors, detector ? &*detector : nullptr, o.threads, progress);
  const ReidMetrics m = rankCrops(qd.vectors, query, gd.vectors, gallery, ro);
  nlohmann::json out = runJson(o, query.size(), gallery.size());
  out.update(metricsJson(m));
  const MetricDescriptor described = cropMetricDescriptor(vectors);
  out["descriptor"] = described.name;
  out["descriptor_length"] = described.length;
  out["distance"] = metric ? std::string(metricKindName(metric->metric.kind)) : std::string(distanceName(ro.distance));
  if (!vectors.stripe) {
    out["model"] = modelPath.string();
    out["undetected_crops"] = qd.undetected + gd.undetected;
  }
  if (metric)
    out["metric"] = {{"file", o.metric},
                     {"kind", std::string(metricKindName(metric->metric.kind))},
                     {"dimension", metric->metric.dimension()},
                     {"training_set", metric->trainingSet},
                     {"training_images", metric->metric.examples}};
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  emitJson(out, o.output);
}

// Every descriptor at the detected joints x SPM/FSM x the distances that apply (one detection of
// every crop), then the stripe descriptor with every distance.
void runAllMethods(const CropCliOptions& o) {
  if (!o.metric.empty() || !o.descriptor.empty() || !o.distance.empty())
    throw Error("", "", "--all-methods", "runs every descriptor and distance: give no --metric, --descriptor or --distance");
  std::filesystem::path modelPath;
  const PartsDetector detector = loadDetector(o, modelPath);
  const Progress progress = interruptibleProgress(true);
  const auto query = listCropSet(o.query), gallery = listCropSet(o.gallery);
  const auto t0 = std::chrono::steady_clock::now();
  CropReidOptions ro;
  ro.crop.personHeight = o.personHeight;
  ro.crossCamera = o.crossCamera;
  ro.threads = o.threads;
  const JointTheta theta = parseTheta(o.theta, "--theta");
  const auto gdet = detectCrops(detector, gallery, ro.crop, o.threads, progress);
  const auto qdet = detectCrops(detector, query, ro.crop, o.threads, progress);
  nlohmann::json methods = nlohmann::json::array();
  for (DescriptorKind kind : allDescriptors()) {
    ro.descriptor.kind = kind;
    const auto gsig = cropSignatures(gdet, gallery, ro.descriptor), qsig = cropSignatures(qdet, query, ro.descriptor);
    for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm})
      for (DistanceKind d : allDistances()) {
        if (!distanceApplies(kind, d)) continue;
        ro.matching = {s, d, theta};
        nlohmann::json row = {{"method", reidMethodName({kind, d, s})}, {"descriptor", descriptorName(kind)},
                              {"strategy", strategyName(s)}, {"distance", distanceName(d)}};
        row.update(metricsJson(rankCropSignatures(qsig, query, gsig, gallery, ro)));
        methods.push_back(row);
      }
  }
  const StripeDescriptorOptions stripe = stripeOptions(o, {});
  const Eigen::MatrixXf qd = describeCrops(query, stripe, o.threads), gd = describeCrops(gallery, stripe, o.threads);
  for (DistanceKind d : allDistances()) {
    CropRankingOptions vr;
    vr.distance = d;
    vr.crossCamera = o.crossCamera;
    nlohmann::json row = {{"method", "STRIPE-" + std::string(distanceName(d))}, {"descriptor", "stripe"},
                          {"distance", distanceName(d)}};
    for (char& c : row["method"].get_ref<std::string&>()) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    row.update(metricsJson(rankCrops(qd, query, gd, gallery, vr)));
    methods.push_back(row);
  }
  nlohmann::json out = runJson(o, query.size(), gallery.size());
  out["model"] = modelPath.string();
  int undetected = 0;
  for (const auto* list : {&gdet, &qdet})
    for (const CropDetection& d : *list) undetected += !d.detected;
  out["undetected_crops"] = undetected;
  out["methods"] = methods;
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  emitJson(out, o.output);
}

void runCrops(const CropCliOptions& o) {
  if (o.allMethods) {
    runAllMethods(o);
    return;
  }
  if (!o.metric.empty() || o.descriptor == "stripe") {
    runVectorCrops(o);
    return;
  }
  if (o.illumination || o.hsvBins || o.scales)
    throw Error("", "", o.illumination ? "--illumination" : o.hsvBins ? "--hsv-bins" : "--scales",
                "a setting of the stripe descriptor (--descriptor stripe or a --metric file)");
  const std::string descriptor = o.descriptor.empty() ? "hist-rgb" : o.descriptor;
  const auto kind = parseDescriptor(descriptor);
  if (!kind) throw Error("", "", "--descriptor", "unknown descriptor \"" + descriptor + "\"");
  const DistanceKind dist = distanceOption(o).value_or(defaultDistance(*kind));
  if (!distanceApplies(*kind, dist))
    throw Error("", "", "--distance", std::string(distanceName(dist)) + " does not apply to " + descriptor);
  const auto strategy = parseStrategy(o.strategy);
  if (!strategy) throw Error("", "", "--strategy", "expected spm, fsm or fsm-same-camera");
  std::filesystem::path modelPath;
  const PartsDetector detector = loadDetector(o, modelPath);

  CropReidOptions ro;
  ro.crop.personHeight = o.personHeight;
  ro.descriptor.kind = *kind;
  ro.matching = {*strategy, dist, parseTheta(o.theta, "--theta")};
  ro.crossCamera = o.crossCamera;
  ro.threads = o.threads;
  const auto query = listCropSet(o.query), gallery = listCropSet(o.gallery);
  const auto t0 = std::chrono::steady_clock::now();
  const CropReidResult r = evaluateCropReid(detector, query, gallery, ro);
  nlohmann::json out = runJson(o, query.size(), gallery.size());
  out.update(metricsJson(r.metrics));
  out["model"] = modelPath.string();
  out["joints_source"] = "parts detector on each crop scaled to " + std::to_string(static_cast<int>(o.personHeight)) +
                         " px height (best candidate)";
  out["descriptor"] = descriptorName(*kind);
  out["distance"] = distanceName(dist);
  out["strategy"] = strategyName(*strategy);
  out["undetected_crops"] = r.undetected;
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  emitJson(out, o.output);
}

void setupReidCrops(CLI::App& app) {
  auto o = std::make_shared<CropCliOptions>();
  CLI::App* cmd = app.add_subcommand("reid-crops", "Single-view re-identification on pedestrian crops (CMC, mAP)");
  cmd->add_option("--query", o->query, "Query folder: <identity>/<camera>_<angle>.png")->required();
  cmd->add_option("--gallery", o->gallery, "Gallery folder, same layout")->required();
  cmd->add_option("--model", o->model, "Parts model (default $MVREID_SHARED/models/PARSE_model.mat)");
  cmd->add_option("--descriptor", o->descriptor, "hist-rgb | hist-hsv | hist-rg | sift | surf | surf128 | stripe (whole crop)");
  cmd->add_option("--metric", o->metric, "Metric file of reid-train: its descriptor, its distance");
  cmd->add_option("--distance", o->distance, "correlation | chi-square | intersection | bhattacharyya | euclidean");
  cmd->add_option("--strategy", o->strategy, "spm | fsm | fsm-same-camera");
  cmd->add_option("--theta", o->theta, "Joint weights: 14 values, 7 per joint group, or default");
  cmd->add_flag("--all-methods", o->allMethods, "Every descriptor x SPM/FSM x distance, and the stripe descriptor");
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
