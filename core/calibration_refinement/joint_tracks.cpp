#include "calibration_refinement/joint_tracks.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "util/error.hpp"

namespace mvreid {
namespace {

bool selected(const std::vector<int>& framesets, int index) {
  return framesets.empty() || std::find(framesets.begin(), framesets.end(), index) != framesets.end();
}

using PersonJoints = PerJoint<std::optional<Eigen::Vector3d>>;

std::map<std::pair<int, int>, PersonJoints> triangulatePeople(const Rig& rig, const std::vector<JointTrack>& tracks) {
  std::map<std::pair<int, int>, PersonJoints> out;
  TriangulationOptions to;
  to.weighted = true;
  for (const JointTrack& t : tracks) {
    const TriangulatedPoint p = triangulate(rig, t.views, to);
    if (p) out[{t.frameset, t.person}][static_cast<std::size_t>(t.joint)] = *p.point;
  }
  return out;
}

}  // namespace

std::vector<double> peopleHeights(const Rig& rig, const std::vector<JointTrack>& tracks) {
  std::vector<double> out;
  auto J = [](Joint j) { return static_cast<std::size_t>(j); };
  for (const auto& [key, p] : triangulatePeople(rig, tracks)) {
    if (!p[J(Joint::Head)] || !p[J(Joint::Neck)] || !p[J(Joint::RightHip)] || !p[J(Joint::LeftHip)]) continue;
    std::vector<double> legs;
    for (const auto& [hip, knee, ankle] : {std::tuple{Joint::RightHip, Joint::RightKnee, Joint::RightAnkle},
                                           std::tuple{Joint::LeftHip, Joint::LeftKnee, Joint::LeftAnkle}})
      if (p[J(knee)] && p[J(ankle)])
        legs.push_back((*p[J(hip)] - *p[J(knee)]).norm() + (*p[J(knee)] - *p[J(ankle)]).norm());
    if (legs.empty()) continue;
    const Eigen::Vector3d midHip = 0.5 * (*p[J(Joint::RightHip)] + *p[J(Joint::LeftHip)]);
    double leg = 0;
    for (double l : legs) leg += l / static_cast<double>(legs.size());
    out.push_back((*p[J(Joint::Head)] - *p[J(Joint::Neck)]).norm() + (*p[J(Joint::Neck)] - midHip).norm() + leg);
  }
  return out;
}

std::vector<double> boneLengths(const Rig& rig, const std::vector<JointTrack>& tracks, int bone) {
  const auto [a, b] = skeletonBones().at(static_cast<std::size_t>(bone));
  std::vector<double> out;
  for (const auto& [key, p] : triangulatePeople(rig, tracks))
    if (p[static_cast<std::size_t>(a)] && p[static_cast<std::size_t>(b)])
      out.push_back((*p[static_cast<std::size_t>(a)] - *p[static_cast<std::size_t>(b)]).norm());
  return out;
}

std::vector<JointTrack> jointTracksFromResults(const FusionResults& results, const Rig& rig,
                                               const std::vector<int>& framesets, const std::string& file) {
  std::vector<std::size_t> cameraOf;
  for (const std::string& id : results.cameras) {
    const auto i = rig.indexOf(id);
    if (!i) throw Error(file, "camera \"" + id + "\"", "cameras", "is not in the calibration");
    cameraOf.push_back(*i);
  }
  std::vector<JointTrack> out;
  for (const FrameSetFusionRecord& fs : results.framesets) {
    if (!selected(framesets, fs.frameset)) continue;
    for (const FusedPersonRecord& p : fs.people) {
      if (p.filled) continue;
      for (int j = 0; j < kJointCount; ++j) {
        JointTrack t{fs.frameset, p.person, j, {}};
        for (std::size_t v = 0; v < p.pose.viewCount() && v < cameraOf.size(); ++v) {
          if (!p.pose.triangulates(v, j)) continue;
          const Skeleton2D& s = p.pose.observed[v];
          t.views.push_back({cameraOf[v], s.joints[static_cast<std::size_t>(j)], s.confidence[static_cast<std::size_t>(j)]});
        }
        if (t.views.size() >= 2) out.push_back(std::move(t));
      }
    }
  }
  return out;
}

std::vector<JointTrack> jointTracksFromAnnotations(const Annotations& annotations, const Rig& rig,
                                                   const std::vector<int>& framesets) {
  // (frame-set, person) in the order the annotations first name them.
  std::vector<std::pair<int, std::string>> people;
  std::set<std::pair<int, std::string>> seen;
  for (const PersonAnnotation& a : annotations.items)
    if (!a.person.empty() && selected(framesets, a.frameset) && seen.insert({a.frameset, a.person}).second)
      people.emplace_back(a.frameset, a.person);
  std::map<std::string, int> personIndex;
  std::vector<JointTrack> out;
  for (const auto& [frameset, person] : people) {
    const int index = personIndex.emplace(person, static_cast<int>(personIndex.size())).first->second;
    const auto views = annotationsOfPerson(annotations, frameset, person);
    for (int j = 0; j < kJointCount; ++j) {
      JointTrack t{frameset, index, j, {}};
      for (const PersonAnnotation* a : views) {
        const auto camera = rig.indexOf(a->camera);
        const JointAnnotation& ja = a->joints[static_cast<std::size_t>(j)];
        if (!camera || !ja.labelled()) continue;
        t.views.push_back({*camera, Eigen::Vector2d(ja.x, ja.y), 1.0});
      }
      if (t.views.size() >= 2) out.push_back(std::move(t));
    }
  }
  return out;
}

std::vector<int> observationsPerCamera(const std::vector<JointTrack>& tracks, std::size_t cameras) {
  std::vector<int> n(cameras, 0);
  for (const JointTrack& t : tracks)
    for (const Observation& o : t.views)
      if (o.camera < cameras) ++n[o.camera];
  return n;
}

}  // namespace mvreid
