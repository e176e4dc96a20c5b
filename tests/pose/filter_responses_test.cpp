#include "pose/filter_responses.hpp"

#include <cmath>
#include <random>

#include "pose/kernel_variant.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

// Features of rows x cols cells and `count` filters, the first `big` of bigY x bigX cells and the
// rest smallY x smallX, uniformly random from `seed` (features first, then each filter).
struct RandomFilters {
  FeatureMap features;
  std::vector<PartsFilter> filters;
};

RandomFilters randomFilters(unsigned seed, int rows, int cols, int count, int big, int bigY, int bigX, int smallY,
                            int smallX) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 0.3f), wu(-0.2f, 0.2f);
  RandomFilters r;
  r.features.rows = rows;
  r.features.cols = cols;
  r.features.data.resize(static_cast<std::size_t>(rows) * cols * kFeatureDims);
  for (auto& v : r.features.data) v = u(rng);
  for (int i = 0; i < count; ++i) {
    PartsFilter pf;
    pf.sizy = i < big ? bigY : smallY;
    pf.sizx = i < big ? bigX : smallX;
    pf.w.resize(static_cast<std::size_t>(pf.sizy) * pf.sizx * kFeatureDims);
    for (auto& v : pf.w) v = wu(rng);
    r.filters.push_back(pf);
  }
  return r;
}

// The blocked float kernel against a plain double cross-correlation, filters of two sizes.
class FilterResponses : public ::testing::TestWithParam<KernelVariant> {
protected:
  void SetUp() override { useKernelVariant(GetParam()); }
  void TearDown() override { useDefaultKernelVariant(); }
};

TEST_P(FilterResponses, MatchReferenceCorrelation) {
  const RandomFilters problem = randomFilters(3, 23, 31, 21, 17, 5, 5, 4, 6);
  const FeatureMap& f = problem.features;
  const std::vector<PartsFilter>& filters = problem.filters;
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

INSTANTIATE_TEST_SUITE_P(Kernels, FilterResponses, ::testing::ValuesIn(supportedKernelVariants()),
                         [](const auto& info) { return std::string(kernelVariantName(info.param)); });

// The SIMD variants run the same fused multiply-adds per output, so they agree bit for bit;
// the portable loop (multiply, then add) within rounding. 35 feature columns leave response
// rows of 31 = 16 + 8 + 4 + 2 + 1 positions (every strip of the AVX-512 kernel) and 30.
TEST(FilterResponseVariants, SimdVariantsAgreeBitForBit) {
  const RandomFilters problem = randomFilters(9, 9, 35, 19, 18, 5, 5, 3, 6);
  const FeatureMap& f = problem.features;
  const std::vector<PartsFilter>& filters = problem.filters;
  const auto packed = packFilters(filters);
  const auto responsesOf = [&](KernelVariant v) {
    useKernelVariant(v);
    auto r = computeResponses(f, packed);
    useDefaultKernelVariant();
    return r;
  };
  const auto portable = responsesOf(KernelVariant::portable);
  std::vector<std::vector<ResponseMap>> simd;
  for (KernelVariant v : supportedKernelVariants())
    if (v != KernelVariant::portable) simd.push_back(responsesOf(v));
  for (std::size_t s = 0; s < simd.size(); ++s)
    for (std::size_t i = 0; i < filters.size(); ++i) {
      ASSERT_EQ(simd[s][i].data.size(), portable[i].data.size());
      for (std::size_t k = 0; k < portable[i].data.size(); ++k) {
        ASSERT_EQ(simd[s][i].data[k], simd[0][i].data[k]) << "variant " << s << " filter " << i << " at " << k;
        ASSERT_NEAR(simd[s][i].data[k], portable[i].data[k], 1e-5f * (1 + std::abs(portable[i].data[k])));
      }
    }
}

}  // namespace
}  // namespace mvreid
