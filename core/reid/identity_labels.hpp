#pragma once
// Which labelled person a fused skeleton is. Identity labels are annotations (per frame-set,
// camera and person, a few joints or a whole skeleton); each labelled person is located in 3D by
// triangulating every joint labelled in two or more views, and a fused person takes the label
// whose located joints lie nearest to its own. One rule for the CLI, the studio and the tests, so
// a label keeps meaning the same person whatever detector or fusion produced the skeletons.

#include <optional>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "geometry/camera.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

// A labelled person of one frame-set, located from its annotations.
struct LocatedPerson {
  int frameset = 0;
  std::string person;
  PerJoint<std::optional<Eigen::Vector3d>> joints{};  // triangulated joints (world), where labelled in >= 2 views
  int views = 0;                                      // views with at least one labelled joint
  bool located() const;                               // at least one joint triangulated
};

// Every identified person of every frame-set in the annotations, in (frame-set, person) order.
// Occluded joints (visibility 1) count: their position was marked. Cameras the rig does not have
// are ignored.
std::vector<LocatedPerson> locateAnnotatedPeople(const Annotations& annotations, const Rig& rig);

struct LabelMatchOptions {
  // A fused person is a labelled one when the mean distance between their joints (the joints
  // both have) is at most this (metres). People stand at least a shoulder's width apart.
  double maxDistance = 0.5;
};

// For each skeleton (one frame-set's fused people), the label it is, or an empty string: pairs are
// taken by increasing distance, one skeleton per label and one label per skeleton, so a second
// skeleton of one person (a duplicate upper body, say) stays unlabelled.
std::vector<std::string> matchLabels(const std::vector<Skeleton3D>& skeletons, const std::vector<LocatedPerson>& labels,
                                     const LabelMatchOptions& options = {});

}  // namespace mvreid
