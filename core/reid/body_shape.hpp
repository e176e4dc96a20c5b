#pragma once
// The body around a fused 3D skeleton, as capsules (a segment with a radius) along its bones plus
// the filled quad of the shoulders and hips, projected into a view: which pixels each person's
// body covers there, and which person is nearest the camera at each pixel. From it come the
// body-shaped mask of a person, the joints hidden by somebody else, and (body_part_regions.hpp)
// the part of the body each joint is described by.

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/camera.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

struct BodyShapeOptions {
  // Radii around the bones (metres) for an adult of average build, all multiplied by `scale`: a
  // generous shape absorbs the skeleton's errors of a few centimetres, the foreground mask then
  // trims it to the person's pixels.
  double headRadius = 0.11;      // around head top to neck
  double torsoRadius = 0.08;     // around the edges of the shoulder-hip quad (the quad is filled)
  double upperArmRadius = 0.06;
  double forearmRadius = 0.05;
  double thighRadius = 0.09;
  double shankRadius = 0.07;
  double handLength = 0.12;      // beyond the wrist, along the forearm
  double footLength = 0.12;      // beyond the ankle, along the shank (the shoe)
  double scale = 1.3;
};

// Throws Error naming the field for a radius or length that is negative or not finite, or a
// scale outside (0, 5] (named by its CLI option, --body-scale).
void checkBodyShapeOptions(const BodyShapeOptions& options);

struct BodyCapsule {
  Eigen::Vector3d a, b;  // world, metres
  double radius = 0.0;   // metres, scale applied
  // The joints at a and b: a bone's half next to a joint is that joint's part of the body. A hand
  // or a shoe (past the wrist or ankle) is all the end joint's: jointB = jointA.
  int jointA = -1, jointB = -1;
};

// The capsules of one skeleton; bones with an invalid end are left out.
std::vector<BodyCapsule> bodyCapsules(const Skeleton3D& skeleton, const BodyShapeOptions& options = {});

// Everybody's bodies in one view.
struct BodiesInView {
  cv::Mat owner;  // CV_16S, image size: index of the person nearest the camera at the pixel, -1 none
  cv::Mat depth;  // CV_32F, image size: that person's depth there (metres along the optical axis)

  // Whether the point (depth along the optical axis) of `person` at `pixel` is hidden by another
  // person's body there. Pixels outside the image are not hidden.
  bool hiddenByOther(int person, const Eigen::Vector2d& pixel, double depth) const;
  // 8-bit mask (255 = the person's body is the nearest there).
  cv::Mat visibleMask(int person) const;
};

// Renders every skeleton's body into the camera's image (distortion applied to the capsules'
// ends, a capsule's depth taken as the nearer of its ends, the quad's as its mean).
BodiesInView renderBodies(const Camera& camera, const std::vector<Skeleton3D>& skeletons,
                          const BodyShapeOptions& options = {});

}  // namespace mvreid
