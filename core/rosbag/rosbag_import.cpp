#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "dataset/import_common.hpp"
#include "rosbag/rosbag_import.hpp"
#include "rosbag/ros_wire.hpp"
#include "rosbag/rosbag_io_plugin.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/limits.hpp"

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

Camera cameraFromInfo(const std::string& id, const roswire::CameraInfo& info, const std::string& where) {
  Camera c;
  c.id = id;
  if (info.width > static_cast<std::uint32_t>(kMaxImageSide) || info.height > static_cast<std::uint32_t>(kMaxImageSide))
    throw Error(where, "", "width", std::to_string(info.width) + "x" + std::to_string(info.height) + " is beyond " +
                                        std::to_string(kMaxImageSide) + " pixels a side");
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.K(r, k) = info.K[static_cast<std::size_t>(3 * r + k)];
  c.distortion = info.D;
  return c;
}

// The serialized bytes of one message, its declared size checked before they are copied out.
std::vector<unsigned char> messageBytes(RosbagFile& bag, const BagMessage& m, const std::string& where) {
  if (m.size > kMaxBagMessageBytes)
    throw Error(where, "", "size", "declares " + formatByteCount(m.size) + ", more than the " +
                                       formatByteCount(static_cast<double>(kMaxBagMessageBytes)) + " this program reads per message");
  return bag.bytes(m);
}

}  // namespace

Dataset importRosbag(const RosbagImportOptions& options, const fs::path& output, const Progress& progress) {
  const std::string bagName = options.bag.string();
  std::error_code ec;
  if (!fs::is_regular_file(options.bag, ec))
    throw Error(bagName, "", "", fs::exists(options.bag, ec) ? "is not a regular file (expected a .bag file)" : "bag file not found");
  // librosbag trusts the lengths it reads: the file's structure is checked first.
  roswire::checkBagStructure(bagName);
  RosbagFile bag(bagName);

  // Topics by type.
  std::vector<std::string> imageTopics, infoTopics;
  for (const BagConnection& c : bag.connections()) {
    if (c.type == "sensor_msgs/Image" && std::find(imageTopics.begin(), imageTopics.end(), c.topic) == imageTopics.end())
      imageTopics.push_back(c.topic);
    if (c.type == "sensor_msgs/CameraInfo" && std::find(infoTopics.begin(), infoTopics.end(), c.topic) == infoTopics.end())
      infoTopics.push_back(c.topic);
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

  detail::checkCameraIds(ids, bagName, "topics");
  std::vector<fs::path> inputs = {options.bag};
  if (!options.calibration.empty()) inputs.push_back(options.calibration);
  StagedFolder staged(output, inputs);
  detail::ImageSources sources;
  std::map<std::string, CameraStream> streams;
  std::map<std::string, Camera> infos;
  std::vector<std::string> topics = imageTopics;
  for (const auto& [id, t] : infoOfCamera)
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) topics.push_back(t);
  try {
    const std::size_t total = bag.selectTopics(topics);
    std::size_t done = 0;
    for (BagMessage m; bag.next(m);) {
      progress.throwIfCancelled();
      ++done;
      if (m.type == "sensor_msgs/CameraInfo") {
        const std::string id = cameraIdFromTopic(m.topic);
        if (infos.count(id)) continue;
        const std::string where = bagName + ": topic \"" + m.topic + "\" camera_info";
        const std::vector<unsigned char> bytes = messageBytes(bag, m, where);
        infos.emplace(id, cameraFromInfo(id, roswire::decodeCameraInfo(bytes.data(), bytes.size(), where), where));
        continue;
      }
      if (m.type != "sensor_msgs/Image") continue;
      const std::string& id = cameraOfTopic.at(m.topic);
      CameraStream& s = streams[id];
      s.camera = id;
      const std::string where = bagName + ": topic \"" + m.topic + "\" message " + std::to_string(s.frames.size());
      const std::vector<unsigned char> bytes = messageBytes(bag, m, where);
      const roswire::Image msg = roswire::decodeImage(bytes.data(), bytes.size(), where);
      const cv::Mat image = roswire::imageToBgr(msg, where);
      const std::string rel = "images/" + id + "/" + cv::format("%06zu.jpg", s.frames.size());
      detail::writeStagedImage(image, staged, rel, where);
      sources[rel] = where;
      // The camera's own stamp; the recording time only if the driver left it empty.
      const double t = msg.header.stampIsZero() ? m.time() : msg.header.stamp();
      s.frames.push_back({t, rel});
      if (done % 16 == 0) progress(done, total, "reading");
    }
  } catch (const Error&) {
    throw;
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(bagName, "", "", std::string("cannot read the bag: ") + e.what());
  }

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
  return detail::finishImport(std::move(d), staged, sources);
}

#else

bool rosbagImportAvailable() { return false; }

Dataset importRosbag(const RosbagImportOptions& options, const fs::path&, const Progress&) {
  throw Error(options.bag.string(), "", "", "this build has no ROS bag support (librosbag was not found)");
}

#endif

}  // namespace mvreid
