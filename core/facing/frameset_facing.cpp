#include "facing/frameset_facing.hpp"

#include "facing/facing_decision.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

constexpr const char* kCueList = "none, all, or a comma-separated list of faces, keypoints, motion";

}  // namespace

FacingOptions facingOptionsFromName(std::string_view cues, const std::string& field) {
  FacingOptions o;
  if (cues == "all") return o;
  o.faces = o.keypoints = o.motion = false;
  if (cues == "none") return o;
  std::size_t start = 0;
  while (start <= cues.size()) {
    const std::size_t comma = std::min(cues.find(',', start), cues.size());
    const std::string_view cue = cues.substr(start, comma - start);
    if (cue == "faces")
      o.faces = true;
    else if (cue == "keypoints")
      o.keypoints = true;
    else if (cue == "motion")
      o.motion = true;
    else
      throw Error("", "", field, std::string("expected ") + kCueList + " but got \"" + std::string(cues) + "\"");
    start = comma + 1;
  }
  return o;
}

std::string facingCuesName(const FacingOptions& o) {
  if (o.faces && o.keypoints && o.motion) return "all";
  if (!o.any()) return "none";
  std::string out;
  for (const auto& [on, name] : {std::pair{o.faces, "faces"}, std::pair{o.keypoints, "keypoints"}, std::pair{o.motion, "motion"}})
    if (on) out += (out.empty() ? "" : ",") + std::string(name);
  return out;
}

void swapPersonSides(FusedPersonRecord& person) {
  person.pose = mirroredFusedPose(person.pose);
  const PerJoint<bool> interpolated = person.interpolated;
  for (int j = 0; j < kJointCount; ++j) person.interpolated[j] = interpolated[mirroredJoint(j)];
  if (person.facing) {
    person.facing->direction = -person.facing->direction;
    person.facing->swapped = !person.facing->swapped;
  }
}

FrameSetFacing::FrameSetFacing(const FacingOptions& options, bool facesRequired) : options_(options) {
  if (!options_.faces) return;
  try {
    faces_ = std::make_unique<FaceDetector>(options_.cascades);
  } catch (const Error& e) {
    if (facesRequired) throw;
    unavailable_ = std::string("faces: ") + e.what();
  }
}

FrameSetFacing::~FrameSetFacing() = default;
FrameSetFacing::FrameSetFacing(FrameSetFacing&&) noexcept = default;

namespace {

double overlap(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i > 0 ? i / (a.area() + b.area() - i) : 0.0;
}

}  // namespace

std::vector<std::vector<FaceDetection>> FrameSetFacing::facesOfPeople(const FrameSetFusionRecord& record, std::size_t view,
                                                                       const cv::Mat& image) const {
  const std::size_t n = record.people.size();
  std::vector<std::vector<FaceDetection>> out(n);
  if (!faces_ || image.empty()) return out;
  std::vector<std::optional<ExpectedFace>> expected(n);
  for (std::size_t p = 0; p < n; ++p)
    if (view < record.people[p].pose.reprojected.size()) expected[p] = expectedFace(record.people[p].pose.reprojected[view]);
  // Every face in anybody's head region, once (the regions of people side by side overlap).
  std::vector<FaceDetection> found;
  for (std::size_t p = 0; p < n; ++p) {
    if (!expected[p]) continue;
    for (const FaceDetection& f : facesInHeadRegion(*faces_, image, *expected[p], options_.weights)) {
      bool known = false;
      for (FaceDetection& g : found)
        if (g.view == f.view && overlap(g.box, f.box) > 0.5) {
          known = true;
          if (f.weight > g.weight) g = f;
        }
      if (!known) found.push_back(f);
    }
  }
  // Each face is the face of the person whose expected face it lies nearest to, if near enough:
  // the region of a person in front also holds the faces of the people behind.
  for (const FaceDetection& f : found) {
    std::optional<std::size_t> best;
    double bestDistance = options_.weights.maxFaceDistance;
    for (std::size_t p = 0; p < n; ++p)
      if (expected[p] && expected[p]->distance(f.box) <= bestDistance) {
        bestDistance = expected[p]->distance(f.box);
        best = p;
      }
    if (!best) continue;
    // The strongest face of each kind: several boxes on one face are one piece of evidence.
    bool kept = false;
    for (FaceDetection& g : out[*best])
      if (g.view == f.view) {
        kept = true;
        if (f.weight > g.weight) g = f;
      }
    if (!kept) out[*best].push_back(f);
  }
  return out;
}

void FrameSetFacing::decide(FrameSetFusionRecord& record, const Rig& rig, const std::vector<std::string>& cameras,
                            const std::vector<ViewCandidates>& candidates, const std::vector<cv::Mat>& images,
                            const std::optional<Eigen::Vector3d>& worldUp) const {
  if (!faces_ && !options_.keypoints) return;
  std::vector<std::vector<std::vector<FaceDetection>>> faces(cameras.size());  // per view, per person
  for (std::size_t v = 0; v < cameras.size() && v < images.size(); ++v) faces[v] = facesOfPeople(record, v, images[v]);
  for (std::size_t p = 0; p < record.people.size(); ++p) {
    FusedPersonRecord& person = record.people[p];
    const FusedPose& pose = person.pose;
    const std::optional<Eigen::Vector3d> up = worldUp ? worldUp : bodyUpDirection(pose.skeleton);
    if (!up) continue;
    std::vector<FacingEvidence> evidence;
    std::vector<std::optional<FaceKeypoints>> keypoints(rig.cameras.size());  // rig order, for the nose
    for (std::size_t v = 0; v < cameras.size(); ++v) {
      const auto c = rig.indexOf(cameras[v]);
      if (!c) continue;
      const Camera& camera = rig.cameras[*c];
      if (!faces[v].empty())
        if (auto e = faceEvidence(faces[v][p], camera, cameras[v], pose.skeleton, *up, options_.weights)) evidence.push_back(std::move(*e));
      if (options_.keypoints && v < pose.chosen.size() && v < candidates.size()) {
        const int index = pose.chosen[v].index;
        if (index >= 0 && index < static_cast<int>(candidates[v].size()) && candidates[v][index].face) {
          keypoints[*c] = candidates[v][index].face;
          if (auto e = keypointEvidence(*keypoints[*c], camera, cameras[v], pose.skeleton, *up, options_.weights))
            evidence.push_back(std::move(*e));
        }
      }
    }
    if (options_.keypoints)
      if (auto e = noseEvidence(rig, keypoints, pose.skeleton, *up, options_.weights)) evidence.push_back(std::move(*e));
    std::optional<PersonFacing> decided = decideFacing(pose.skeleton, *up, std::move(evidence));
    if (!decided) continue;
    person.facing.reset();
    if (decided->swapped) swapPersonSides(person);
    person.facing = std::move(decided);
  }
}

void FrameSetFacing::decide(FrameSetFusionRecord& record, const Dataset& dataset, const FrameSet& frameset,
                            const std::vector<ViewCandidates>& candidates, const std::optional<Eigen::Vector3d>& up) const {
  // Faces where the images are: a dataset of imported detections may come without its images,
  // and a view whose image cannot be read gives no face evidence (the other cues still apply).
  std::vector<cv::Mat> images(dataset.cameras.size());
  if (faces_ && !record.people.empty())
    for (std::size_t v = 0; v < dataset.cameras.size(); ++v) {
      if (!frameset.images.count(dataset.cameras[v])) continue;
      try {
        images[v] = loadDatasetImage(dataset, frameset, dataset.cameras[v]);
      } catch (const Error&) {
        images[v] = cv::Mat();
      }
    }
  decide(record, dataset.rig, dataset.cameras, candidates, images, up);
}

Json facingOptionsToJson(const FacingOptions& o, const std::string& unavailable) {
  const FacingWeights& w = o.weights;
  Json j = {{"cues", facingCuesName(o)},
            {"weights",
             {{"face", w.face},
              {"keypoints_frontal", w.keypointsFrontal},
              {"keypoints_profile", w.keypointsProfile},
              {"nose", w.nose},
              {"motion", w.motion}}},
            {"min_face_level", w.minFaceLevel},
            {"motion_speed_mps", {w.minSpeed, w.fullSpeed}},
            {"motion_window_s", o.motionWindowSeconds}};
  if (!unavailable.empty()) j["unavailable"] = unavailable;
  return j;
}

}  // namespace mvreid
