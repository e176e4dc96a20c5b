#pragma once
// Identity labels located in 3D. Identity labels are annotations (per frame-set, camera and
// person, a few joints or a whole skeleton); each labelled person is located by triangulating
// every joint labelled in two or more views. (Which labelled person a fused skeleton is, is
// fusion/fused_person_identity.hpp's rule, in the views.)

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

}  // namespace mvreid
