#include "evaluation/pose_evaluation.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

namespace mvreid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string csvNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

PoseError poseError(const Skeleton2D& estimate, const Skeleton2D& truth) {
  PoseError e;
  e.jointPx.fill(kNaN);
  for (int j = 0; j < kJointCount; ++j) {
    if (!estimate.valid[j] || !truth.valid[j]) continue;
    e.jointPx[j] = (estimate.joints[j] - truth.joints[j]).norm();
    e.totalPx += e.jointPx[j];
    ++e.joints;
  }
  return e;
}

std::string PictureKey::label() const { return camera + "/" + std::to_string(frameset) + "/" + person; }

const SeriesSummary* PoseEvaluationReport::find(const std::string& name) const {
  for (const auto& s : series)
    if (s.name == name) return &s;
  return nullptr;
}

void PoseEvaluation::add(const std::string& series, const PictureKey& picture, const Skeleton2D& estimate,
                         const Skeleton2D& truth) {
  if (std::find(order_.begin(), order_.end(), series) == order_.end()) order_.push_back(series);
  samples_.push_back({series, picture, poseError(estimate, truth)});
}

void PoseEvaluation::addReprojectionError(const PictureKey& picture, double errorPx) { reprojection_[picture] = errorPx; }

PoseEvaluationReport PoseEvaluation::report(double radiusPx) const {
  PoseEvaluationReport r;
  r.radiusPx = radiusPx;
  std::set<PictureKey> pictures;
  for (const auto& s : samples_) pictures.insert(s.picture);
  // Figs. 4.3/4.4 run through camera 1's pictures, then camera 2's, ...
  r.pictures.assign(pictures.begin(), pictures.end());
  std::stable_sort(r.pictures.begin(), r.pictures.end(), [](const PictureKey& a, const PictureKey& b) {
    if (a.camera != b.camera) return a.camera < b.camera;
    if (a.frameset != b.frameset) return a.frameset < b.frameset;
    return a.person < b.person;
  });
  std::map<PictureKey, std::size_t> position;
  for (std::size_t i = 0; i < r.pictures.size(); ++i) position[r.pictures[i]] = i;

  for (const auto& name : order_) {
    SeriesSummary s;
    s.name = name;
    PerJoint<double> jointSum{};
    std::array<int, kJointGroupCount> hits{};
    double totalSum = 0.0, allJointSum = 0.0;
    int allJoints = 0;
    auto& series = r.perPictureErrorPx[name];
    series.assign(r.pictures.size(), kNaN);
    for (const auto& sample : samples_) {
      if (sample.series != name) continue;
      ++s.poses;
      totalSum += sample.error.totalPx;
      series[position[sample.picture]] = sample.error.totalPx;
      for (int j = 0; j < kJointCount; ++j) {
        const double e = sample.error.jointPx[j];
        if (!std::isfinite(e)) continue;
        jointSum[j] += e;
        ++s.jointCount[j];
        allJointSum += e;
        ++allJoints;
        const int g = static_cast<int>(jointGroup(j));
        ++s.groupCount[g];
        hits[g] += e <= radiusPx;
      }
    }
    s.meanTotalErrorPx = s.poses ? totalSum / s.poses : kNaN;
    s.meanJointErrorPx = allJoints ? allJointSum / allJoints : kNaN;
    for (int j = 0; j < kJointCount; ++j) s.jointMeanErrorPx[j] = s.jointCount[j] ? jointSum[j] / s.jointCount[j] : kNaN;
    for (int g = 0; g < kJointGroupCount; ++g) {
      s.detectionRate[g] = s.groupCount[g] ? static_cast<double>(hits[g]) / s.groupCount[g] : kNaN;
      s.theta[g] = s.groupCount[g] ? s.detectionRate[g] : 0.0;
    }
    r.series.push_back(s);
  }
  r.reprojectionErrorPx.assign(r.pictures.size(), kNaN);
  for (const auto& [key, value] : reprojection_) {
    const auto it = position.find(key);
    if (it != position.end()) r.reprojectionErrorPx[it->second] = value;
  }
  return r;
}

nlohmann::json poseEvaluationToJson(const PoseEvaluationReport& r) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : r.series) {
    nlohmann::json joints = nlohmann::json::object(), groups = nlohmann::json::object(),
                   theta = nlohmann::json::object();
    for (int j = 0; j < kJointCount; ++j)
      joints[std::string(jointName(j))] = {{"mean_error_px", numberOrNull(s.jointMeanErrorPx[j])},
                                           {"count", s.jointCount[j]}};
    for (int g = 0; g < kJointGroupCount; ++g) {
      const auto name = std::string(jointGroupName(static_cast<JointGroup>(g)));
      groups[name] = {{"detection_rate", numberOrNull(s.detectionRate[g])}, {"count", s.groupCount[g]}};
      theta[name] = s.theta[g];
    }
    series.push_back({{"name", s.name},
                      {"poses", s.poses},
                      {"mean_total_error_px", numberOrNull(s.meanTotalErrorPx)},
                      {"mean_joint_error_px", numberOrNull(s.meanJointErrorPx)},
                      {"joints", joints},
                      {"groups", groups},
                      {"theta", theta}});
  }
  nlohmann::json pictures = nlohmann::json::array();
  for (std::size_t i = 0; i < r.pictures.size(); ++i) {
    nlohmann::json p = {{"frameset", r.pictures[i].frameset},
                        {"camera", r.pictures[i].camera},
                        {"person", r.pictures[i].person}};
    nlohmann::json errors = nlohmann::json::object();
    for (const auto& [name, values] : r.perPictureErrorPx) errors[name] = numberOrNull(values[i]);
    p["total_error_px"] = errors;
    p["reprojection_error_px"] = numberOrNull(r.reprojectionErrorPx[i]);
    pictures.push_back(p);
  }
  return {{"radius_px", r.radiusPx}, {"series", series}, {"pictures", pictures}};
}

std::string perPictureCsv(const PoseEvaluationReport& r) {
  std::ostringstream out;
  out << "frameset,camera,person";
  for (const auto& s : r.series) out << "," << csvField(s.name + "_total_error_px");
  out << ",reprojection_error_px\n";
  for (std::size_t i = 0; i < r.pictures.size(); ++i) {
    out << r.pictures[i].frameset << "," << csvField(r.pictures[i].camera) << "," << csvField(r.pictures[i].person);
    for (const auto& s : r.series) out << "," << csvNumber(r.perPictureErrorPx.at(s.name)[i]);
    out << "," << csvNumber(r.reprojectionErrorPx[i]) << "\n";
  }
  return out.str();
}

std::string summaryCsv(const PoseEvaluationReport& r) {
  std::ostringstream out;
  out << "series,kind,name,value,count\n";
  for (const auto& s : r.series) {
    out << csvField(s.name) << ",pose,mean_total_error_px," << csvNumber(s.meanTotalErrorPx) << "," << s.poses << "\n";
    for (int j = 0; j < kJointCount; ++j)
      out << csvField(s.name) << ",joint_mean_error_px," << jointName(j) << "," << csvNumber(s.jointMeanErrorPx[j]) << ","
          << s.jointCount[j] << "\n";
    for (int g = 0; g < kJointGroupCount; ++g)
      out << csvField(s.name) << ",detection_rate," << jointGroupName(static_cast<JointGroup>(g)) << ","
          << csvNumber(s.detectionRate[g]) << "," << s.groupCount[g] << "\n";
  }
  return out.str();
}

std::string poseEvaluationTable(const PoseEvaluationReport& r) {
  std::ostringstream out;
  char buf[256];
  auto cell = [&](double v, const char* fmt) {
    if (!std::isfinite(v)) return std::string("     -");
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  out << "Mean error per joint [px]";
  for (const auto& s : r.series) {
    std::snprintf(buf, sizeof buf, " %20s", s.name.c_str());
    out << buf;
  }
  out << "\n";
  for (int j = 0; j < kJointCount; ++j) {
    std::snprintf(buf, sizeof buf, "  %-23s", std::string(jointLabel(j)).c_str());
    out << buf;
    for (const auto& s : r.series) out << "               " << cell(s.jointMeanErrorPx[j], "%6.1f");
    out << "\n";
  }
  std::snprintf(buf, sizeof buf, "  %-23s", "Pose total (eq. 4.1)");
  out << buf;
  for (const auto& s : r.series) out << "               " << cell(s.meanTotalErrorPx, "%6.1f");
  out << "\n";
  std::snprintf(buf, sizeof buf, "Detection rate within %.0f px", r.radiusPx);
  out << buf << "\n";
  for (int g = 0; g < kJointGroupCount; ++g) {
    std::snprintf(buf, sizeof buf, "  %-23s", std::string(jointGroupName(static_cast<JointGroup>(g))).c_str());
    out << buf;
    for (const auto& s : r.series) out << "               " << cell(s.detectionRate[g], "%6.2f");
    out << "\n";
  }
  std::snprintf(buf, sizeof buf, "%-25s", "Poses");
  out << buf;
  for (const auto& s : r.series) {
    std::snprintf(buf, sizeof buf, " %20d", s.poses);
    out << buf;
  }
  out << "\n";
  return out.str();
}

}  // namespace mvreid
