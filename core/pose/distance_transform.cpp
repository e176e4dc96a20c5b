#include "pose/distance_transform.hpp"

#include <algorithm>
#include <limits>

namespace mvreid {
namespace {

constexpr float kInf = 1e20f;
inline int square(int x) { return x * x; }

// One dimension: lower envelope of the parabolas (a < 0 for a maximum), sampled at
// q = dshift + i * dstep. Breakpoints are float, as in the original, which decides ties.
inline void dt1d(const double* src, int sstride, double* dst, int dstride, int* ptr, int len, double a, double b,
                 int dshift, int dlen, int dstep, int* v, float* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = +kInf;
  for (int q = 1; q <= len - 1; q++) {
    float s = static_cast<float>(((src[q * sstride] - src[v[k] * sstride]) - b * (q - v[k]) +
                                  a * (square(q) - square(v[k]))) /
                                 (2 * a * (q - v[k])));
    while (s <= z[k]) {
      k--;
      s = static_cast<float>(((src[q * sstride] - src[v[k] * sstride]) - b * (q - v[k]) +
                              a * (square(q) - square(v[k]))) /
                             (2 * a * (q - v[k])));
    }
    k++;
    v[k] = q;
    z[k] = s;
    z[k + 1] = +kInf;
  }
  k = 0;
  int q = dshift;
  for (int i = 0; i <= dlen - 1; i++) {
    while (z[k + 1] < static_cast<float>(q)) k++;
    dst[i * dstride] = a * square(q - v[k]) + b * (q - v[k]) + src[v[k] * sstride];
    ptr[i] = v[k];
    q += dstep;
  }
}

}  // namespace

void shiftDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                            int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy,
                            DistanceTransformWorkspace& ws) {
  // Negated weights define the cost, as the original does.
  const double ax = -w[0], bx = -w[1], ay = -w[2], by = -w[3];
  const int n = std::max(rows, cols) + 2;
  ws.v.resize(n);
  ws.z.resize(n + 1);
  ws.tmp.resize(static_cast<std::size_t>(leny) * cols);
  ws.tmpIy.resize(static_cast<std::size_t>(leny) * cols);
  std::vector<int> colPtr(leny);
  // Along y for every child column: tmp[i][x], i < leny.
  for (int x = 0; x < cols; ++x) {
    dt1d(score + x, cols, ws.tmp.data() + x, cols, colPtr.data(), rows, ay, by, offy, leny, step, ws.v.data(),
         ws.z.data());
    for (int i = 0; i < leny; ++i) ws.tmpIy[static_cast<std::size_t>(i) * cols + x] = colPtr[i];
  }
  // Along x for every output row.
  std::vector<int> rowPtr(lenx);
  for (int y = 0; y < leny; ++y) {
    const double* src = ws.tmp.data() + static_cast<std::size_t>(y) * cols;
    double* dst = M + static_cast<std::size_t>(y) * lenx;
    dt1d(src, 1, dst, 1, rowPtr.data(), cols, ax, bx, offx, lenx, step, ws.v.data(), ws.z.data());
    int32_t* ix = Ix + static_cast<std::size_t>(y) * lenx;
    int32_t* iy = Iy + static_cast<std::size_t>(y) * lenx;
    const int* ty = ws.tmpIy.data() + static_cast<std::size_t>(y) * cols;
    for (int i = 0; i < lenx; ++i) {
      ix[i] = rowPtr[i];
      iy[i] = ty[rowPtr[i]];
    }
  }
}

void bruteForceDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                                 int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy) {
  for (int j = 0; j < leny; ++j)
    for (int i = 0; i < lenx; ++i) {
      const int qx = offx + i * step, qy = offy + j * step;
      double best = -std::numeric_limits<double>::infinity();
      int bx = 0, by = 0;
      for (int px = 0; px < cols; ++px)
        for (int py = 0; py < rows; ++py) {
          const double d = qx - px, e = qy - py;
          const double s = score[static_cast<std::size_t>(py) * cols + px] - w[0] * d * d - w[1] * d - w[2] * e * e -
                           w[3] * e;
          if (s > best) {
            best = s;
            bx = px;
            by = py;
          }
        }
      M[static_cast<std::size_t>(j) * lenx + i] = best;
      Ix[static_cast<std::size_t>(j) * lenx + i] = bx;
      Iy[static_cast<std::size_t>(j) * lenx + i] = by;
    }
}

}  // namespace mvreid
