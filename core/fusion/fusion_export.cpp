#include "fusion/fusion_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>

#include "util/error.hpp"

namespace mvreid {
namespace {

std::string number(double v, const char* format = "%.6f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const FusedPersonRecord* personOf(const FrameSetFusionRecord& f, int person) {
  for (const auto& p : f.people)
    if (p.person == person) return &p;
  return nullptr;
}

}  // namespace

ExportFormat exportFormatFromName(const std::string& name, const std::string& field) {
  if (name == "trc") return ExportFormat::Trc;
  if (name == "csv") return ExportFormat::Csv;
  if (name == "json") return ExportFormat::Json;
  throw Error("", "", field, "expected trc, csv or json but got \"" + name + "\"");
}

Eigen::Vector3d trcCoordinates(const FusionResults& results, const Eigen::Vector3d& X) {
  if (results.floor) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(results.floor->normal, Eigen::Vector3d::UnitY());
    Eigen::Vector3d p = q * X;
    p.y() += results.floor->offset;  // (q X).y = normal . X, so Y is the height above the floor
    return p;
  }
  return {X.x(), -X.y(), -X.z()};
}

std::string toTrc(const FusionResults& results, const TrcOptions& o) {
  if (results.framesets.empty()) throw Error("", "", "framesets", "the results have no frame-set to export");
  const double period = results.framePeriod();
  const double rate = 1.0 / period;
  if (!std::isfinite(rate) || !(rate > 0) || !std::isfinite(period))
    throw Error("", "", "framesets", "the frame-sets' timestamps give no frame rate for the TRC header");
  const double t0 = results.framesets.front().timestamp.value_or(0.0);
  const std::size_t frames = results.framesets.size();
  std::ostringstream out;
  out << "PathFileType\t4\t(X/Y/Z)\t" << (o.fileName.empty() ? "markers.trc" : o.fileName) << "\n";
  out << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out << number(rate, "%.4f") << "\t" << number(rate, "%.4f") << "\t" << frames << "\t" << kJointCount << "\tm\t"
      << number(rate, "%.4f") << "\t1\t" << frames << "\n";
  out << "Frame#\tTime";
  for (int j = 0; j < kJointCount; ++j) out << "\t" << jointName(j) << "\t\t";
  out << "\n\t";
  for (int j = 0; j < kJointCount; ++j) out << "\tX" << j + 1 << "\tY" << j + 1 << "\tZ" << j + 1;
  out << "\n\n";
  long previous = 0;
  for (std::size_t i = 0; i < frames; ++i) {
    const FrameSetFusionRecord& f = results.framesets[i];
    const double t = f.timestamp ? *f.timestamp - t0 : static_cast<double>(i) * period;
    // Frame numbers at the rate, increasing even where frame-sets are not evenly spaced.
    const long frame = std::max(previous + 1, std::lround(t / period) + 1);
    previous = frame;
    out << frame << "\t" << number(t);
    const FusedPersonRecord* p = personOf(f, o.person);
    for (int j = 0; j < kJointCount; ++j) {
      if (!p || !p->pose.skeleton.valid[j]) {
        out << "\t\t\t";
        continue;
      }
      const Eigen::Vector3d X = trcCoordinates(results, p->pose.skeleton.joints[j]);
      out << "\t" << number(X.x()) << "\t" << number(X.y()) << "\t" << number(X.z());
    }
    out << "\n";
  }
  return out.str();
}

std::string toAniposeCsv(const FusionResults& results) {
  std::ostringstream out;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string n(jointName(j));
    out << n << "_x," << n << "_y," << n << "_z," << n << "_error," << n << "_ncams,";
  }
  out << "frameset,person,time\n";
  for (const auto& f : results.framesets)
    for (const auto& p : f.people) {
      const FusedPose& pose = p.pose;
      for (int j = 0; j < kJointCount; ++j) {
        if (!pose.skeleton.valid[j]) {
          out << "NaN,NaN,NaN,NaN,0,";
          continue;
        }
        double error = 0;
        int cams = 0;
        for (std::size_t v = 0; v < pose.viewCount(); ++v)
          if (v < pose.viewUsed.size() && pose.viewUsed[v] && pose.observed[v].valid[j] &&
              std::isfinite(pose.errorPx[v][j])) {
            error += pose.errorPx[v][j];
            ++cams;
          }
        const Eigen::Vector3d& X = pose.skeleton.joints[j];
        out << number(X.x()) << "," << number(X.y()) << "," << number(X.z()) << ","
            << (cams ? number(error / cams, "%.3f") : std::string("NaN")) << "," << cams << ",";
      }
      out << f.frameset << "," << p.person << "," << (f.timestamp ? number(*f.timestamp) : std::string("NaN")) << "\n";
    }
  return out.str();
}

std::map<std::string, Json> toEasyMocapKeypoints3d(const FusionResults& results) {
  std::map<std::string, Json> files;
  for (const auto& f : results.framesets) {
    Json people = Json::array();
    for (const auto& p : f.people) {
      Json k = Json::array();
      for (int j = 0; j < kJointCount; ++j) {
        const auto& s = p.pose.skeleton;
        if (s.valid[j]) {
          k.push_back({s.joints[j].x(), s.joints[j].y(), s.joints[j].z(), 1.0});
        } else {
          k.push_back({0.0, 0.0, 0.0, 0.0});
        }
      }
      people.push_back({{"id", p.person}, {"keypoints3d", std::move(k)}});
    }
    char name[32];
    std::snprintf(name, sizeof name, "%06d.json", f.frameset);
    files[name] = std::move(people);
  }
  return files;
}

Json toCocoResults(const FusionResults& results, const Dataset& dataset, const Json& groundTruth) {
  std::map<std::string, int> ids;  // file name -> image id
  int next = 1;
  if (groundTruth.is_object() && groundTruth.contains("images"))
    for (const auto& im : groundTruth["images"]) {
      const int id = im.value("id", 0);
      ids[im.value("file_name", std::string())] = id;
      next = std::max(next, id + 1);
    }
  Json out = Json::array();
  for (const auto& f : results.framesets) {
    const FrameSet* fs = dataset.findFrameSet(f.frameset);
    if (!fs) throw Error("", "frame-set " + std::to_string(f.frameset), "frameset", "not a frame-set of the dataset");
    for (const auto& p : f.people)
      for (std::size_t v = 0; v < results.cameras.size() && v < p.pose.reprojected.size(); ++v) {
        const auto& observed = p.pose.observed[v].valid;
        if (std::none_of(observed.begin(), observed.end(), [](bool b) { return b; })) continue;
        const auto image = fs->images.find(results.cameras[v]);
        if (image == fs->images.end()) continue;
        auto [it, added] = ids.emplace(image->second, next);
        if (added) ++next;
        Json kp = Json::array();
        const Skeleton2D& r = p.pose.reprojected[v];
        for (int j = 0; j < kJointCount; ++j) {
          if (r.valid[j]) {
            kp.insert(kp.end(), {r.joints[j].x(), r.joints[j].y(), 1.0});
          } else {
            kp.insert(kp.end(), {0.0, 0.0, 0.0});
          }
        }
        // Higher is better: a person fused with a small reprojection error scores near 1.
        const double score = 1.0 / (1.0 + p.pose.meanErrorPx() / 10.0);
        out.push_back({{"image_id", it->second}, {"file_name", image->second}, {"category_id", 1},
                       {"keypoints", std::move(kp)}, {"score", score}, {"frameset", f.frameset},
                       {"camera", results.cameras[v]}, {"person", p.person}});
      }
  }
  return out;
}

}  // namespace mvreid
