#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset/import_common.hpp"
#include "dataset/importers.hpp"
#include "util/error.hpp"

#ifdef MVREID_HAVE_ROSBAG
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "dataset/ros_messages.hpp"
#endif

namespace mvreid {
namespace fs = std::filesystem;

std::string cameraIdFromTopic(const std::string& topic) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : topic) {
    if (c == '/') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  // "/cam1/image_raw" -> "cam1"; "/rig/left/image" -> "rig_left"; "/image" -> "image".
  std::string id;
  const std::size_t n = parts.size() > 1 ? parts.size() - 1 : parts.size();
  for (std::size_t i = 0; i < n; ++i) id += (id.empty() ? "" : "_") + parts[i];
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return id.empty() ? std::string("camera") : id;
}

#ifdef MVREID_HAVE_ROSBAG

bool rosbagImportAvailable() { return true; }

namespace {

using rosmsg::CameraInfoMessage;
using rosmsg::ImageMessage;

cv::Mat imageFromMessage(const ImageMessage& m, const std::string& where) {
  const std::string enc(m.encoding.begin(), m.encoding.end());
  int type = 0, code = -1;
  if (enc == "bgr8" || enc == "8UC3") {
    type = CV_8UC3;
  } else if (enc == "rgb8") {
    type = CV_8UC3;
    code = cv::COLOR_RGB2BGR;
  } else if (enc == "bgra8") {
    type = CV_8UC4;
    code = cv::COLOR_BGRA2BGR;
  } else if (enc == "rgba8") {
    type = CV_8UC4;
    code = cv::COLOR_RGBA2BGR;
  } else if (enc == "mono8" || enc == "8UC1") {
    type = CV_8UC1;
    code = cv::COLOR_GRAY2BGR;
  } else {
    throw Error(where, "", "encoding", "unsupported image encoding \"" + enc + "\" (bgr8, rgb8, bgra8, rgba8, mono8)");
  }
  const std::size_t rowBytes = static_cast<std::size_t>(m.width) * CV_ELEM_SIZE(type);
  if (m.width == 0 || m.height == 0 || m.step < rowBytes || m.data.size() < static_cast<std::size_t>(m.step) * m.height)
    throw Error(where, "", "data", "image buffer smaller than width x height x step");
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), type,
                     const_cast<unsigned char*>(m.data.data()), m.step);
  cv::Mat out;
  if (code >= 0) {
    cv::cvtColor(view, out, code);
  } else {
    out = view.clone();
  }
  return out;
}

Camera cameraFromInfo(const std::string& id, const CameraInfoMessage& info) {
  Camera c;
  c.id = id;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.K(r, k) = info.K[static_cast<std::size_t>(3 * r + k)];
  c.distortion.assign(info.D.begin(), info.D.end());
  return c;
}

}  // namespace

Dataset importRosbag(const RosbagImportOptions& options, const fs::path& output, const Progress& progress) {
  const std::string bagName = options.bag.string();
  std::error_code ec;
  if (!fs::is_regular_file(options.bag, ec)) throw Error(bagName, "", "", "bag file not found");
  rosbag::Bag bag;
  try {
    bag.open(bagName, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw Error(bagName, "", "", std::string("cannot open the bag: ") + e.what());
  }

  // Topics by type.
  std::vector<std::string> imageTopics, infoTopics;
  {
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      if (c->datatype == "sensor_msgs/Image" && std::find(imageTopics.begin(), imageTopics.end(), c->topic) == imageTopics.end())
        imageTopics.push_back(c->topic);
      if (c->datatype == "sensor_msgs/CameraInfo" && std::find(infoTopics.begin(), infoTopics.end(), c->topic) == infoTopics.end())
        infoTopics.push_back(c->topic);
    }
  }
  std::sort(imageTopics.begin(), imageTopics.end());
  if (!options.imageTopics.empty()) {
    for (const std::string& t : options.imageTopics)
      if (std::find(imageTopics.begin(), imageTopics.end(), t) == imageTopics.end())
        throw Error(bagName, "topic \"" + t + "\"", "", "no sensor_msgs/Image messages on this topic");
    imageTopics = options.imageTopics;
  }
  if (imageTopics.empty()) throw Error(bagName, "", "", "no sensor_msgs/Image topics");

  std::map<std::string, std::string> cameraOfTopic;
  std::vector<std::string> ids;
  for (const std::string& t : imageTopics) {
    const std::string id = cameraIdFromTopic(t);
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      throw Error(bagName, "topic \"" + t + "\"", "", "two image topics map to camera id \"" + id + "\"");
    ids.push_back(id);
    cameraOfTopic[t] = id;
  }
  std::map<std::string, std::string> infoOfCamera;  // camera id -> info topic
  for (const std::string& t : infoTopics) infoOfCamera.emplace(cameraIdFromTopic(t), t);

  StagedFolder staged(output);
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 95};
  std::map<std::string, CameraStream> streams;
  std::map<std::string, Camera> infos;
  std::vector<std::string> topics = imageTopics;
  for (const auto& [id, t] : infoOfCamera)
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) topics.push_back(t);
  try {
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    const std::size_t total = view.size();
    std::size_t done = 0;
    for (const rosbag::MessageInstance& m : view) {
      progress.throwIfCancelled();
      ++done;
      if (m.getDataType() == "sensor_msgs/CameraInfo") {
        const std::string id = cameraIdFromTopic(m.getTopic());
        if (infos.count(id)) continue;
        if (auto info = m.instantiate<CameraInfoMessage>()) infos.emplace(id, cameraFromInfo(id, *info));
        continue;
      }
      auto msg = m.instantiate<ImageMessage>();
      if (!msg) continue;
      const std::string& id = cameraOfTopic.at(m.getTopic());
      CameraStream& s = streams[id];
      s.camera = id;
      const std::string where = bagName + ": topic \"" + m.getTopic() + "\" message " + std::to_string(s.frames.size());
      const cv::Mat image = imageFromMessage(*msg, where);
      const std::string rel = "images/" + id + "/" + cv::format("%06zu.jpg", s.frames.size());
      fs::create_directories((staged.path() / rel).parent_path(), ec);
      if (!cv::imwrite((staged.path() / rel).string(), image, jpeg))
        throw Error((staged.path() / rel).string(), "", "", "cannot write the image");
      // The camera's own stamp; the recording time only if the driver left it empty.
      const double t = msg->header.stamp.isZero() ? m.getTime().toSec() : msg->header.stamp.toSec();
      s.frames.push_back({t, rel});
      if (done % 16 == 0) progress(done, total, "reading");
    }
  } catch (const rosbag::BagException& e) {
    throw Error(bagName, "", "", std::string("cannot read the bag: ") + e.what());
  }
  bag.close();

  Rig rig;
  if (!options.calibration.empty()) {
    rig = detail::readRigForCameras(options.calibration, ids);
  } else {
    for (const std::string& id : ids) {
      auto it = infos.find(id);
      if (it == infos.end())
        throw Error(bagName, "camera \"" + id + "\"", "camera_info",
                    "no sensor_msgs/CameraInfo for this camera and no calibration file given");
      rig.cameras.push_back(it->second);
    }
    rig.world = WorldFrame::Source;
    rig.source = {"rosbag", "intrinsics from sensor_msgs/CameraInfo; extrinsics unknown (identity)", "metres", bagName};
  }

  std::vector<CameraStream> list;
  for (const std::string& id : ids) {
    auto it = streams.find(id);
    if (it == streams.end() || it->second.frames.empty())
      throw Error(bagName, "camera \"" + id + "\"", "", "no images");
    list.push_back(it->second);
  }
  SyncResult synced;
  try {
    synced = synchroniseStreams(list, options.sync);
  } catch (const Error& e) {
    throw Error(bagName, e.item(), e.field(), e.reason());
  }
  // Frames that made no frame-set are not kept.
  std::set<std::string> used;
  for (const FrameSet& f : synced.framesets)
    for (const auto& [cam, rel] : f.images) used.insert(rel);
  for (const CameraStream& s : list)
    for (const TimedImage& f : s.frames)
      if (!used.count(f.image)) fs::remove(staged.path() / f.image, ec);

  Dataset d;
  d.name = options.name.empty() ? options.bag.stem().string() : options.name;
  d.source = "rosbag: " + fs::absolute(options.bag).string();
  d.cameras = ids;
  d.rig = rig;
  d.framesets = synced.framesets;
  Json topicsJson = Json::object();
  for (const auto& [t, id] : cameraOfTopic) topicsJson[id] = t;
  d.extra["import"] = {{"format", "rosbag"}, {"topics", topicsJson}, {"tolerance", options.sync.tolerance},
                       {"rate", options.sync.targetRate}};
  return detail::finishImport(std::move(d), staged);
}

#else

bool rosbagImportAvailable() { return false; }

Dataset importRosbag(const RosbagImportOptions& options, const fs::path&, const Progress&) {
  throw Error(options.bag.string(), "", "", "this build has no ROS bag support (librosbag was not found)");
}

#endif

}  // namespace mvreid
