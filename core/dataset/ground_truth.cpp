#include "dataset/ground_truth.hpp"

#include <cmath>
#include <set>
#include <tuple>

#include "util/error.hpp"

namespace mvreid {

const PersonPose3D* GroundTruth3D::find(int frameset, const std::string& person) const {
  for (const PersonPose3D& p : poses)
    if (p.frameset == frameset && p.person == person) return &p;
  return nullptr;
}

std::vector<const PersonPose3D*> GroundTruth3D::inFrameSet(int frameset) const {
  std::vector<const PersonPose3D*> out;
  for (const PersonPose3D& p : poses)
    if (p.frameset == frameset) out.push_back(&p);
  return out;
}

Json groundTruthToJson(const GroundTruth3D& gt) {
  Json poses = Json::array();
  for (const PersonPose3D& p : gt.poses) {
    Json joints = Json::object();
    for (int j = 0; j < kJointCount; ++j) {
      if (!p.skeleton.valid[j]) continue;
      const Eigen::Vector3d& X = p.skeleton.joints[j];
      joints[std::string(jointName(j))] = {X.x(), X.y(), X.z()};
    }
    poses.push_back({{"frameset", p.frameset}, {"person", p.person}, {"joints", joints}});
  }
  return {{"schema", kGroundTruthSchema}, {"version", kGroundTruthVersion}, {"source", gt.source},
          {"units", "metres"}, {"poses", poses}};
}

GroundTruth3D groundTruthFromJson(const Json& j, const std::string& file) {
  const JsonReader r(file);
  if (!j.is_object()) r.fail("", "expected a JSON object");
  const std::string schema = r.string(j, "schema");
  if (schema != kGroundTruthSchema)
    r.fail("schema", "expected \"" + std::string(kGroundTruthSchema) + "\", got \"" + schema + "\"");
  const int version = r.integer(j, "version");
  if (version != kGroundTruthVersion)
    r.fail("version", "unsupported version " + std::to_string(version) + " (this build reads " +
                          std::to_string(kGroundTruthVersion) + ")");
  GroundTruth3D gt;
  if (j.contains("source")) gt.source = r.string(j, "source");
  const Json& poses = r.require(j, "poses");
  if (!poses.is_array()) r.fail("poses", "expected an array");
  std::set<std::pair<int, std::string>> keys;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const JsonReader pr = r.withItem("poses[" + std::to_string(i) + "]");
    PersonPose3D p;
    p.frameset = pr.integer(poses[i], "frameset");
    p.person = pr.string(poses[i], "person");
    if (!keys.insert({p.frameset, p.person}).second)
      pr.fail("person", "\"" + p.person + "\" appears twice in frame-set " + std::to_string(p.frameset));
    const Json& joints = pr.require(poses[i], "joints");
    if (!joints.is_object()) pr.fail("joints", "expected an object joint name -> [x, y, z]");
    for (auto it = joints.begin(); it != joints.end(); ++it) {
      const auto joint = jointFromName(it.key());
      if (!joint) pr.fail("joints." + it.key(), "unknown joint name");
      const std::vector<double> v = pr.vector(joints, it.key());
      if (v.size() != 3) pr.fail("joints." + it.key(), "expected [x, y, z]");
      p.skeleton.joints[*joint] = Eigen::Vector3d(v[0], v[1], v[2]);
      p.skeleton.valid[*joint] = true;
    }
    gt.poses.push_back(std::move(p));
  }
  return gt;
}

GroundTruth3D loadGroundTruth3D(const std::filesystem::path& path) {
  return groundTruthFromJson(readJsonFile(path), path.string());
}

void saveGroundTruth3D(const GroundTruth3D& gt, const std::filesystem::path& path) {
  writeJsonFileAtomic(path, groundTruthToJson(gt));
}

}  // namespace mvreid
