// mvreid validate / export-coco: check a dataset folder (and its annotations) the way every
// other command loads it, and export the annotations as COCO keypoints.

#include <iostream>

#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_export.hpp"
#include "fusion/fusion_result_io.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct ValidateOptions {
  std::string dataset, annotations, output, results;
  bool skipImages = false;
};

// The dataset's annotations: the given file, else annotations.json in the folder if present.
std::optional<Annotations> loadDatasetAnnotations(const Dataset& d, const std::string& given) {
  const std::filesystem::path path = given.empty() ? d.folder / kAnnotationsFileName : std::filesystem::path(given);
  if (given.empty() && !std::filesystem::exists(path)) return std::nullopt;
  Annotations a = loadAnnotations(path);
  validateAnnotations(a, d, path.string());
  return a;
}

void runValidate(const ValidateOptions& o) {
  DatasetLoadOptions load;
  load.checkImages = !o.skipImages;
  load.checkImageSizes = !o.skipImages;
  const Dataset d = loadDataset(o.dataset, load);
  const auto a = loadDatasetAnnotations(d, o.annotations);
  std::cout << o.dataset << ": " << d.name << (d.isSynthetic() ? " (" + d.synthetic + ")" : "") << ": "
            << d.cameras.size() << " cameras, " << d.framesets.size() << " frame-sets, " << d.persons.size() << " persons";
  if (a) {
    std::size_t joints = 0;
    for (const auto& item : a->items)
      for (const auto& j : item.joints) joints += j.labelled();
    std::cout << ", " << a->items.size() << " annotated views with " << joints << " joints";
  }
  std::cout << "; valid\n";
}

void runExportCoco(const ValidateOptions& o) {
  const Dataset d = loadDataset(o.dataset);
  const auto a = loadDatasetAnnotations(d, o.annotations);
  if (!o.results.empty()) {
    // The fused people reprojected, with the image ids of the ground-truth export where there is one.
    const FusionResults results = loadFusionResults(o.results);
    checkFusionResultsMatchDataset(results, d, o.results);
    emitJson(toCocoResults(results, d, a ? exportCocoKeypoints(d, *a) : Json()), o.output);
    return;
  }
  if (!a) throw Error((d.folder / kAnnotationsFileName).string(), "", "", "no annotations to export");
  emitJson(exportCocoKeypoints(d, *a), o.output);
}

void setupValidate(CLI::App& app) {
  auto v = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand("validate", "Check a dataset folder (images, calibration, annotations) and print a summary");
  cmd->add_option("--dataset", v->dataset, "Dataset folder (holding dataset.json)")->required();
  cmd->add_option("--annotations", v->annotations, "Annotations file (default: annotations.json in the dataset, if any)");
  cmd->add_flag("--skip-images", v->skipImages, "Do not open the images (structure and calibration only)");
  cmd->callback([v]() { runValidate(*v); });

  auto c = std::make_shared<ValidateOptions>();
  auto* coco = app.add_subcommand("export-coco", "Export the ground-truth annotations as COCO keypoints JSON");
  coco->add_option("--dataset", c->dataset, "Dataset folder")->required();
  coco->add_option("--annotations", c->annotations, "Annotations file (default: annotations.json in the dataset)");
  coco->add_option("--results", c->results,
                   "Fusion results: write the fused people's reprojections as a COCO keypoint results file instead");
  coco->add_option("--output", c->output, "Output JSON (default stdout)")->check(outputFile());
  coco->callback([c]() { runExportCoco(*c); });
}

}  // namespace
MVREID_CLI_COMMAND(setupValidate);
}  // namespace mvreid::cli
