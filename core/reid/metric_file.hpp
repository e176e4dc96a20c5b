#pragma once
// The metric file: a learned metric (metric_learning.hpp) with everything needed to use it on
// other images and to know what it was trained on. JSON, versioned:
//
//   {"format": "mvreid-metric", "version": 1, "metric": "xqda" | "kissme",
//    "descriptor": {"name": "stripe", "length": 26960, "parameters": {...}},
//    "training": {"set": "...", "images": 992, "identities": 62, ...},
//    "input_dimension": 26960, "dimension": 120, "eigenvalues": [...],
//    "encoding": "float32-le-base64",
//    "mean": "<input_dimension floats>", "projection": "<input_dimension x dimension floats, row-major>"}
//
// The numbers are float32 little-endian in base64 (a projection of 27,000 x 200 would be some
// 80 MB as JSON numbers). A file of another format or version, or whose sizes disagree, is refused
// naming the field; so is a metric used with a descriptor other than its own (checkMetricDescriptor).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "features/stripe_descriptor.hpp"
#include "reid/metric_learning.hpp"

namespace mvreid {

inline constexpr int kMetricFileVersion = 1;

// What a metric compares: the descriptor's name, length and parameters.
struct MetricDescriptor {
  std::string name;  // e.g. "stripe"
  int length = 0;
  nlohmann::json parameters = nlohmann::json::object();
};

struct MetricFile {
  LearnedMetric metric;
  MetricDescriptor descriptor;
  std::string trainingSet;  // e.g. "reid-crops/train"
  // Everything else about the training (options, tuning, sizes); written as given and read back.
  nlohmann::json training = nlohmann::json::object();
};

// The descriptor of the stripe descriptor with these options, and the options back from one
// (Error naming "descriptor.parameters.<field>" for a missing or wrong field; `file` names the file).
MetricDescriptor stripeMetricDescriptor(const StripeDescriptorOptions& options);
StripeDescriptorOptions stripeOptionsFromMetric(const MetricDescriptor& descriptor, const std::string& file);

nlohmann::json metricFileJson(const MetricFile& file);
MetricFile metricFileFromJson(const nlohmann::json& json, const std::string& file);

void writeMetricFile(const std::filesystem::path& path, const MetricFile& file);
MetricFile readMetricFile(const std::filesystem::path& path);

// Throws Error(file, "", "descriptor.<field>", ...) when the metric was trained on another
// descriptor than `used`: another name, length or parameter (the first that differs is named,
// with both values).
void checkMetricDescriptor(const MetricFile& metric, const MetricDescriptor& used, const std::string& file);

}  // namespace mvreid
