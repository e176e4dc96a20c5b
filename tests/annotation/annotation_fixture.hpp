#pragma once
// A dataset in memory for the annotation tests: four calibrated cameras on a circle (the
// geometry tests' rig, with lens distortion), three frame-sets, persons A and B, and a
// standing skeleton in 3D whose projections are the marks a careful annotator would place.

#include <optional>
#include <string>

#include "dataset/dataset.hpp"
#include "geometry/projection.hpp"
#include "geometry/rig_fixture.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid::test {

inline Dataset annotationDataset(int framesets = 3) {
  Dataset d;
  d.name = "annotation test";
  d.rig = circleRig(4);
  d.cameras = d.rig.ids();
  for (int i = 0; i < framesets; ++i) {
    FrameSet f;
    f.index = 10 + i;  // indices are not positions
    f.timestamp = 0.5 * i;
    for (const std::string& c : d.cameras) f.images[c] = c + "_" + std::to_string(i) + ".jpg";
    d.framesets.push_back(f);
  }
  d.persons = {{"A", "", ""}, {"B", "", ""}};
  return d;
}

// A person 1.75 m tall standing at (x, y) on the floor z = 0, facing +y.
inline Skeleton3D standingSkeleton(double x = 0.1, double y = -0.2) {
  static const double joints[kJointCount][3] = {
      {0.0, 0.0, 1.75},   {0.0, 0.0, 1.52},   {-0.19, 0.0, 1.45}, {-0.24, 0.05, 1.17}, {-0.26, 0.12, 0.92},
      {0.19, 0.0, 1.45},  {0.25, 0.03, 1.17}, {0.28, 0.08, 0.93}, {-0.11, 0.0, 0.95},  {-0.12, 0.04, 0.52},
      {-0.12, 0.0, 0.08}, {0.11, 0.0, 0.95},  {0.13, -0.03, 0.52}, {0.13, 0.0, 0.08}};
  Skeleton3D s;
  for (int j = 0; j < kJointCount; ++j) {
    s.joints[static_cast<std::size_t>(j)] = Eigen::Vector3d(x + joints[j][0], y + joints[j][1], joints[j][2]);
    s.valid[static_cast<std::size_t>(j)] = true;
  }
  return s;
}

// Where joint `joint` of `s` appears in camera `c`.
inline Eigen::Vector2d seen(const Rig& rig, std::size_t c, const Skeleton3D& s, int joint) {
  return *projectPoint(rig.cameras[c], s.joints[static_cast<std::size_t>(joint)]);
}

}  // namespace mvreid::test
