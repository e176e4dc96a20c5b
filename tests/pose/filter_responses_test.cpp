#include "pose/filter_responses.hpp"

#include <random>

#include <gtest/gtest.h>

namespace mvreid {
namespace {

// The blocked float kernel against a plain double cross-correlation, filters of two sizes.
class FilterResponses : public ::testing::TestWithParam<bool> {
protected:
  void SetUp() override { forcePortableKernels(GetParam()); }
  void TearDown() override { forcePortableKernels(false); }
};

TEST_P(FilterResponses, MatchReferenceCorrelation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 0.3f), wu(-0.2f, 0.2f);
  FeatureMap f;
  f.rows = 23;
  f.cols = 31;
  f.data.resize(static_cast<std::size_t>(f.rows) * f.cols * kFeatureDims);
  for (auto& v : f.data) v = u(rng);
  std::vector<PartsFilter> filters;
  for (int i = 0; i < 21; ++i) {
    PartsFilter pf;
    pf.sizy = i < 17 ? 5 : 4;
    pf.sizx = i < 17 ? 5 : 6;
    pf.w.resize(static_cast<std::size_t>(pf.sizy) * pf.sizx * kFeatureDims);
    for (auto& v : pf.w) v = wu(rng);
    filters.push_back(pf);
  }
  const auto packed = packFilters(filters);
  EXPECT_EQ(packed.groups.size(), 2u);
  const auto resp = computeResponses(f, packed);
  ASSERT_EQ(resp.size(), filters.size());
  for (std::size_t i = 0; i < filters.size(); ++i) {
    const auto ref = referenceResponse(f, filters[i]);
    ASSERT_EQ(resp[i].rows, f.rows - filters[i].sizy + 1);
    ASSERT_EQ(resp[i].cols, f.cols - filters[i].sizx + 1);
    ASSERT_EQ(ref.size(), resp[i].data.size());
    for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_NEAR(resp[i].data[k], ref[k], 1e-4) << "filter " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, FilterResponses, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "portable" : "native"; });

}  // namespace
}  // namespace mvreid
