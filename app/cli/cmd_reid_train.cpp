// mvreid reid-train: learns a re-identification metric (XQDA or KISSME) from identity-labelled
// images and writes it as a metric file (reid/metric_file.hpp) for reid-crops --metric.
// Its settings are chosen on held-out identities of the training set itself (reid/metric_tuning.hpp).

#include <chrono>
#include <optional>
#include <sstream>

#include "cli/command.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "evaluation/crop_descriptors.hpp"
#include "reid/metric_file.hpp"
#include "evaluation/metric_tuning.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct TrainCliOptions {
  std::string crops, output, report, model;
  double personHeight = CropOptions{}.personHeight;
  std::string metric = "xqda";
  std::string descriptor = "stripe";
  std::string illumination = std::string(illuminationName(StripeDescriptorOptions{}.illumination));
  std::string regularisations, dimensions;
  StripeDescriptorOptions stripe;
  MetricTuningOptions tuning;
  bool quiet = false;
};

template <typename T>
std::vector<T> parseList(const std::string& text, const std::string& field) {
  std::vector<T> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    std::stringstream p(part);
    T v{};
    if (!(p >> v) || !(p >> std::ws).eof()) throw Error("", "", field, "expected comma-separated numbers, got \"" + part + "\"");
    out.push_back(v);
  }
  return out;
}

nlohmann::json metricsJson(const ReidMetrics& m) {
  return {{"rank1", m.rank1}, {"rank5", m.cmc.rate.size() >= 5 ? m.cmc.rate[4] : 1.0}, {"mAP", m.mAP},
          {"nauc", m.nAuc}, {"queries", m.queries}};
}

void runTrain(TrainCliOptions o) {
  const auto kind = parseMetricKind(o.metric);
  if (!kind) throw Error("", "", "--metric", "expected xqda or kissme");
  CropVectorOptions vectors;
  vectors.stripe = o.descriptor == "stripe";
  if (vectors.stripe) {
    const auto ill = parseIllumination(o.illumination);
    if (!ill) throw Error("", "", "--illumination", "expected retinex or none");
    o.stripe.illumination = *ill;
    try {
      checkStripeDescriptorOptions(o.stripe);
    } catch (const Error& e) {
      throw Error("", "", "--" + e.field(), e.reason());
    }
    vectors.stripeOptions = o.stripe;
  } else {
    const auto kind = parseDescriptor(o.descriptor);
    if (!kind) throw Error("", "", "--descriptor", "expected stripe, hist-rgb, hist-hsv, hist-rg, sift, surf or surf128");
    vectors.joints.kind = *kind;
    vectors.crop.personHeight = o.personHeight;
  }
  o.tuning.base.kind = *kind;
  if (!o.regularisations.empty()) o.tuning.regularisations = parseList<double>(o.regularisations, "--regularisation");
  if (!o.dimensions.empty()) o.tuning.dimensions = parseList<int>(o.dimensions, "--dimension");
  checkMetricTuningOptions(o.tuning);
  checkOutputs({o.output, o.report});

  std::optional<PartsDetector> detector;
  if (!vectors.stripe) {
    const std::filesystem::path model = o.model.empty() ? defaultCropPartsModel() : std::filesystem::path(o.model);
    if (!std::filesystem::exists(model))
      throw Error(model.string(), "", "--model", "parts model not found (give the PARSE_model.mat path)");
    detector.emplace(loadPartsModel(model));
  }
  const Progress progress = interruptibleProgress(o.quiet);
  const auto items = listCropSet(o.crops);
  const auto t0 = std::chrono::steady_clock::now();
  const CropVectors described =
      describeCropVectors(items, vectors, detector ? &*detector : nullptr, o.tuning.base.threads, progress);
  const Eigen::MatrixXf& x = described.vectors;
  const auto t1 = std::chrono::steady_clock::now();
  const TunedMetric tuned = tuneAndTrainMetric(x, items, o.tuning, progress);
  const auto t2 = std::chrono::steady_clock::now();

  MetricFile file;
  file.metric = tuned.metric;
  file.descriptor = cropMetricDescriptor(vectors);
  file.trainingSet = o.crops;
  nlohmann::json tuning = nlohmann::json::array();
  for (const MetricTuningRow& r : tuned.tuning)
    tuning.push_back({{"regularisation", r.regularisation}, {"dimension", r.dimension},
                      {"learned_dimension", r.learnedDimension}, {"tuning", metricsJson(r.metrics)}});
  file.training = {{"options",
                    {{"regularisation", tuned.chosen.regularisation},
                     {"dimension", tuned.chosen.dimension},
                     {"min_eigenvalue", tuned.chosen.minEigenvalue},
                     {"pca_energy", tuned.chosen.pcaEnergy}}},
                   {"tuning", tuning},
                   {"tuning_identities", tuned.tuningIdentities},
                   {"fit_identities", tuned.fitIdentities},
                   {"tune_fraction", o.tuning.tuneFraction},
                   {"seed", o.tuning.seed}};
  writeMetricFile(o.output, file);
  const double describeSeconds = std::chrono::duration<double>(t1 - t0).count();
  const double trainSeconds = std::chrono::duration<double>(t2 - t1).count();
  nlohmann::json report = file.training;
  report["set"] = o.crops;
  report["images"] = tuned.metric.examples;
  report["identities"] = tuned.metric.identities;
  report["metric"] = std::string(metricKindName(*kind));
  report["descriptor"] = file.descriptor.name;
  report["descriptor_length"] = tuned.metric.inputDimension();
  if (!vectors.stripe) report["undetected_crops"] = described.undetected;
  report["dimension"] = tuned.metric.dimension();
  report["subspace_dimension"] = tuned.metric.subspaceDimension;
  report["ridge"] = tuned.metric.ridge;
  report["intra_covariance_singular"] = tuned.metric.intraSingular;
  report["output"] = o.output;
  report["seconds"] = {{"describe", describeSeconds}, {"train", trainSeconds}};
  emitJson(report, o.report);
}

void setupReidTrain(CLI::App& app) {
  auto o = std::make_shared<TrainCliOptions>();
  CLI::App* cmd = app.add_subcommand("reid-train", "Learn a re-identification metric (XQDA, KISSME) from labelled crops");
  cmd->add_option("--crops", o->crops, "Training crops: <identity>/<camera>_<angle>.png")->required();
  cmd->add_option("--metric", o->metric, "xqda | kissme");
  cmd->add_option("--output,-o", o->output, "Metric file to write")->required()->check(outputFile(false));
  cmd->add_option("--report", o->report, "Write the training report (JSON) here instead of stdout")->check(outputFile());
  cmd->add_option("--descriptor", o->descriptor,
                  "stripe (the whole crop) | hist-rgb | hist-hsv | hist-rg | sift | surf | surf128 (at the joints the "
                  "parts detector finds, one after the other)");
  cmd->add_option("--model", o->model, "Parts model for joint descriptors (default $MVREID_SHARED/models/PARSE_model.mat)");
  cmd->add_option("--person-height", o->personHeight, "Joint descriptors: height the crops are scaled to before detection")
      ->check(CLI::Range(40.0, 600.0));
  cmd->add_option("--illumination", o->illumination, "retinex | none");
  cmd->add_option("--hsv-bins", o->stripe.hsvBins, "Stripe descriptor: HSV bins per channel");
  cmd->add_option("--scales", o->stripe.scales, "Stripe descriptor: scales (the image and its halvings)");
  cmd->add_option("--regularisation", o->regularisations,
                  "Ridge on Sigma_I as a fraction of its mean eigenvalue; several (comma-separated) are tuned");
  cmd->add_option("--dimension", o->dimensions,
                  "XQDA: most directions kept (0 = all above --min-eigenvalue); KISSME: PCA dimension (0 = by "
                  "--pca-energy); several are tuned");
  cmd->add_option("--min-eigenvalue", o->tuning.base.minEigenvalue, "XQDA: generalised eigenvalues kept above this");
  cmd->add_option("--pca-energy", o->tuning.base.pcaEnergy, "KISSME: share of the variance kept when --dimension is 0");
  cmd->add_option("--tune-fraction", o->tuning.tuneFraction, "Share of the training identities held out to tune on");
  cmd->add_option("--seed", o->tuning.seed, "Seed of the tuning split");
  cmd->add_flag("--cross-camera", o->tuning.crossCamera, "Tune on cross-camera queries only");
  cmd->add_option("--threads", o->tuning.base.threads, "Threads")->check(CLI::Range(1, 64));
  cmd->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  cmd->callback([o] { runTrain(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupReidTrain);
}  // namespace mvreid::cli
