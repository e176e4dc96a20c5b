#include "annotation/joint_proposals.hpp"

#include <algorithm>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"

namespace mvreid {

namespace {

// The marks of one joint of a person in one frame-set, one per view at most.
std::vector<Observation> marksOf(const Rig& rig, const Annotations& a, int frameset, const std::string& person, int joint) {
  std::vector<Observation> marks;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const PersonAnnotation* p = findAnnotation(a, frameset, rig.cameras[c].id, person);
    if (!p) continue;
    const JointAnnotation& j = p->joints[static_cast<std::size_t>(joint)];
    if (j.labelled()) marks.push_back(Observation{c, Eigen::Vector2d(j.x, j.y), 1.0});
  }
  return marks;
}

}  // namespace

std::vector<JointProposal> proposeJoints(const Rig& rig, const Annotations& a, int frameset, const std::string& person,
                                         const ProposalOptions& options) {
  std::vector<JointProposal> out;
  if (person.empty()) return out;
  for (int joint = 0; joint < kJointCount; ++joint) {
    const std::vector<Observation> here = marksOf(rig, a, frameset, person, joint);
    std::vector<Observation> source = here;
    int from = frameset;
    if (here.size() < 2 && options.carryFrom) {
      source = marksOf(rig, a, *options.carryFrom, person, joint);
      from = *options.carryFrom;
    }
    if (source.size() < 2) continue;
    const TriangulatedPoint point = triangulate(rig, source);
    if (!point) continue;
    const double error = point.meanReprojectionErrorPx();
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      const bool marked = std::any_of(here.begin(), here.end(), [c](const Observation& o) { return o.camera == c; });
      if (marked || (options.skipView && options.skipView(c))) continue;
      const auto pixel = projectPoint(rig.cameras[c], *point.point);
      if (!pixel || !insideImage(rig.cameras[c], pixel->x(), pixel->y())) continue;
      out.push_back(JointProposal{c, joint, *pixel, error, static_cast<int>(source.size()), from, error > options.warningPx});
    }
  }
  return out;
}

}  // namespace mvreid
