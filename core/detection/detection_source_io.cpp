#include "detection/detection_source_io.hpp"

#include <cmath>

#include "util/error.hpp"

namespace mvreid {
namespace {

Json reportToJson(const DetectionMatchReport& r) {
  return {{"files", r.files},       {"matched", r.matched},
          {"unmatched", r.unmatched}, {"people", r.people},
          {"framesets_without", r.framesetsWithout}, {"unmatched_frames", r.unmatchedFrames}};
}

DetectionMatchReport reportFromJson(const JsonReader& r, const Json& j) {
  DetectionMatchReport out;
  out.files = r.integer(j, "files");
  out.matched = r.integer(j, "matched");
  out.unmatched = r.integer(j, "unmatched");
  out.people = r.integer(j, "people");
  out.framesetsWithout = r.integer(j, "framesets_without");
  for (double f : r.vector(j, "unmatched_frames")) out.unmatchedFrames.push_back(static_cast<int>(f));
  return out;
}

Json candidateToJson(const PoseCandidate& c) {
  Json joints = Json::array();
  for (int j = 0; j < kJointCount; ++j) {
    if (!c.skeleton.valid[j]) {
      joints.push_back(nullptr);
    } else {
      joints.push_back({c.skeleton.joints[j].x(), c.skeleton.joints[j].y(), c.skeleton.confidence[j]});
    }
  }
  return {{"score", c.score}, {"joints", std::move(joints)}};
}

PoseCandidate candidateFromJson(const JsonReader& r, const Json& j) {
  PoseCandidate c;
  c.score = r.number(j, "score");
  const Json& joints = r.require(j, "joints");
  if (!joints.is_array() || joints.size() != kJointCount)
    r.fail("joints", "expected " + std::to_string(kJointCount) + " joints (null or [x, y, confidence])");
  for (int k = 0; k < kJointCount; ++k) {
    const Json& p = joints[k];
    if (p.is_null()) {
      c.skeleton.confidence[k] = 0.0;
      continue;
    }
    const std::string field = "joints[" + std::to_string(k) + "]";
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      r.fail(field, "expected null or [x, y, confidence]");
    const double x = p[0].get<double>(), y = p[1].get<double>(), conf = p[2].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y)) r.fail(field, "coordinates are not finite");
    if (!(conf >= 0.0 && conf <= 1.0)) r.fail(field, "confidence outside [0, 1]");
    c.skeleton.joints[k] = {x, y};
    c.skeleton.valid[k] = true;
    c.skeleton.confidence[k] = conf;
  }
  return c;
}

}  // namespace

Json detectionSourceToJson(const DetectionSource& s) {
  Json report = Json::object();
  for (const auto& [cam, r] : s.report) report[cam] = reportToJson(r);
  Json framesets = Json::array();
  for (const auto& [index, views] : s.framesets) {
    Json v = Json::array();
    for (const auto& view : views) {
      Json list = Json::array();
      for (const auto& c : view) list.push_back(candidateToJson(c));
      v.push_back(std::move(list));
    }
    framesets.push_back({{"frameset", index}, {"views", std::move(v)}});
  }
  return {{"schema", kDetectionsSchema}, {"version", kDetectionsVersion}, {"name", s.name},
          {"format", s.format},          {"layout", s.layout},            {"imported_from", s.importedFrom},
          {"cameras", s.cameras},        {"report", std::move(report)},   {"framesets", std::move(framesets)}};
}

DetectionSource detectionSourceFromJson(const Json& json, const std::string& file) {
  const JsonReader r(file);
  if (!json.is_object()) r.fail("", "expected a JSON object");
  if (r.string(json, "schema") != kDetectionsSchema) r.fail("schema", std::string("expected \"") + kDetectionsSchema + "\"");
  if (r.integer(json, "version") != kDetectionsVersion)
    r.fail("version", "expected " + std::to_string(kDetectionsVersion));
  DetectionSource s;
  s.name = r.string(json, "name");
  s.format = r.string(json, "format");
  s.layout = r.string(json, "layout");
  s.importedFrom = r.string(json, "imported_from");
  const Json& cameras = r.require(json, "cameras");
  if (!cameras.is_array()) r.fail("cameras", "expected a list of camera ids");
  for (const auto& c : cameras) {
    if (!c.is_string()) r.fail("cameras", "expected a list of camera ids");
    s.cameras.push_back(c.get<std::string>());
  }
  if (json.contains("report") && json["report"].is_object())
    for (const auto& [cam, rep] : json["report"].items())
      s.report[cam] = reportFromJson(r.withItem("camera \"" + cam + "\""), rep);
  const Json& framesets = r.require(json, "framesets");
  if (!framesets.is_array()) r.fail("framesets", "expected a list");
  for (const auto& f : framesets) {
    const int index = r.integer(f, "frameset");
    const JsonReader fr = r.withItem("frame-set " + std::to_string(index));
    if (s.framesets.count(index)) fr.fail("frameset", "appears twice");
    const Json& views = fr.require(f, "views");
    if (!views.is_array() || views.size() != s.cameras.size())
      fr.fail("views", "expected one list per camera (" + std::to_string(s.cameras.size()) + ")");
    std::vector<ViewCandidates> out(s.cameras.size());
    for (std::size_t v = 0; v < views.size(); ++v) {
      const JsonReader vr = r.withItem("frame-set " + std::to_string(index) + ", camera \"" + s.cameras[v] + "\"");
      if (!views[v].is_array()) vr.fail("views", "expected a list of detections");
      for (const auto& c : views[v]) out[v].push_back(candidateFromJson(vr, c));
    }
    s.framesets[index] = std::move(out);
  }
  return s;
}

DetectionSource loadDetectionSource(const std::filesystem::path& path) {
  return detectionSourceFromJson(readJsonFile(path), path.string());
}

void saveDetectionSource(const DetectionSource& source, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  writeJsonFileAtomic(path, detectionSourceToJson(source), -1);
}

}  // namespace mvreid
