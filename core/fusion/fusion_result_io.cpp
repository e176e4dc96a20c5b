#include "fusion/fusion_result_io.hpp"

#include <algorithm>
#include <set>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "util/error.hpp"

namespace mvreid {
namespace {

Json skeleton2DToJson(const Skeleton2D& s) {
  Json j = Json::object();
  for (int i = 0; i < kJointCount; ++i)
    j[std::string(jointName(i))] = s.valid[i] ? Json::array({s.joints[i].x(), s.joints[i].y()}) : Json(nullptr);
  return j;
}

Json skeleton3DToJson(const Skeleton3D& s) {
  Json j = Json::object();
  for (int i = 0; i < kJointCount; ++i)
    j[std::string(jointName(i))] =
        s.valid[i] ? Json::array({s.joints[i].x(), s.joints[i].y(), s.joints[i].z()}) : Json(nullptr);
  return j;
}

Json perJointToJson(const PerJoint<double>& v) {
  Json j = Json::object();
  for (int i = 0; i < kJointCount; ++i) j[std::string(jointName(i))] = std::isfinite(v[i]) ? Json(v[i]) : Json(nullptr);
  return j;
}

template <int N>
void readPoints(const JsonReader& r, const Json& obj, const std::string& field, PerJoint<Eigen::Matrix<double, N, 1>>& joints,
                PerJoint<bool>& valid) {
  const Json& j = r.require(obj, field);
  if (!j.is_object()) r.fail(field, "expected an object of joints");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto joint = jointFromName(it.key());
    if (!joint) r.fail(field, "unknown joint \"" + it.key() + "\"");
    if (it->is_null()) continue;
    if (!it->is_array() || it->size() != N) r.fail(field, "joint \"" + it.key() + "\": expected " + std::to_string(N) + " numbers or null");
    for (int d = 0; d < N; ++d) {
      if (!(*it)[d].is_number()) r.fail(field, "joint \"" + it.key() + "\": expected numbers");
      joints[*joint][d] = (*it)[d].get<double>();
      // Metres or pixels: anything this far is no person, and would overflow what is made of it
      // (a turned TRC frame, squared distances) into values that are not finite.
      if (!(std::abs(joints[*joint][d]) <= 1e6)) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", joints[*joint][d]);
        r.fail(field, "joint \"" + it.key() + "\": " + text + " is beyond 1e+06");
      }
    }
    valid[*joint] = true;
  }
}

Skeleton2D readSkeleton2D(const JsonReader& r, const Json& obj, const std::string& field) {
  Skeleton2D s;
  readPoints<2>(r, obj, field, s.joints, s.valid);
  return s;
}

PerJoint<double> readPerJoint(const JsonReader& r, const Json& obj, const std::string& field) {
  PerJoint<double> out;
  out.fill(std::numeric_limits<double>::quiet_NaN());
  const Json& j = r.require(obj, field);
  if (!j.is_object()) r.fail(field, "expected an object of joints");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto joint = jointFromName(it.key());
    if (!joint) r.fail(field, "unknown joint \"" + it.key() + "\"");
    if (it->is_null()) continue;
    if (!it->is_number()) r.fail(field, "joint \"" + it.key() + "\": expected a number or null");
    out[*joint] = it->get<double>();
  }
  return out;
}

// Joints flagged true, by name; absent when none is.
Json jointList(const PerJoint<bool>& flags) {
  Json list = Json::array();
  for (int j = 0; j < kJointCount; ++j)
    if (flags[j]) list.push_back(std::string(jointName(j)));
  return list;
}

PerJoint<bool> readJointList(const JsonReader& r, const Json& obj, const std::string& field) {
  PerJoint<bool> flags{};
  const Json& list = r.require(obj, field);
  if (!list.is_array()) r.fail(field, "expected a list of joint names");
  for (const auto& name : list) {
    const auto joint = name.is_string() ? jointFromName(name.get<std::string>()) : std::nullopt;
    if (!joint) r.fail(field, "expected joint names, got " + name.dump());
    flags[*joint] = true;
  }
  return flags;
}

// Per bone (skeletonBones() order) by name; NaN is null.
Json perBoneToJson(const std::vector<double>& values) {
  Json j = Json::object();
  for (std::size_t b = 0; b < values.size(); ++b)
    j[boneName(static_cast<int>(b))] = std::isfinite(values[b]) ? Json(values[b]) : Json(nullptr);
  return j;
}

std::vector<double> readPerBone(const JsonReader& r, const Json& obj, const std::string& field) {
  std::vector<double> out(skeletonBones().size(), std::numeric_limits<double>::quiet_NaN());
  if (!obj.contains(field)) return out;
  const Json& j = obj[field];
  if (!j.is_object()) r.fail(field, "expected an object of bones");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto bone = boneFromName(it.key());
    if (!bone) r.fail(field, "unknown bone \"" + it.key() + "\"");
    if (it->is_null()) continue;
    if (!it->is_number()) r.fail(field, "bone \"" + it.key() + "\": expected a number or null");
    out[*bone] = it->get<double>();
  }
  return out;
}

Json trackToJson(const TrackRecord& t) {
  return {{"track", t.track},
          {"first_frameset", t.firstFrameset},
          {"last_frameset", t.lastFrameset},
          {"framesets", t.framesets},
          {"filled", t.filled},
          {"bone_length_m", perBoneToJson(t.boneLengths)},
          {"bone_cv_fused", perBoneToJson(t.boneCvFused)},
          {"bone_cv", perBoneToJson(t.boneCvTracked)},
          {"reprojection_px", {{"fused", t.reprojectionFusedPx}, {"tracked", t.reprojectionTrackedPx}}}};
}

TrackRecord readTrack(const JsonReader& r, const Json& j) {
  TrackRecord t;
  t.track = r.integer(j, "track");
  const JsonReader tr = r.withItem("track " + std::to_string(t.track));
  t.firstFrameset = tr.integer(j, "first_frameset");
  t.lastFrameset = tr.integer(j, "last_frameset");
  t.framesets = tr.integer(j, "framesets");
  t.filled = j.contains("filled") ? tr.integer(j, "filled") : 0;
  t.boneLengths = readPerBone(tr, j, "bone_length_m");
  t.boneCvFused = readPerBone(tr, j, "bone_cv_fused");
  t.boneCvTracked = readPerBone(tr, j, "bone_cv");
  if (j.contains("reprojection_px")) {
    const Json& e = j["reprojection_px"];
    if (!e.is_object()) tr.fail("reprojection_px", "expected {\"fused\": px, \"tracked\": px}");
    t.reprojectionFusedPx = tr.number(e, "fused", 0.0);
    t.reprojectionTrackedPx = tr.number(e, "tracked", 0.0);
  }
  return t;
}

bool readBool(const JsonReader& r, const Json& obj, const std::string& field, bool fallback) {
  if (!obj.contains(field)) return fallback;
  if (!obj[field].is_boolean()) r.fail(field, "expected true or false");
  return obj[field].get<bool>();
}

// The MRE search of one person: its size, the search that ran, whether its tuple is proven to
// have the smallest error and otherwise the gap to the proven lower bound.
Json searchToJson(const FusedPose& pose) {
  Json j = {{"tuples_evaluated", pose.tuplesEvaluated}, {"tuples_total", pose.tuplesTotal}};
  if (pose.method != FusionMethod::ClusterCentroids) {
    j["strategy"] = mreSearchModeName(pose.search);
    j["certified"] = pose.searchCertified;
    j["gap_px"] = pose.searchGapPx;
  }
  return j;
}

// Files written before the fast search existed have only the counts: exact, certified.
void readSearch(const JsonReader& r, const Json& j, FusedPose& pose) {
  pose.tuplesEvaluated = r.count(j, "tuples_evaluated", 0);
  pose.tuplesTotal = r.count(j, "tuples_total", 0);
  if (j.contains("strategy")) {
    try {
      pose.search = mreSearchModeFromName(r.string(j, "strategy"), "search.strategy");
    } catch (const Error& e) {
      r.fail("search.strategy", e.reason());
    }
  }
  pose.searchCertified = r.boolean(j, "certified", true);
  pose.searchGapPx = r.number(j, "gap_px", 0.0);
}

Json vector3ToJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d readVector3(const JsonReader& r, const Json& obj, const std::string& field) {
  const Json& j = r.require(obj, field);
  if (!j.is_array() || j.size() != 3) r.fail(field, "expected [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) r.fail(field, "expected [x, y, z] numbers");
    v[i] = j[i].get<double>();
  }
  if (!v.allFinite()) r.fail(field, "expected finite numbers");
  return v;
}

Json facingToJson(const PersonFacing& f) {
  Json evidence = Json::array();
  for (const FacingEvidence& e : f.evidence) {
    Json item = {{"cue", facingCueName(e.cue)}, {"direction", vector3ToJson(e.direction)}, {"weight", e.weight}};
    if (!e.view.empty()) item["view"] = e.view;
    if (!e.detail.empty()) item["detail"] = e.detail;
    evidence.push_back(std::move(item));
  }
  return {{"direction", vector3ToJson(f.direction)},
          {"confidence", f.confidence},
          {"swapped", f.swapped},
          {"evidence", std::move(evidence)}};
}

PersonFacing readFacing(const JsonReader& r, const Json& j) {
  if (!j.is_object()) r.fail("facing", "expected an object");
  const JsonReader& fr = r;
  PersonFacing f;
  f.direction = readVector3(fr, j, "direction");
  f.confidence = fr.number(j, "confidence");
  if (!(f.confidence >= 0.0 && f.confidence <= 1.0)) fr.fail("confidence", "expected a probability in [0, 1]");
  f.swapped = readBool(fr, j, "swapped", false);
  if (j.contains("evidence")) {
    const Json& list = j["evidence"];
    if (!list.is_array()) fr.fail("evidence", "expected an array");
    for (const Json& ej : list) {
      if (!ej.is_object()) fr.fail("evidence", "expected objects");
      FacingEvidence e;
      try {
        e.cue = facingCueFromName(fr.string(ej, "cue"), "evidence.cue");
      } catch (const Error& err) {
        fr.fail("evidence.cue", err.reason());
      }
      e.direction = readVector3(fr, ej, "direction");
      e.weight = fr.number(ej, "weight");
      if (ej.contains("view")) e.view = fr.string(ej, "view");
      if (ej.contains("detail")) e.detail = fr.string(ej, "detail");
      f.evidence.push_back(std::move(e));
    }
  }
  return f;
}

}  // namespace

Json frameSetRecordToJson(const FrameSetFusionRecord& f, const std::vector<std::string>& cameras) {
  Json people = Json::array();
  for (const auto& p : f.people) {
    Json views = Json::object();
    for (std::size_t v = 0; v < cameras.size() && v < p.pose.viewCount(); ++v) {
      const CandidateChoice& c = p.pose.chosen[v];
      Json view = {{"used", static_cast<bool>(p.pose.viewUsed[v])},
                   {"candidate", c.index},
                   {"mirrored", c.mirrored},
                   {"centroid", c.centroid},
                   {"observed", skeleton2DToJson(p.pose.observed[v])},
                   {"reprojected", skeleton2DToJson(p.pose.reprojected[v])},
                   {"error_px", perJointToJson(p.pose.errorPx[v])},
                   {"error_sum_px", p.pose.viewErrorPx[v]}};
      // Detectors with confidences (imported ones): the weight of each observed joint.
      const PerJoint<double>& conf = p.pose.observed[v].confidence;
      if (std::any_of(conf.begin(), conf.end(), [](double c) { return c != 1.0; })) {
        PerJoint<double> shown;
        for (int j = 0; j < kJointCount; ++j)
          shown[j] = p.pose.observed[v].valid[j] ? conf[j] : std::numeric_limits<double>::quiet_NaN();
        view["observed_confidence"] = perJointToJson(shown);
      }
      if (v < p.bestDetection.size() && p.bestDetection[v]) view["best_detection"] = skeleton2DToJson(*p.bestDetection[v]);
      if (v < p.sourcePerson.size() && !p.sourcePerson[v].empty()) view["source_person"] = p.sourcePerson[v];
      if (v < p.pose.excluded.size()) {
        Json excluded = jointList(p.pose.excluded[v]);
        if (!excluded.empty()) view["excluded"] = std::move(excluded);
      }
      views[cameras[v]] = std::move(view);
    }
    Json person = {{"person", p.person},
                   {"method", fusionMethodName(p.pose.method)},
                   {"skeleton3d", skeleton3DToJson(p.pose.skeleton)},
                   {"total_error_px", p.pose.totalErrorPx},
                   {"mean_error_px", p.pose.meanErrorPx()},
                   {"joint_error_px", perJointToJson(p.pose.jointErrorPx)},
                   {"association_error", p.associationErrorFraction},
                   {"search", searchToJson(p.pose)},
                   {"views", std::move(views)}};
    if (p.track) person["track"] = *p.track;
    Json interpolated = jointList(p.interpolated);
    if (!interpolated.empty()) person["interpolated"] = std::move(interpolated);
    if (p.filled) person["filled"] = true;
    if (p.facing) person["facing"] = facingToJson(*p.facing);
    people.push_back(std::move(person));
  }
  Json record = {{"frameset", f.frameset}, {"people", std::move(people)}};
  if (f.timestamp) record["timestamp"] = *f.timestamp;
  return record;
}

namespace {

// Everything of the file but its frame-sets ("framesets": []).
Json fusionResultsHeaderToJson(const FusionResults& results, Json framesets) {
  Json out = {{"schema", kFusionResultsSchema},
              {"version", kFusionResultsVersion},
              {"dataset", results.dataset},
              {"detector", results.detector},
              {"detector_options", results.detectorOptions},
              {"fusion", fusionOptionsToJson(results.options)},
              {"cameras", results.cameras},
              {"complete", results.complete},
              {"framesets", std::move(framesets)}};
  if (results.floorPass) out["fusion"]["floor_pass"] = true;
  if (results.up) out["fusion"]["up"] = {results.up->x(), results.up->y(), results.up->z()};
  if (results.minViews > 0) out["fusion"]["min_views"] = results.minViews;
  if (!results.hiddenPairs) out["fusion"]["hidden_pairs"] = false;
  if (results.ranks > 1) out["ranks"] = results.ranks;
  if (!results.tracking.is_null()) {
    Json tracking = results.tracking;
    Json tracks = Json::array();
    for (const TrackRecord& t : results.tracks) tracks.push_back(trackToJson(t));
    tracking["tracks"] = std::move(tracks);
    out["tracking"] = std::move(tracking);
  }
  if (!results.facing.is_null()) out["facing"] = results.facing;
  // Options without a field of their own above (added since) as their declarations record them.
  for (const auto& [section, recorded] : results.recordedOptions.items()) {
    if (!recorded.is_object() || !out.contains(section) || !out[section].is_object()) continue;
    for (const auto& [key, value] : recorded.items())
      if (!out[section].contains(key)) out[section][key] = value;
  }
  if (results.floor) {
    const Eigen::Vector3d& n = results.floor->normal;
    out["floor"] = {{"normal", {n.x(), n.y(), n.z()}}, {"offset_m", results.floor->offset}, {"ankles", results.floor->support}};
  }
  return out;
}

}  // namespace

Json fusionResultsToJson(const FusionResults& results) {
  Json framesets = Json::array();
  for (const auto& f : results.framesets) framesets.push_back(frameSetRecordToJson(f, results.cameras));
  return fusionResultsHeaderToJson(results, std::move(framesets));
}

namespace {
// The keys of the "fusion" section that FusionResults holds in fields of their own.
const std::set<std::string> kFusionFields = {"method", "k", "flip_aware", "robust", "robust_joints", "robust_ratio",
                                             "robust_min_error_px", "search", "floor_pass", "up", "min_views",
                                             "hidden_pairs"};
}  // namespace

FusionResults fusionResultsFromJson(const Json& json, const std::string& file) {
  const JsonReader r(file);
  if (r.string(json, "schema") != kFusionResultsSchema)
    r.fail("schema", std::string("expected \"") + kFusionResultsSchema + "\"");
  if (r.integer(json, "version") != kFusionResultsVersion)
    r.fail("version", "expected " + std::to_string(kFusionResultsVersion));
  FusionResults out;
  out.dataset = r.string(json, "dataset", "");
  out.detector = r.string(json, "detector");
  if (json.contains("detector_options") && !json["detector_options"].is_null()) {
    if (!json["detector_options"].is_object()) r.fail("detector_options", "expected an object");
    out.detectorOptions = json["detector_options"];
  } else {
    out.detectorOptions = Json::object();
  }
  out.complete = r.boolean(json, "complete", false);
  // The fusion options without a field of their own (detector_options and tracking are kept whole).
  if (json.contains("fusion") && json["fusion"].is_object())
    for (const auto& [key, value] : json["fusion"].items())
      if (!kFusionFields.count(key)) out.recordedOptions["fusion"][key] = value;
  out.ranks = r.integer(json, "ranks", 1);
  if (out.ranks < 1) r.fail("ranks", "expected 1 or more processes");
  const Json& fusion = r.require(json, "fusion");
  const JsonReader fr(file, "fusion");
  try {
    out.options.method = fusionMethodFromName(fr.string(fusion, "method"), "method");
  } catch (const Error& e) {
    throw Error(file, "fusion", "method", e.reason());
  }
  out.options.k = fr.integer(fusion, "k", out.options.k);
  if (out.options.k < 1) fr.fail("k", "expected at least 1 candidate per view");
  out.options.flipAware = fr.boolean(fusion, "flip_aware", false);
  out.options.robust = fr.boolean(fusion, "robust", false);
  out.options.robustJoints = fr.boolean(fusion, "robust_joints", false);
  out.options.robustRatio = fr.number(fusion, "robust_ratio", out.options.robustRatio);
  out.floorPass = fr.boolean(fusion, "floor_pass", false);
  out.minViews = fr.integer(fusion, "min_views", 0);
  if (out.minViews < 0) fr.fail("min_views", "expected 0 or more views");
  out.hiddenPairs = fr.boolean(fusion, "hidden_pairs", true);
  if (fusion.contains("up") && !fusion["up"].is_null()) {
    const Json& uj = fusion["up"];
    if (!uj.is_array() || uj.size() != 3 || !std::all_of(uj.begin(), uj.end(), [](const Json& v) { return v.is_number(); }))
      fr.fail("up", "expected [x, y, z]");
    const Eigen::Vector3d up(uj[0].get<double>(), uj[1].get<double>(), uj[2].get<double>());
    if (!up.allFinite() || std::abs(up.norm() - 1.0) > 1e-6) fr.fail("up", "expected a unit vector");
    out.up = up;
  }
  out.options.robustMinErrorPx = fr.number(fusion, "robust_min_error_px", out.options.robustMinErrorPx);
  if (fusion.contains("search")) {
    try {
      out.options.search = mreSearchModeFromName(fr.string(fusion, "search"), "search");
    } catch (const Error& e) {
      throw Error(file, "fusion", "search", e.reason());
    }
  }
  if (json.contains("floor") && !json["floor"].is_null()) {
    const Json& fj = json["floor"];
    const JsonReader flr(file, "floor");
    if (!fj.is_object()) r.fail("floor", "expected an object or null");
    const Json& nj = flr.require(fj, "normal");
    if (!nj.is_array() || nj.size() != 3) flr.fail("normal", "expected [x, y, z]");
    FloorPlane floor;
    for (int i = 0; i < 3; ++i) {
      if (!nj[i].is_number()) flr.fail("normal", "expected [x, y, z] numbers");
      floor.normal[i] = nj[i].get<double>();
    }
    if (!floor.normal.allFinite() || std::abs(floor.normal.norm() - 1.0) > 1e-6)
      flr.fail("normal", "expected a unit vector");
    floor.offset = flr.number(fj, "offset_m");
    floor.support = flr.integer(fj, "ankles");
    out.floor = floor;
  }
  if (json.contains("tracking") && !json["tracking"].is_null()) {
    const JsonReader tr(file, "tracking");
    if (!json["tracking"].is_object()) r.fail("tracking", "expected an object or null");
    out.tracking = json["tracking"];
    if (out.tracking.contains("tracks")) {
      const Json& tracks = out.tracking["tracks"];
      if (!tracks.is_array()) tr.fail("tracks", "expected an array");
      for (const auto& t : tracks) {
        if (!t.is_object()) tr.fail("tracks", "expected objects");
        out.tracks.push_back(readTrack(tr, t));
      }
      out.tracking.erase("tracks");
    }
  }
  if (json.contains("facing") && !json["facing"].is_null()) {
    if (!json["facing"].is_object()) r.fail("facing", "expected an object or null");
    out.facing = json["facing"];
  }
  const Json& cameras = r.require(json, "cameras");
  if (!cameras.is_array()) r.fail("cameras", "expected an array of camera ids");
  for (const auto& c : cameras) {
    if (!c.is_string()) r.fail("cameras", "expected camera ids (strings)");
    if (std::find(out.cameras.begin(), out.cameras.end(), c.get<std::string>()) != out.cameras.end())
      throw Error(file, "camera \"" + c.get<std::string>() + "\"", "cameras", "appears twice");
    out.cameras.push_back(c.get<std::string>());
  }
  const std::size_t n = out.cameras.size();
  const Json& framesets = r.require(json, "framesets");
  if (!framesets.is_array()) r.fail("framesets", "expected an array");
  std::set<int> seenFramesets;
  for (const auto& fj : framesets) {
    FrameSetFusionRecord f;
    f.frameset = r.integer(fj, "frameset");
    const JsonReader frr(file, "frame-set " + std::to_string(f.frameset));
    if (!seenFramesets.insert(f.frameset).second) frr.fail("frameset", "appears twice");
    if (fj.contains("timestamp")) {
      f.timestamp = frr.number(fj, "timestamp");
      if (!(std::abs(*f.timestamp) <= 1e12)) frr.fail("timestamp", "beyond 1e12 s (no recording's clock)");
    }
    const Json& people = frr.require(fj, "people");
    if (!people.is_array()) frr.fail("people", "expected an array");
    for (const auto& pj : people) {
      FusedPersonRecord p;
      p.person = frr.integer(pj, "person");
      const JsonReader pr(file, "frame-set " + std::to_string(f.frameset) + " person " + std::to_string(p.person));
      try {
        p.pose.method = fusionMethodFromName(pr.string(pj, "method"), "method");
      } catch (const Error& e) {
        throw Error(file, "frame-set " + std::to_string(f.frameset) + " person " + std::to_string(p.person), "method", e.reason());
      }
      readPoints<3>(pr, pj, "skeleton3d", p.pose.skeleton.joints, p.pose.skeleton.valid);
      p.pose.totalErrorPx = pr.number(pj, "total_error_px");
      p.pose.jointErrorPx = readPerJoint(pr, pj, "joint_error_px");
      for (double& e : p.pose.jointErrorPx)
        if (!std::isfinite(e)) e = 0.0;
      p.associationErrorFraction = pr.number(pj, "association_error", 0.0);
      if (pj.contains("search") && !pj["search"].is_null()) {
        const JsonReader sr(file, "frame-set " + std::to_string(f.frameset) + " person " + std::to_string(p.person) + " search");
        if (!pj["search"].is_object()) pr.fail("search", "expected an object");
        readSearch(sr, pj["search"], p.pose);
      }
      if (pj.contains("track")) p.track = pr.integer(pj, "track");
      if (pj.contains("interpolated")) p.interpolated = readJointList(pr, pj, "interpolated");
      p.filled = readBool(pr, pj, "filled", false);
      if (pj.contains("facing") && !pj["facing"].is_null()) p.facing = readFacing(pr, pj["facing"]);
      const Json& views = pr.require(pj, "views");
      if (!views.is_object()) pr.fail("views", "expected an object keyed by camera id");
      p.pose.observed.assign(n, Skeleton2D{});
      p.pose.reprojected.assign(n, Skeleton2D{});
      PerJoint<double> nan;
      nan.fill(std::numeric_limits<double>::quiet_NaN());
      p.pose.errorPx.assign(n, nan);
      p.pose.viewErrorPx.assign(n, 0.0);
      p.pose.chosen.assign(n, CandidateChoice{});
      p.pose.viewUsed.assign(n, false);
      p.bestDetection.assign(n, std::nullopt);
      p.sourcePerson.assign(n, "");
      for (auto it = views.begin(); it != views.end(); ++it) {
        std::size_t v = n;
        for (std::size_t i = 0; i < n; ++i)
          if (out.cameras[i] == it.key()) v = i;
        if (v == n) pr.fail("views", "camera \"" + it.key() + "\" is not in \"cameras\"");
        const JsonReader vr(file, "frame-set " + std::to_string(f.frameset) + " person " + std::to_string(p.person) +
                                      " camera \"" + it.key() + "\"");
        const Json& vj = *it;
        p.pose.viewUsed[v] = vr.boolean(vj, "used", false);
        p.pose.chosen[v].index = vr.integer(vj, "candidate");
        p.pose.chosen[v].mirrored = vr.boolean(vj, "mirrored", false);
        p.pose.chosen[v].centroid = vr.boolean(vj, "centroid", false);
        p.pose.observed[v] = readSkeleton2D(vr, vj, "observed");
        p.pose.reprojected[v] = readSkeleton2D(vr, vj, "reprojected");
        if (vj.contains("observed_confidence")) {
          const PerJoint<double> conf = readPerJoint(vr, vj, "observed_confidence");
          for (int j = 0; j < kJointCount; ++j)
            if (std::isfinite(conf[j])) p.pose.observed[v].confidence[j] = conf[j];
        }
        p.pose.errorPx[v] = readPerJoint(vr, vj, "error_px");
        p.pose.viewErrorPx[v] = vr.number(vj, "error_sum_px");
        if (vj.contains("best_detection")) p.bestDetection[v] = readSkeleton2D(vr, vj, "best_detection");
        if (vj.contains("source_person")) p.sourcePerson[v] = vr.string(vj, "source_person");
        if (vj.contains("excluded")) {
          p.pose.excluded.resize(n, PerJoint<bool>{});
          p.pose.excluded[v] = readJointList(vr, vj, "excluded");
        }
      }
      f.people.push_back(std::move(p));
    }
    out.framesets.push_back(std::move(f));
  }
  return out;
}

FusionResults loadFusionResults(const std::filesystem::path& path) {
  return fusionResultsFromJson(readJsonFile(path), path.string());
}

void saveFusionResults(const FusionResults& results, const std::filesystem::path& path) {
  writeJsonFileAtomic(path, fusionResultsToJson(results));
}

namespace {

// A frame-set's text as it stands inside the file's "framesets" array (writeJsonFileAtomic's
// indent of 2, two levels down): the same bytes the whole document's dump gives it.
std::string frameSetText(const FrameSetFusionRecord& record, const std::vector<std::string>& cameras) {
  const std::string alone = dumpJson(frameSetRecordToJson(record, cameras), 2);
  std::string text = "    ";
  text.reserve(alone.size() + alone.size() / 4);
  // Every newline of the dump is its layout (strings have theirs escaped).
  for (std::size_t at = 0; at < alone.size();) {
    const std::size_t nl = alone.find('\n', at);
    if (nl == std::string::npos) {
      text.append(alone, at, std::string::npos);
      break;
    }
    text.append(alone, at, nl + 1 - at);
    text += "    ";
    at = nl + 1;
  }
  return text;
}

}  // namespace

FusionResultsWriter::FusionResultsWriter(std::filesystem::path path, double maxShare)
    : path_(std::move(path)), maxShare_(maxShare) {}

void FusionResultsWriter::changed(std::size_t index) {
  if (index < texts_.size()) texts_[index].reset();
}

void FusionResultsWriter::changedAll() { texts_.clear(); }

bool FusionResultsWriter::due() const {
  if (!written_) return true;
  const double since = std::chrono::duration<double>(Clock::now() - lastEnd_).count();
  return since * maxShare_ >= lastSeconds_ * (1.0 - maxShare_);
}

bool FusionResultsWriter::save(const FusionResults& results, bool force) {
  if (!force && !due()) {
    pending_ = true;
    return false;
  }
  const auto start = Clock::now();
  texts_.resize(results.framesets.size());
  std::string header = dumpJson(fusionResultsHeaderToJson(results, Json::array()), 2);
  std::string bytes;
  if (!results.framesets.empty()) {
    static const std::string kEmpty = "\n  \"framesets\": []";
    const std::size_t at = header.find(kEmpty);
    if (at == std::string::npos) throw Error(path_.string(), "", "framesets", "not in the results header");
    std::size_t size = header.size();
    for (std::size_t i = 0; i < results.framesets.size(); ++i) {
      if (!texts_[i]) texts_[i] = frameSetText(results.framesets[i], results.cameras);
      size += texts_[i]->size() + 2;
    }
    bytes.reserve(size + 16);
    bytes.append(header, 0, at + kEmpty.size() - 1);
    bytes += '\n';
    for (std::size_t i = 0; i < texts_.size(); ++i) {
      bytes += *texts_[i];
      bytes += i + 1 < texts_.size() ? ",\n" : "\n";
    }
    bytes += "  ]";
    bytes.append(header, at + kEmpty.size(), std::string::npos);
  } else {
    bytes = std::move(header);
  }
  bytes += '\n';
  writeFileAtomic(path_, bytes);
  lastEnd_ = Clock::now();
  lastSeconds_ = std::chrono::duration<double>(lastEnd_ - start).count();
  written_ = true;
  pending_ = false;
  return true;
}

}  // namespace mvreid
