#pragma once
// 3D ground truth of a dataset (the synthetic demo writes it): per frame-set and person, the
// 14 joints in world coordinates (metres, the calibration's world frame).

#include <filesystem>
#include <string>
#include <vector>

#include "skeleton/skeleton.hpp"
#include "util/json_file.hpp"

namespace mvreid {

inline constexpr const char* kGroundTruthSchema = "mvreid.ground_truth";
inline constexpr int kGroundTruthVersion = 1;
inline constexpr const char* kGroundTruthFileName = "ground_truth.json";

struct PersonPose3D {
  int frameset = 0;
  std::string person;
  Skeleton3D skeleton;
};

struct GroundTruth3D {
  std::string source;  // e.g. "synthetic demo"
  std::vector<PersonPose3D> poses;

  const PersonPose3D* find(int frameset, const std::string& person) const;
  std::vector<const PersonPose3D*> inFrameSet(int frameset) const;
};

// {"schema": "mvreid.ground_truth", "version": 1, "source": ..., "poses": [
//   {"frameset": 0, "person": "p1", "joints": {"head": [x, y, z], ...}}]}
Json groundTruthToJson(const GroundTruth3D& gt);
GroundTruth3D groundTruthFromJson(const Json& json, const std::string& file);
GroundTruth3D loadGroundTruth3D(const std::filesystem::path& path);
void saveGroundTruth3D(const GroundTruth3D& gt, const std::filesystem::path& path);

}  // namespace mvreid
