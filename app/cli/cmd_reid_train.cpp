// mvreid reid-train: learns a re-identification metric (XQDA or KISSME) from identity-labelled
// images and writes it as a metric file (reid/metric_file.hpp) for reid-crops --metric.
// Its settings are chosen on held-out identities of the training set itself (reid/metric_tuning.hpp).

#include <chrono>
#include <optional>
#include <sstream>

#include "cli/command.hpp"
#include "pose/parts_detector.hpp"
#include "pose/parts_model_cache.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_result_io.hpp"
#include "evaluation/crop_descriptors.hpp"
#include "evaluation/metric_reid.hpp"
#include "reid/person_sampling.hpp"
#include "reid/metric_file.hpp"
#include "evaluation/metric_tuning.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct TrainCliOptions {
  std::string crops, dataset, results, output, report, model;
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

// The examples of a dataset's fused people: every view of every identified person and frame-set
// (body parts of the reprojected 3D skeleton on the foreground against the median background),
// as the crops' items (identity = person, camera = the view's camera).
struct FusedExamples {
  Eigen::MatrixXf x;
  std::vector<CropItem> items;
  int observations = 0;
};

FusedExamples fusedExamples(const TrainCliOptions& o, const ViewVectorOptions& vectors, const Progress& progress) {
  const Dataset dataset = loadDataset(o.dataset);
  const FusionResults results = loadFusionResults(o.results);
  checkFusionResultsMatchDataset(results, dataset, o.results);
  const auto annotationsPath = dataset.folder / kAnnotationsFileName;
  std::optional<Annotations> annotations;
  if (std::filesystem::exists(annotationsPath)) annotations = loadAnnotations(annotationsPath);
  const FusedObservations fused =
      observationsFromFusion(dataset, results, annotations ? &*annotations : nullptr, PersonSamplingOptions{}, progress);
  const std::vector<Eigen::MatrixXf> views = observationVectors(fused.observations, vectors);
  FusedExamples out;
  out.observations = static_cast<int>(fused.observations.size());
  Eigen::Index rows = 0;
  for (const Eigen::MatrixXf& v : views) rows += v.rows();
  out.x.resize(rows, viewMetricDescriptor(vectors).length);
  Eigen::Index r = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const PersonObservation& obs = fused.observations[i];
    for (Eigen::Index k = 0; k < views[i].rows(); ++k, ++r) {
      out.x.row(r) = views[i].row(k);
      CropItem item;
      item.identity = obs.person;
      item.camera = obs.views[static_cast<std::size_t>(std::min<Eigen::Index>(k, static_cast<Eigen::Index>(obs.views.size()) - 1))].camera;
      item.view = "frame-set " + std::to_string(obs.frameset) + " view " + std::to_string(k);
      item.path = o.dataset;
      out.items.push_back(std::move(item));
    }
  }
  return out;
}

void runTrain(TrainCliOptions o) {
  if (o.crops.empty() == o.dataset.empty()) throw Error("", "", "--crops", "give --crops DIR or --dataset D --results F");
  if (!o.dataset.empty() && o.results.empty()) throw Error("", "", "--results", "--dataset needs the fused results of a run");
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
  if (!vectors.stripe && !o.crops.empty()) {
    const std::filesystem::path model = o.model.empty() ? defaultCropPartsModel() : std::filesystem::path(o.model);
    if (!std::filesystem::exists(model))
      throw Error(model.string(), "", "--model", "parts model not found (give the PARSE_model.mat path)");
    detector.emplace(loadPartsModel(model));
  }
  const Progress progress = interruptibleProgress(o.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<CropItem> items;
  Eigen::MatrixXf x;
  int undetected = 0;
  if (!o.crops.empty()) {
    items = listCropSet(o.crops);
    CropVectors described =
        describeCropVectors(items, vectors, detector ? &*detector : nullptr, o.tuning.base.threads, progress);
    x = std::move(described.vectors);
    undetected = described.undetected;
  } else {
    FusedExamples fused = fusedExamples(o, vectors, progress);
    x = std::move(fused.x);
    items = std::move(fused.items);
  }
  const auto t1 = std::chrono::steady_clock::now();
  const TunedMetric tuned = tuneAndTrainMetric(x, items, o.tuning, progress);
  const auto t2 = std::chrono::steady_clock::now();

  MetricFile file;
  file.metric = tuned.metric;
  // Fused people's joint vectors carry no crop detection parameters.
  file.descriptor = o.crops.empty() ? viewMetricDescriptor(vectors) : cropMetricDescriptor(vectors);
  file.trainingSet = o.crops.empty() ? o.dataset + " (" + o.results + ")" : o.crops;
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
  report["set"] = file.trainingSet;
  report["images"] = tuned.metric.examples;
  report["identities"] = tuned.metric.identities;
  report["metric"] = std::string(metricKindName(*kind));
  report["descriptor"] = file.descriptor.name;
  report["descriptor_length"] = tuned.metric.inputDimension();
  if (!vectors.stripe && !o.crops.empty()) report["undetected_crops"] = undetected;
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
  cmd->add_option("--crops", o->crops, "Training crops: <identity>/<camera>_<angle>.png");
  cmd->add_option("--dataset", o->dataset, "Or a dataset whose fused people (--results) are identified");
  cmd->add_option("--results", o->results, "Fused results of the dataset (mvreid fuse --output)");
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
