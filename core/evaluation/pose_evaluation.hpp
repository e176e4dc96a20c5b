#pragma once
// Pose estimation performance (§4.2.1) against ground-truth 2D joints: the total error per pose
// (eq. 4.1, the sum of pixel distances over the joints), the mean error per joint type
// (Fig. 4.5), the detection rate within R pixels per joint group (Fig. 4.6, R = 30 by default)
// and those rates as the theta weights of the matching (Table 4.1), and per-picture error series
// (Figs. 4.3/4.4) for several estimators side by side, plus MRE's own reprojection error.
// A picture is one person in one view of one frame-set.

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skeleton/skeleton.hpp"

namespace mvreid {

// Eq. 4.1 over the joints valid in both skeletons; per-joint distances NaN elsewhere.
struct PoseError {
  double totalPx = 0.0;
  int joints = 0;
  PerJoint<double> jointPx{};
};
PoseError poseError(const Skeleton2D& estimate, const Skeleton2D& truth);

struct PictureKey {
  int frameset = 0;
  std::string camera;
  std::string person;
  auto operator<=>(const PictureKey&) const = default;
  std::string label() const;  // "cam1/3/p1"
};

struct SeriesSummary {
  std::string name;
  int poses = 0;
  double meanTotalErrorPx = 0.0;        // mean of eq. 4.1 over poses
  double meanJointErrorPx = 0.0;        // over all compared joints
  PerJoint<double> jointMeanErrorPx{};  // Fig. 4.5 (NaN for a joint never compared)
  PerJoint<int> jointCount{};
  std::array<double, kJointGroupCount> detectionRate{};  // Fig. 4.6, fraction in [0, 1]
  std::array<int, kJointGroupCount> groupCount{};
  // Table 4.1: theta per group, the detection rates normalised to [0, 1] (they are fractions
  // already; a group never compared gets 0).
  std::array<double, kJointGroupCount> theta{};
};

// §4.2.1's R: a joint within this distance of its annotation is detected.
inline constexpr double kDetectionRadiusPx = 30.0;

struct PoseEvaluationReport {
  double radiusPx = kDetectionRadiusPx;
  std::vector<SeriesSummary> series;
  // Figs. 4.3/4.4: per picture (ordered by camera, then frame-set, then person) eq. 4.1 for each
  // series (NaN where a series has no pose for the picture), and MRE's reprojection error.
  std::vector<PictureKey> pictures;
  std::map<std::string, std::vector<double>> perPictureErrorPx;
  std::vector<double> reprojectionErrorPx;

  const SeriesSummary* find(const std::string& name) const;
};

class PoseEvaluation {
public:
  // One estimate of a picture by the named series (e.g. "single_camera_best", "mre").
  void add(const std::string& series, const PictureKey& picture, const Skeleton2D& estimate, const Skeleton2D& truth);
  // MRE's own reprojection error for a picture (the method's criterion, Figs. 4.3/4.4 green).
  void addReprojectionError(const PictureKey& picture, double errorPx);
  PoseEvaluationReport report(double radiusPx = kDetectionRadiusPx) const;
  bool empty() const { return samples_.empty(); }

private:
  struct Sample {
    std::string series;
    PictureKey picture;
    PoseError error;
  };
  std::vector<Sample> samples_;
  std::vector<std::string> order_;  // series in order of first appearance
  std::map<PictureKey, double> reprojection_;
};

nlohmann::json poseEvaluationToJson(const PoseEvaluationReport& report);
// One row per picture: frameset, camera, person, one column per series, reprojection error.
std::string perPictureCsv(const PoseEvaluationReport& report);
// One row per series and joint/group: mean error per joint and detection rates per group.
std::string summaryCsv(const PoseEvaluationReport& report);
// A fixed-width table for the terminal.
std::string poseEvaluationTable(const PoseEvaluationReport& report);

}  // namespace mvreid
