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
#include "reid/dataset_observations.hpp"
#include "reid/reid_evaluation.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct ReidCliOptions {
  std::string dataset;
  std::string gallery;
  std::string descriptor = "hist-rgb";
  std::string distance;
  std::string strategy = "spm";
  std::string theta = "default";
  std::string results;
  std::string output;
  std::string csv;
  bool allMethods = false;
  int threads = 2;
  int bins = 0;
  double patchFraction = KeypointOptions{}.patchFraction;
};

Json metricsJson(const ReidEvaluation& ev) {
  return {{"cmc", ev.metrics.cmc.rate},
          {"rank1", ev.metrics.rank1},
          {"nauc", ev.metrics.nAuc},
          {"mAP", ev.metrics.mAP},
          {"queries", ev.metrics.queries},
          {"queries_without_gallery_identity", ev.metrics.skippedQueries},
          {"gallery_identities", ev.galleryIdentities}};
}

std::string methodName(MatchingStrategy s, DescriptorKind d, DistanceKind dist) {
  std::string name = std::string(strategyName(s)) + "-" + std::string(descriptorName(d));
  if (isHistogram(d)) name += "-" + std::string(distanceName(dist));
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

void runReid(const ReidCliOptions& o) {
  const Dataset dataset = loadDataset(o.dataset);
  const GallerySelection gallery = parseGallerySelection(o.gallery, "--gallery");
  std::vector<int> galleryFramesets = gallery.all;
  for (const auto& [person, list] : gallery.perPerson) {
    if (!dataset.findPerson(person))
      throw Error(o.dataset, "person \"" + person + "\"", "--gallery", "no such person in the dataset");
    galleryFramesets.insert(galleryFramesets.end(), list.begin(), list.end());
  }
  for (int f : galleryFramesets)
    if (!dataset.findFrameSet(f))
      throw Error(o.dataset, "frame-set " + std::to_string(f), "--gallery", "no such frame-set in the dataset");

  ViewSkeletons skeletons;
  std::string jointsSource;
  int unidentified = 0;
  if (!o.results.empty()) {
    const FusionResults results = loadFusionResults(o.results);
    checkFusionResultsMatchDataset(results, dataset, o.results);
    const auto annotationsPath = dataset.folder / kAnnotationsFileName;
    std::optional<Annotations> annotations;
    if (std::filesystem::exists(annotationsPath)) annotations = loadAnnotations(annotationsPath);
    skeletons = skeletonsFromFusionResults(results, annotations ? &*annotations : nullptr, &unidentified);
    jointsSource = "fused results (" + o.results + ", method " +
                   std::string(fusionMethodName(results.options.method)) + ", detector " + results.detector +
                   ", reprojected joints)";
  } else {
    const auto path = dataset.folder / kAnnotationsFileName;
    const Annotations annotations = loadAnnotations(path);
    validateAnnotations(annotations, dataset, path.string());
    skeletons = skeletonsFromAnnotations(annotations);
    jointsSource = "ground-truth annotations (" + path.string() + ", visible joints)";
  }
  const std::vector<PersonObservation> observations = observationsFromSkeletons(dataset, skeletons);
  const JointTheta theta = parseTheta(o.theta, "--theta");

  DescriptorOptions descriptor;
  descriptor.histogramBins = o.bins;
  descriptor.keypoints.patchFraction = o.patchFraction;

  Json base = {{"dataset", dataset.folder.string()},
               {"synthetic", dataset.synthetic},
               {"joints_source", jointsSource},
               {"gallery", o.gallery},
               {"observations", observations.size()},
               {"unidentified_fused_people", unidentified},
               {"theta", theta},
               {"patch_fraction", o.patchFraction}};

  if (!o.allMethods) {
    const auto kind = parseDescriptor(o.descriptor);
    if (!kind) throw Error("", "", "--descriptor", "unknown descriptor \"" + o.descriptor + "\"");
    const DistanceKind dist = o.distance.empty() ? defaultDistance(*kind) : [&] {
      const auto d = parseDistance(o.distance);
      if (!d) throw Error("", "", "--distance", "unknown distance \"" + o.distance + "\"");
      return *d;
    }();
    if (!distanceApplies(*kind, dist))
      throw Error("", "", "--distance",
                  std::string(distanceName(dist)) + " does not apply to " + std::string(descriptorName(*kind)) +
                      " (histograms: correlation, chi-square, intersection, bhattacharyya; SIFT/SURF: euclidean)");
    const auto strategy = parseStrategy(o.strategy);
    if (!strategy) throw Error("", "", "--strategy", "expected spm, fsm or fsm-same-camera");
    descriptor.kind = *kind;
    const auto signatures = extractSignatures(observations, descriptor);
    MatchingOptions m{*strategy, dist, theta};
    const ReidEvaluation ev = evaluateReid(observations, signatures, gallery, m, o.threads);
    Json out = base;
    out["descriptor"] = descriptorName(*kind);
    out["distance"] = distanceName(dist);
    out["strategy"] = strategyName(*strategy);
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
  for (DescriptorKind kind : allDescriptors()) {
    descriptor.kind = kind;
    const auto signatures = extractSignatures(observations, descriptor);
    for (MatchingStrategy s : {MatchingStrategy::Spm, MatchingStrategy::Fsm, MatchingStrategy::FsmSameCamera}) {
      for (DistanceKind dist : allDistances()) {
        if (!distanceApplies(kind, dist)) continue;
        const ReidEvaluation ev = evaluateReid(observations, signatures, gallery, {s, dist, theta}, o.threads);
        const std::string name = methodName(s, kind, dist);
        char line[160];
        std::snprintf(line, sizeof line, "%-40s%12.1f%10.3f%10.3f\n", name.c_str(), 100.0 * ev.metrics.rank1,
                      ev.metrics.nAuc, ev.metrics.mAP);
        table << line;
        Json m = metricsJson(ev);
        m["method"] = name;
        m["descriptor"] = descriptorName(kind);
        m["distance"] = distanceName(dist);
        m["strategy"] = strategyName(s);
        all["methods"].push_back(m);
        ranks = std::max(ranks, ev.metrics.cmc.rate.size());
        curves.emplace_back(name, ev.metrics.cmc.rate);
      }
    }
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
            << "\n# joints: " << jointsSource << "\n# gallery frame-sets: " << o.gallery << "\n"
            << table.str();
  if (o.csv.empty()) {
    std::cout << "\n" << csv.str();
  } else {
    writeFileAtomic(o.csv, csv.str());
  }
  if (!o.output.empty()) emitJson(all, o.output);
}

void setupReid(CLI::App& app) {
  auto o = std::make_shared<ReidCliOptions>();
  CLI::App* cmd = app.add_subcommand("reid", "Re-identification on a dataset: CMC, rank-1, nAUC, mAP (§4.2.2)");
  cmd->add_option("--dataset,-d", o->dataset, "Dataset folder (dataset.json, annotations.json)")->required();
  cmd->add_option("--gallery,-g", o->gallery, "Gallery models: frame-sets for everybody (0-2,7) or per person (p1=0,4;p2=3)")
      ->required();
  cmd->add_option("--descriptor", o->descriptor, "hist-rgb | hist-hsv | hist-rg | sift | surf | surf128");
  cmd->add_option("--distance", o->distance,
                  "correlation | chi-square | intersection | bhattacharyya (histograms), euclidean (SIFT/SURF); "
                  "default: correlation for histograms, euclidean otherwise");
  cmd->add_option("--strategy", o->strategy, "spm | fsm | fsm-same-camera");
  cmd->add_option("--theta", o->theta, "Joint weights: 14 values, 7 per joint group, or default (Table 4.1)");
  cmd->add_option("--results", o->results, "Fused results JSON giving the joints per view (default: ground truth)");
  cmd->add_flag("--all-methods", o->allMethods, "Evaluate every descriptor, distance and strategy (Table 4.2)");
  cmd->add_option("--csv", o->csv, "With --all-methods: write the CMC curves here instead of stdout");
  cmd->add_option("--output,-o", o->output, "Write the JSON here instead of stdout");
  cmd->add_option("--threads", o->threads, "Matching threads")->check(CLI::Range(1, 64));
  cmd->add_option("--bins", o->bins, "Histogram bins per dimension (default 8 for RGB/HSV, 16 for rg)")
      ->check(CLI::Range(0, 64));
  cmd->add_option("--patch-fraction", o->patchFraction, "Patch side as a fraction of the skeleton height")
      ->check(CLI::Range(0.01, 1.0));
  cmd->callback([o] { runReid(*o); });
}

}  // namespace
MVREID_CLI_COMMAND(setupReid);
}  // namespace mvreid::cli
