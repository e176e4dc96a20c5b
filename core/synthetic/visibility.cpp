#include "synthetic/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/projection.hpp"

namespace mvreid::synthetic {

std::vector<PersonAnnotation> annotateView(const Camera& cam, int frameset, const std::vector<std::string>& people,
                                           const std::vector<Skeleton3D>& skeletons,
                                           const std::vector<Primitive>& prims, const cv::Mat& labels) {
  std::vector<PersonAnnotation> out;
  for (std::size_t i = 0; i < people.size(); ++i) {
    const Skeleton3D& s3 = skeletons[i];
    PersonAnnotation ann;
    ann.frameset = frameset;
    ann.camera = cam.id;
    ann.person = people[i];
    bool any = false;
    for (int j = 0; j < kJointCount; ++j) {
      const auto px = projectPoint(cam, s3.joints[j]);
      if (!px) continue;
      JointAnnotation& ja = ann.joints[j];
      ja.x = px->x();
      ja.y = px->y();
      const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
      if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) continue;  // outside: unlabelled
      const int label = labels.at<std::uint16_t>(v, u);
      bool visible = label == 0;
      if (label > 0) {
        const Primitive& top = prims[static_cast<std::size_t>(label - 1)];
        visible = top.person == static_cast<int>(i) &&
                  std::find(top.joints.begin(), top.joints.end(), j) != top.joints.end();
      }
      ja.visibility = visible ? Visibility::Visible : Visibility::Occluded;
      any = true;
    }
    if (any) out.push_back(std::move(ann));
  }
  return out;
}

}  // namespace mvreid::synthetic
