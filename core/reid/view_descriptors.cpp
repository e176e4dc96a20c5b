#include "reid/view_descriptors.hpp"

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {

namespace {
constexpr const char* kJointPrefix = "joints/";
}

int jointVectorLength(const DescriptorOptions& options) { return kJointCount * descriptorLength(options); }

Eigen::MatrixXf jointVectors(const SkeletonSignature& s, const DescriptorOptions& options, std::vector<int>* views) {
  const int length = descriptorLength(options);
  const int count = s.viewCount();
  std::vector<int> rowOf(static_cast<std::size_t>(count), -1);
  for (const auto& list : s.joints)
    for (const SignatureDescriptor& d : list) rowOf[static_cast<std::size_t>(d.view)] = 0;
  std::vector<int> kept;
  for (int v = 0; v < count; ++v)
    if (rowOf[static_cast<std::size_t>(v)] == 0) {
      rowOf[static_cast<std::size_t>(v)] = static_cast<int>(kept.size());
      kept.push_back(v);
    }
  Eigen::MatrixXf out = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(kept.size()), kJointCount * length);
  for (int j = 0; j < kJointCount; ++j)
    for (const SignatureDescriptor& d : s.joints[static_cast<std::size_t>(j)]) {
      if (static_cast<int>(d.values.size()) != length)
        throw Error("", "signature", "descriptor",
                    "a descriptor of length " + std::to_string(d.values.size()) + ", expected " + std::to_string(length));
      out.row(rowOf[static_cast<std::size_t>(d.view)]).segment(j * length, length) =
          Eigen::Map<const Eigen::RowVectorXf>(d.values.data(), length);
    }
  if (views) *views = kept;
  return out;
}

MetricDescriptor jointMetricDescriptor(const DescriptorOptions& options, const nlohmann::json& extra) {
  MetricDescriptor d;
  d.name = kJointPrefix + std::string(descriptorName(options.kind));
  d.length = jointVectorLength(options);
  d.parameters = extra.is_object() ? extra : nlohmann::json::object();
  d.parameters["bins"] = options.histogramBins;  // 0: the descriptor's default (the length tells which)
  d.parameters["patch_fraction"] = options.keypoints.patchFraction;
  d.parameters["min_patch_side"] = options.keypoints.minPatchSide;
  d.parameters["max_patch_side"] = options.keypoints.maxPatchSide;
  return d;
}

bool isJointMetric(const MetricDescriptor& d) { return d.name.rfind(kJointPrefix, 0) == 0; }

DescriptorOptions jointOptionsFromMetric(const MetricDescriptor& d, const std::string& file) {
  const JsonReader r(file);
  if (!isJointMetric(d)) r.fail("descriptor.name", "expected \"joints/<descriptor>\", found \"" + d.name + "\"");
  const auto kind = parseDescriptor(d.name.substr(std::string(kJointPrefix).size()));
  if (!kind) r.fail("descriptor.name", "unknown descriptor \"" + d.name + "\"");
  DescriptorOptions o;
  o.kind = *kind;
  const nlohmann::json& p = d.parameters;
  auto number = [&](const char* f) {
    if (!p.contains(f) || !p[f].is_number()) r.fail(std::string("descriptor.parameters.") + f, "expected a number");
    return p[f].get<double>();
  };
  o.histogramBins = static_cast<int>(number("bins"));
  o.keypoints.patchFraction = number("patch_fraction");
  o.keypoints.minPatchSide = number("min_patch_side");
  o.keypoints.maxPatchSide = number("max_patch_side");
  try {
    checkDescriptorOptions(o);
  } catch (const Error& e) {
    throw Error(file, "", "descriptor.parameters.bins", e.reason());
  }
  if (jointVectorLength(o) != d.length)
    r.fail("descriptor.length",
           std::to_string(d.length) + " does not match the parameters (" + std::to_string(jointVectorLength(o)) + ")");
  return o;
}

std::optional<std::vector<float>> personViewStripe(const PersonView& view, const StripeDescriptorOptions& options,
                                                   int minPixels) {
  const cv::Mat mask = describedPixels(view);
  if (cv::countNonZero(mask) < minPixels) return std::nullopt;
  const cv::Rect box = cv::boundingRect(mask);
  return stripeDescriptor(view.image(box), mask(box), options);
}

MetricDescriptor viewMetricDescriptor(const ViewVectorOptions& o) {
  return o.stripe ? stripeMetricDescriptor(o.stripeOptions) : jointMetricDescriptor(o.joints);
}

ViewVectorOptions viewVectorOptionsFromMetric(const MetricDescriptor& d, const std::string& file) {
  ViewVectorOptions o;
  o.stripe = !isJointMetric(d);
  if (o.stripe)
    o.stripeOptions = stripeOptionsFromMetric(d, file);
  else
    o.joints = jointOptionsFromMetric(d, file);
  return o;
}

}  // namespace mvreid
