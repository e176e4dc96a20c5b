#pragma once
// Signatures from the person, not the background: how the observations of fused people are
// sampled. With the 3D skeletons of a fusion run, each person's body is projected into every view
// (body_shape.hpp), intersected with the foreground against the rig's empty scene
// (background_model.hpp) and with what no other person hides; every joint is described by its own
// part of that body (body_part_regions.hpp), and joints hidden by somebody else are left out. The
// method's original sampling (a square at each reprojected joint, §3.1) stays available, for
// comparison and for skeletons without 3D.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "fusion/fusion_result.hpp"
#include "reid/background_model.hpp"
#include "reid/body_shape.hpp"
#include "reid/identity_labels.hpp"
#include "reid/person_observation.hpp"
#include "util/progress.hpp"

namespace mvreid {

enum class PatchPlacement {
  JointSquares,  // a square at each reprojected joint, its side a fraction of the 2D height (§3.1)
  BodyParts,     // each joint's part of the projected 3D body (body_part_regions.hpp)
};
std::string_view patchPlacementName(PatchPlacement placement);  // "squares", "body"
std::optional<PatchPlacement> parsePatchPlacement(std::string_view name);

enum class BackgroundSource {
  None,    // no background: the body shape alone bounds the person
  Median,  // the median of the recording's frame-sets per camera (a static rig)
  Folder,  // given empty-scene images, <camera>.png or .jpg in a folder
};

struct PersonSamplingOptions {
  PatchPlacement placement = PatchPlacement::BodyParts;
  // JointSquares only: keep only the person's pixels of each square (the masks BodyParts uses).
  bool maskSquares = false;
  BackgroundSource background = BackgroundSource::Median;
  std::filesystem::path backgroundFolder;  // BackgroundSource::Folder
  int backgroundFrames = 25;               // BackgroundSource::Median: frame-sets used at most
  ForegroundOptions foreground;
  BodyShapeOptions body;
  // Joints hidden by another person's body in a view are not described in that view.
  bool leaveOutOccluded = true;
  // A joint's part of the body with fewer visible pixels than this is not described.
  int minJointPixels = 25;

  // Whether person masks are used at all (BodyParts, or masked squares).
  bool masks() const { return placement == PatchPlacement::BodyParts || maskSquares; }
};

// Throws Error naming the option (background_frames, foreground_threshold, body_scale,
// min_joint_pixels, background) of a value no run can use.
void checkPersonSamplingOptions(const PersonSamplingOptions& options);

// The background the options ask for (an empty model for None). A median leaves out the pixels
// of `people` (fused results of the dataset, may be null): their bodies, drawn twice as wide.
BackgroundModel loadBackground(const Dataset& dataset, const PersonSamplingOptions& options,
                               const FusionResults* people = nullptr, const Progress& progress = {});

struct FusedObservations {
  std::vector<PersonObservation> observations;  // (frame-set, person) order, views in camera order
  int unidentified = 0;                         // fused people without identity (skipped)
  std::string background;                       // BackgroundModel::source, empty without
};

// One observation per identified fused person and frame-set (fusion/fused_person_identity.hpp:
// by position against `annotations`, which may be null, else as the results record it), sampled
// as the options say; every fused person (identified or not) hides what is behind it. Reports per frame-set and honours cancel.
FusedObservations observationsFromFusion(const Dataset& dataset, const FusionResults& results,
                                         const Annotations* annotations, const PersonSamplingOptions& options,
                                         const Progress& progress = {});

}  // namespace mvreid
