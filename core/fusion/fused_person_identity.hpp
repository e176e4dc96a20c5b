#pragma once
// Which annotated person a fused person is: the one rule for every caller (the observations of
// `mvreid reid` and of the Matching panel, pose evaluation, the studio's colours and pose-error
// marks), so a person keeps meaning the same whatever detector or fusion produced the skeleton.
//
// By position first: a fused person is the annotated person of its frame-set whose annotations
// its reprojections lie nearest to (annotationDistancePx), pairs taken by increasing distance, one
// fused person per annotated person and one annotated person per fused person, nearer than a
// fraction of the fused person's size in those views (so the rule reads the same on a 320x240
// demo and on HD recordings). Where no annotation claims a fused person, it is the person its
// detections came from in most views, where the fusion recorded it (the simulated detector does),
// that person has no annotation in the frame-set and no other fused person is that person
// already. Everybody else is nobody.

#include <limits>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "fusion/fusion_result.hpp"

namespace mvreid {

struct FusedIdentityOptions {
  // A fused person is an annotated one only when annotationDistancePx is below this fraction of
  // its size in the views compared (per view the longer side of the box around its reprojected
  // joints, averaged): half a person, the 80 px of a 170 px tall person that pose evaluation
  // allowed before.
  double maxDistance = 0.5;
};

// The mean distance (pixels) between a fused person's reprojections and one person's annotations
// in the same frame-set, over the views (`cameras`: the results' view order) and joints both
// have, each left/right pair of joints in its nearer pairing (skeleton/skeleton_distance.hpp: a
// skeleton facing backwards is still its person); infinity when they share none. `annotations`
// are that person's, one per camera at most.
double annotationDistancePx(const FusedPersonRecord& fused, const std::vector<std::string>& cameras,
                            const std::vector<const PersonAnnotation*>& annotations);

struct IdentifiedPerson {
  std::size_t fused = 0;  // index in the frame-set's people
  std::string person;     // the annotated (or recorded) person it is
  // annotationDistancePx to that person; infinity for a person known by its detections only.
  double distancePx = std::numeric_limits<double>::infinity();
};

// The identified fused people of one frame-set: by position, nearest first, then those known by
// their detections (in the order of the people). `annotations` may be null (detections only).
std::vector<IdentifiedPerson> identifyFusedPeople(const FrameSetFusionRecord& frameset,
                                                  const std::vector<std::string>& cameras,
                                                  const Annotations* annotations,
                                                  const FusedIdentityOptions& options = {});

// The same per fused person of the frame-set (its index): the person it is, or "" for nobody.
std::vector<std::string> fusedPersonIdentities(const FrameSetFusionRecord& frameset,
                                               const std::vector<std::string>& cameras,
                                               const Annotations* annotations,
                                               const FusedIdentityOptions& options = {});

}  // namespace mvreid
