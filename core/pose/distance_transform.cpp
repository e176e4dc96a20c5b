#include "pose/distance_transform.hpp"

#include "pose/kernel_variant.hpp"

#include <algorithm>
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

// Offsets d = q - p whose deformation cost a d^2 + b d is at least t (a < 0: between the
// roots), widened by one; `none` when no d reaches t.
struct Offsets {
  bool none = true;
  double dlo = 0, dhi = 0;
};

Offsets offsetsAbove(double a, double b, double t) {
  const double disc = b * b + 4 * a * t;
  if (!(disc >= 0)) return {};
  const double r = std::sqrt(disc);
  const double d1 = (-b + r) / (2 * a), d2 = (-b - r) / (2 * a);
  return {false, std::floor(std::min(d1, d2)) - 1, std::ceil(std::max(d1, d2)) + 1};
}

// The offsets whose cost is at least cost(d0) - range. Not inlined (nor fillCostTable): the
// SIMD variants call them as they are, built for the base instruction set where no multiply
// and add is fused, so their windows and costs are the portable ones, bit for bit.
[[gnu::noinline]] Offsets offsetsWithin(double a, double b, int d0, double range) {
  return offsetsAbove(a, b, cost(a, b, d0) - range);
}

// Candidates p = q - d for the offsets, plus pc = clamp(q).
[[gnu::always_inline]] inline Window windowOf(const Offsets& o, int q, int n) {
  const int pc = std::clamp(q, 0, n - 1);
  if (o.none) return {pc, pc};
  const double plo = std::max(0.0, q - o.dhi), phi = std::min(static_cast<double>(n - 1), q - o.dlo);
  Window wnd{static_cast<int>(plo), static_cast<int>(phi)};
  if (plo > phi) wnd = {pc, pc};
  wnd.p0 = std::min(wnd.p0, pc);
  wnd.p1 = std::max(wnd.p1, pc);
  return wnd;
}

// The windows of one pass. For q inside [0, n) the threshold is the same, cost(0) - range, so
// its offsets are found once; outside, per q (the nearest valid p then has a cost of its own).
class Windows {
public:
  Windows(double a, double b, int n, double range)
      : a_(a), b_(b), n_(n), range_(range), inside_(offsetsWithin(a, b, 0, range)) {}
  [[gnu::always_inline]] Window at(int q) const {
    if (q >= 0 && q < n_) return windowOf(inside_, q, n_);
    return windowOf(offsetsWithin(a_, b_, q - std::clamp(q, 0, n_ - 1), range_), q, n_);
  }

private:
  double a_, b_;
  int n_;
  double range_;
  Offsets inside_;
};

// The deformation costs of one pass as floats, by offset d = q - p over every offset the pass
// meets (p < n, q = dshift + i dstep, i < m): found once, not once per output row.
[[gnu::noinline]] void fillCostTable(double a, double b, int dmin, int dmax, float* table) {
  for (int d = dmin; d <= dmax; ++d) table[d - dmin] = static_cast<float>(cost(a, b, d));
}

class CostTable {
public:
  CostTable(double a, double b, int n, int dshift, int m, int dstep, std::vector<float>& storage)
      : dmin_(dshift - (n - 1)) {
    const int dmax = dshift + (m - 1) * dstep;
    storage.resize(static_cast<std::size_t>(dmax - dmin_ + 1));
    fillCostTable(a, b, dmin_, dmax, storage.data());
    table_ = storage.data();
  }
  // For output q: the cost of candidate p is at(q)[-p].
  const float* at(int q) const { return table_ + (q - dmin_); }

private:
  int dmin_;
  const float* table_ = nullptr;
};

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
  const Windows windows(a, b, n, range);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = windows.at(q);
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
                      float* out, int32_t* arg, std::vector<float>& costs) {
  const CostTable table(a, b, n, dshift, m, dstep, costs);
  const Windows windows(a, b, n, range);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = windows.at(q);
    const float* cq = table.at(q);
    float* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    {
      const float c = cq[-wnd.p0];
      const float* src = in + static_cast<std::size_t>(wnd.p0) * w;
      for (int x = 0; x < w; ++x) {
        o[x] = c + src[x];
        g[x] = wnd.p0;
      }
    }
    for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
      const float c = cq[-p];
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
  const Windows windows(a, b, n, range);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = windows.at(q);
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
                                                   int m, int dstep, double range, float* out, int32_t* arg,
                                                   std::vector<float>& costs) {
  if (w < 8) return maxRowsPortableF(in, n, w, a, b, dshift, m, dstep, range, out, arg, costs);
  const CostTable table(a, b, n, dshift, m, dstep, costs);
  const Windows windows(a, b, n, range);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = windows.at(q);
    const float* cq = table.at(q);
    float* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    // Groups of 8 lanes; the last one overlaps the previous so no lane is left to scalar code
    // (overlapping lanes compute the same values twice).
    for (int x0 = 0; x0 < w; x0 += 8) {
      const int x = std::min(x0, w - 8);
      __m256 best = _mm256_add_ps(_mm256_set1_ps(cq[-wnd.p0]),
                                  _mm256_loadu_ps(in + static_cast<std::size_t>(wnd.p0) * w + x));
      __m256i bi = _mm256_set1_epi32(wnd.p0);
      for (int p = wnd.p0 + 1; p <= wnd.p1; ++p) {
        const __m256 v = _mm256_add_ps(_mm256_broadcast_ss(cq - p), _mm256_loadu_ps(in + static_cast<std::size_t>(p) * w + x));
        const __m256 gt = _mm256_cmp_ps(v, best, _CMP_GT_OQ);
        best = _mm256_blendv_ps(best, v, gt);
        bi = _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(bi), _mm256_castsi256_ps(_mm256_set1_epi32(p)), gt));
      }
      _mm256_storeu_ps(o + x, best);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(g + x), bi);
    }
  }
}
#define MVREID_AVX512 __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,fma")))

// G groups of 16 lanes (x0 .. x0 + 16 G), the last one masked to `last`: independent running
// maxima in flight, so the compare-and-blend chain of one group overlaps the others'. Every lane
// sees the float sums and strict comparisons of maxRowsPortableF, in the same order.
template <int G>
MVREID_AVX512 inline void maxLanesAvx512(const float* in, int w, int p0, int p1, const float* cq, int x0,
                                         __mmask16 last, float* o, int32_t* g) {
  __m512 best[G];
  __m512i bi[G];
  const __m512 c0 = _mm512_set1_ps(cq[-p0]);
  const float* row0 = in + static_cast<std::size_t>(p0) * w + x0;
  for (int k = 0; k < G; ++k) {
    const __mmask16 mk = k == G - 1 ? last : static_cast<__mmask16>(0xffff);
    best[k] = _mm512_add_ps(c0, _mm512_maskz_loadu_ps(mk, row0 + 16 * k));
    bi[k] = _mm512_set1_epi32(p0);
  }
  // p in every lane, stepped in a register: one blend per group, no broadcast from a scalar.
  __m512i pv = _mm512_set1_epi32(p0);
  const __m512i one = _mm512_set1_epi32(1);
  for (int p = p0 + 1; p <= p1; ++p) {
    const __m512 c = _mm512_set1_ps(cq[-p]);
    pv = _mm512_add_epi32(pv, one);
    const float* row = in + static_cast<std::size_t>(p) * w + x0;
    for (int k = 0; k < G; ++k) {
      const __mmask16 mk = k == G - 1 ? last : static_cast<__mmask16>(0xffff);
      const __m512 v = _mm512_add_ps(c, _mm512_maskz_loadu_ps(mk, row + 16 * k));
      const __mmask16 gt = _mm512_cmp_ps_mask(v, best[k], _CMP_GT_OQ);
      best[k] = _mm512_mask_mov_ps(best[k], gt, v);
      bi[k] = _mm512_mask_mov_epi32(bi[k], gt, pv);
    }
  }
  for (int k = 0; k < G; ++k) {
    const __mmask16 mk = k == G - 1 ? last : static_cast<__mmask16>(0xffff);
    _mm512_mask_storeu_ps(o + x0 + 16 * k, mk, best[k]);
    _mm512_mask_storeu_epi32(g + x0 + 16 * k, mk, bi[k]);
  }
}

MVREID_AVX512 void maxRowsAvx512F(const float* in, int n, int w, double a, double b, int dshift, int m, int dstep,
                                  double range, float* out, int32_t* arg, std::vector<float>& costs) {
  const CostTable table(a, b, n, dshift, m, dstep, costs);
  const Windows windows(a, b, n, range);
  for (int i = 0; i < m; ++i) {
    const int q = dshift + i * dstep;
    const Window wnd = windows.at(q);
    const float* cq = table.at(q);
    float* o = out + static_cast<std::size_t>(i) * w;
    int32_t* g = arg + static_cast<std::size_t>(i) * w;
    // All of a row's lanes in one call where they fit in 8 groups (16 registers of maxima and
    // pointers): as many independent chains as the row offers.
    int x0 = 0;
    for (; w - x0 > 128; x0 += 128) maxLanesAvx512<8>(in, w, wnd.p0, wnd.p1, cq, x0, 0xffff, o, g);
    const int rest = w - x0, groups = (rest + 15) / 16;
    const auto last = static_cast<__mmask16>(0xffffu >> (16 * groups - rest));
    switch (groups) {
      case 1: maxLanesAvx512<1>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 2: maxLanesAvx512<2>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 3: maxLanesAvx512<3>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 4: maxLanesAvx512<4>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 5: maxLanesAvx512<5>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 6: maxLanesAvx512<6>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      case 7: maxLanesAvx512<7>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
      default: maxLanesAvx512<8>(in, w, wnd.p0, wnd.p1, cq, x0, last, o, g); break;
    }
  }
}

// Smallest and largest of v[0..n) (n > 0): min and max are exact, so any order gives the same.
MVREID_AVX512 void minMaxAvx512(const float* v, std::size_t n, float& lo, float& hi) {
  __m512 l = _mm512_set1_ps(v[0]), h = l;
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 x = _mm512_loadu_ps(v + i);
    // Masked forms with every lane set: GCC 12's unmasked ones warn of an undefined operand.
    l = _mm512_maskz_min_ps(0xffff, l, x);
    h = _mm512_maskz_max_ps(0xffff, h, x);
  }
  if (i < n) {
    const auto mk = static_cast<__mmask16>((1u << (n - i)) - 1);
    l = _mm512_mask_min_ps(l, mk, l, _mm512_maskz_loadu_ps(mk, v + i));
    h = _mm512_mask_max_ps(h, mk, h, _mm512_maskz_loadu_ps(mk, v + i));
  }
  alignas(64) float ls[16], hs[16];
  _mm512_store_ps(ls, l);
  _mm512_store_ps(hs, h);
  lo = *std::min_element(ls, ls + 16);
  hi = *std::max_element(hs, hs + 16);
}

// dst (cols x rows) = transpose of src (rows x cols), 32-bit elements, in 8 x 8 tiles.
MVREID_AVX512 void transpose32(const void* srcv, int rows, int cols, void* dstv) {
  const auto* src = static_cast<const float*>(srcv);
  auto* dst = static_cast<float*>(dstv);
  const auto at = [](int r, int c, int stride) { return static_cast<std::size_t>(r) * stride + c; };
  int r0 = 0;
  for (; r0 + 8 <= rows; r0 += 8) {
    int c0 = 0;
    for (; c0 + 8 <= cols; c0 += 8) {
      __m256 r[8], t[8];
      for (int k = 0; k < 8; ++k) r[k] = _mm256_loadu_ps(src + at(r0 + k, c0, cols));
      for (int k = 0; k < 8; k += 2) {
        t[k] = _mm256_unpacklo_ps(r[k], r[k + 1]);
        t[k + 1] = _mm256_unpackhi_ps(r[k], r[k + 1]);
      }
      for (int k = 0; k < 8; k += 4) {
        r[k] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(1, 0, 1, 0));
        r[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(3, 2, 3, 2));
        r[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(1, 0, 1, 0));
        r[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(3, 2, 3, 2));
      }
      for (int k = 0; k < 4; ++k) {
        _mm256_storeu_ps(dst + at(c0 + k, r0, rows), _mm256_permute2f128_ps(r[k], r[k + 4], 0x20));
        _mm256_storeu_ps(dst + at(c0 + k + 4, r0, rows), _mm256_permute2f128_ps(r[k], r[k + 4], 0x31));
      }
    }
    for (; c0 < cols; ++c0)
      for (int k = 0; k < 8; ++k) dst[at(c0, r0 + k, rows)] = src[at(r0 + k, c0, cols)];
  }
  for (; r0 < rows; ++r0)
    for (int c = 0; c < cols; ++c) dst[at(c, r0, rows)] = src[at(r0, c, cols)];
}

// The message update of shiftDistanceTransformMaxF on row-major values and child x: 8 cells
// at a time, the double comparison of the float value plus the bias, the earlier mixture
// keeping ties.
MVREID_AVX512 void maxIntoMessageAvx512(const float* value, const int32_t* px, const int32_t* arg1, int leny,
                                        int lenx, int cols, double bias, int8_t mixture, bool first, double* msg,
                                        int32_t* Ix, int32_t* Iy, int8_t* Ik) {
  const __m512d vb = _mm512_set1_pd(bias);
  const __m128i vk = _mm_set1_epi8(mixture);
  for (int i = 0; i < leny; ++i) {
    const std::size_t r = static_cast<std::size_t>(i) * lenx;
    const int32_t* a1 = arg1 + static_cast<std::size_t>(i) * cols;
    for (int j = 0; j < lenx; j += 8) {
      const auto valid = static_cast<__mmask8>(lenx - j >= 8 ? 0xff : (1u << (lenx - j)) - 1);
      const std::size_t o = r + j;
      const __m512d v = _mm512_add_pd(_mm512_maskz_cvtps_pd(0xff, _mm256_maskz_loadu_ps(valid, value + o)), vb);
      const __mmask8 gt =
          first ? valid : _mm512_mask_cmp_pd_mask(valid, v, _mm512_maskz_loadu_pd(valid, msg + o), _CMP_GT_OQ);
      if (!gt) continue;
      const __m256i x = _mm256_maskz_loadu_epi32(gt, px + o);
      // The child's y at its x: outputs next to each other have their maxima next to each other,
      // so the 16 entries of the row from the first lane's x mostly hold them all (a permute),
      // else a gather.
      const int base = px[o];
      const __m256i idx = _mm256_sub_epi32(x, _mm256_set1_epi32(base));
      __m256i y;
      if (_mm256_mask_cmplt_epu32_mask(gt, idx, _mm256_set1_epi32(16)) == gt) {
        const int left = cols - base;  // entries of the row from base on, at least 1
        const auto m0 = static_cast<__mmask8>(left >= 8 ? 0xff : (1u << left) - 1);
        const auto m1 = static_cast<__mmask8>(left >= 16 ? 0xff : left <= 8 ? 0 : (1u << (left - 8)) - 1);
        y = _mm256_permutex2var_epi32(_mm256_maskz_loadu_epi32(m0, a1 + base), idx,
                                      _mm256_maskz_loadu_epi32(m1, a1 + base + 8));
      } else {
        y = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), gt, x, a1, 4);
      }
      _mm512_mask_storeu_pd(msg + o, gt, v);
      _mm256_mask_storeu_epi32(Ix + o, gt, x);
      _mm256_mask_storeu_epi32(Iy + o, gt, y);
      _mm_mask_storeu_epi8(Ik + o, gt, vk);
    }
  }
}
#undef MVREID_AVX512

bool avx2Dt() {
  const KernelVariant v = activeKernelVariant();
  return v == KernelVariant::avx2 || v == KernelVariant::avx512;
}
#endif

void maxRowsF(const float* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range, float* out,
              int32_t* arg, std::vector<float>& costs) {
#if defined(__x86_64__)
  switch (activeKernelVariant()) {
    case KernelVariant::avx512: return maxRowsAvx512F(in, n, w, a, b, dshift, m, dstep, range, out, arg, costs);
    case KernelVariant::avx2: return maxRowsAvx2F(in, n, w, a, b, dshift, m, dstep, range, out, arg, costs);
    case KernelVariant::portable: break;
  }
#else
  (void)costs;
#endif
  maxRowsPortableF(in, n, w, a, b, dshift, m, dstep, range, out, arg, costs);
}

void maxRows(const double* in, int n, int w, double a, double b, int dshift, int m, int dstep, double range, double* out,
             int32_t* arg) {
#if defined(__x86_64__)
  if (avx2Dt()) return maxRowsAvx2(in, n, w, a, b, dshift, m, dstep, range, out, arg);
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
  const std::size_t n2 = static_cast<std::size_t>(lenx) * leny;
  ws.ftmp.resize(n1);
  ws.arg1.resize(n1);
  ws.ftmpT.resize(n1);
  ws.foutT.resize(n2);
  ws.arg2.resize(n2);
  const auto mix = static_cast<int8_t>(mixture);
  // Ranges are widened slightly: float sums round.
  const auto widened = [](float lo, float hi) { return (hi - lo) * 1.0001 + 1e-4; };
#if defined(__x86_64__)
  if (activeKernelVariant() == KernelVariant::avx512) {
    // The same steps on whole vectors; the passes' results come back to row-major order so
    // that the message update runs over contiguous cells.
    float lo, hi;
    minMaxAvx512(score, static_cast<std::size_t>(rows) * cols, lo, hi);
    maxRowsAvx512F(score, rows, cols, ay, by, offy, leny, step, widened(lo, hi), ws.ftmp.data(), ws.arg1.data(),
                   ws.costs);
    minMaxAvx512(ws.ftmp.data(), n1, lo, hi);
    transpose32(ws.ftmp.data(), leny, cols, ws.ftmpT.data());
    maxRowsAvx512F(ws.ftmpT.data(), cols, leny, ax, bx, offx, lenx, step, widened(lo, hi), ws.foutT.data(),
                   ws.arg2.data(), ws.costs);
    ws.fout.resize(n2);
    ws.arg2T.resize(n2);
    transpose32(ws.foutT.data(), lenx, leny, ws.fout.data());
    transpose32(ws.arg2.data(), lenx, leny, ws.arg2T.data());
    maxIntoMessageAvx512(ws.fout.data(), ws.arg2T.data(), ws.arg1.data(), leny, lenx, cols, bias, mix, first, msg, Ix,
                         Iy, Ik);
    return;
  }
#endif
  float lo = score[0], hi = score[0];
  for (std::size_t i = 1; i < static_cast<std::size_t>(rows) * cols; ++i) {
    lo = std::min(lo, score[i]);
    hi = std::max(hi, score[i]);
  }
  maxRowsF(score, rows, cols, ay, by, offy, leny, step, widened(lo, hi), ws.ftmp.data(), ws.arg1.data(), ws.costs);
  float lo2 = ws.ftmp[0], hi2 = ws.ftmp[0];
  for (int i = 0; i < leny; ++i)
    for (int x = 0; x < cols; ++x) {
      const float v = ws.ftmp[static_cast<std::size_t>(i) * cols + x];
      ws.ftmpT[static_cast<std::size_t>(x) * leny + i] = v;
      lo2 = std::min(lo2, v);
      hi2 = std::max(hi2, v);
    }
  maxRowsF(ws.ftmpT.data(), cols, leny, ax, bx, offx, lenx, step, widened(lo2, hi2), ws.foutT.data(), ws.arg2.data(),
           ws.costs);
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

}  // namespace mvreid
