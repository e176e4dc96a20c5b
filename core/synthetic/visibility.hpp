#pragma once
// The synthetic demo's 2D ground truth in one view: every joint projected through the camera
// (with its distortion), marked visible or occluded from what the painter left on top.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/annotations.hpp"
#include "geometry/camera.hpp"
#include "skeleton/skeleton.hpp"
#include "synthetic/body_painter.hpp"

namespace mvreid::synthetic {

// One annotation per person with a joint in front of the camera (`people[i]` is the id of
// `skeletons[i]`). A joint outside the image is unlabelled; inside it is visible when the pixel
// shows a primitive of that person containing the joint, or only the room (the joint is on its
// own outline), and occluded otherwise.
std::vector<PersonAnnotation> annotateView(const Camera& camera, int frameset, const std::vector<std::string>& people,
                                           const std::vector<Skeleton3D>& skeletons,
                                           const std::vector<Primitive>& primitives, const cv::Mat& labels);

}  // namespace mvreid::synthetic
