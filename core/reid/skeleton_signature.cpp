#include "reid/skeleton_signature.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace mvreid {

void SkeletonSignature::add(int joint, int camera, int view, std::vector<float> values) {
  if (joint < 0 || joint >= kJointCount) throw Error("", "signature", "joint", "index out of range");
  joints[static_cast<std::size_t>(joint)].push_back({camera, view, std::move(values)});
}

int SkeletonSignature::viewCount() const {
  int n = 0;
  for (const auto& list : joints)
    for (const auto& d : list) n = std::max(n, d.view + 1);
  return n;
}

std::size_t SkeletonSignature::descriptorCount() const {
  std::size_t n = 0;
  for (const auto& list : joints) n += list.size();
  return n;
}

std::vector<int> SkeletonSignature::viewCameras() const {
  std::vector<int> cams(static_cast<std::size_t>(viewCount()), -1);
  for (const auto& list : joints)
    for (const auto& d : list) cams[static_cast<std::size_t>(d.view)] = d.camera;
  return cams;
}

void SkeletonSignature::merge(const SkeletonSignature& other) {
  const int base = viewCount();
  for (int j = 0; j < kJointCount; ++j)
    for (const auto& d : other.joints[static_cast<std::size_t>(j)])
      joints[static_cast<std::size_t>(j)].push_back({d.camera, d.view + base, d.values});
}

std::vector<JointKeypoint> viewKeypoints(const PersonView& view, const KeypointOptions& options) {
  return view.keypoints ? *view.keypoints : jointKeypoints(view.skeleton, view.image.size(), options);
}

cv::Mat describedPixels(const PersonView& view, const KeypointOptions& options) {
  cv::Mat used(view.image.size(), CV_8U, cv::Scalar(0));
  for (const JointKeypoint& kp : viewKeypoints(view, options)) {
    const cv::Rect patch = kp.patch & cv::Rect(0, 0, used.cols, used.rows);
    if (patch.empty()) continue;
    if (kp.mask.empty())
      used(patch).setTo(255);
    else
      used(patch).setTo(255, kp.mask(patch - kp.patch.tl()));
  }
  return used;
}

SkeletonSignature extractSignature(const std::vector<PersonView>& views, const DescriptorOptions& options) {
  SkeletonSignature sig;
  sig.kind = options.kind;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const PersonView& view = views[v];
    if (view.image.empty()) continue;
    std::vector<JointDescriptorValue> described =
        view.keypoints ? describeKeypoints(view.image, *view.keypoints, options)
                       : describeSkeleton(view.image, view.skeleton, options);
    for (JointDescriptorValue& d : described)
      sig.add(d.joint, view.camera, static_cast<int>(v), std::move(d.values));
  }
  return sig;
}

JointTheta parseTheta(const std::string& text, const std::string& field) {
  JointTheta theta = defaultJointTheta();
  if (text.empty() || text == "default") return theta;
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      // Weights are relative: beyond 10^6 the weighted sums of distances lose their precision (and
      // near the largest double they overflow to infinity, every gallery entry then tying).
      if (used != item.size() || !(v >= 0) || !(v <= 1e6)) throw std::invalid_argument(item);
      values.push_back(v);
    } catch (const std::exception&) {
      throw Error("", "", field, "expected numbers from 0 to 1000000 but got \"" + item + "\"");
    }
  }
  if (values.size() == static_cast<std::size_t>(kJointCount)) {
    std::copy(values.begin(), values.end(), theta.begin());
  } else if (values.size() == static_cast<std::size_t>(kJointGroupCount)) {
    for (int j = 0; j < kJointCount; ++j) theta[j] = values[static_cast<std::size_t>(jointGroup(j))];
  } else {
    throw Error("", "", field,
                "expected 14 values (one per joint) or 7 (one per joint group) but got " +
                    std::to_string(values.size()));
  }
  bool any = false;
  for (double t : theta) any = any || t > 0;
  if (!any) throw Error("", "", field, "every weight is 0: no joint left to match");
  return theta;
}

}  // namespace mvreid
