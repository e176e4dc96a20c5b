#pragma once
// The synthetic demo's people: who they are (height, clothing, skin, hair, shoes, as the
// re-identification descriptors see them) and the oval each one walks.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace mvreid::synthetic {

inline constexpr int kMaxDemoPeople = 16;
// Up to this many people each walk an oval in their own quarter of the room (the classic demo);
// a larger crowd walks two concentric ovals round the middle of the room.
inline constexpr int kQuarterPeople = 4;

struct PersonSpec {
  std::string id, name;
  double height;                                 // metres
  cv::Vec3d shirt, trousers, skin, hair, shoes;  // BGR
  bool longSleeves;
  Eigen::Vector2d centre;  // of the elliptic path
  double a, b;             // its radii
  double direction;        // +1 anticlockwise, -1 clockwise
  double speed;            // metres per second (mean)
  int ring = -1;           // crowds: 0 the outer oval, 1 the inner one; -1 an oval of its own
};

// The first `count` people (at most kMaxDemoPeople): the classic demo's four first, in their
// quarters when there are no more than four, on the crowd's ovals otherwise.
std::vector<PersonSpec> demoPeople(int count);

}  // namespace mvreid::synthetic
