#pragma once
// People laid out in the pixels of a view, for tests whose distances are known in closed form: a
// standing figure and its annotation.

#include <string>

#include "dataset/annotations.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid::test {

// A figure with its head at (x, y): every joint 20 px below the one before and 0, 3 or 6 px to the
// right, so it is 260 px tall and 6 px wide.
inline Skeleton2D standingFigure(double x, double y) {
  Skeleton2D s;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j) {
    s.joints[j] = Eigen::Vector2d(x + 3.0 * static_cast<double>(j % 3), y + 20.0 * static_cast<double>(j));
    s.valid[j] = true;
  }
  return s;
}

// `s` as the annotation of `person` in one view, its valid joints marked visible.
inline PersonAnnotation annotationOf(int frameset, const std::string& camera, const std::string& person, const Skeleton2D& s) {
  PersonAnnotation a;
  a.frameset = frameset;
  a.camera = camera;
  a.person = person;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kJointCount); ++j)
    if (s.valid[j]) a.joints[j] = {s.joints[j].x(), s.joints[j].y(), Visibility::Visible};
  return a;
}

}  // namespace mvreid::test
