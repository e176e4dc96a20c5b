#include "synthetic/synthetic_demo.hpp"

#include <algorithm>
#include <cmath>
#include <functional>


#include "dataset/staged_folder.hpp"
#include "synthetic/body_painter.hpp"
#include "synthetic/demo_people.hpp"
#include "synthetic/demo_random.hpp"
#include "synthetic/demo_rig.hpp"
#include "synthetic/demo_room.hpp"
#include "synthetic/illumination.hpp"
#include "synthetic/sensor_noise.hpp"
#include "synthetic/visibility.hpp"
#include "synthetic/walking_body.hpp"
#include "synthetic/walking_paths.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/image_file.hpp"

namespace mvreid {
namespace fs = std::filesystem;
using namespace synthetic;

namespace {

const DemoOptions kDefaults;

std::string sizeText(const DemoOptions& o) { return std::to_string(o.width) + "x" + std::to_string(o.height); }

}  // namespace

void checkDemoOptions(const DemoOptions& options, bool keepImages) {
  if (options.cameras < 1 || options.cameras > kMaxDemoCameras)
    throw Error("", "", "cameras", "expected 1 to " + std::to_string(kMaxDemoCameras) + " cameras");
  if (options.people < 1 || options.people > kMaxDemoPeople)
    throw Error("", "", "people", "expected 1 to " + std::to_string(kMaxDemoPeople) + " people");
  if (options.framesets <= 0) throw Error("", "", "framesets", "must be positive");
  if (!(options.rate > 0) || !std::isfinite(options.rate)) throw Error("", "", "rate", "must be positive");
  if (options.width < 64 || options.height < 48) throw Error("", "", "size", "expected at least 64x48 pixels");
  if (options.width > kMaxImageSide || options.height > kMaxImageSide)
    throw Error("", "", "size", "expected at most " + std::to_string(kMaxImageSide) + " pixels a side");
  const double bytes = demoMemoryBytes(options, keepImages);
  if (bytes > kMaxDemoMemoryBytes)
    throw Error("", "", "size",
                sizeText(options) + " with " + std::to_string(options.cameras) + (options.cameras == 1 ? " camera" : " cameras") +
                    " needs about " + formatByteCount(bytes) + " of memory at once, more than the " +
                    formatByteCount(kMaxDemoMemoryBytes) + " a demo may take (choose a smaller size or fewer cameras)");
}

double demoMemoryBytes(const DemoOptions& o, bool keepImages) {
  const double pixels = static_cast<double>(o.width) * static_cast<double>(o.height);
  const double perCamera = 3 + 12 + 3;     // room, light map, the frame-set's view
  const double rendering = 3 + 2 + 3 * 12 + 3;  // painted view, labels, lit, noise and exposed floats, the result
  double bytes = pixels * (perCamera * o.cameras + rendering);
  if (keepImages) bytes += pixels * 3 * o.cameras * static_cast<double>(std::max(o.framesets, 0));
  return bytes;
}

std::string demoSource(const DemoOptions& o) {
  std::string source = "synthetic demo: seed " + std::to_string(o.seed);
  if (o.cameras != kDefaults.cameras) source += ", cameras " + std::to_string(o.cameras);
  if (o.people != kDefaults.people) source += ", people " + std::to_string(o.people);
  if (o.width != kDefaults.width || o.height != kDefaults.height) source += ", size " + sizeText(o);
  return source;
}

namespace {

// Sees each frame-set's views (in camera order) once the frame-set is the last of `dataset`.
using FrameSetImages = std::function<void(const Dataset& dataset, std::vector<cv::Mat>&& views)>;

// The scene without its images, which go to `sink` one frame-set at a time (a long demo of a
// large rig does not fit in memory).
DemoScene synthesiseDemo(const DemoOptions& options, const Progress& progress, const FrameSetImages& sink) {
  checkDemoOptions(options);
  DemoRng rng(options.seed);
  DemoScene scene;
  Dataset& d = scene.dataset;
  d.name = "mvreid synthetic demo (seed " + std::to_string(options.seed);
  if (options.cameras != kDefaults.cameras || options.people != kDefaults.people)
    d.name += ", " + std::to_string(options.cameras) + " cameras, " + std::to_string(options.people) + " people";
  d.name += ")";
  d.synthetic = kSyntheticDemoLabel;
  d.source = demoSource(options);
  d.rig = demoRig(options.cameras, options.width, options.height);
  d.cameras = d.rig.ids();
  d.extra["demo"] = {{"seed", options.seed}, {"rate", options.rate}, {"framesets", options.framesets},
                     {"world", "room frame: metres, z up, floor z = 0"}};

  std::vector<PersonSpec> people = demoPeople(options.people);
  std::vector<std::string> ids;
  for (const PersonSpec& p : people) {
    d.persons.push_back({p.id, p.name});
    ids.push_back(p.id);
  }
  const double duration = (options.framesets - 1) / options.rate;
  const std::vector<PathTrack> tracks = choosePaths(people, duration, rng);
  d.extra["demo"]["clearance"] = minimumClearance(people, tracks, duration);

  const std::vector<Quad> room = roomQuads(rng);
  std::vector<cv::Mat> backgrounds, lights;
  for (std::size_t c = 0; c < d.rig.cameras.size(); ++c) {
    backgrounds.push_back(renderRoom(d.rig.cameras[c], room));
    lights.push_back(illuminationMap(illuminationOf(c), options.width, options.height));
  }
  scene.annotations.source = std::string("ground truth (") + kSyntheticDemoLabel + ")";
  scene.truth.source = kSyntheticDemoLabel;
  cv::RNG noise(static_cast<std::uint64_t>(options.seed * 2654435761ull + 17));

  for (int f = 0; f < options.framesets; ++f) {
    progress.throwIfCancelled();
    progress(static_cast<std::size_t>(f), static_cast<std::size_t>(options.framesets), "rendering");
    const double t = f / options.rate;
    FrameSet set;
    set.index = f;
    set.timestamp = t;
    std::vector<Primitive> prims;
    std::vector<Skeleton3D> skeletons;
    for (std::size_t i = 0; i < people.size(); ++i) {
      const Body body = walkingBody(people[i], pathState(people[i], tracks[i], t));
      scene.truth.poses.push_back({f, people[i].id, body.skeleton});
      skeletons.push_back(body.skeleton);
      for (Primitive& pr : bodyPrimitives(people[i], body, static_cast<int>(i))) prims.push_back(std::move(pr));
    }
    std::vector<cv::Mat> views;
    for (std::size_t c = 0; c < d.rig.cameras.size(); ++c) {
      const Camera& cam = d.rig.cameras[c];
      set.images[cam.id] = "images/" + cam.id + "/" + cv::format("%04d.jpg", f);
      const PaintedView painted = paintPrimitives(cam, prims, backgrounds[c]);
      views.push_back(exposeWithNoise(illuminate(painted.image, lights[c]), noise));
      for (PersonAnnotation& a : annotateView(cam, f, ids, skeletons, prims, painted.labels))
        scene.annotations.items.push_back(std::move(a));
    }
    d.framesets.push_back(std::move(set));
    sink(d, std::move(views));
  }
  progress(static_cast<std::size_t>(options.framesets), static_cast<std::size_t>(options.framesets), "rendering");
  return scene;
}

}  // namespace

DemoScene generateDemoScene(const DemoOptions& options, const Progress& progress) {
  checkDemoOptions(options, true);
  std::vector<std::vector<cv::Mat>> images;
  DemoScene scene = synthesiseDemo(options, progress,
                                   [&](const Dataset&, std::vector<cv::Mat>&& views) { images.push_back(std::move(views)); });
  scene.images = std::move(images);
  return scene;
}

Dataset writeDemoDataset(const fs::path& folder, const DemoOptions& options, const Progress& progress) {
  checkDemoOptions(options);
  StagedFolder staged(folder);  // refuses a folder it must not replace before any work
  const fs::path root = staged.path();
  DemoScene scene = synthesiseDemo(options, progress, [&](const Dataset& d, std::vector<cv::Mat>&& views) {
    for (std::size_t c = 0; c < views.size(); ++c) {
      const fs::path p = root / d.framesets.back().images.at(d.cameras[c]);
      fs::create_directories(p.parent_path());
      writeFileBytes(p, encodeJpeg(views[c], 93, p.string()));
    }
  });
  saveDataset(scene.dataset, root);
  saveAnnotations(scene.annotations, root / kAnnotationsFileName);
  saveGroundTruth3D(scene.truth, root / kGroundTruthFileName);
  staged.commit(progress);
  scene.dataset.folder = folder;
  return scene.dataset;
}

}  // namespace mvreid
