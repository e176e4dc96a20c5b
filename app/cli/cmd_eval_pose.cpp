// mvreid eval-pose: pose estimation performance of fusion results against the dataset's
// annotations (§4.2.1), printed as a table; JSON and CSV on request. With --reference, against
// another run instead (no annotations needed): per frame-set whether the reference's people were
// found, and nobody else, by median joint distance.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "evaluation/fusion_comparison.hpp"
#include "evaluation/fusion_evaluation.hpp"
#include "fusion/fusion_result_io.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct EvalPoseOptions {
  std::string dataset;
  std::vector<std::string> results;
  double radius = kDetectionRadiusPx;
  std::string json, csv, summaryCsv;
  std::string reference;
  double maxDistance = ReferenceComparisonOptions{}.maxDistanceMetres;
  bool quiet = false;
};

std::string metres(const std::optional<double>& v) {
  if (!v) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", *v);
  return text;
}

// Each run against the reference run: a table per run, JSON and (one run) CSV on request.
void runAgainstReference(const EvalPoseOptions& o, const Dataset& dataset) {
  if (!(o.maxDistance > 0)) throw Error("", "", "--max-distance", "expected a positive number of metres");
  if (!o.summaryCsv.empty()) throw Error("", "", "--summary-csv", "not available with --reference");
  if (!o.csv.empty() && o.results.size() != 1) throw Error("", "", "--csv", "with --reference, expected one results file");
  const FusionResults reference = loadFusionResults(o.reference);
  checkFusionResultsMatchDataset(reference, dataset, o.reference);
  std::vector<FusionResults> results;
  for (const auto& path : o.results) {
    FusionResults r = loadFusionResults(path);
    checkFusionResultsMatchDataset(r, dataset, path);
    results.push_back(std::move(r));
  }
  checkOutputs({o.json, o.csv});
  ReferenceComparisonOptions options;
  options.maxDistanceMetres = o.maxDistance;
  Json json = {{"dataset", dataset.name}, {"reference", o.reference}, {"reference_detector", reference.detector},
               {"max_distance_m", o.maxDistance}, {"runs", Json::array()}};
  std::string csv;
  std::ostringstream table;
  for (std::size_t r = 0; r < results.size(); ++r) {
    const ReferenceComparison c = compareWithReference(results[r], reference, options);
    int others = 0;
    Json framesets = Json::array();
    for (const auto& f : c.framesets) {
      others += f.others();
      Json nearest = Json::array();
      for (const auto& d : f.nearestMetres) nearest.push_back(d ? Json(*d) : Json(nullptr));
      framesets.push_back({{"frameset", f.frameset}, {"people", f.people}, {"reference_people", f.referencePeople},
                           {"matched", f.matched}, {"others", f.others()}, {"right", f.right()}, {"nearest_m", nearest}});
    }
    json["runs"].push_back({{"results", o.results[r]}, {"detector", results[r].detector}, {"right", c.right()},
                            {"framesets_compared", c.framesets.size()}, {"others", others}, {"framesets", framesets}});
    if (r == 0) csv = referenceComparisonCsv(c);
    table << o.results[r] << " (" << results[r].detector << "): right in " << c.right() << " of " << c.framesets.size()
          << " frame-sets, " << others << " other people\n"
          << "  frame-set  people  reference  matched  nearest (m)\n";
    for (const auto& f : c.framesets) {
      char row[96];
      std::snprintf(row, sizeof row, "  %9d  %6d  %9d  %7d  ", f.frameset, f.people, f.referencePeople, f.matched);
      table << row;
      for (std::size_t i = 0; i < f.nearestMetres.size(); ++i) table << (i ? " " : "") << metres(f.nearestMetres[i]);
      table << (f.right() ? "" : "  <-") << "\n";
    }
  }
  OutputTransaction files;
  if (!o.json.empty()) files.stage(o.json, dumpJson(json) + "\n");
  if (!o.csv.empty()) files.stage(o.csv, csv);
  if (!o.quiet)
    std::cout << "Against the reference " << o.reference << " (" << reference.detector << "): its people found within "
              << metres(o.maxDistance) << " m (median joint distance), and nobody else\n"
              << table.str();
  commitOutputs(files);
}

void runEvalPose(const EvalPoseOptions& o) {
  if (!(o.radius > 0)) throw Error("", "", "--radius", "expected a positive number of pixels");
  DatasetLoadOptions load;
  load.checkImages = false;  // evaluation needs the annotations, not the pixels
  load.checkImageSizes = false;
  const Dataset dataset = loadDataset(o.dataset, load);
  if (!o.reference.empty()) return runAgainstReference(o, dataset);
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
  const FusionEvaluation ev = evaluateFusionResults(truth, results, {}, &dataset.rig);
  // Nothing to compare only when no frame-set of the results has an annotated person; people
  // that no fused person matches are counted, not an error.
  if (ev.annotatedPeople == 0)
    throw Error(o.results.front(), "", "framesets", "no annotated person in the frame-sets of the results");
  const PoseEvaluationReport report = ev.evaluation.report(o.radius);

  Json json = poseEvaluationToJson(report);
  json["dataset"] = dataset.name;
  if (dataset.isSynthetic()) json["synthetic"] = dataset.synthetic;
  json["detectors"] = Json::array();
  for (const auto& r : results) json["detectors"].push_back(r.detector);
  json["annotated_people"] = ev.annotatedPeople;
  json["matched_people"] = ev.matchedPeople;
  json["people"] = peopleEvaluationToJson(ev.people);
  // All files or none: a failure on the last leaves no first one behind.
  OutputTransaction files;
  if (!o.json.empty()) files.stage(o.json, dumpJson(json) + "\n");
  if (!o.csv.empty()) files.stage(o.csv, perPictureCsv(report));
  if (!o.summaryCsv.empty()) files.stage(o.summaryCsv, summaryCsv(report));
  if (!o.quiet) {
    std::cout << "Pose evaluation of " << dataset.name;
    if (dataset.isSynthetic()) std::cout << " (" << dataset.synthetic << ")";
    std::cout << ", detector " << results.front().detector << ": " << ev.matchedPeople << " of " << ev.annotatedPeople
              << " annotated people matched, " << ev.people.front().mirrored << " of them mirrored\n"
              << poseEvaluationTable(report) << peopleEvaluationTable(ev.people);
  }
  commitOutputs(files);
}

void setupEvalPose(CLI::App& app) {
  auto o = std::make_shared<EvalPoseOptions>();
  CLI::App* cmd = app.add_subcommand("eval-pose", "Evaluate fused poses against the annotations (§4.2.1)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder (with annotations.json, unless --reference)")->required();
  cmd->add_option("--results,-r", o->results, "Results of mvreid fuse (one or more, compared side by side)")
      ->required();
  cmd->add_option("--radius", o->radius, "Detection radius in pixels")->capture_default_str();
  cmd->add_option("--json", o->json, "Write the evaluation as JSON")->check(outputFile(false));
  cmd->add_option("--csv", o->csv, "Write the per-picture error series as CSV")->check(outputFile(false));
  cmd->add_option("--summary-csv", o->summaryCsv, "Write per-joint errors and per-group rates as CSV")->check(outputFile(false));
  cmd->add_option("--reference", o->reference,
                  "Compare with this results file instead of the annotations (e.g. a fusion of another detector's detections)");
  cmd->add_option("--max-distance", o->maxDistance,
                  "--reference: a person is the reference's within this median joint distance (metres)")
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", o->quiet, "Do not print the table");
  cmd->callback([o] { runEvalPose(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupEvalPose);
}  // namespace mvreid::cli
