#include "fusion/fused_person_identity.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "skeleton/skeleton_distance.hpp"

namespace mvreid {

namespace {

// The fused person's reprojection in the view of each of `annotations` the results have, with it.
std::vector<std::pair<const Skeleton2D*, const PersonAnnotation*>> comparedViews(
    const FusedPersonRecord& fused, const std::vector<std::string>& cameras,
    const std::vector<const PersonAnnotation*>& annotations) {
  std::vector<std::pair<const Skeleton2D*, const PersonAnnotation*>> out;
  for (const PersonAnnotation* a : annotations) {
    const auto view = std::find(cameras.begin(), cameras.end(), a->camera);
    const auto v = static_cast<std::size_t>(view - cameras.begin());
    if (view != cameras.end() && v < fused.pose.reprojected.size()) out.emplace_back(&fused.pose.reprojected[v], a);
  }
  return out;
}

// The fused person's size in the views of `annotations`: per view the longer side of the box
// around its valid reprojected joints, averaged (0 without any).
double sizeInViewsPx(const FusedPersonRecord& fused, const std::vector<std::string>& cameras,
                     const std::vector<const PersonAnnotation*>& annotations) {
  double sum = 0.0;
  int views = 0;
  for (const auto& [estimate, annotation] : comparedViews(fused, cameras, annotations)) {
    Eigen::AlignedBox2d box;
    for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j)
      if (estimate->valid[j]) box.extend(estimate->joints[j]);
    if (box.isEmpty()) continue;
    sum += box.sizes().maxCoeff();
    ++views;
  }
  return views ? sum / views : 0.0;
}

// The person most of the fused person's views recorded as the source of their detections (the
// first by name on a tie), or "".
std::string recordedPerson(const FusedPersonRecord& fused) {
  std::map<std::string, int> votes;
  for (const std::string& s : fused.sourcePerson)
    if (!s.empty()) ++votes[s];
  std::string out;
  int most = 0;
  for (const auto& [name, n] : votes)
    if (n > most) out = name, most = n;
  return out;
}

}  // namespace

double annotationDistancePx(const FusedPersonRecord& fused, const std::vector<std::string>& cameras,
                            const std::vector<const PersonAnnotation*>& annotations) {
  // However the skeleton faces: each left/right pair of joints in its nearer pairing, so a
  // mirrored skeleton is still its person.
  SkeletonDistance d;
  for (const auto& [estimate, a] : comparedViews(fused, cameras, annotations)) d.add(compareSkeletons(*estimate, a->skeleton()));
  return d.sideFree();
}

std::vector<IdentifiedPerson> identifyFusedPeople(const FrameSetFusionRecord& frameset,
                                                  const std::vector<std::string>& cameras,
                                                  const Annotations* annotations,
                                                  const FusedIdentityOptions& options) {
  std::map<std::string, std::vector<const PersonAnnotation*>> annotated;  // by person, in name order
  if (annotations)
    for (const PersonAnnotation& a : annotations->items)
      if (a.frameset == frameset.frameset && !a.person.empty()) annotated[a.person].push_back(&a);
  std::vector<IdentifiedPerson> pairs;
  for (std::size_t i = 0; i < frameset.people.size(); ++i)
    for (const auto& [person, views] : annotated) {
      const double d = annotationDistancePx(frameset.people[i], cameras, views);
      if (d < options.maxDistance * sizeInViewsPx(frameset.people[i], cameras, views)) pairs.push_back({i, person, d});
    }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const IdentifiedPerson& a, const IdentifiedPerson& b) { return a.distancePx < b.distancePx; });
  std::vector<IdentifiedPerson> out;
  std::vector<bool> identified(frameset.people.size(), false);
  std::set<std::string> claimed;
  for (IdentifiedPerson& p : pairs) {
    if (identified[p.fused] || claimed.count(p.person)) continue;
    identified[p.fused] = true;
    claimed.insert(p.person);
    out.push_back(std::move(p));
  }
  // Where the annotations say who is where, they decide; the detections' record only elsewhere.
  std::set<std::string> taken;
  for (const auto& [person, views] : annotated) taken.insert(person);
  for (std::size_t i = 0; i < frameset.people.size(); ++i) {
    if (identified[i]) continue;
    std::string person = recordedPerson(frameset.people[i]);
    if (person.empty() || taken.count(person)) continue;
    taken.insert(person);
    out.push_back({i, std::move(person), std::numeric_limits<double>::infinity()});
  }
  return out;
}

std::vector<std::string> fusedPersonIdentities(const FrameSetFusionRecord& frameset,
                                               const std::vector<std::string>& cameras,
                                               const Annotations* annotations,
                                               const FusedIdentityOptions& options) {
  std::vector<std::string> out(frameset.people.size());
  for (IdentifiedPerson& p : identifyFusedPeople(frameset, cameras, annotations, options))
    out[p.fused] = std::move(p.person);
  return out;
}

}  // namespace mvreid
