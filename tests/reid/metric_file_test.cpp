#include "reid/metric_file.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

MetricFile smallMetric() {
  MetricFile f;
  StripeDescriptorOptions o;
  o.scales = 1;
  o.hsvBins = 2;
  o.siltpRadii = {3};
  f.descriptor = stripeMetricDescriptor(o);
  const int d = f.descriptor.length;
  f.metric.kind = MetricKind::Kissme;
  f.metric.mean = Eigen::VectorXf::LinSpaced(d, -1.f, 1.f);
  f.metric.projection = Eigen::MatrixXf::Random(d, 3);
  f.metric.projection(0, 0) = 1.0f;
  f.metric.eigenvalues = {3.0, 2.0, 1.5};
  f.metric.examples = 40;
  f.metric.identities = 10;
  f.trainingSet = "crops/train";
  return f;
}

TEST(MetricFile, RoundTripKeepsEveryNumberAndTheTrainingFacts) {
  test::TempDir dir;
  const MetricFile f = smallMetric();
  writeMetricFile(dir / "m.json", f);
  const MetricFile g = readMetricFile(dir / "m.json");
  EXPECT_EQ(g.metric.kind, MetricKind::Kissme);
  EXPECT_EQ(g.descriptor.name, "stripe");
  EXPECT_EQ(g.descriptor.length, f.descriptor.length);
  EXPECT_EQ(g.descriptor.parameters, f.descriptor.parameters);
  EXPECT_EQ(g.trainingSet, "crops/train");
  EXPECT_EQ(g.metric.examples, 40);
  EXPECT_EQ(g.metric.identities, 10);
  EXPECT_EQ(g.metric.eigenvalues, f.metric.eigenvalues);
  ASSERT_EQ(g.metric.projection.rows(), f.metric.projection.rows());
  ASSERT_EQ(g.metric.projection.cols(), 3);
  EXPECT_TRUE(g.metric.projection == f.metric.projection);  // bit for bit
  EXPECT_TRUE(g.metric.mean == f.metric.mean);
  const StripeDescriptorOptions back = stripeOptionsFromMetric(g.descriptor, "m.json");
  EXPECT_EQ(back.scales, 1);
  EXPECT_EQ(back.hsvBins, 2);
  EXPECT_EQ(back.siltpRadii, std::vector<int>{3});
}

TEST(MetricFile, FloatsAreLittleEndianBase64) {
  // 1.0f is 0x3F800000: bytes 00 00 80 3F, base64 "AACAPw==".
  MetricFile f = smallMetric();
  f.metric.mean.setZero();
  f.metric.mean(0) = 1.0f;
  const Json j = metricFileJson(f);
  EXPECT_EQ(j["mean"].get<std::string>().substr(0, 8), "AACAPwAA");
  // A one-value field pads: "AACAPw==".
  Json k = j;
  k["input_dimension"] = 1;
  k["descriptor"]["length"] = 1;
  k["dimension"] = 1;
  k["mean"] = "AACAPw==";
  k["projection"] = "AAAAQA==";  // 2.0f = 0x40000000
  const MetricFile one = metricFileFromJson(k, "k.json");
  EXPECT_EQ(one.metric.mean(0), 1.0f);
  EXPECT_EQ(one.metric.projection(0, 0), 2.0f);
}

TEST(MetricFile, RefusesOtherVersionsAndInconsistentSizesNamingTheField) {
  const Json j = metricFileJson(smallMetric());
  auto refused = [&](const std::function<void(Json&)>& change) {
    Json k = j;
    change(k);
    return test::errorText([&] { metricFileFromJson(k, "m.json"); });
  };
  EXPECT_EQ(refused([](Json& k) { k["version"] = 2; }).rfind("m.json: version: version 2 is not read", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["format"] = "other"; }).rfind("m.json: format:", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["metric"] = "lmnn"; }).rfind("m.json: metric:", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["input_dimension"] = 7; }).rfind("m.json: input_dimension:", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["dimension"] = 4; }).rfind("m.json: projection: holds", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["projection"] = "@@@@"; }).rfind("m.json: projection: not base64", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k["mean"] = "AACAfw=="; }).rfind("m.json: mean: holds", 0), 0u);  // one value of many
  EXPECT_EQ(refused([](Json& k) { k["encoding"] = "float64"; }).rfind("m.json: encoding:", 0), 0u);
  EXPECT_EQ(refused([](Json& k) { k.erase("descriptor"); }).rfind("m.json: descriptor: missing", 0), 0u);
}

TEST(MetricFile, RefusesAnotherDescriptorNamingTheField) {
  const MetricFile f = smallMetric();
  StripeDescriptorOptions o;
  o.scales = 1;
  o.hsvBins = 2;
  o.siltpRadii = {3};
  EXPECT_EQ(test::errorText([&] { checkMetricDescriptor(f, stripeMetricDescriptor(o), "m.json"); }), "(no error)");
  StripeDescriptorOptions bins = o;
  bins.hsvBins = 4;
  EXPECT_EQ(test::errorText([&] { checkMetricDescriptor(f, stripeMetricDescriptor(bins), "m.json"); }),
            "m.json: descriptor.parameters.hsv_bins: the metric was trained on 2, this run describes with 4");
  StripeDescriptorOptions light = o;
  light.illumination = Illumination::None;
  EXPECT_EQ(test::errorText([&] { checkMetricDescriptor(f, stripeMetricDescriptor(light), "m.json"); }).rfind(
                "m.json: descriptor.parameters.illumination:", 0),
            0u);
  MetricDescriptor other = stripeMetricDescriptor(o);
  other.name = "hist-rgb";
  EXPECT_EQ(test::errorText([&] { checkMetricDescriptor(f, other, "m.json"); }).rfind("m.json: descriptor.name:", 0), 0u);
  other = stripeMetricDescriptor(o);
  other.length += 1;
  EXPECT_EQ(test::errorText([&] { checkMetricDescriptor(f, other, "m.json"); }).rfind("m.json: descriptor.length:", 0), 0u);
  // Parameters read back from a file are checked too.
  MetricDescriptor broken = f.descriptor;
  broken.parameters["window"] = 0;
  EXPECT_EQ(test::errorText([&] { stripeOptionsFromMetric(broken, "m.json"); }).rfind("m.json: descriptor.parameters.window:", 0), 0u);
  broken = f.descriptor;
  broken.length = 5;
  EXPECT_EQ(test::errorText([&] { stripeOptionsFromMetric(broken, "m.json"); }).rfind("m.json: descriptor.length:", 0), 0u);
}

}  // namespace
}  // namespace mvreid
