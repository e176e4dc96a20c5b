#pragma once
// Deciding which way the fused people of a frame-set face, and putting mirrored skeletons right:
// per person the evidence of the views (faces in the head region, the face keypoints of the
// candidates fusion chose, the nose triangulated from them; facing_evidence.hpp) is weighed
// against the skeleton's own facing, and a skeleton the evidence says is mirrored has its left
// and right exchanged as a whole (the 3D joints, every view's observations, reprojections and
// errors, the chosen candidates' flags), before tracking, the bone prior and the signatures
// take it. The direction of travel over a track is added by tracking (trackPeople), which knows
// the tracks. The run's option "facing" (pipeline/fusion_run_options.cpp) chooses the cues.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.hpp"
#include "facing/face_detector.hpp"
#include "facing/facing_evidence.hpp"
#include "fusion/fusion_result.hpp"
#include "pose/pose_candidate.hpp"
#include "util/json_file.hpp"

namespace mvreid {

struct FacingOptions {
  bool faces = true;      // faces in the views' head regions (needs the images and the cascades)
  bool keypoints = true;  // face keypoints of imported detections, and the nose they triangulate
  bool motion = true;     // the direction of travel (only with tracking)
  FacingWeights weights;
  std::filesystem::path cascades;  // folder of the face cascades; empty: defaultFaceCascadeFolder()
  // Motion: the track's position this many seconds before and after a frame-set (at most)
  // gives its velocity there.
  double motionWindowSeconds = 1.0;
  bool any() const { return faces || keypoints || motion; }
  bool operator==(const FacingOptions&) const = default;
};

// `none`, `all`, or a comma-separated list of faces, keypoints, motion; Error naming `field`.
FacingOptions facingOptionsFromName(std::string_view cues, const std::string& field = "facing");
// The cues as facingOptionsFromName reads them: "none", "all" or e.g. "faces,keypoints".
std::string facingCuesName(const FacingOptions& options);

// Left and right of a fused person exchanged as a whole (its facing, if decided, reversed).
void swapPersonSides(FusedPersonRecord& person);

// The per-frame-set part of a run's facing: the face detector loaded once (when faces are asked
// for and the cascades can be loaded; otherwise why not, in `unavailable`).
class FrameSetFacing {
public:
  // Throws Error when `required` cues cannot be used (faces asked for by name without the
  // plugin or the cascades).
  explicit FrameSetFacing(const FacingOptions& options, bool facesRequired = false);
  ~FrameSetFacing();
  FrameSetFacing(FrameSetFacing&&) noexcept;

  const FacingOptions& options() const { return options_; }
  bool findsFaces() const { return faces_ != nullptr; }
  // Why a cue asked for does not run ("faces: ..."); empty when all do.
  const std::string& unavailable() const { return unavailable_; }

  // Every person of `record` (fused from `candidates`, one list per camera; `images` one per
  // camera, empty where not loaded): evidence, decision, swap. `up`: the world's, else each
  // person's body axis.
  void decide(FrameSetFusionRecord& record, const Rig& rig, const std::vector<std::string>& cameras,
              const std::vector<ViewCandidates>& candidates, const std::vector<cv::Mat>& images,
              const std::optional<Eigen::Vector3d>& up) const;
  // The same, loading the frame-set's images when faces are looked for (a view whose image is
  // missing or unreadable gives no face evidence).
  void decide(FrameSetFusionRecord& record, const Dataset& dataset, const FrameSet& frameset,
              const std::vector<ViewCandidates>& candidates, const std::optional<Eigen::Vector3d>& up) const;

private:
  // The faces found in one view, per person of `record`: each face found in anybody's head
  // region goes to the person whose expected face it lies nearest to.
  std::vector<std::vector<FaceDetection>> facesOfPeople(const FrameSetFusionRecord& record, std::size_t view,
                                                        const cv::Mat& image) const;
  FacingOptions options_;
  std::unique_ptr<FaceDetector> faces_;
  std::string unavailable_;
};

// As recorded in results ("facing"): the cues, the weights, and what could not run.
Json facingOptionsToJson(const FacingOptions& options, const std::string& unavailable = {});

}  // namespace mvreid
