#include "pose/distance_transform.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <limits>
#include <vector>

namespace mvreid {
namespace {

constexpr float kInf = 1e20f;
inline int square(int x) { return x * x; }

// One dimension: upper envelope of the parabolas (a < 0), sampled at q = dshift + i * dstep.
// Breakpoints are float, as in the original, which decides ties. inv[d] = 1 / (2 a d): a
// multiplication instead of the original's division gives the same float breakpoints
// except when the two double quotients straddle a float rounding boundary (~2^-29).
template <int SStride>
inline void dt1d(const double* src, int sstride, double* dst, int dstride, int* ptr, int len, double a, double b,
                 const double* inv, int dshift, int dlen, int dstep, int* v, float* z) {
  const int ss = SStride > 0 ? SStride : sstride;
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = +kInf;
  for (int q = 1; q <= len - 1; q++) {
    float s;
    for (;;) {
      const int vk = v[k];
      // ((src[q] - src[vk]) - b (q - vk) + a (q^2 - vk^2)) / (2 a (q - vk)), grouped as the original.
      s = static_cast<float>(((src[q * ss] - src[vk * ss]) - b * (q - vk) + a * (square(q) - square(vk))) *
                             inv[q - vk]);
      if (s > z[k]) break;
      k--;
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
    const int vk = v[k];
    dst[i * dstride] = a * square(q - vk) + b * (q - vk) + src[vk * ss];
    ptr[i] = vk;
    q += dstep;
  }
}

}  // namespace

void envelopeDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                               int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy,
                               DistanceTransformWorkspace& ws) {
  // Negated weights define the cost, as the original does.
  const double ax = -w[0], bx = -w[1], ay = -w[2], by = -w[3];
  const int n = std::max(rows, cols) + 2;
  ws.v.resize(n);
  ws.z.resize(n + 1);
  ws.invx.resize(n);
  ws.invy.resize(n);
  for (int d = 1; d < n; ++d) {
    ws.invx[d] = 1.0 / (2 * ax * d);
    ws.invy[d] = 1.0 / (2 * ay * d);
  }
  ws.tmp.resize(static_cast<std::size_t>(leny) * cols);
  ws.tmpIy.resize(static_cast<std::size_t>(leny) * cols);
  ws.ptr.resize(std::max(lenx, leny));
  int* ptr = ws.ptr.data();
  // Along y for every child column: tmp[i][x], i < leny.
  for (int x = 0; x < cols; ++x) {
    dt1d<0>(score + x, cols, ws.tmp.data() + x, cols, ptr, rows, ay, by, ws.invy.data(), offy, leny, step, ws.v.data(),
            ws.z.data());
    for (int i = 0; i < leny; ++i) ws.tmpIy[static_cast<std::size_t>(i) * cols + x] = ptr[i];
  }
  // Along x for every output row.
  for (int y = 0; y < leny; ++y) {
    const double* src = ws.tmp.data() + static_cast<std::size_t>(y) * cols;
    double* dst = M + static_cast<std::size_t>(y) * lenx;
    dt1d<1>(src, 1, dst, 1, ptr, cols, ax, bx, ws.invx.data(), offx, lenx, step, ws.v.data(), ws.z.data());
    int32_t* ix = Ix + static_cast<std::size_t>(y) * lenx;
    int32_t* iy = Iy + static_cast<std::size_t>(y) * lenx;
    const int* ty = ws.tmpIy.data() + static_cast<std::size_t>(y) * cols;
    for (int i = 0; i < lenx; ++i) {
      ix[i] = ptr[i];
      iy[i] = ty[ptr[i]];
    }
  }
}

namespace {

// out[i][x] = max over p of in[p][x] + a (q - p)^2 + b (q - p), q = dshift + i * dstep, with
// the first (smallest) p on ties. Only candidates that can reach the value at the nearest
// valid p = clamp(q) are visited: with R the range of `in`, any p whose deformation cost is
// more than R below that one's is strictly worse, so the window is exact. Rows of `in` are
// independent lanes (SIMD over x).
struct Window {
  int p0, p1;  // inclusive candidate range
};

inline double cost(double a, double b, int d) { return a * square(d) + b * d; }

// Candidates p whose deformation cost a d^2 + b d (d = q - p) is at least t, plus pc = clamp(q).
Window windowAbove(double a, double b, int q, int n, double t) {
  const int pc = std::clamp(q, 0, n - 1);
  // a d^2 + b d >= t, a < 0: d between the roots.
  const double disc = b * b + 4 * a * t;
  if (!(disc >= 0)) return {pc, pc};
  const double r = std::sqrt(disc);
  const double d1 = (-b + r) / (2 * a), d2 = (-b - r) / (2 * a);
  const double dlo = std::floor(std::min(d1, d2)) - 1, dhi = std::ceil(std::max(d1, d2)) + 1;
  // p = q - d
  const double plo = std::max(0.0, q - dhi), phi = std::min(static_cast<double>(n - 1), q - dlo);
  Window wnd{static_cast<int>(plo), static_cast<int>(phi)};
  if (plo > phi) wnd = {pc, pc};
  wnd.p0 = std::min(wnd.p0, pc);
  wnd.p1 = std::max(wnd.p1, pc);
  return wnd;
}

Window window(double a, double b, int q, int n, double range) {
  const int pc = std::clamp(q, 0, n - 1);
  return windowAbove(a, b, q, n, cost(a, b, q - pc) - range);
}

double rangeOf(const double* v, std::size_t n) {
  double lo = v[0], hi = v[0];
  for (std::size_t i = 1; i < n; ++i) {
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
  }
  return hi - lo;
}

void maxRowsPortable(const double* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range,
                     double* out, int32_t* arg) {
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = window(a, b, q, n, range);
    double* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    {
      const double c = cost(a, b, q - wnd.p0);
      const double* src = in + static_cast<std::size_t>(wnd.p0) * w;
      for (int x = 0; x < w; ++x) {
        o[x] = c + src[x];
        g[x] = wnd.p0;
      }
    }
    for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
      const double c = cost(a, b, q - p);
      const double* src = in + static_cast<std::size_t>(p) * w;
      for (int x = 0; x < w; ++x) {
        const double v = c + src[x];
        if (v > o[x]) {
          o[x] = v;
          g[x] = p;
        }
      }
    }
  }
}

void maxRowsPortableF(const float* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range,
                      float* out, int32_t* arg) {
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = window(a, b, q, n, range);
    float* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    {
      const float c = static_cast<float>(cost(a, b, q - wnd.p0));
      const float* src = in + static_cast<std::size_t>(wnd.p0) * w;
      for (int x = 0; x < w; ++x) {
        o[x] = c + src[x];
        g[x] = wnd.p0;
      }
    }
    for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
      const float c = static_cast<float>(cost(a, b, q - p));
      const float* src = in + static_cast<std::size_t>(p) * w;
      for (int x = 0; x < w; ++x) {
        const float v = c + src[x];
        const bool gt = v > o[x];
        o[x] = gt ? v : o[x];
        g[x] = gt ? p : g[x];
      }
    }
  }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void maxRowsAvx2(const double* in, int n, int w, double a, double b, int dshift,
                                                  int m, int dstep, double range, double* out, int32_t* arg) {
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = window(a, b, q, n, range);
    double* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    int x = 0;
    for (; x + 4 <= w; x += 4) {
      __m256d best = _mm256_add_pd(_mm256_set1_pd(cost(a, b, q - wnd.p0)),
                                   _mm256_loadu_pd(in + static_cast<std::size_t>(wnd.p0) * w + x));
      __m256d bi = _mm256_set1_pd(wnd.p0);
      for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
        const __m256d v = _mm256_add_pd(_mm256_set1_pd(cost(a, b, q - p)),
                                        _mm256_loadu_pd(in + static_cast<std::size_t>(p) * w + x));
        const __m256d gt = _mm256_cmp_pd(v, best, _CMP_GT_OQ);
        best = _mm256_blendv_pd(best, v, gt);
        bi = _mm256_blendv_pd(bi, _mm256_set1_pd(p), gt);
      }
      _mm256_storeu_pd(o + x, best);
      const __m128i idx = _mm256_cvtpd_epi32(bi);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(g + x), idx);
    }
    for (; x < w; ++x) {
      double bv = cost(a, b, q - wnd.p0) + in[static_cast<std::size_t>(wnd.p0) * w + x];
      int bp = wnd.p0;
      for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
        const double v = cost(a, b, q - p) + in[static_cast<std::size_t>(p) * w + x];
        if (v > bv) {
          bv = v;
          bp = p;
        }
      }
      o[x] = bv;
      g[x] = bp;
    }
  }
}
__attribute__((target("avx2"))) void maxRowsAvx2F(const float* in, int n, int w, double a, double b, int dshift,
                                                   int m, int dstep, double range, float* out, int32_t* arg) {
  if (w < 8) return maxRowsPortableF(in, n, w, a, b, dshift, m, dstep, range, out, arg);
  std::vector<float> costs(n);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = window(a, b, q, n, range);
    for (int p = wnd.p0; p <= wnd.p1; ++p) costs[p] = static_cast<float>(cost(a, b, q - p));
    float* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    // Groups of 8 lanes; the last one overlaps the previous so no lane is left to scalar code
    // (overlapping lanes compute the same values twice).
    for (int x0 = 0; x0 < w; x0 += 8) {
      const int x = std::min(x0, w - 8);
      __m256 best = _mm256_add_ps(_mm256_set1_ps(costs[wnd.p0]),
                                  _mm256_loadu_ps(in + static_cast<std::size_t>(wnd.p0) * w + x));
      __m256i bi = _mm256_set1_epi32(wnd.p0);
      for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
        const __m256 v = _mm256_add_ps(_mm256_broadcast_ss(&costs[p]), _mm256_loadu_ps(in + static_cast<std::size_t>(p) * w + x));
        const __m256 gt = _mm256_cmp_ps(v, best, _CMP_GT_OQ);
        best = _mm256_blendv_ps(best, v, gt);
        bi = _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(bi), _mm256_castsi256_ps(_mm256_set1_epi32(p)), gt));
      }
      _mm256_storeu_ps(o + x, best);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(g + x), bi);
    }
  }
}
std::atomic<bool> g_forcePortableDt{false};
bool haveAvx2Dt() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have && !g_forcePortableDt.load(std::memory_order_relaxed);
}
#endif

void maxRowsF(const float* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range, float* out,
              int32_t* arg) {
#if defined(__x86_64__)
  if (haveAvx2Dt()) return maxRowsAvx2F(in, n, w, a, b, dshift, m, dstep, range, out, arg);
#endif
  maxRowsPortableF(in, n, w, a, b, dshift, m, dstep, range, out, arg);
}

void maxRows(const double* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range, double* out,
             int32_t* arg) {
#if defined(__x86_64__)
  if (haveAvx2Dt()) return maxRowsAvx2(in, n, w, a, b, dshift, m, dstep, range, out, arg);
#endif
  maxRowsPortable(in, n, w, a, b, dshift, m, dstep, range, out, arg);
}

}  // namespace

namespace {

// Both windowed passes; results in ws.outT ([x][y] of the output grid), ws.arg2 (child x) and
// ws.arg1 (child y per pass-1 row and child x).
void windowedPasses(const double* score, int rows, int cols, double ax, double bx, double ay, double by, int offx,
                    int offy, int lenx, int leny, int step, DistanceTransformWorkspace& ws) {
  const std::size_t n1 = static_cast<std::size_t>(leny) * cols;
  ws.tmp.resize(n1);
  ws.arg1.resize(n1);
  // Along y, lanes over x: tmp[i][x].
  maxRows(score, rows, cols, ay, by, offy, leny, step, rangeOf(score, static_cast<std::size_t>(rows) * cols),
          ws.tmp.data(), ws.arg1.data());
  // Along x on the transpose, lanes over y: outT[j][i].
  ws.tmpT.resize(n1);
  for (int i = 0; i < leny; ++i)
    for (int x = 0; x < cols; ++x)
      ws.tmpT[static_cast<std::size_t>(x) * leny + i] = ws.tmp[static_cast<std::size_t>(i) * cols + x];
  const std::size_t n2 = static_cast<std::size_t>(lenx) * leny;
  ws.outT.resize(n2);
  ws.arg2.resize(n2);
  maxRows(ws.tmpT.data(), cols, leny, ax, bx, offx, lenx, step, rangeOf(ws.tmpT.data(), n1), ws.outT.data(),
          ws.arg2.data());
}

}  // namespace

void shiftDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                            int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy,
                            DistanceTransformWorkspace& ws) {
  const double ax = -w[0], bx = -w[1], ay = -w[2], by = -w[3];
  if (rows <= 0 || cols <= 0 || lenx <= 0 || leny <= 0) return;
  if (!(ax < 0) || !(ay < 0)) {  // not a maximum of concave parabolas: the original's algorithm
    envelopeDistanceTransform(score, rows, cols, w, offx, offy, lenx, leny, step, M, Ix, Iy, ws);
    return;
  }
  windowedPasses(score, rows, cols, ax, bx, ay, by, offx, offy, lenx, leny, step, ws);
  for (int i = 0; i < leny; ++i)
    for (int j = 0; j < lenx; ++j) {
      const std::size_t t = static_cast<std::size_t>(j) * leny + i, o = static_cast<std::size_t>(i) * lenx + j;
      M[o] = ws.outT[t];
      const int px = ws.arg2[t];
      Ix[o] = px;
      Iy[o] = ws.arg1[static_cast<std::size_t>(i) * cols + px];
    }
}

void shiftDistanceTransformMax(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                               int offy, int lenx, int leny, int step, double bias, int mixture, bool first,
                               double* msg, int32_t* Ix, int32_t* Iy, int8_t* Ik, DistanceTransformWorkspace& ws) {
  const double ax = -w[0], bx = -w[1], ay = -w[2], by = -w[3];
  if (rows <= 0 || cols <= 0 || lenx <= 0 || leny <= 0) return;
  const std::size_t n = static_cast<std::size_t>(lenx) * leny;
  if (!(ax < 0) || !(ay < 0)) {
    ws.M.resize(n);
    ws.Ix.resize(n);
    ws.Iy.resize(n);
    envelopeDistanceTransform(score, rows, cols, w, offx, offy, lenx, leny, step, ws.M.data(), ws.Ix.data(),
                              ws.Iy.data(), ws);
    for (std::size_t o = 0; o < n; ++o) {
      const double v = ws.M[o] + bias;
      if (first || v > msg[o]) {
        msg[o] = v;
        Ix[o] = ws.Ix[o];
        Iy[o] = ws.Iy[o];
        Ik[o] = static_cast<int8_t>(mixture);
      }
    }
    return;
  }
  windowedPasses(score, rows, cols, ax, bx, ay, by, offx, offy, lenx, leny, step, ws);
  const auto mix = static_cast<int8_t>(mixture);
  for (int i = 0; i < leny; ++i) {
    const int32_t* a1 = ws.arg1.data() + static_cast<std::size_t>(i) * cols;
    double* mrow = msg + static_cast<std::size_t>(i) * lenx;
    int32_t* xrow = Ix + static_cast<std::size_t>(i) * lenx;
    int32_t* yrow = Iy + static_cast<std::size_t>(i) * lenx;
    int8_t* krow = Ik + static_cast<std::size_t>(i) * lenx;
    if (first) {
      for (int j = 0; j < lenx; ++j) {
        const std::size_t t = static_cast<std::size_t>(j) * leny + i;
        const int px = ws.arg2[t];
        mrow[j] = ws.outT[t] + bias;
        xrow[j] = px;
        yrow[j] = a1[px];
        krow[j] = mix;
      }
    } else {
      // Branch-free select: the earlier mixture keeps ties.
      for (int j = 0; j < lenx; ++j) {
        const std::size_t t = static_cast<std::size_t>(j) * leny + i;
        const int px = ws.arg2[t];
        const double v = ws.outT[t] + bias;
        const bool gt = v > mrow[j];
        mrow[j] = gt ? v : mrow[j];
        xrow[j] = gt ? px : xrow[j];
        yrow[j] = gt ? a1[px] : yrow[j];
        krow[j] = gt ? mix : krow[j];
      }
    }
  }
}

void shiftDistanceTransformMaxF(const float* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                                int offy, int lenx, int leny, int step, double bias, int mixture, bool first,
                                double* msg, int32_t* Ix, int32_t* Iy, int8_t* Ik, DistanceTransformWorkspace& ws) {
  const double ax = -w[0], bx = -w[1], ay = -w[2], by = -w[3];
  if (rows <= 0 || cols <= 0 || lenx <= 0 || leny <= 0) return;
  if (!(ax < 0) || !(ay < 0)) {
    std::vector<double> d(score, score + static_cast<std::size_t>(rows) * cols);
    shiftDistanceTransformMax(d.data(), rows, cols, w, offx, offy, lenx, leny, step, bias, mixture, first, msg, Ix, Iy,
                              Ik, ws);
    return;
  }
  const std::size_t n1 = static_cast<std::size_t>(leny) * cols;
  ws.ftmp.resize(n1);
  ws.arg1.resize(n1);
  float lo = score[0], hi = score[0];
  for (std::size_t i = 1; i < static_cast<std::size_t>(rows) * cols; ++i) {
    lo = std::min(lo, score[i]);
    hi = std::max(hi, score[i]);
  }
  // Ranges are widened slightly: float sums round.
  maxRowsF(score, rows, cols, ay, by, offy, leny, step, (hi - lo) * 1.0001 + 1e-4, ws.ftmp.data(), ws.arg1.data());
  ws.ftmpT.resize(n1);
  float lo2 = ws.ftmp[0], hi2 = ws.ftmp[0];
  for (int i = 0; i < leny; ++i)
    for (int x = 0; x < cols; ++x) {
      const float v = ws.ftmp[static_cast<std::size_t>(i) * cols + x];
      ws.ftmpT[static_cast<std::size_t>(x) * leny + i] = v;
      lo2 = std::min(lo2, v);
      hi2 = std::max(hi2, v);
    }
  const std::size_t n2 = static_cast<std::size_t>(lenx) * leny;
  ws.foutT.resize(n2);
  ws.arg2.resize(n2);
  maxRowsF(ws.ftmpT.data(), cols, leny, ax, bx, offx, lenx, step, (hi2 - lo2) * 1.0001 + 1e-4, ws.foutT.data(),
           ws.arg2.data());
  const auto mix = static_cast<int8_t>(mixture);
  for (int i = 0; i < leny; ++i) {
    const int32_t* a1 = ws.arg1.data() + static_cast<std::size_t>(i) * cols;
    double* mrow = msg + static_cast<std::size_t>(i) * lenx;
    int32_t* xrow = Ix + static_cast<std::size_t>(i) * lenx;
    int32_t* yrow = Iy + static_cast<std::size_t>(i) * lenx;
    int8_t* krow = Ik + static_cast<std::size_t>(i) * lenx;
    for (int j = 0; j < lenx; ++j) {
      const std::size_t t = static_cast<std::size_t>(j) * leny + i;
      const int px = ws.arg2[t];
      const double v = static_cast<double>(ws.foutT[t]) + bias;
      const bool gt = first || v > mrow[j];
      mrow[j] = gt ? v : mrow[j];
      xrow[j] = gt ? px : xrow[j];
      yrow[j] = gt ? a1[px] : yrow[j];
      krow[j] = gt ? mix : krow[j];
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

void forcePortableDistanceTransform(bool on) {
#if defined(__x86_64__)
  g_forcePortableDt = on;
#else
  (void)on;
#endif
}

}  // namespace mvreid
