#pragma once
// The resource limits of mvreid, in one place (the README's "Limits" lists them). Each is checked
// before anything is decoded or allocated, so a hostile or broken file fails with a message that
// names the file and the dimension instead of growing memory without end.

#include <cstddef>
#include <cstdint>

namespace mvreid {

// Images (JPEG, PNG, BMP, TIFF, PNM, WebP): each side and the pixel count, as the header
// declares them, and the file itself. 8192 x 8192 decodes to 192 MB of 8-bit colour.
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{8192} * 8192;
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;

// Text files read whole (JSON, YAML, XML calibrations, CSV): a parsed JSON document takes up to
// about ten times its text in memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;

// One ROS bag message (an image or a CameraInfo), and one chunk of messages, as the bag declares
// them (librosbag holds a whole chunk in memory).
inline constexpr std::size_t kMaxBagMessageBytes = std::size_t{256} << 20;
inline constexpr std::size_t kMaxBagChunkBytes = std::size_t{512} << 20;

// Pose candidates per person and view that fusion combines (fuse --k): MRE searches up to k^n
// tuples per person, and the simulated detector makes k candidates per view.
inline constexpr int kMaxFusionCandidates = 100;
// Detections per view the parts detector hands to grouping (fuse --candidates).
inline constexpr int kMaxDetectionsPerView = 10000;

// Cells of one colour histogram (reid --bins): bins^3 for RGB and HSV (at most 16 bins), bins^2
// for rg (at most 64); one histogram per joint, view and observation is kept in memory.
inline constexpr int kMaxHistogramCells = 4096;

}  // namespace mvreid
