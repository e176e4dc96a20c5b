// mvreid reid: the re-identification experiment of §4.2.2 on a dataset: gallery models from
// chosen frame-sets, every other (frame-set, person) a query; CMC, rank-1, nAUC and mAP.

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_result_io.hpp"
#include "pipeline/matching_run.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct ReidCliOptions {
  std::string dataset;
  std::string descriptor = "hist-rgb";
  std::string distance;
  std::string strategy = "spm";
  std::string results;
  std::string output;
  std::string csv;
  bool allMethods = false;
  bool quiet = false;
  // Bound straight to the core struct, except the choices given by name.
  MatchingRunOptions run;
  std::string patches = std::string(patchPlacementName(PersonSamplingOptions{}.placement));
  std::string background = "median";
  bool keepOccluded = false;
};

// --background: median | none | a folder of empty-scene images.
void bindBackground(const std::string& text, PersonSamplingOptions& sampling) {
  sampling.backgroundFolder.clear();
  if (text == "median") {
    sampling.background = BackgroundSource::Median;
  } else if (text == "none") {
    sampling.background = BackgroundSource::None;
  } else {
    if (!std::filesystem::is_directory(text))
      throw Error(text, "", "--background", "expected median, none or a folder of empty-scene images (<camera>.png)");
    sampling.background = BackgroundSource::Folder;
    sampling.backgroundFolder = text;
  }
}

// Core names the run's options (until their declaration gives the flags); the user knows them by
// their flags.
Error withReidFlag(const Error& e) {
  const std::string& f = e.field();
  const bool option = f == "gallery" || (e.item().empty() && (f == "descriptor" || f == "distance" || f == "theta"));
  return option ? Error(e.file(), e.item(), "--" + f, e.reason()) : e;
}

void drawProgress(std::size_t done, std::size_t total, const std::string& label) {
  std::cerr << "\rreid: " << label << " (" << done << "/" << total << ")        " << std::flush;
  if (done == total) std::cerr << "\n";
}

Json metricsJson(const ReidEvaluation& ev) {
  return {{"cmc", ev.metrics.cmc.rate},
          {"rank1", ev.metrics.rank1},
          {"nauc", ev.metrics.nAuc},
          {"mAP", ev.metrics.mAP},
          {"queries", ev.metrics.queries},
          {"queries_without_gallery_identity", ev.metrics.skippedQueries},
          {"gallery_identities", ev.galleryIdentities}};
}


void runReid(const ReidCliOptions& o) {
  MatchingRunOptions run = o.run;
  const auto placement = parsePatchPlacement(o.patches);
  if (!placement) throw Error("", "", "--patches", "expected body or squares but got \"" + o.patches + "\"");
  run.sampling.placement = *placement;
  run.sampling.leaveOutOccluded = !o.keepOccluded;
  bindBackground(o.background, run.sampling);
  if (!o.allMethods) {
    const auto kind = parseDescriptor(o.descriptor);
    if (!kind) throw Error("", "", "--descriptor", "unknown descriptor \"" + o.descriptor + "\"");
    run.descriptors = {*kind};
  }
  run.allMethods = o.allMethods;
  if (!o.distance.empty()) {
    const auto d = parseDistance(o.distance);
    if (!d) throw Error("", "", "--distance", "unknown distance \"" + o.distance + "\"");
    run.distance = *d;
  }
  const auto strategy = parseStrategy(o.strategy);
  if (!strategy) throw Error("", "", "--strategy", "expected spm, fsm or fsm-same-camera");
  run.strategy = *strategy;
  // Limits first: nothing is read or allocated for options that cannot run.
  try {
    checkMatchingRunOptions(run);
  } catch (const Error& e) {
    throw withReidFlag(e);
  }
  const Dataset dataset = loadDataset(o.dataset);
  MatchingSource source;
  source.dataset = &dataset;
  std::optional<FusionResults> results;
  std::optional<Annotations> annotations;
  const auto annotationsPath = dataset.folder / kAnnotationsFileName;
  source.annotationsFile = annotationsPath.string();
  if (!o.results.empty()) {
    results = loadFusionResults(o.results);
    checkFusionResultsMatchDataset(*results, dataset, o.results);
    if (std::filesystem::exists(annotationsPath)) annotations = loadAnnotations(annotationsPath);
    source.fused = &*results;
    source.fusedFile = o.results;
  } else {
    annotations = loadAnnotations(annotationsPath);
    validateAnnotations(*annotations, dataset, annotationsPath.string());
  }
  source.annotations = annotations ? &*annotations : nullptr;
  checkOutputs({o.output, o.csv});
  Progress progress;
  if (!o.quiet) progress.report = drawProgress;
  const MatchingRun done = [&] {
    try {
      return matchDataset(source, run, progress);
    } catch (const Error& e) {
      throw withReidFlag(e);
    }
  }();

  Json base = {{"dataset", dataset.folder.string()},
               {"synthetic", dataset.synthetic},
               {"joints_source", done.jointsSource},
               {"gallery", run.gallery},
               {"observations", done.observations.size()},
               {"unidentified_fused_people", done.unidentified},
               {"theta", done.theta},
               {"patches", done.sampled},
               {"background", done.background.empty() ? Json(nullptr) : Json(done.background)},
               {"patch_fraction", run.patchFraction}};

  if (!o.allMethods) {
    const ReidEvaluation& ev = done.methods.front().evaluation;
    const ReidMethod& method = done.methods.front().method;
    Json out = base;
    out["descriptor"] = descriptorName(method.descriptor);
    out["distance"] = distanceName(method.distance);
    out["strategy"] = strategyName(method.strategy);
    out.update(metricsJson(ev));
    Json queries = Json::array();
    for (const ReidQueryResult& q : ev.queries)
      queries.push_back({{"frameset", q.frameset}, {"person", q.person}, {"rank", q.rank}, {"ranking", q.top}});
    out["per_query"] = queries;
    emitJson(out, o.output);
    return;
  }

  // Every combination; Table 4.2 shape plus the CMC curves as CSV.
  std::ostringstream table, csv;
  table << std::left << std::setw(40) << "Re-identification method" << std::right << std::setw(12) << "Rank-1 [%]"
        << std::setw(10) << "nAUC" << std::setw(10) << "mAP" << "\n";
  Json all = base;
  all["methods"] = Json::array();
  std::size_t ranks = 0;
  std::vector<std::pair<std::string, std::vector<double>>> curves;
  for (const MatchingMethodRun& r : done.methods) {
    const ReidEvaluation& ev = r.evaluation;
    const std::string name = reidMethodName(r.method);
    char line[160];
    std::snprintf(line, sizeof line, "%-40s%12.1f%10.3f%10.3f\n", name.c_str(), 100.0 * ev.metrics.rank1,
                  ev.metrics.nAuc, ev.metrics.mAP);
    table << line;
    Json m = metricsJson(ev);
    m["method"] = name;
    m["descriptor"] = descriptorName(r.method.descriptor);
    m["distance"] = distanceName(r.method.distance);
    m["strategy"] = strategyName(r.method.strategy);
    all["methods"].push_back(m);
    ranks = std::max(ranks, ev.metrics.cmc.rate.size());
    curves.emplace_back(name, ev.metrics.cmc.rate);
  }
  csv << "method";
  for (std::size_t r = 1; r <= ranks; ++r) csv << ",rank" << r;
  csv << "\n";
  for (const auto& [name, rate] : curves) {
    csv << name;
    for (std::size_t r = 0; r < ranks; ++r) csv << "," << (r < rate.size() ? rate[r] : 1.0);
    csv << "\n";
  }
  std::cout << "# dataset: " << dataset.folder.string() << (dataset.isSynthetic() ? " (" + dataset.synthetic + ")" : "")
            << "\n# joints: " << done.jointsSource << "\n# patches: " << done.sampled
            << (done.background.empty() ? "" : "\n# background: " + done.background) << "\n# gallery: " << run.gallery
            << "\n" << table.str();
  OutputTransaction files;
  if (o.csv.empty()) {
    std::cout << "\n" << csv.str();
  } else {
    files.stage(o.csv, csv.str());
  }
  if (!o.output.empty() && o.output != "-") {
    files.stage(o.output, dumpJson(all) + "\n");
  } else if (o.output == "-") {
    emitJson(all, "-");
  }
  commitOutputs(files);
}

void setupReid(CLI::App& app) {
  auto o = std::make_shared<ReidCliOptions>();
  CLI::App* cmd = app.add_subcommand("reid", "Re-identification on a dataset: CMC, rank-1, nAUC, mAP (§4.2.2)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder (dataset.json, annotations.json)")->required();
  cmd->add_option("--gallery,-g", o->run.gallery,
                  "Gallery models: frame-sets for everybody (0-2,7), per person (p1=0,4;p2=3), or leave-one-out "
                  "(each frame-set in turn the queries, the others the gallery)")
      ->required();
  cmd->add_option("--descriptor", o->descriptor, "hist-rgb | hist-hsv | hist-rg | sift | surf | surf128");
  cmd->add_option("--distance", o->distance,
                  "correlation | chi-square | intersection | bhattacharyya (histograms), euclidean (SIFT/SURF); "
                  "default: correlation for histograms, euclidean otherwise");
  cmd->add_option("--strategy", o->strategy, "spm | fsm | fsm-same-camera");
  cmd->add_option("--theta", o->run.theta, "Joint weights: 14 values, 7 per joint group, or default (Table 4.1)");
  cmd->add_option("--results", o->results, "Fused results JSON giving the joints per view (default: ground truth)");
  cmd->add_flag("--all-methods", o->allMethods, "Evaluate every descriptor, distance and strategy (Table 4.2)");
  cmd->add_option("--csv", o->csv, "With --all-methods: write the CMC curves here instead of stdout")->check(outputFile(false));
  cmd->add_option("--output,-o", o->output, "Write the JSON here instead of stdout")->check(outputFile());
  cmd->add_option("--threads", o->run.threads, "Matching threads")->check(CLI::Range(1, 64));
  cmd->add_option("--bins", o->run.bins, "Histogram bins per dimension (default 8 for RGB/HSV, 16 for rg)")
      ->check(CLI::Range(0, 64));
  cmd->add_option("--patch-fraction", o->run.patchFraction, "Square patches: side as a fraction of the skeleton height")
      ->check(CLI::Range(0.01, 1.0));
  const PersonSamplingOptions d;
  cmd->add_option("--patches", o->patches,
                  "With --results: body (each joint's part of the projected 3D body, on the person's pixels) or "
                  "squares (a square at each reprojected joint, the method's §3.1)")
      ->default_str(std::string(patchPlacementName(d.placement)));
  cmd->add_flag("--mask-squares", o->run.sampling.maskSquares, "With --patches squares: keep only the person's pixels of each square");
  cmd->add_option("--background", o->background,
                  "Empty scene per camera for the person masks: median (of the recording's frame-sets), none, or a "
                  "folder of <camera>.png|jpg")
      ->default_str("median");
  cmd->add_option("--background-frames", o->run.sampling.backgroundFrames, "Frame-sets the median background uses at most")
      ->default_val(d.backgroundFrames);
  cmd->add_option("--foreground-threshold", o->run.sampling.foreground.threshold,
                  "Summed BGR difference from the background above which a pixel is a person's")
      ->default_val(d.foreground.threshold);
  cmd->add_option("--body-scale", o->run.sampling.body.scale, "Scale of the body shape around the 3D skeleton")
      ->default_val(d.body.scale);
  cmd->add_option("--min-joint-pixels", o->run.sampling.minJointPixels,
                  "A joint with fewer visible pixels of its part of the body is not described")
      ->default_val(d.minJointPixels);
  cmd->add_flag("--keep-occluded", o->keepOccluded, "Describe joints hidden by another person too");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  cmd->callback([o] { runReid(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupReid);
}  // namespace mvreid::cli
