#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace fs = std::filesystem;

Dataset importPose2Sim(const Pose2SimImportOptions& options, const fs::path& output, const Progress& progress) {
  const fs::path& src = options.source;
  std::error_code ec;
  if (!fs::is_directory(src, ec)) throw Error(src.string(), "", "", "Pose2Sim folder not found");
  if (options.every < 1) throw Error("", "", "every", "must be at least 1");
  if (options.maxFrames < 0) throw Error("", "", "max-frames", "must be >= 0");

  std::vector<fs::path> videos;
  if (fs::is_directory(src / "videos", ec))
    for (const auto& e : fs::directory_iterator(src / "videos")) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".mp4" || ext == ".avi" || ext == ".mov" || ext == ".mkv" || ext == ".MP4"))
        videos.push_back(e.path());
    }
  std::sort(videos.begin(), videos.end());
  if (videos.empty()) throw Error((src / "videos").string(), "", "", "no videos (.mp4, .avi, .mov, .mkv)");

  fs::path calibration;
  if (fs::is_directory(src / "calibration", ec))
    for (const auto& e : fs::directory_iterator(src / "calibration")) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.size() > 8 && name.substr(name.size() - 8) == ".qca.txt") calibration = e.path();
    }
  if (calibration.empty()) throw Error((src / "calibration").string(), "", "", "no Qualisys calibration (*.qca.txt)");

  std::vector<std::string> cameras;
  for (const fs::path& v : videos) cameras.push_back(v.stem().string());
  Rig rig = detail::readRigForCameras(calibration, cameras, "qualisys");
  Json sizeNotes = Json::object();

  StagedFolder staged(output);
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 95};
  std::vector<CameraStream> streams;
  double fpsUsed = 0;
  // FFmpeg reports a damaged file on stderr on its own, beside our one message; keep it quiet
  // unless the user asked for its log.
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "0", 0);
  for (std::size_t c = 0; c < videos.size(); ++c) {
    cv::VideoCapture capture(videos[c].string(), cv::CAP_FFMPEG);
    if (!capture.isOpened()) throw Error(videos[c].string(), "", "", "cannot open the video (truncated, or not a video file)");
    const double listed = capture.get(cv::CAP_PROP_FRAME_COUNT);
    int decoded = 0;
    double fps = capture.get(cv::CAP_PROP_FPS);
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
      const fs::path p = staged.path() / rel;
      fs::create_directories(p.parent_path(), ec);
      if (!cv::imwrite(p.string(), frame, jpeg)) throw Error(p.string(), "", "", "cannot write the image");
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
