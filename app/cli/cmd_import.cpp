// mvreid import folders|panoptic|pose2sim|rosbag: turns a recording into a dataset folder;
// mvreid import detections: other tools' 2D detections into a dataset.

#include <chrono>
#include <iostream>

#include "cli/command.hpp"
#include "dataset/dataset_store.hpp"
#include "detection/detection_import.hpp"
#include "detection/detection_source_io.hpp"
#include "dataset/importers.hpp"
#include "rosbag/rosbag_import.hpp"
#include "util/error.hpp"

namespace mvreid::cli {
namespace {

struct Common {
  std::string output, name;
  bool copy = false, quiet = false;
};

void addCommon(CLI::App* cmd, Common& c, bool images) {
  cmd->add_option("--output,-o", c.output, "Dataset folder to write (must be new, empty or a dataset)")
      ->required()
      ->check(CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty folder name") : std::string(); }, "FOLDER"));
  cmd->add_option("--name", c.name, "Dataset name");
  if (images) cmd->add_flag("--copy", c.copy, "Copy the images instead of linking them");
  cmd->add_flag("--quiet,-q", c.quiet, "No progress on stderr");
}

void printSummary(const Dataset& d, double seconds) {
  emitJson({{"dataset", d.folder.string()},
            {"name", d.name},
            {"source", d.source},
            {"cameras", d.cameras},
            {"framesets", d.framesets.size()},
            {"seconds", seconds}},
           "-");
}

template <typename F>
void timed(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  const Dataset d = f();
  printSummary(d, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t comma = s.find(',', pos);
    const std::string part = s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (!part.empty()) out.push_back(part);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

// Other tools' 2D detections into an existing dataset's detections/ folder (not a recording:
// no --output, the dataset is the target).
void setupImportDetections(CLI::App* cmd) {
  struct O {
    std::string dataset, format, layout, input, mapping, images, name;
    double fps = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<O>();
  CLI::App* sub = cmd->add_subcommand(
      "detections", "2D detections of another detector (OpenPose, MMPose, Detectron2, DeepLabCut) into a dataset");
  sub->add_option("input", o->input, "openpose: folder of <camera>_json/ folders; coco: results file; dlc: folder of CSVs")
      ->required();
  sub->add_option("--dataset,-d", o->dataset, "Dataset folder")->required();
  sub->add_option("--format", o->format, "openpose | coco | dlc")->required();
  sub->add_option("--layout", o->layout, "Keypoint layout: body_25 | body_25b | coco_18 | halpe_26 | coco_17 (openpose, coco)");
  sub->add_option("--mapping", o->mapping, "dlc: JSON mapping joint name -> body part (or list of parts: their midpoint)");
  sub->add_option("--images", o->images, "coco: the COCO file whose images the results' image_id refer to");
  sub->add_option("--name", o->name, "Source name (default <format>-<layout>); importing a name again replaces it");
  sub->add_option("--fps", o->fps, "Frame rate, to match frames by timestamp when image names carry no frame number");
  sub->add_flag("--quiet,-q", o->quiet, "No progress on stderr");
  sub->callback([o] {
    const auto start = std::chrono::steady_clock::now();
    DetectionImportOptions d;
    d.format = detectionFormatFromName(o->format, "--format");
    if (!o->layout.empty()) d.layout = keypointLayoutFromName(o->layout, "--layout");
    d.input = o->input;
    d.mapping = o->mapping;
    d.images = o->images;
    d.name = o->name;
    d.fps = o->fps;
    const Dataset dataset = loadDataset(o->dataset, {.checkImages = false, .checkImageSizes = false});
    const DetectionSource source = importDetections(dataset, d, interruptibleProgress(o->quiet));
    const auto path = detectionSourcePath(dataset, source.name);
    // What fuse will read: the file as written must read back.
    const std::string text = dumpJson(detectionSourceToJson(source), -1) + "\n";
    detectionSourceFromJson(parseJson(text, path.string()), path.string());
    if (interruptFlag()->load()) throw Cancelled();  // a signal during the last file: keep the previous source
    DatasetStore store(dataset.folder);
    store.write(pathInDataset(dataset.folder, path), text);
    store.commit();
    nlohmann::json cameras = nlohmann::json::object();
    int unmatched = 0, matched = 0;
    for (const auto& [cam, r] : source.report) {
      cameras[cam] = {{"files", r.files},     {"matched", r.matched},       {"unmatched", r.unmatched},
                      {"people", r.people},   {"framesets_without", r.framesetsWithout},
                      {"unmatched_frames", r.unmatchedFrames}};
      unmatched += r.unmatched;
      matched += r.matched;
    }
    if (unmatched > 0)
      std::cerr << "mvreid: " << unmatched << " detection file(s) are of frames without a frame-set (see \"unmatched\")\n";
    emitJson({{"source", source.name},
              {"file", path.string()},
              {"format", source.format},
              {"layout", source.layout},
              {"framesets", source.framesets.size()},
              {"matched", matched},
              {"unmatched", unmatched},
              {"cameras", std::move(cameras)},
              {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}},
             "-");
  });
}

void setupImport(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("import", "Import a recording as a dataset folder");
  cmd->require_subcommand(1);

  {  // folders
    struct O {
      Common c;
      std::vector<std::string> folders;
      std::string ids, calibration, timestamps = "filename", csv, reference;
      double timeScale = 1.0, tolerance = 0.05, rate = 2.0;
    };
    auto o = std::make_shared<O>();
    CLI::App* sub = cmd->add_subcommand("folders", "One image folder per camera, timestamps from names, a CSV or file times");
    sub->add_option("folders", o->folders, "Camera folders (folder name = camera id)")->required();
    sub->add_option("--camera-ids", o->ids, "Camera ids, comma-separated, one per folder");
    sub->add_option("--calibration,-c", o->calibration, "Calibration file (any supported format)")->required();
    sub->add_option("--timestamps", o->timestamps, "filename | csv | mtime")->check(CLI::IsMember({"filename", "csv", "mtime"}));
    sub->add_option("--csv", o->csv, "CSV with rows camera,file,timestamp (for --timestamps csv)");
    sub->add_option("--time-scale", o->timeScale, "Seconds per unit of the number in file names (e.g. 0.001 for ms)");
    sub->add_option("--tolerance", o->tolerance, "Maximum time spread within a frame-set, seconds");
    sub->add_option("--rate", o->rate, "Frame-sets per second to keep (0 = all)");
    sub->add_option("--reference", o->reference, "Reference camera id (default: the first)");
    addCommon(sub, o->c, true);
    sub->callback([o] {
      FolderImportOptions f;
      for (const auto& p : o->folders) f.cameraFolders.push_back(p);
      f.cameraIds = splitList(o->ids);
      f.calibration = o->calibration;
      f.timestamps = o->timestamps;
      f.timestampsCsv = o->csv;
      f.timeScale = o->timeScale;
      f.sync.tolerance = o->tolerance;
      f.sync.targetRate = o->rate;
      f.sync.reference = o->reference;
      f.name = o->c.name;
      f.images = o->c.copy ? ImageMode::Copy : ImageMode::Link;
      timed([&] { return importFolders(f, o->c.output, interruptibleProgress(o->c.quiet)); });
    });
  }
  {  // panoptic
    struct O {
      Common c;
      std::string source, cameras;
      double fps = 29.97;
    };
    auto o = std::make_shared<O>();
    CLI::App* sub = cmd->add_subcommand("panoptic", "CMU Panoptic layout: <cam>/<cam>_<frame>.jpg and camera_parameters.json");
    sub->add_option("source", o->source, "Panoptic folder")->required();
    sub->add_option("--cameras", o->cameras, "Cameras, comma-separated (default: every camera folder present)");
    sub->add_option("--fps", o->fps, "Frame rate of the frame numbers");
    addCommon(sub, o->c, true);
    sub->callback([o] {
      PanopticImportOptions p;
      p.source = o->source;
      p.cameras = splitList(o->cameras);
      p.fps = o->fps;
      p.name = o->c.name;
      p.images = o->c.copy ? ImageMode::Copy : ImageMode::Link;
      timed([&] { return importPanoptic(p, o->c.output, interruptibleProgress(o->c.quiet)); });
    });
  }
  {  // pose2sim
    struct O {
      Common c;
      std::string source;
      int every = 30, maxFrames = 0;
    };
    auto o = std::make_shared<O>();
    CLI::App* sub = cmd->add_subcommand("pose2sim", "Pose2Sim recording: videos/*.mp4 and calibration/*.qca.txt");
    sub->add_option("source", o->source, "Pose2Sim recording folder")->required();
    sub->add_option("--every", o->every, "Keep every n-th video frame")->check(wholeNumberAtLeast(1));
    sub->add_option("--max-frames", o->maxFrames, "Frame-sets to keep (0 = all)")->check(wholeNumberAtLeast(0));
    addCommon(sub, o->c, false);
    sub->callback([o] {
      Pose2SimImportOptions p;
      p.source = o->source;
      p.every = o->every;
      p.maxFrames = o->maxFrames;
      p.name = o->c.name;
      timed([&] { return importPose2Sim(p, o->c.output, interruptibleProgress(o->c.quiet)); });
    });
  }
  {  // rosbag
    struct O {
      Common c;
      std::string bag, topics, calibration, reference;
      double tolerance = 0.05, rate = 2.0;
    };
    auto o = std::make_shared<O>();
    CLI::App* sub = cmd->add_subcommand("rosbag", "ROS bag with sensor_msgs/Image and CameraInfo topics");
    sub->add_option("bag", o->bag, "The .bag file")->required();
    sub->add_option("--topics", o->topics, "Image topics, comma-separated (default: every sensor_msgs/Image topic)");
    sub->add_option("--calibration,-c", o->calibration, "Calibration with the extrinsics (camera ids from the topics)");
    sub->add_option("--tolerance", o->tolerance, "Maximum time spread within a frame-set, seconds");
    sub->add_option("--rate", o->rate, "Frame-sets per second to keep (0 = all)");
    sub->add_option("--reference", o->reference, "Reference camera id (default: the first)");
    addCommon(sub, o->c, false);
    sub->callback([o] {
      if (!rosbagImportAvailable()) throw Error("", "", "rosbag", "this build has no ROS bag support (librosbag not found)");
      RosbagImportOptions r;
      r.bag = o->bag;
      r.imageTopics = splitList(o->topics);
      r.calibration = o->calibration;
      r.sync.tolerance = o->tolerance;
      r.sync.targetRate = o->rate;
      r.sync.reference = o->reference;
      r.name = o->c.name;
      timed([&] { return importRosbag(r, o->c.output, interruptibleProgress(o->c.quiet)); });
    });
  }
  setupImportDetections(cmd);
}

}  // namespace
MVREID_CLI_COMMAND(setupImport);
}  // namespace mvreid::cli
