#pragma once
// Synchronisation of independent camera streams into frame-sets, as in the method's recordings:
// each reference frame is matched to the nearest frame of every other camera, sets whose time
// spread exceeds a tolerance are dropped, and the result is subsampled to a target rate.

#include <string>
#include <vector>

#include "dataset/dataset.hpp"

namespace mvreid {

struct TimedImage {
  double timestamp = 0.0;  // seconds
  std::string image;       // path (relative to the dataset folder once imported)
};

struct CameraStream {
  std::string camera;
  std::vector<TimedImage> frames;  // any order; sorted internally
};

struct SyncOptions {
  std::string reference;   // camera id of the reference stream; empty = the first stream
  double tolerance = 0.05; // seconds: max(timestamp) - min(timestamp) within a set
  double targetRate = 2.0; // frame-sets per second; <= 0 keeps every matched set
};

struct SyncResult {
  std::vector<FrameSet> framesets;  // indices 0..n-1, timestamp = the reference frame's
  std::size_t referenceFrames = 0;  // frames of the reference stream
  std::size_t droppedSpread = 0;    // sets dropped for exceeding the tolerance
  std::size_t droppedRate = 0;      // sets dropped by subsampling
};

// Throws Error if a stream is empty, a camera repeats, a stream has duplicate timestamps, or no
// set survives the tolerance ("unsynchronisable").
SyncResult synchroniseStreams(const std::vector<CameraStream>& streams, const SyncOptions& options = {});

}  // namespace mvreid
