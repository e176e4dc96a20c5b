// mvreid calib refine | from-people | perturb | compare: calibration from the people in the scene.

#include "cli/calib_people.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "calibration/calibration_io.hpp"
#include "calibration_refinement/rig_comparison.hpp"
#include "calibration_refinement/rig_from_people.hpp"
#include "calibration_refinement/rig_refinement.hpp"
#include "cli/command.hpp"
#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_result_io.hpp"
#include "skeleton/skeleton.hpp"
#include "util/error.hpp"
#include "util/index_list.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {

std::string calibrationText(const Rig& rig, const std::string& output, const std::string& toName) {
  std::string to = toName;
  const std::string ext = std::filesystem::path(output).extension().string();
  if (to.empty()) to = ext == ".yaml" || ext == ".yml" ? "opencv" : ext == ".toml" ? "toml" : "json";
  if (to != "json" && to != "opencv" && to != "toml")
    throw Error("", "", "--to", "expected json, opencv or toml but got \"" + to + "\"");
  validateRig(rig, output);  // never write what the readers would refuse
  return to == "opencv" ? rigOpenCvText(rig) : to == "toml" ? rigTomlText(rig, output) : dumpJson(rigToJson(rig)) + "\n";
}

namespace {

// What refine and from-people share: where the people come from, how the solve goes, the outputs.
struct PeopleOptions {
  std::string dataset, results, framesets, output, report, reference, refine = "extrinsics", loss = "huber",
                                                                        world = "first-camera", joints = "all";
  bool annotations = false, noConfidence = false, quiet = false;
  double lossScale = 4.0;
  int iterations = 100, threads = 1;
  CLI::Option* framesetsOption = nullptr;
};

struct RefineOptions : PeopleOptions {
  std::string calibration;
};

struct FromPeopleOptions : PeopleOptions {
  std::string intrinsics, bone;
  std::optional<double> height;
  double ransacThreshold = 3.0;
  int minPairInliers = 30;
};

void addPeopleOptions(CLI::App* cmd, PeopleOptions& o) {
  cmd->add_option("--dataset,-d", o.dataset, "Dataset folder")->required();
  cmd->add_option("--results,-r", o.results, "Fusion results (the people's 2D joints as fusion triangulated them)");
  cmd->add_flag("--annotations", o.annotations, "Take the people from the dataset's annotations instead of --results");
  o.framesetsOption = cmd->add_option("--framesets", o.framesets, "Frame-set indices, e.g. 0-49 (default all)");
  cmd->add_option("--joints", o.joints,
                  "all | stable (head, neck, shoulders, hips: what detectors find best) | joint names, comma-separated")
      ->capture_default_str();
  cmd->add_option("--refine", o.refine,
                  "extrinsics | focal (and one focal factor per camera) | intrinsics (and principal point, k1, k2)")
      ->capture_default_str();
  cmd->add_option("--loss", o.loss, "huber | cauchy | squared")->capture_default_str();
  cmd->add_option("--loss-scale", o.lossScale, "Pixels where the robust loss starts to give way")->capture_default_str();
  cmd->add_flag("--no-confidence", o.noConfidence, "Weigh every observation 1 (default: by the detector's confidence)");
  cmd->add_option("--iterations", o.iterations, "Most iterations of the solver")->check(wholeNumberAtLeast(1))->capture_default_str();
  cmd->add_option("--threads", o.threads, "Solver threads")->check(wholeNumberAtLeast(1))->capture_default_str();
  cmd->add_option("--output,-o", o.output, "The new calibration (.json own format, .yaml OpenCV, .toml aniposelib)")
      ->required()
      ->check(outputFile(false));
  cmd->add_option("--report", o.report, "The report as JSON (- for standard output instead of the text)")->check(outputFile());
  cmd->add_option("--reference", o.reference,
                  "A calibration to measure the result against after the gauge (e.g. the one a rig was perturbed from)");
  cmd->add_flag("--quiet,-q", o.quiet, "No progress on stderr");
}

RigRefinementOptions refinementOptions(const PeopleOptions& o) {
  RigRefinementOptions r;
  r.refine = refinedParametersFromName(o.refine, "--refine");
  r.loss = robustLossFromName(o.loss, "--loss");
  r.lossScalePx = o.lossScale;
  r.confidenceWeights = !o.noConfidence;
  if (o.world == "first-camera")
    r.world = RefinementWorld::FirstCamera;
  else if (o.world == "dataset")
    r.world = RefinementWorld::Dataset;
  else
    throw Error("", "", "--world", "expected first-camera or dataset, got \"" + o.world + "\"");
  r.maxIterations = o.iterations;
  r.threads = o.threads;
  try {
    checkRigRefinementOptions(r);
  } catch (const Error& e) {
    throw Error("", "", "--" + e.field(), e.reason());
  }
  return r;
}

// The people of the run: the dataset (with its frame-sets), the joint tracks in `rig`'s camera order.
std::vector<JointTrack> peopleTracks(const PeopleOptions& o, const Dataset& dataset, const Rig& rig) {
  if (o.annotations == !o.results.empty())
    throw Error("", "", "--results", "give either --results or --annotations (where the people come from)");
  std::vector<int> framesets;
  if (o.framesetsOption->count() > 0) {
    const std::vector<int> available = frameSetIndices(dataset);
    framesets = parseIndexList(o.framesets, "--framesets", &available, "frame-set");
  }
  std::vector<int> joints;
  if (o.joints == "stable") {
    joints = stableJoints();
  } else if (o.joints != "all") {
    std::stringstream ss(o.joints);
    std::string name;
    while (std::getline(ss, name, ',')) {
      const auto j = jointFromName(name);
      if (!j) throw Error("", "", "--joints", "no joint \"" + name + "\" (all, stable, or names such as head,neck,left_hip)");
      joints.push_back(*j);
    }
    if (joints.empty()) throw Error("", "", "--joints", "no joint given");
  }
  std::vector<JointTrack> tracks;
  if (o.annotations) {
    const auto file = dataset.folder / kAnnotationsFileName;
    if (!std::filesystem::exists(file)) throw Error(file.string(), "", "", "the dataset has no annotations");
    tracks = jointTracksFromAnnotations(loadAnnotations(file), rig, framesets);
  } else {
    const FusionResults results = loadFusionResults(o.results);
    checkFusionResultsMatchDataset(results, dataset, o.results);
    tracks = jointTracksFromResults(results, rig, framesets, o.results);
  }
  if (!joints.empty())
    std::erase_if(tracks, [&](const JointTrack& t) { return std::find(joints.begin(), joints.end(), t.joint) == joints.end(); });
  return tracks;
}

Rig readCameras(const std::string& file, const Dataset& dataset) {
  CalibrationReadOptions read;
  read.cameras = dataset.cameras;
  return readRig(file, read);
}

// The result against a reference calibration after the gauge (the similarity that lays it onto
// the reference), per camera.
Json referenceComparison(const Rig& reference, const Rig& before, const Rig& after, std::string& text) {
  Json cams = Json::array();
  char line[200];
  text += "\nAgainst the reference after the gauge (similarity fit):  before cm  deg  focal %   after cm  deg  focal %\n";
  const Rig b = transformRig(before, alignRigs(before, reference)), a = transformRig(after, alignRigs(after, reference));
  const auto mb = cameraMoves(reference, b), ma = cameraMoves(reference, a);
  double worstCm = 0, worstDeg = 0;
  for (std::size_t i = 0; i < mb.size(); ++i) {
    std::snprintf(line, sizeof line, "  %-12s %44.2f %6.3f %+7.2f %10.2f %6.3f %+7.2f\n", mb[i].camera.c_str(),
                  100 * mb[i].centreMetres, mb[i].rotationDegrees, mb[i].focalPercent, 100 * ma[i].centreMetres,
                  ma[i].rotationDegrees, ma[i].focalPercent);
    text += line;
    worstCm = std::max(worstCm, 100 * ma[i].centreMetres);
    worstDeg = std::max(worstDeg, ma[i].rotationDegrees);
    cams.push_back({{"camera", mb[i].camera},
                    {"before", {{"cm", 100 * mb[i].centreMetres}, {"deg", mb[i].rotationDegrees}, {"focal_percent", mb[i].focalPercent}}},
                    {"after", {{"cm", 100 * ma[i].centreMetres}, {"deg", ma[i].rotationDegrees}, {"focal_percent", ma[i].focalPercent}}}});
  }
  std::snprintf(line, sizeof line, "  largest after: %.2f cm, %.3f deg\n", worstCm, worstDeg);
  text += line;
  return {{"cameras", cams}, {"largest_after_cm", worstCm}, {"largest_after_deg", worstDeg}};
}

void finish(const PeopleOptions& o, const Rig& rig, Json report, std::string text) {
  OutputTransaction files;
  files.stage(o.output, calibrationText(rig, o.output));
  if (o.report == "-") {
    emitJson(report, "-");
  } else {
    if (!o.report.empty()) files.stage(o.report, dumpJson(report) + "\n");
    std::cout << text;
  }
  commitOutputs(files);
}

void runRefine(const RefineOptions& o) {
  RigRefinementOptions ro = refinementOptions(o);
  checkOutputs({o.output, o.report});
  const Dataset dataset = loadDataset(o.dataset, {.checkImages = false, .checkImageSizes = false});
  const Rig rig = o.calibration.empty() ? dataset.rig : readCameras(o.calibration, dataset);
  const std::vector<JointTrack> tracks = peopleTracks(o, dataset, rig);
  ro.progress = interruptibleProgress(o.quiet);
  const RigRefinement r = refineRig(rig, tracks, ro);
  if (!o.quiet) std::cerr << "\n";
  Json report = rigRefinementToJson(r);
  std::string text = rigRefinementText(r);
  if (!o.reference.empty()) report["reference"] = referenceComparison(readCameras(o.reference, dataset), rig, r.rig, text);
  Rig out = r.rig;
  out.source.format = "refined";
  finish(o, out, std::move(report), std::move(text));
}

void runFromPeople(const FromPeopleOptions& o) {
  RigFromPeopleOptions fo;
  fo.refinement = refinementOptions(o);
  fo.ransacThresholdPx = o.ransacThreshold;
  fo.minPairInliers = o.minPairInliers;
  fo.scale.personHeight = o.height;
  if (!o.bone.empty()) {
    const auto eq = o.bone.find('=');
    if (eq == std::string::npos) throw Error("", "", "--bone-length", "expected BONE=METRES, e.g. right_knee-right_ankle=0.42");
    const auto bone = boneFromName(o.bone.substr(0, eq));
    if (!bone) throw Error("", "", "--bone-length", "no bone \"" + o.bone.substr(0, eq) + "\" (e.g. right_knee-right_ankle)");
    fo.scale.bone = *bone;
    try {
      fo.scale.boneLength = std::stod(o.bone.substr(eq + 1));
    } catch (const std::exception&) {
      throw Error("", "", "--bone-length", "expected a length in metres after '=', got \"" + o.bone.substr(eq + 1) + "\"");
    }
  }
  if (o.height && fo.scale.bone) throw Error("", "", "--bone-length", "give --person-height or --bone-length, not both");
  try {
    checkRigFromPeopleOptions(fo);
  } catch (const Error& e) {
    throw Error("", "", "--" + e.field(), e.reason());
  }
  checkOutputs({o.output, o.report});
  const Dataset dataset = loadDataset(o.dataset, {.checkImages = false, .checkImageSizes = false});
  const Rig intrinsics = readCameras(o.intrinsics, dataset);
  const std::vector<JointTrack> tracks = peopleTracks(o, dataset, intrinsics);
  fo.refinement.progress = interruptibleProgress(o.quiet);
  const RigFromPeople r = rigFromPeople(intrinsics, tracks, fo);
  if (!o.quiet) std::cerr << "\n";
  Json report = rigFromPeopleToJson(r);
  std::string text = rigFromPeopleText(r);
  if (!o.reference.empty()) {
    // Against the reference in its first camera's world, as the result is.
    const Rig reference = toCameraWorld(readCameras(o.reference, dataset), 0);
    report["reference"] = referenceComparison(reference, r.chained, r.rig, text);
    const auto moves = cameraMoves(reference, r.rig);
    double cm = 0;
    for (const auto& m : moves) cm = std::max(cm, 100 * m.centreMetres);
    char line[120];
    std::snprintf(line, sizeof line, "  without the gauge (the scale from the people): largest %.2f cm\n", cm);
    text += line;
    report["reference"]["largest_without_gauge_cm"] = cm;
  }
  finish(o, r.rig, std::move(report), std::move(text));
}

struct PerturbOptions {
  std::string input, output, to;
  double rotation = 2.0, translation = 0.05, focal = 0.0;
  std::uint64_t seed = 1;
  bool keepFirst = false;
};

void runPerturb(const PerturbOptions& o) {
  checkOutputs({o.output});
  RigPerturbation p;
  p.rotationDegrees = o.rotation;
  p.translationMetres = o.translation;
  p.focalFraction = o.focal;
  p.seed = o.seed;
  p.keepFirstCamera = o.keepFirst;
  if (!(o.rotation >= 0 && o.rotation < 90)) throw Error("", "", "--rotation", "expected degrees from 0 to 90");
  if (!(o.translation >= 0 && o.translation < 10)) throw Error("", "", "--translation", "expected metres from 0 to 10");
  if (!(o.focal >= 0 && o.focal < 0.5)) throw Error("", "", "--focal", "expected a fraction from 0 to 0.5");
  const Rig rig = readRig(o.input);
  Rig out = perturbRig(rig, p);
  OutputTransaction files;
  files.stage(o.output, calibrationText(out, o.output, o.to));
  char line[200];
  std::snprintf(line, sizeof line, "%s: %zu cameras turned by %.3g deg, moved by %.3g m, focal lengths x(1 +- %.3g), seed %llu\n",
                o.output.c_str(), rig.cameras.size() - (o.keepFirst ? 1 : 0), o.rotation, o.translation, o.focal,
                static_cast<unsigned long long>(o.seed));
  std::cout << line;
  commitOutputs(files);
}

struct CompareOptions {
  std::string reference, input;
  bool noGauge = false, json = false;
};

void runCompare(const CompareOptions& o) {
  const Rig reference = readRig(o.reference);
  CalibrationReadOptions read;
  read.cameras = reference.ids();
  Rig other = readRig(o.input, read);
  if (!o.noGauge) other = transformRig(other, alignRigs(other, reference));
  const auto moves = cameraMoves(reference, other);
  Json cams = Json::array();
  std::string text = std::string(o.noGauge ? "As they are" : "After the gauge (similarity fit)") +
                     ":\ncamera        moved cm     deg  focal %\n";
  double cm = 0, deg = 0;
  for (const auto& m : moves) {
    char line[160];
    std::snprintf(line, sizeof line, "%-12s %9.2f %7.3f %+8.2f\n", m.camera.c_str(), 100 * m.centreMetres, m.rotationDegrees,
                  m.focalPercent);
    text += line;
    cm = std::max(cm, 100 * m.centreMetres);
    deg = std::max(deg, m.rotationDegrees);
    cams.push_back({{"camera", m.camera}, {"cm", 100 * m.centreMetres}, {"deg", m.rotationDegrees}, {"focal_percent", m.focalPercent}});
  }
  char line[120];
  std::snprintf(line, sizeof line, "largest: %.2f cm, %.3f deg\n", cm, deg);
  text += line;
  if (o.json)
    emitJson({{"gauge", !o.noGauge}, {"cameras", cams}, {"largest_cm", cm}, {"largest_deg", deg}}, "-");
  else
    std::cout << text;
}

}  // namespace

void addCalibPeopleCommands(CLI::App& calib) {
  {
    auto o = std::make_shared<RefineOptions>();
    auto* cmd = calib.add_subcommand(
        "refine", "Refine a calibrated rig by a bundle adjustment over the people of a fusion run (or the annotations)");
    addPeopleOptions(cmd, *o);
    cmd->add_option("--calibration", o->calibration, "The calibration to refine (default: the dataset's)");
    cmd->add_option("--world", o->world,
                    "first-camera (the method's §2.1.1) | dataset (the dataset's world and scale kept by a similarity fit)")
        ->capture_default_str();
    cmd->callback([o] { runRefine(*o); });
  }
  {
    auto o = std::make_shared<FromPeopleOptions>();
    auto* cmd = calib.add_subcommand(
        "from-people",
        "Find the cameras' poses from their intrinsics and the people: five-point pairs, a spanning tree, a bundle adjustment");
    addPeopleOptions(cmd, *o);
    cmd->add_option("--intrinsics", o->intrinsics, "A calibration with the cameras' intrinsics (their poses are ignored)")
        ->required();
    cmd->add_option("--person-height", o->height,
                    "Metres from the top of the head to the ankles (the median person's) that set the scale");
    cmd->add_option("--bone-length", o->bone, "BONE=METRES (e.g. right_knee-right_ankle=0.42): the median bone sets the scale");
    cmd->add_option("--ransac-threshold", o->ransacThreshold, "Pixels: the five-point RANSAC's inlier distance")
        ->capture_default_str();
    cmd->add_option("--min-pair-inliers", o->minPairInliers, "Inliers a camera pair needs to join the spanning tree")
        ->capture_default_str();
    cmd->callback([o] { runFromPeople(*o); });
  }
  {
    auto o = std::make_shared<PerturbOptions>();
    auto* cmd = calib.add_subcommand("perturb", "Turn and move every camera of a calibration at random by given amounts");
    cmd->add_option("--input", o->input, "Calibration file")->required();
    cmd->add_option("--rotation", o->rotation, "Degrees each camera is turned by (about a random axis)")->capture_default_str();
    cmd->add_option("--translation", o->translation, "Metres each camera centre is moved by (in a random direction)")
        ->capture_default_str();
    cmd->add_option("--focal", o->focal, "Focal lengths multiplied by 1 + or - this fraction")->capture_default_str();
    cmd->add_option("--seed", o->seed, "Random seed")->check(wholeNumberAtLeast(0))->capture_default_str();
    cmd->add_flag("--keep-first", o->keepFirst, "Leave the first camera as it is");
    cmd->add_option("--to", o->to, "json|opencv|toml (default: by the output's extension)");
    cmd->add_option("--output,-o", o->output, "Output calibration")->required()->check(outputFile(false));
    cmd->callback([o] { runPerturb(*o); });
  }
  {
    auto o = std::make_shared<CompareOptions>();
    auto* cmd = calib.add_subcommand("compare", "How far each camera of a calibration is from a reference's");
    cmd->add_option("--reference", o->reference, "The reference calibration")->required();
    cmd->add_option("--input", o->input, "The calibration to measure")->required();
    cmd->add_flag("--no-gauge", o->noGauge, "Compare as they are (default: after the similarity that fits them best)");
    cmd->add_flag("--json", o->json, "JSON on standard output");
    cmd->callback([o] { runCompare(*o); });
  }
}

}  // namespace mvreid::cli
