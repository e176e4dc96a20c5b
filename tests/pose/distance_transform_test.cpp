#include "pose/distance_transform.hpp"

#include <algorithm>
#include <random>

#include "pose/kernel_variant.hpp"

#include <gtest/gtest.h>

namespace mvreid {
namespace {

struct Case {
  int rows, cols, offx, offy, lenx, leny, step;
};

// The fast transform, the original's envelope algorithm and a brute-force maximum agree.
class DistanceTransform : public ::testing::TestWithParam<KernelVariant> {
protected:
  void SetUp() override { useKernelVariant(GetParam()); }
  void TearDown() override { useDefaultKernelVariant(); }
};

TEST_P(DistanceTransform, AgreesWithBruteForceAndEnvelope) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5), wq(0.005, 0.05), wl(-0.02, 0.02);
  const Case cases[] = {{20, 25, 0, 0, 25, 20, 1}, {17, 9, 3, -2, 9, 17, 1}, {30, 31, -4, 5, 12, 14, 2},
                        {1, 7, 2, 0, 7, 1, 1},    {6, 1, 0, 1, 3, 6, 1}};
  DistanceTransformWorkspace ws;
  for (const auto& c : cases) {
    for (int rep = 0; rep < 5; ++rep) {
      std::vector<double> s(static_cast<std::size_t>(c.rows) * c.cols);
      for (auto& v : s) v = u(rng);
      const std::array<double, 4> w = {wq(rng), wl(rng), wq(rng), wl(rng)};
      const std::size_t n = static_cast<std::size_t>(c.lenx) * c.leny;
      std::vector<double> M(n), Mb(n), Me(n);
      std::vector<int32_t> Ix(n), Iy(n), Ixb(n), Iyb(n), Ixe(n), Iye(n);
      shiftDistanceTransform(s.data(), c.rows, c.cols, w, c.offx, c.offy, c.lenx, c.leny, c.step, M.data(), Ix.data(),
                             Iy.data(), ws);
      bruteForceDistanceTransform(s.data(), c.rows, c.cols, w, c.offx, c.offy, c.lenx, c.leny, c.step, Mb.data(),
                                  Ixb.data(), Iyb.data());
      envelopeDistanceTransform(s.data(), c.rows, c.cols, w, c.offx, c.offy, c.lenx, c.leny, c.step, Me.data(),
                                Ixe.data(), Iye.data(), ws);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_NEAR(M[i], Mb[i], 1e-12);
        ASSERT_EQ(Ix[i], Ixb[i]);
        ASSERT_EQ(Iy[i], Iyb[i]);
        ASSERT_EQ(M[i], Me[i]);
        ASSERT_EQ(Ix[i], Ixe[i]);
        ASSERT_EQ(Iy[i], Iye[i]);
        // The value is the score at the pointer minus its deformation cost.
        const int qx = c.offx + static_cast<int>(i % c.lenx) * c.step, qy = c.offy + static_cast<int>(i / c.lenx) * c.step;
        const double dx = qx - Ix[i], dy = qy - Iy[i];
        ASSERT_NEAR(M[i], s[static_cast<std::size_t>(Iy[i]) * c.cols + Ix[i]] - w[0] * dx * dx - w[1] * dx -
                              w[2] * dy * dy - w[3] * dy,
                    1e-12);
      }
    }
  }
}

// The message form (bias, running maximum over mixtures) in double and single precision.
TEST_P(DistanceTransform, MessageMaximumOverMixtures) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5), wq(0.005, 0.05), wl(-0.02, 0.02);
  const int rows = 19, cols = 27, n = rows * cols;
  DistanceTransformWorkspace ws;
  std::vector<double> msg(n), msgF(n), M(n), best(n);
  std::vector<int32_t> ix(n), iy(n), ixF(n), iyF(n), Ix(n), Iy(n), bx(n), by(n);
  std::vector<int8_t> ik(n), ikF(n), bk(n);
  for (int m = 0; m < 4; ++m) {
    std::vector<double> s(n);
    for (auto& v : s) v = u(rng);
    std::vector<float> sf(s.begin(), s.end());
    for (auto& v : s) v = static_cast<double>(static_cast<float>(v));  // same inputs for both
    const std::array<double, 4> w = {wq(rng), wl(rng), wq(rng), wl(rng)};
    const double bias = u(rng) * 0.1;
    shiftDistanceTransformMax(s.data(), rows, cols, w, 1, 2, cols, rows, 1, bias, m, m == 0, msg.data(), ix.data(),
                              iy.data(), ik.data(), ws);
    shiftDistanceTransformMaxF(sf.data(), rows, cols, w, 1, 2, cols, rows, 1, bias, m, m == 0, msgF.data(), ixF.data(),
                               iyF.data(), ikF.data(), ws);
    bruteForceDistanceTransform(s.data(), rows, cols, w, 1, 2, cols, rows, 1, M.data(), Ix.data(), Iy.data());
    for (int i = 0; i < n; ++i) {
      const double v = M[i] + bias;
      if (m == 0 || v > best[i]) {
        best[i] = v;
        bx[i] = Ix[i];
        by[i] = Iy[i];
        bk[i] = static_cast<int8_t>(m);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    ASSERT_NEAR(msg[i], best[i], 1e-12);
    ASSERT_EQ(ix[i], bx[i]);
    ASSERT_EQ(iy[i], by[i]);
    ASSERT_EQ(ik[i], bk[i]);
    ASSERT_NEAR(msgF[i], best[i], 1e-5);
    ASSERT_EQ(ixF[i], bx[i]);
    ASSERT_EQ(iyF[i], by[i]);
    ASSERT_EQ(ikF[i], bk[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, DistanceTransform, ::testing::ValuesIn(supportedKernelVariants()),
                         [](const auto& info) { return std::string(kernelVariantName(info.param)); });

// Every variant this CPU runs gives the portable loops' messages bit for bit (float sums and
// strict comparisons in the same order), on grids whose widths leave every kind of vector tail.
TEST(DistanceTransformVariants, GiveThePortableMessages) {
  struct Grid {
    int rows, cols, offx, offy, lenx, leny, step;
  };
  const Grid grids[] = {{23, 70, -3, 2, 70, 23, 1}, {41, 13, 1, -1, 13, 41, 1}, {5, 6, 0, 0, 6, 5, 1},
                        {36, 37, 2, 3, 17, 15, 2}, {66, 81, 0, 1, 81, 66, 1}, {9, 150, 4, 0, 150, 9, 1}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  std::uniform_real_distribution<double> wq(0.005, 0.05), wl(-0.02, 0.02);
  DistanceTransformWorkspace ws;
  for (const auto& g : grids) {
    const int n = g.lenx * g.leny;
    std::vector<std::vector<float>> scores(4, std::vector<float>(static_cast<std::size_t>(g.rows) * g.cols));
    std::vector<std::array<double, 4>> ws4(4);
    std::vector<double> biases(4);
    for (int m = 0; m < 4; ++m) {
      for (auto& v : scores[m]) v = u(rng);
      // Ties between mixtures: mixture 3 repeats mixture 1 with its bias.
      ws4[m] = {wq(rng), wl(rng), wq(rng), wl(rng)};
      biases[m] = u(rng) * 0.1;
    }
    scores[3] = scores[1];
    ws4[3] = ws4[1];
    biases[3] = biases[1];
    const auto run = [&](KernelVariant v, std::vector<double>& msg, std::vector<int32_t>& ix, std::vector<int32_t>& iy,
                         std::vector<int8_t>& ik) {
      useKernelVariant(v);
      msg.assign(n, 0.0);
      ix.assign(n, -1);
      iy.assign(n, -1);
      ik.assign(n, -1);
      for (int m = 0; m < 4; ++m)
        shiftDistanceTransformMaxF(scores[m].data(), g.rows, g.cols, ws4[m], g.offx, g.offy, g.lenx, g.leny, g.step,
                                   biases[m], m, m == 0, msg.data(), ix.data(), iy.data(), ik.data(), ws);
      useDefaultKernelVariant();
    };
    std::vector<double> msg0, msg;
    std::vector<int32_t> ix0, iy0, ix, iy;
    std::vector<int8_t> ik0, ik;
    run(KernelVariant::portable, msg0, ix0, iy0, ik0);
    EXPECT_EQ(std::count(ik0.begin(), ik0.end(), 3), 0) << "the earlier mixture keeps ties";
    for (KernelVariant v : supportedKernelVariants()) {
      run(v, msg, ix, iy, ik);
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(msg[i], msg0[i]) << kernelVariantName(v) << " grid " << g.cols << "x" << g.rows << " cell " << i;
        ASSERT_EQ(ix[i], ix0[i]) << kernelVariantName(v) << " cell " << i;
        ASSERT_EQ(iy[i], iy0[i]) << kernelVariantName(v) << " cell " << i;
        ASSERT_EQ(ik[i], ik0[i]) << kernelVariantName(v) << " cell " << i;
      }
    }
  }
}

}  // namespace
}  // namespace mvreid
