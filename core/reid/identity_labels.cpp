#include "reid/identity_labels.hpp"

#include <algorithm>
#include <map>

#include "geometry/triangulation.hpp"

namespace mvreid {

bool LocatedPerson::located() const {
  return std::any_of(joints.begin(), joints.end(), [](const auto& j) { return j.has_value(); });
}

std::vector<LocatedPerson> locateAnnotatedPeople(const Annotations& annotations, const Rig& rig) {
  // (frame-set, person) -> per joint the observations, and the views seen.
  std::map<std::pair<int, std::string>, std::pair<PerJoint<std::vector<Observation>>, int>> grouped;
  for (const PersonAnnotation& a : annotations.items) {
    if (a.person.empty()) continue;
    const auto camera = rig.indexOf(a.camera);
    if (!camera) continue;
    auto& [observations, views] = grouped[{a.frameset, a.person}];
    bool any = false;
    for (int j = 0; j < kJointCount; ++j) {
      const JointAnnotation& joint = a.joints[static_cast<std::size_t>(j)];
      if (!joint.labelled()) continue;
      observations[static_cast<std::size_t>(j)].push_back({*camera, Eigen::Vector2d(joint.x, joint.y)});
      any = true;
    }
    views += any;
  }
  std::vector<LocatedPerson> out;
  for (const auto& [key, value] : grouped) {
    LocatedPerson p;
    p.frameset = key.first;
    p.person = key.second;
    p.views = value.second;
    for (int j = 0; j < kJointCount; ++j) {
      const auto& observations = value.first[static_cast<std::size_t>(j)];
      if (observations.size() < 2) continue;
      if (const TriangulatedPoint t = triangulate(rig, observations)) p.joints[static_cast<std::size_t>(j)] = *t.point;
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace mvreid
