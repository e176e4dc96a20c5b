#include "annotation/annotation_progress.hpp"

#include <set>
#include <string>

namespace mvreid {

std::map<int, FrameSetProgress> annotationProgress(const Dataset& dataset, const Annotations& annotations) {
  struct Seen {
    std::set<std::string> views, persons;
    int joints = 0;
  };
  std::map<int, Seen> seen;
  for (const PersonAnnotation& item : annotations.items) {
    if (!dataset.cameraIndex(item.camera)) continue;
    Seen& s = seen[item.frameset];
    s.views.insert(item.camera);
    s.persons.insert(item.person);
    for (const JointAnnotation& j : item.joints) s.joints += j.labelled();
  }
  std::map<int, FrameSetProgress> out;
  const int views = static_cast<int>(dataset.cameras.size());
  for (const FrameSet& f : dataset.framesets) {
    FrameSetProgress& p = out[f.index];
    p.views = views;
    const auto it = seen.find(f.index);
    if (it == seen.end()) continue;
    p.annotatedViews = static_cast<int>(it->second.views.size());
    p.persons = static_cast<int>(it->second.persons.size());
    p.joints = it->second.joints;
    p.expectedJoints = p.persons * views * kJointCount;
  }
  return out;
}

FrameSetProgress frameSetProgress(const Dataset& dataset, const Annotations& annotations, int frameset) {
  Annotations one;
  for (const PersonAnnotation& item : annotations.items)
    if (item.frameset == frameset) one.items.push_back(item);
  const auto all = annotationProgress(dataset, one);
  const auto it = all.find(frameset);
  return it == all.end() ? FrameSetProgress{} : it->second;
}

}  // namespace mvreid
