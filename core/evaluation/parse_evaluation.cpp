#include "evaluation/parse_evaluation.hpp"

#include <algorithm>
#include <memory>

#include "pose/mat5_structure.hpp"
#include "pose/matio_library.hpp"
#include "util/error.hpp"

namespace mvreid {

const std::array<std::string, kParseJointCount>& parseJointNames() {
  static const std::array<std::string, kParseJointCount> names = {
      "right_ankle", "right_knee",    "right_hip",     "left_hip",   "left_knee", "left_ankle", "right_wrist",
      "right_elbow", "right_shoulder", "left_shoulder", "left_elbow", "left_wrist", "neck",      "head_top"};
  return names;
}

const std::array<int, kParseJointCount>& parseToProjectJoint() {
  using J = Joint;
  static const std::array<int, kParseJointCount> map = {
      static_cast<int>(J::RightAnkle), static_cast<int>(J::RightKnee),     static_cast<int>(J::RightHip),
      static_cast<int>(J::LeftHip),    static_cast<int>(J::LeftKnee),      static_cast<int>(J::LeftAnkle),
      static_cast<int>(J::RightWrist), static_cast<int>(J::RightElbow),    static_cast<int>(J::RightShoulder),
      static_cast<int>(J::LeftShoulder), static_cast<int>(J::LeftElbow),   static_cast<int>(J::LeftWrist),
      static_cast<int>(J::Neck),       static_cast<int>(J::Head)};
  return map;
}

std::vector<ParsePose> readParseLabels(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(file, "", "", "cannot open: no such file");
  if (!isMat5File(path)) throw Error(file, "", "", "not a MATLAB .mat file (a MATLAB 5 header is expected)");
  const MatioLibrary& matio = matioLibrary(file);
  std::unique_ptr<mat_t, decltype(matio.close)> mat(matio.open(file.c_str(), MAT_ACC_RDONLY), matio.close);
  if (!mat) throw Error(file, "", "", "not a MATLAB .mat file");
  if (const std::string bad = mat5StructureProblem(path); !bad.empty()) throw Error(file, "", "ptsAll", "the file " + bad);
  std::unique_ptr<matvar_t, decltype(matio.varFree)> v(matio.varRead(mat.get(), "ptsAll"), matio.varFree);
  if (!v) throw Error(file, "", "ptsAll", "is missing or unreadable");
  if (v->class_type != MAT_C_DOUBLE || v->isComplex || v->rank < 2 || v->dims[0] != kParseJointCount ||
      v->dims[1] != 2 || !v->data)
    throw Error(file, "", "ptsAll", "expected a real 14 x 2 x N double array");
  const std::size_t n = v->rank >= 3 ? v->dims[2] : 1;
  const auto* d = static_cast<const double*>(v->data);
  std::vector<ParsePose> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < kParseJointCount; ++j)
      out[i][j] = Eigen::Vector2d(d[j + kParseJointCount * (0 + 2 * i)] - 1, d[j + kParseJointCount * (1 + 2 * i)] - 1);
  return out;
}

ParsePose toParsePose(const Skeleton2D& s) {
  ParsePose p;
  const auto& map = parseToProjectJoint();
  for (int j = 0; j < kParseJointCount; ++j) p[j] = s.joints[map[j]];
  return p;
}

const std::vector<ParseStick>& parseSticks() {
  static const std::vector<ParseStick> sticks = {
      {"head", 12, 12, 13, 13},           {"torso", 2, 3, 8, 9},
      {"right_upper_arm", 8, 8, 7, 7},    {"right_lower_arm", 7, 7, 6, 6},
      {"left_upper_arm", 9, 9, 10, 10},   {"left_lower_arm", 10, 10, 11, 11},
      {"right_upper_leg", 2, 2, 1, 1},    {"right_lower_leg", 1, 1, 0, 0},
      {"left_upper_leg", 3, 3, 4, 4},     {"left_lower_leg", 4, 4, 5, 5}};
  return sticks;
}

ParseAccuracy evaluateParse(const std::vector<const ParsePose*>& predicted, const std::vector<ParsePose>& truth,
                            const std::vector<double>& alphas) {
  if (predicted.size() != truth.size()) throw Error("predictions and ground truth differ in number");
  ParseAccuracy acc;
  acc.images = static_cast<int>(truth.size());
  acc.alphas = alphas;
  acc.pck.assign(alphas.size(), {});
  acc.pckMean.assign(alphas.size(), 0.0);
  const auto& sticks = parseSticks();
  acc.pcpEndpoint.assign(sticks.size(), 0.0);
  acc.pcpAverage.assign(sticks.size(), 0.0);
  if (truth.empty()) return acc;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const ParsePose& gt = truth[i];
    Eigen::Vector2d lo = gt[0], hi = gt[0];
    for (const auto& p : gt) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double size = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    const ParsePose* pr = predicted[i];
    if (!pr) continue;
    for (std::size_t a = 0; a < alphas.size(); ++a)
      for (int j = 0; j < kParseJointCount; ++j)
        if (((*pr)[j] - gt[j]).norm() <= alphas[a] * size) acc.pck[a][j] += 1;
    for (std::size_t s = 0; s < sticks.size(); ++s) {
      const auto& st = sticks[s];
      const Eigen::Vector2d ga = (gt[st.a0] + gt[st.a1]) / 2, gb = (gt[st.b0] + gt[st.b1]) / 2;
      const Eigen::Vector2d pa = ((*pr)[st.a0] + (*pr)[st.a1]) / 2, pb = ((*pr)[st.b0] + (*pr)[st.b1]) / 2;
      const double len = (ga - gb).norm();
      const double da = (pa - ga).norm(), db = (pb - gb).norm();
      if (da <= 0.5 * len && db <= 0.5 * len) acc.pcpEndpoint[s] += 1;
      if ((da + db) / 2 <= 0.5 * len) acc.pcpAverage[s] += 1;
    }
  }
  const double n = static_cast<double>(truth.size());
  for (std::size_t a = 0; a < alphas.size(); ++a) {
    for (auto& v : acc.pck[a]) v /= n;
    double sum = 0;
    for (double v : acc.pck[a]) sum += v;
    acc.pckMean[a] = sum / kParseJointCount;
  }
  for (auto& v : acc.pcpEndpoint) v /= n;
  for (auto& v : acc.pcpAverage) v /= n;
  for (std::size_t s = 0; s < sticks.size(); ++s) {
    acc.pcpEndpointMean += acc.pcpEndpoint[s] / sticks.size();
    acc.pcpAverageMean += acc.pcpAverage[s] / sticks.size();
  }
  return acc;
}

}  // namespace mvreid
