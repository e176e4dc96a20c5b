// mvreid reid: the re-identification experiment of §4.2.2 on a dataset: gallery models from
// chosen frame-sets, every other (frame-set, person) a query; CMC, rank-1, nAUC and mAP.

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/cli_options.hpp"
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
  std::string results;
  std::string output;
  std::string csv;
  bool quiet = false;
};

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


void runReid(const ReidCliOptions& o, const MatchingRunOptions& run) {
  // Limits first: nothing is read or allocated for options that cannot run.
  checkMatchingRunOptions(run);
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
  const MatchingRun done = matchDataset(source, run, progress);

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

  if (!run.allMethods) {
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
  // Every option of the run, from its one declaration (pipeline/matching_run_options.hpp).
  auto flags = std::make_shared<OptionFlags<MatchingRunOptions>>(cmd, matchingRunOptionSet());
  cmd->get_option("--gallery")->required();
  cmd->add_option("--results", o->results, "Fused results JSON giving the joints per view (default: ground truth)");
  cmd->add_option("--csv", o->csv, "With --all-methods: write the CMC curves here instead of stdout")->check(outputFile(false));
  cmd->add_option("--output,-o", o->output, "Write the JSON here instead of stdout")->check(outputFile());
  cmd->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  cmd->callback([o, flags] {
    MatchingRunOptions run;
    flags->apply(run);
    runReid(*o, run);
  });
}

}  // namespace
MVREID_CLI_COMMAND(setupReid);
}  // namespace mvreid::cli
