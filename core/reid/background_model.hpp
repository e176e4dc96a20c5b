#pragma once
// The empty scene of a static rig, per camera, and the foreground of an image against it: the
// pixels where a person (or anything that moved) is. Re-identification describes a person with
// these pixels only, so a patch that reaches past the body samples nothing of the floor or walls.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.hpp"
#include "util/progress.hpp"

namespace mvreid {

struct BackgroundModel {
  std::vector<cv::Mat> images;  // per dataset camera (Dataset::cameras order), BGR; empty = none
  std::string source;           // how it was made, e.g. "median of 5 frame-sets"
  const cv::Mat& image(std::size_t camera) const;  // empty Mat when there is none
};

// Per pixel and channel, the median of the images (all of one size and type CV_8UC3); for an
// even count the lower of the two middle values. With `exclude` (one 8-bit mask per image, or
// empty ones) a pixel's median leaves out the images whose mask is set there, unless every image
// is excluded there. Throws Error when the images or masks differ in size or type, or there is
// no image.
cv::Mat medianImage(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& exclude = {});

// Pixels known to show a person in a frame-set's image of a camera (8-bit, image size, or empty):
// a median leaves them out, so a person who stands still over several frame-sets stays out of the
// background as long as one frame-set sees the place empty.
using OccupiedPixels = std::function<cv::Mat(const FrameSet& frameset, std::size_t camera)>;

// The median of up to `maxFrames` frame-sets spread evenly over the recording, per camera: people
// who move between them vanish. Needs at least 3 frame-sets (throws Error naming the dataset
// otherwise: with 2 the median is one of the frames). Reports (camera, cameras) and honours cancel.
BackgroundModel medianBackground(const Dataset& dataset, int maxFrames = 25, const Progress& progress = {},
                                 const OccupiedPixels& occupied = {});

// Empty-scene images, one per camera, in `folder` named after the camera (<camera>.png or .jpg).
// Throws Error naming the folder and the camera for a missing image or one of another size than
// the calibrated camera.
BackgroundModel backgroundFromFolder(const Dataset& dataset, const std::filesystem::path& folder);

struct ForegroundOptions {
  // A pixel is foreground when |B - B'| + |G - G'| + |R - R'| against the background, averaged
  // over 5 x 5 pixels, exceeds this: JPEG noise and the small exposure changes between frames of
  // a recording stay well below it, clothes against a plain studio well above.
  double threshold = 40.0;
};

// 8-bit mask (255 = foreground) of an image against its background (same size, BGR), opened with a
// 3 x 3 square to drop isolated pixels.
cv::Mat foregroundMask(const cv::Mat& image, const cv::Mat& background, const ForegroundOptions& options = {});

}  // namespace mvreid
