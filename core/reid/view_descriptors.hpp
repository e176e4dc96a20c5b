#pragma once
// One vector per view of a person, what a learned metric (metric_learning.hpp) compares:
//  - joints: the view's joint descriptors of a Skeleton-based Person Signature (§3.1) one after
//    the other in joint order, zeros where the view has none of a joint, so the vector keeps the
//    signature's joint structure (which part looks how, not which patch happens to be nearest);
//  - stripe: the stripe descriptor (features/stripe_descriptor.hpp) of the person's pixels in the
//    view (the pixels its keypoints describe: the body parts of the reprojected 3D skeleton on the
//    foreground, or the squares at the 2D joints), over their bounding box.
// The metric file names which (MetricDescriptor), with the parameters that change the vector.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "features/descriptor.hpp"
#include "features/stripe_descriptor.hpp"
#include "reid/metric_file.hpp"
#include "reid/skeleton_signature.hpp"

namespace mvreid {

// kJointCount x the descriptor's length.
int jointVectorLength(const DescriptorOptions& options);

// One row per view of the signature that has at least one descriptor (in view order), each
// jointVectorLength long; `views` receives their view indices when given. Throws Error naming
// "descriptor" when a descriptor's length is not the options' length.
Eigen::MatrixXf jointVectors(const SkeletonSignature& signature, const DescriptorOptions& options,
                             std::vector<int>* views = nullptr);

// The metric descriptor of joint vectors: name "joints/<descriptor>" ("joints/hist-rgb"), the
// descriptor's parameters (bins, patch fraction) and `extra` (how the joints were found).
MetricDescriptor jointMetricDescriptor(const DescriptorOptions& options, const nlohmann::json& extra = nlohmann::json::object());
// The descriptor options back from a metric of joint vectors (Error naming the field otherwise).
DescriptorOptions jointOptionsFromMetric(const MetricDescriptor& descriptor, const std::string& file);
// Whether a metric descriptor describes joint vectors (its name starts with "joints/").
bool isJointMetric(const MetricDescriptor& descriptor);

// Which vector describes a view: the stripe descriptor of its person's pixels, or the joint vector.
struct ViewVectorOptions {
  bool stripe = true;
  StripeDescriptorOptions stripeOptions;
  DescriptorOptions joints;  // when not stripe
};
MetricDescriptor viewMetricDescriptor(const ViewVectorOptions& options);
// The options back from a metric's descriptor (Error naming the field).
ViewVectorOptions viewVectorOptionsFromMetric(const MetricDescriptor& descriptor, const std::string& file);

// The stripe descriptor of the pixels a view's keypoints describe (describedPixels), or nullopt when
// they are fewer than `minPixels`.
std::optional<std::vector<float>> personViewStripe(const PersonView& view, const StripeDescriptorOptions& options,
                                                   int minPixels = 200);

}  // namespace mvreid
