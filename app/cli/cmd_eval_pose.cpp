// mvreid eval-pose: pose estimation performance of fusion results against the dataset's
// annotations (§4.2.1), printed as a table; JSON and CSV on request.

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_evaluation.hpp"
#include "fusion/fusion_result_io.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct EvalPoseOptions {
  std::string dataset;
  std::vector<std::string> results;
  double radius = 30.0;
  std::string json, csv, summaryCsv;
  bool quiet = false;
};

void runEvalPose(const EvalPoseOptions& o) {
  if (!(o.radius > 0)) throw Error("", "", "--radius", "expected a positive number of pixels");
  DatasetLoadOptions load;
  load.checkImages = false;  // evaluation needs the annotations, not the pixels
  load.checkImageSizes = false;
  const Dataset dataset = loadDataset(o.dataset, load);
  const auto annotationsPath = dataset.folder / kAnnotationsFileName;
  if (!std::filesystem::exists(annotationsPath))
    throw Error(annotationsPath.string(), "", "", "missing: pose evaluation needs ground-truth annotations");
  const Annotations truth = loadAnnotations(annotationsPath);

  std::vector<FusionResults> results;
  for (const auto& path : o.results) {
    FusionResults r = loadFusionResults(path);
    checkFusionResultsMatchDataset(r, dataset, path);
    results.push_back(std::move(r));
  }
  checkOutputs({o.json, o.csv, o.summaryCsv});
  const FusionEvaluation ev = evaluateFusionResults(truth, results);
  if (ev.evaluation.empty())
    throw Error(o.results.front(), "", "framesets", "no fused person matches an annotated person");
  const PoseEvaluationReport report = ev.evaluation.report(o.radius);

  Json json = poseEvaluationToJson(report);
  json["dataset"] = dataset.name;
  if (dataset.isSynthetic()) json["synthetic"] = dataset.synthetic;
  json["detectors"] = Json::array();
  for (const auto& r : results) json["detectors"].push_back(r.detector);
  json["annotated_people"] = ev.annotatedPeople;
  json["matched_people"] = ev.matchedPeople;
  // All files or none: a failure on the last leaves no first one behind.
  OutputTransaction files;
  if (!o.json.empty()) files.stage(o.json, dumpJson(json) + "\n");
  if (!o.csv.empty()) files.stage(o.csv, perPictureCsv(report));
  if (!o.summaryCsv.empty()) files.stage(o.summaryCsv, summaryCsv(report));
  if (!o.quiet) {
    std::cout << "Pose evaluation of " << dataset.name;
    if (dataset.isSynthetic()) std::cout << " (" << dataset.synthetic << ")";
    std::cout << ", detector " << results.front().detector << ": " << ev.matchedPeople << " of " << ev.annotatedPeople
              << " annotated people matched\n"
              << poseEvaluationTable(report);
  }
  commitOutputs(files);
}

void setupEvalPose(CLI::App& app) {
  auto o = std::make_shared<EvalPoseOptions>();
  CLI::App* cmd = app.add_subcommand("eval-pose", "Evaluate fused poses against the annotations (§4.2.1)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder (with annotations.json)")->required();
  cmd->add_option("--results,-r", o->results, "Results of mvreid fuse (one or more, compared side by side)")
      ->required();
  cmd->add_option("--radius", o->radius, "Detection radius in pixels")->capture_default_str();
  cmd->add_option("--json", o->json, "Write the evaluation as JSON")->check(outputFile(false));
  cmd->add_option("--csv", o->csv, "Write the per-picture error series as CSV")->check(outputFile(false));
  cmd->add_option("--summary-csv", o->summaryCsv, "Write per-joint errors and per-group rates as CSV")->check(outputFile(false));
  cmd->add_flag("--quiet,-q", o->quiet, "Do not print the table");
  cmd->callback([o] { runEvalPose(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupEvalPose);
}  // namespace mvreid::cli
