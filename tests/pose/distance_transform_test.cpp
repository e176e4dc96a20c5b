#include "pose/distance_transform.hpp"

#include <random>

#include <gtest/gtest.h>

namespace mvreid {
namespace {

struct Case {
  int rows, cols, offx, offy, lenx, leny, step;
};

// The fast transform, the original's envelope algorithm and a brute-force maximum agree.
TEST(DistanceTransform, AgreesWithBruteForceAndEnvelope) {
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

}  // namespace
}  // namespace mvreid
