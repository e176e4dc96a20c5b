#include "dataset/synchronisation.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "util/error.hpp"

namespace mvreid {

namespace {
std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

SyncResult synchroniseStreams(const std::vector<CameraStream>& input, const SyncOptions& options) {
  if (input.empty()) throw Error("", "", "streams", "no camera streams to synchronise");
  if (!(options.tolerance >= 0)) throw Error("", "", "tolerance", "must be >= 0 seconds");
  if (!std::isfinite(options.targetRate)) throw Error("", "", "rate", "expected a finite number of frame-sets per second");
  std::vector<CameraStream> streams = input;
  std::set<std::string> ids;
  for (CameraStream& s : streams) {
    const std::string item = "camera \"" + s.camera + "\"";
    if (s.camera.empty()) throw Error("", "", "camera", "empty camera id");
    if (!ids.insert(s.camera).second) throw Error("", item, "camera", "stream listed twice");
    if (s.frames.empty()) throw Error("", item, "frames", "no frames");
    std::stable_sort(s.frames.begin(), s.frames.end(),
                     [](const TimedImage& a, const TimedImage& b) { return a.timestamp < b.timestamp; });
    for (std::size_t i = 0; i < s.frames.size(); ++i) {
      if (!std::isfinite(s.frames[i].timestamp))
        throw Error("", item, s.frames[i].image, "timestamp is not finite");
      if (i > 0 && s.frames[i].timestamp == s.frames[i - 1].timestamp)
        throw Error("", item, s.frames[i].image,
                    "duplicate timestamp " + fmt(s.frames[i].timestamp) + " s (also " + s.frames[i - 1].image + ")");
    }
  }
  std::size_t ref = 0;
  if (!options.reference.empty()) {
    auto it = std::find_if(streams.begin(), streams.end(),
                           [&](const CameraStream& s) { return s.camera == options.reference; });
    if (it == streams.end()) throw Error("", "", "reference", "no stream for camera \"" + options.reference + "\"");
    ref = static_cast<std::size_t>(it - streams.begin());
  }

  SyncResult result;
  result.referenceFrames = streams[ref].frames.size();
  const double period = options.targetRate > 0 ? 1.0 / options.targetRate : 0.0;
  bool haveKept = false;
  double lastKept = 0.0;
  double bestSpreadSeen = -1.0;
  for (const TimedImage& rf : streams[ref].frames) {
    FrameSet set;
    set.timestamp = rf.timestamp;
    double lo = rf.timestamp, hi = rf.timestamp;
    for (std::size_t c = 0; c < streams.size(); ++c) {
      const auto& frames = streams[c].frames;
      if (c == ref) {
        set.images[streams[c].camera] = rf.image;
        continue;
      }
      // Nearest frame by binary search in the sorted stream.
      auto it = std::lower_bound(frames.begin(), frames.end(), rf.timestamp,
                                 [](const TimedImage& f, double t) { return f.timestamp < t; });
      const TimedImage* best = nullptr;
      if (it != frames.end()) best = &*it;
      if (it != frames.begin()) {
        const TimedImage* before = &*(it - 1);
        if (!best || rf.timestamp - before->timestamp <= best->timestamp - rf.timestamp) best = before;
      }
      set.images[streams[c].camera] = best->image;
      lo = std::min(lo, best->timestamp);
      hi = std::max(hi, best->timestamp);
    }
    const double spread = hi - lo;
    if (bestSpreadSeen < 0 || spread < bestSpreadSeen) bestSpreadSeen = spread;
    if (spread > options.tolerance) {
      ++result.droppedSpread;
      continue;
    }
    // Small slack so a nominal 2/s stream keeps every other frame despite jitter in the stamps.
    if (haveKept && period > 0 && rf.timestamp - lastKept < period * 0.999 - 1e-9) {
      ++result.droppedRate;
      continue;
    }
    haveKept = true;
    lastKept = rf.timestamp;
    set.index = static_cast<int>(result.framesets.size());
    result.framesets.push_back(std::move(set));
  }
  if (result.framesets.empty())
    throw Error("", "", "timestamps",
                "unsynchronisable: no frame of reference camera \"" + streams[ref].camera +
                    "\" has a frame of every other camera within the tolerance of " + fmt(options.tolerance) +
                    " s (the closest set spans " + fmt(bestSpreadSeen) + " s)");
  return result;
}

}  // namespace mvreid
