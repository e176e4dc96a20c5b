#pragma once
// Paints the synthetic demo's people into a camera's view: every body as shaded primitives
// (tapered limbs, a torso with the trousers over the pelvis, a head with hair and a face when it
// faces the camera), drawn farthest first (painter's algorithm), with a label image saying
// which primitive ended on top of every pixel, from which the ground truth's visibility follows.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/camera.hpp"
#include "synthetic/demo_people.hpp"
#include "synthetic/walking_body.hpp"

namespace mvreid::synthetic {

// One drawable piece of a person, with the joints it contains.
struct Primitive {
  enum Kind { Limb, Torso, Head } kind = Limb;
  int person = 0;                       // index in the demo's people
  std::vector<Eigen::Vector3d> points;  // Limb: 2 ends; Torso: corners; Head: centre
  double r0 = 0, r1 = 0;                // metres: limb end radii, head radius
  cv::Vec3d colour, colour2;            // Torso: shirt, trousers; Head: hair, skin
  std::vector<int> joints;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
};

std::vector<Primitive> bodyPrimitives(const PersonSpec& person, const Body& body, int index);

struct PaintedView {
  cv::Mat image;   // CV_8UC3, the background with the people over it
  cv::Mat labels;  // CV_16U: 1 + the index of the primitive on top, 0 where the room shows
};

PaintedView paintPrimitives(const Camera& camera, const std::vector<Primitive>& primitives, const cv::Mat& background);

}  // namespace mvreid::synthetic
