#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"
#include "util/image_file.hpp"
#include "util/limits.hpp"
#include "util/opencv_io_plugin.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

// The container of a video file by its first bytes: MP4/MOV (an ISO media box such as ftyp),
// AVI (RIFF....AVI ) or Matroska/WebM (EBML).
void checkVideoContainer(const fs::path& video) {
  std::ifstream in(video, std::ios::binary);
  unsigned char head[12] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  const auto is = [&](std::size_t at, const char* text) {
    const std::size_t n = std::strlen(text);
    return got >= at + n && std::memcmp(head + at, text, n) == 0;
  };
  if (got == 0) throw Error(video.string(), "", "", "is empty (0 bytes)");
  const bool isoMedia = is(4, "ftyp") || is(4, "moov") || is(4, "mdat") || is(4, "free") || is(4, "wide") || is(4, "skip");
  const bool avi = is(0, "RIFF") && is(8, "AVI ");
  const bool matroska = got >= 4 && head[0] == 0x1A && head[1] == 0x45 && head[2] == 0xDF && head[3] == 0xA3;
  if (isoMedia || avi || matroska) return;
  std::string what = "its first bytes are no MP4, MOV, AVI or Matroska header";
  if (got >= 8 && head[0] == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') what = "it holds a PNG image";
  if (got >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF) what = "it holds a JPEG image";
  throw Error(video.string(), "", "", "is not a video file (" + what + ")");
}

}  // namespace

Dataset importPose2Sim(const Pose2SimImportOptions& options, const fs::path& output, const Progress& progress) {
  const fs::path& src = options.source;
  std::error_code ec;
  if (!fs::is_directory(src, ec)) throw Error(src.string(), "", "", "Pose2Sim folder not found");
  if (options.every < 1) throw Error("", "", "every", "must be at least 1");
  if (options.maxFrames < 0) throw Error("", "", "max-frames", "must be >= 0");

  std::vector<fs::path> videos;
  if (fs::is_directory(src / "videos", ec))
    for (const auto& e : detail::listFolder(src / "videos")) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file(ec) && (ext == ".mp4" || ext == ".avi" || ext == ".mov" || ext == ".mkv" || ext == ".MP4"))
        videos.push_back(e.path());
    }
  if (videos.empty()) throw Error((src / "videos").string(), "", "", "no videos (.mp4, .avi, .mov, .mkv)");
  // FFmpeg opens a still image as a one-frame video: only video containers are taken.
  for (const fs::path& v : videos) checkVideoContainer(v);

  fs::path calibration;
  if (fs::is_directory(src / "calibration", ec))
    for (const auto& e : detail::listFolder(src / "calibration")) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file(ec) && name.size() > 8 && name.substr(name.size() - 8) == ".qca.txt") calibration = e.path();
    }
  if (calibration.empty()) throw Error((src / "calibration").string(), "", "", "no Qualisys calibration (*.qca.txt)");

  std::vector<std::string> cameras;
  for (const fs::path& v : videos) {
    cameras.push_back(v.stem().string());
    detail::checkCameraIds({cameras.back()}, v.string(), "file name");
  }
  Rig rig = detail::readRigForCameras(calibration, cameras, "qualisys");
  Json sizeNotes = Json::object();

  StagedFolder staged(output, {src});
  std::vector<CameraStream> streams;
  double fpsUsed = 0;
  // FFmpeg reports a damaged file on stderr on its own, beside our one message; keep it quiet
  // unless the user asked for its log.
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "0", 0);
  for (std::size_t c = 0; c < videos.size(); ++c) {
    OpenCvVideo capture(videos[c]);
    if (!capture.isOpened()) throw Error(videos[c].string(), "", "", "cannot open the video (truncated, or not a video file)");
    // The decoder allocates frames of the size the file declares: checked before the first one.
    const double width = capture.width(), height = capture.height();
    if (width > kMaxImageSide || height > kMaxImageSide || width * height > static_cast<double>(kMaxImagePixels))
      throw Error(videos[c].string(), "", "size",
                  "declares " + std::to_string(static_cast<long long>(width)) + "x" + std::to_string(static_cast<long long>(height)) +
                      " pixel frames, more than this program decodes (" + imageLimitText() + ")");
    const double listed = capture.frameCount();
    int decoded = 0;
    double fps = capture.fps();
    if (!(fps > 0) || !std::isfinite(fps)) throw Error(videos[c].string(), "", "fps", "the video reports no frame rate");
    fpsUsed = fps;
    CameraStream s;
    s.camera = cameras[c];
    cv::Mat frame;
    for (int i = 0;; ++i) {
      progress.throwIfCancelled();
      if (options.maxFrames > 0 && static_cast<int>(s.frames.size()) >= options.maxFrames) break;
      if (!capture.read(frame) || frame.empty()) break;
      ++decoded;
      if (i == 0) {
        // The calibration describes the cameras' full sensor (Qualisys fov 0..1087 x 0..1919),
        // while a video may have been cut before encoding: in the Pose2Sim demo cam01/cam02 are
        // 1080 wide (H.264 coded 1088 with an 8-column crop signalled at the right, i.e. the
        // encoder was given 1080-wide frames), cam03/cam04 the full 1088. The file cannot tell
        // where the 8 columns went; we keep the pixel grid (columns removed at the right/bottom,
        // the codec's convention), which is off by at most the size difference in x if they were
        // removed elsewhere (8 px here, under 1% of the width), and record it in dataset.json.
        // Larger differences are a wrong calibration.
        Camera& cam = rig.cameras[c];
        if (frame.cols != cam.width || frame.rows != cam.height) {
          if (std::abs(frame.cols - cam.width) > 16 || std::abs(frame.rows - cam.height) > 16)
            throw Error(videos[c].string(), "camera \"" + cameras[c] + "\"", "size",
                        "video frames are " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                            " but the calibration says " + std::to_string(cam.width) + "x" + std::to_string(cam.height));
          sizeNotes[cameras[c]] = "calibration " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                                  ", video " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                                  " (pixel grid kept: the missing columns/rows taken as cut at the right/bottom)";
          cam.width = frame.cols;
          cam.height = frame.rows;
        }
      }
      if (i % options.every != 0) continue;
      const std::string rel = "images/" + cameras[c] + "/" + cv::format("%06d.jpg", i);
      detail::writeStagedImage(frame, staged, rel, videos[c].string() + ": frame " + std::to_string(i));
      s.frames.push_back({i / fps, rel});
    }
    if (s.frames.empty()) throw Error(videos[c].string(), "", "", "no frames could be decoded");
    // A file cut short whose index survived opens and decodes until the data ends; importing the
    // remainder would silently lose most of the recording.
    if (options.maxFrames == 0 && listed > 0 && decoded < 0.95 * listed && listed - decoded >= 2)
      throw Error(videos[c].string(), "", "", "video is truncated: decoded " + std::to_string(decoded) + " of the " +
                                                  std::to_string(static_cast<long>(listed)) + " frames its index lists");
    streams.push_back(std::move(s));
    progress(c + 1, videos.size(), "decoding");
  }
  SyncOptions sync;
  sync.tolerance = 0.5 / fpsUsed;
  sync.targetRate = 0;
  SyncResult synced;
  try {
    synced = synchroniseStreams(streams, sync);
  } catch (const Error& e) {
    throw Error(src.string(), e.item(), e.field(), e.reason());
  }

  Dataset d;
  d.name = options.name.empty() ? "Pose2Sim " + fs::absolute(src).lexically_normal().filename().string() : options.name;
  d.source = "pose2sim: " + fs::absolute(src).string();
  d.cameras = cameras;
  d.rig = rig;
  d.framesets = synced.framesets;
  d.extra["import"] = {{"format", "pose2sim"}, {"every", options.every}, {"fps", fpsUsed},
                       {"calibration", fs::absolute(calibration).string()}};
  if (!sizeNotes.empty()) d.extra["import"]["image sizes"] = sizeNotes;
  return detail::finishImport(std::move(d), staged);
}

}  // namespace mvreid
