#include "pose/feature_pyramid.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "pose/kernel_variant.hpp"
#include "util/error.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define MVREID_X86 1
#endif

// No fused multiply-adds anywhere in this file: the SIMD variants enable instruction sets that
// have them, and the compilers would contract the original's products and sums (GCC even across
// statements and intrinsics), changing the features' last bits. The SIMD variants' lane helpers
// pass registers by value; they have internal linkage and are inlined into the variants' entry
// points, so the ABI the compilers warn about is never used in a call.
#if defined(__clang__)
#pragma clang fp contract(off)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

// Numerics follow the original release bit for bit where it matters for parity: the same
// summation orders, float histograms and norms, double gradients, and the pixel traversal
// order (columns outer, rows inner) of its MATLAB column-major loops.

namespace mvreid {

RgbImage rgbImageFromMat(const cv::Mat& image) {
  if (image.empty()) throw Error("image is empty");
  if (image.depth() != CV_8U) throw Error("", "", "image", "expected an 8-bit image");
  cv::Mat bgr;
  if (image.channels() == 3) {
    bgr = image;
  } else if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    throw Error("", "", "image", "expected 1, 3 or 4 channels");
  }
  RgbImage out;
  out.rows = bgr.rows;
  out.cols = bgr.cols;
  out.data.resize(static_cast<std::size_t>(3) * out.rows * out.cols);
  double* r = out.plane(0);
  double* g = out.plane(1);
  double* b = out.plane(2);
  for (int y = 0; y < bgr.rows; ++y) {
    const auto* p = bgr.ptr<uint8_t>(y);
    const std::size_t o = static_cast<std::size_t>(y) * out.cols;
    for (int x = 0; x < bgr.cols; ++x) {
      b[o + x] = p[3 * x + 0];
      g[o + x] = p[3 * x + 1];
      r[o + x] = p[3 * x + 2];
    }
  }
  return out;
}

namespace {

struct Tap {
  int src, dst;
  double alpha;
};

// The interpolation taps of the original's 1-D resize from n to m samples.
std::vector<Tap> resizeTaps(int n, int m) {
  const double scale = static_cast<double>(m) / static_cast<double>(n);
  const double invscale = static_cast<double>(n) / static_cast<double>(m);
  std::vector<Tap> taps;
  for (int d = 0; d < m; ++d) {
    const double f1 = d * invscale;
    const double f2 = f1 + invscale;
    const int s1 = static_cast<int>(std::ceil(f1));
    const int s2 = static_cast<int>(std::floor(f2));
    if (s1 - f1 > 1e-3) taps.push_back({s1 - 1, d, (s1 - f1) * scale});
    for (int s = s1; s < s2; ++s) taps.push_back({s, d, scale});
    if (f2 - s2 > 1e-3) taps.push_back({std::min(s2, n - 1), d, (f2 - s2) * scale});
  }
  return taps;
}

// One 1-D reduce of n samples (stride `stride` in `s`) into m = round(n/2) samples.
template <typename Get, typename Put>
void reduce1d(int n, int m, Get s, Put put) {
  if (m < 3) {
    // Degenerate sizes the original does not handle: clamp-to-edge filtering.
    for (int d = 0; d < m; ++d) {
      auto at = [&](int i) { return s(std::clamp(i, 0, n - 1)); };
      const int c = 2 * d;
      put(d, at(c - 2) * 0.0625 + at(c - 1) * .25 + at(c) * .375 + at(c + 1) * .25 + at(c + 2) * .0625);
    }
    return;
  }
  put(0, s(0) * .6875 + s(1) * .2500 + s(2) * .0625);
  for (int y = 1; y < m - 2; ++y) {
    const int c = 2 * y;
    put(y, s(c - 2) * 0.0625 + s(c - 1) * .25 + s(c) * .375 + s(c + 1) * .25 + s(c + 2) * .0625);
  }
  {
    const int c = 2 * (m - 2);
    if (m * 2 <= n)
      put(m - 2, s(c - 2) * 0.0625 + s(c - 1) * .25 + s(c) * .375 + s(c + 1) * .25 + s(c + 2) * .0625);
    else
      put(m - 2, s(c + 1) * .3125 + s(c) * .3750 + s(c - 1) * .2500 + s(c - 2) * .0625);
  }
  {
    const int c = 2 * (m - 1);
    put(m - 1, s(c) * .6875 + s(c - 1) * .2500 + s(c - 2) * .0625);
  }
}

// The original's resize and reduce, as its loops run them (the portable variant).
RgbImage resizePortable(const RgbImage& src, double scale) {
  RgbImage dst;
  dst.rows = static_cast<int>(std::round(src.rows * scale));
  dst.cols = static_cast<int>(std::round(src.cols * scale));
  dst.data.assign(static_cast<std::size_t>(3) * dst.rows * dst.cols, 0.0);
  if (dst.rows == 0 || dst.cols == 0) return dst;
  const auto ty = resizeTaps(src.rows, dst.rows);
  const auto tx = resizeTaps(src.cols, dst.cols);
  std::vector<double> tmp(static_cast<std::size_t>(dst.rows) * src.cols);
  for (int c = 0; c < 3; ++c) {
    const double* s = src.plane(c);
    std::fill(tmp.begin(), tmp.end(), 0.0);
    // Vertical pass first, as the original (its first pass runs along MATLAB columns).
    for (const Tap& t : ty) {
      const double* in = s + static_cast<std::size_t>(t.src) * src.cols;
      double* out = tmp.data() + static_cast<std::size_t>(t.dst) * src.cols;
      for (int x = 0; x < src.cols; ++x) out[x] += t.alpha * in[x];
    }
    double* d = dst.plane(c);
    for (int y = 0; y < dst.rows; ++y) {
      const double* in = tmp.data() + static_cast<std::size_t>(y) * src.cols;
      double* out = d + static_cast<std::size_t>(y) * dst.cols;
      for (const Tap& t : tx) out[t.dst] += t.alpha * in[t.src];
    }
  }
  return dst;
}

RgbImage reducePortable(const RgbImage& src) {
  RgbImage dst;
  dst.rows = static_cast<int>(std::round(src.rows * .5));
  dst.cols = static_cast<int>(std::round(src.cols * .5));
  dst.data.assign(static_cast<std::size_t>(3) * dst.rows * dst.cols, 0.0);
  if (dst.rows == 0 || dst.cols == 0) return dst;
  std::vector<double> tmp(static_cast<std::size_t>(dst.rows) * src.cols);
  const int sc = src.cols, dc = dst.cols;
  for (int c = 0; c < 3; ++c) {
    const double* s = src.plane(c);
    for (int x = 0; x < sc; ++x)
      reduce1d(
          src.rows, dst.rows, [&](int i) { return s[static_cast<std::size_t>(i) * sc + x]; },
          [&](int i, double v) { tmp[static_cast<std::size_t>(i) * sc + x] = v; });
    double* d = dst.plane(c);
    for (int y = 0; y < dst.rows; ++y) {
      const double* row = tmp.data() + static_cast<std::size_t>(y) * sc;
      double* out = d + static_cast<std::size_t>(y) * dc;
      reduce1d(
          sc, dc, [&](int i) { return row[i]; }, [&](int i, double v) { out[i] = v; });
    }
  }
  return dst;
}

#ifdef MVREID_X86
// The SIMD variants run both passes of resize and reduce as passes along the columns of a
// plane, on registers of adjacent columns (GCC's vector extensions, lowered to AVX2 or AVX-512
// where the variant's entry point inlines them): the horizontal pass on the transposed plane.
// Every element sees the original's products and sums in the original's order.
typedef double Lanes4 __attribute__((vector_size(32)));
typedef double Lanes8 __attribute__((vector_size(64)));

template <typename L>
inline L loadLanes(const double* p) {
  L v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename L>
inline void storeLanes(double* p, const L& v) {
  std::memcpy(p, &v, sizeof v);
}

// out[x][y] = in[y][x] for an in of rows x cols: tiles of N x N through registers (Tile), the
// edges one by one.
template <int N, void (*Tile)(const double*, std::size_t, double*, std::size_t)>
void transposePlane(const double* in, int rows, int cols, double* out) {
  int y0 = 0;
  for (; y0 + N <= rows; y0 += N) {
    int x0 = 0;
    for (; x0 + N <= cols; x0 += N)
      Tile(in + static_cast<std::size_t>(y0) * cols + x0, static_cast<std::size_t>(cols),
           out + static_cast<std::size_t>(x0) * rows + y0, static_cast<std::size_t>(rows));
    for (int y = y0; y < y0 + N; ++y)
      for (int x = x0; x < cols; ++x) out[static_cast<std::size_t>(x) * rows + y] = in[static_cast<std::size_t>(y) * cols + x];
  }
  for (int y = y0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) out[static_cast<std::size_t>(x) * rows + y] = in[static_cast<std::size_t>(y) * cols + x];
}

__attribute__((target("avx2"))) void tile4Avx2(const double* in, std::size_t is, double* out, std::size_t os) {
  const __m256d r0 = _mm256_loadu_pd(in), r1 = _mm256_loadu_pd(in + is);
  const __m256d r2 = _mm256_loadu_pd(in + 2 * is), r3 = _mm256_loadu_pd(in + 3 * is);
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  _mm256_storeu_pd(out, _mm256_permute2f128_pd(t0, t2, 0x20));
  _mm256_storeu_pd(out + os, _mm256_permute2f128_pd(t1, t3, 0x20));
  _mm256_storeu_pd(out + 2 * os, _mm256_permute2f128_pd(t0, t2, 0x31));
  _mm256_storeu_pd(out + 3 * os, _mm256_permute2f128_pd(t1, t3, 0x31));
}

// Two-source permutes only (GCC 12 warns of its own undefined sources in _mm512_unpacklo_pd and
// _mm512_shuffle_f64x2): pairs of rows interleaved, then pairs of pairs, then the halves.
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"))) void tile8Avx512(const double* in, std::size_t is,
                                                                             double* out, std::size_t os) {
  const __m512i evens = _mm512_setr_epi64(0, 8, 2, 10, 4, 12, 6, 14), odds = _mm512_setr_epi64(1, 9, 3, 11, 5, 13, 7, 15);
  const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), high = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512i first = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11), second = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  __m512d r[8], t[8], u[8];
  for (int i = 0; i < 8; ++i) r[i] = _mm512_loadu_pd(in + i * is);
  for (int i = 0; i < 8; i += 2) {
    t[i] = _mm512_permutex2var_pd(r[i], evens, r[i + 1]);     // rows i, i+1 at columns 0, 2, 4, 6
    t[i + 1] = _mm512_permutex2var_pd(r[i], odds, r[i + 1]);  // at columns 1, 3, 5, 7
  }
  for (int i = 0; i < 8; i += 4)
    for (int k = 0; k < 2; ++k) {
      u[i + k] = _mm512_permutex2var_pd(t[i + k], low, t[i + k + 2]);       // rows i..i+3 at columns k, k + 4
      u[i + k + 2] = _mm512_permutex2var_pd(t[i + k], high, t[i + k + 2]);  // at columns k + 2, k + 6
    }
  // u[k] (rows 0-3) and u[4 + k] (rows 4-7) hold columns k and k + 4.
  for (int k = 0; k < 4; ++k) {
    _mm512_storeu_pd(out + k * os, _mm512_permutex2var_pd(u[k], first, u[4 + k]));
    _mm512_storeu_pd(out + (k + 4) * os, _mm512_permutex2var_pd(u[k], second, u[4 + k]));
  }
}

// dst[t.dst][x] += t.alpha * src[t.src][x] for every tap, in order (dst zeroed, cols wide).
template <typename L>
void tapColumns(const double* src, int cols, const std::vector<Tap>& taps, double* dst) {
  constexpr int N = sizeof(L) / sizeof(double);
  for (const Tap& t : taps) {
    const double* in = src + static_cast<std::size_t>(t.src) * cols;
    double* out = dst + static_cast<std::size_t>(t.dst) * cols;
    int x = 0;
    for (; x + N <= cols; x += N) storeLanes(out + x, loadLanes<L>(out + x) + t.alpha * loadLanes<L>(in + x));
    for (; x < cols; ++x) out[x] += t.alpha * in[x];
  }
}

// reduce1d down each column of an n x cols plane into m rows.
template <typename L>
void reduceColumns(const double* src, int n, int cols, int m, double* dst) {
  constexpr int N = sizeof(L) / sizeof(double);
  int x = 0;
  for (; x + N <= cols; x += N)
    reduce1d(
        n, m, [&](int i) { return loadLanes<L>(src + static_cast<std::size_t>(i) * cols + x); },
        [&](int i, const L& v) { storeLanes(dst + static_cast<std::size_t>(i) * cols + x, v); });
  for (; x < cols; ++x)
    reduce1d(
        n, m, [&](int i) { return src[static_cast<std::size_t>(i) * cols + x]; },
        [&](int i, double v) { dst[static_cast<std::size_t>(i) * cols + x] = v; });
}

template <typename L, void (*Transpose)(const double*, int, int, double*)>
RgbImage resizeLanes(const RgbImage& src, double scale) {
  RgbImage dst;
  dst.rows = static_cast<int>(std::round(src.rows * scale));
  dst.cols = static_cast<int>(std::round(src.cols * scale));
  dst.data.assign(static_cast<std::size_t>(3) * dst.rows * dst.cols, 0.0);
  if (dst.rows == 0 || dst.cols == 0) return dst;
  const auto ty = resizeTaps(src.rows, dst.rows);
  const auto tx = resizeTaps(src.cols, dst.cols);
  std::vector<double> tmp(static_cast<std::size_t>(dst.rows) * src.cols), tmpT(tmp.size());
  std::vector<double> outT(static_cast<std::size_t>(dst.cols) * dst.rows);
  for (int c = 0; c < 3; ++c) {
    std::fill(tmp.begin(), tmp.end(), 0.0);
    tapColumns<L>(src.plane(c), src.cols, ty, tmp.data());
    Transpose(tmp.data(), dst.rows, src.cols, tmpT.data());
    std::fill(outT.begin(), outT.end(), 0.0);
    tapColumns<L>(tmpT.data(), dst.rows, tx, outT.data());
    Transpose(outT.data(), dst.cols, dst.rows, dst.plane(c));
  }
  return dst;
}

template <typename L, void (*Transpose)(const double*, int, int, double*)>
RgbImage reduceLanes(const RgbImage& src) {
  RgbImage dst;
  dst.rows = static_cast<int>(std::round(src.rows * .5));
  dst.cols = static_cast<int>(std::round(src.cols * .5));
  dst.data.assign(static_cast<std::size_t>(3) * dst.rows * dst.cols, 0.0);
  if (dst.rows == 0 || dst.cols == 0) return dst;
  std::vector<double> tmp(static_cast<std::size_t>(dst.rows) * src.cols), tmpT(tmp.size());
  std::vector<double> outT(static_cast<std::size_t>(dst.cols) * dst.rows);
  for (int c = 0; c < 3; ++c) {
    reduceColumns<L>(src.plane(c), src.rows, src.cols, dst.rows, tmp.data());
    Transpose(tmp.data(), dst.rows, src.cols, tmpT.data());
    reduceColumns<L>(tmpT.data(), src.cols, dst.rows, dst.cols, outT.data());
    Transpose(outT.data(), dst.cols, dst.rows, dst.plane(c));
  }
  return dst;
}

__attribute__((target("avx2"), flatten)) RgbImage resizeAvx2(const RgbImage& src, double scale) {
  return resizeLanes<Lanes4, transposePlane<4, tile4Avx2>>(src, scale);
}
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"), flatten)) RgbImage resizeAvx512(const RgbImage& src,
                                                                                           double scale) {
  return resizeLanes<Lanes8, transposePlane<8, tile8Avx512>>(src, scale);
}
__attribute__((target("avx2"), flatten)) RgbImage reduceAvx2(const RgbImage& src) {
  return reduceLanes<Lanes4, transposePlane<4, tile4Avx2>>(src);
}
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"), flatten)) RgbImage reduceAvx512(const RgbImage& src) {
  return reduceLanes<Lanes8, transposePlane<8, tile8Avx512>>(src);
}
#endif

}  // namespace

RgbImage resizeImage(const RgbImage& src, double scale) {
  if (scale > 1) throw Error("", "", "scale", "resize factor must be at most 1");
  switch (activeKernelVariant()) {
#ifdef MVREID_X86
    case KernelVariant::avx512: return resizeAvx512(src, scale);
    case KernelVariant::avx2: return resizeAvx2(src, scale);
#endif
    default: return resizePortable(src, scale);
  }
}

RgbImage reduceImage(const RgbImage& src) {
  switch (activeKernelVariant()) {
#ifdef MVREID_X86
    case KernelVariant::avx512: return reduceAvx512(src);
    case KernelVariant::avx2: return reduceAvx2(src);
#endif
    default: return reducePortable(src);
  }
}

namespace {
// Unit vectors of the 9 orientation bins (as printed in the original, 4 decimals).
constexpr double kUu[9] = {1.0000, 0.9397, 0.7660, 0.500, 0.1736, -0.1736, -0.5000, -0.7660, -0.9397};
constexpr double kVv[9] = {0.0000, 0.3420, 0.6428, 0.8660, 0.9848, 0.9848, 0.8660, 0.6428, 0.3420};
constexpr double kEps = 0.0001;
inline float fmin2(float a, float b) { return a <= b ? a : b; }

// The HOG of one image: sizes, the histograms [orientation][x][y] and energies [x][y], float
// as in the original.
struct HogGrid {
  int H, W, b0, b1, vis0, vis1;
  std::size_t nb;
  std::vector<float> hist, norm;
  HogGrid(int rows, int cols, int sbin)
      : H(rows),
        W(cols),
        b0(static_cast<int>(std::round(static_cast<double>(rows) / static_cast<double>(sbin)))),
        b1(static_cast<int>(std::round(static_cast<double>(cols) / static_cast<double>(sbin)))),
        vis0(b0 * sbin),
        vis1(b1 * sbin),
        nb(static_cast<std::size_t>(b0) * b1),
        hist(nb * 18, 0.0f),
        norm(nb, 0.0f) {}
};

// The strongest channel's gradient at pixel offset o: its orientation bin (0-17, contrast
// sensitive) and magnitude. Earlier channels (R before G before B) and bins win ties.
inline void pixelGradient(const double* const P[3], std::size_t o, int W, int& bin, double& magnitude) {
  double best_v = 0, best_dx = 0, best_dy = 0;
  for (int c = 0; c < 3; ++c) {
    const double* s = P[c] + o;
    const double dy = s[W] - s[-W];
    const double dx = s[1] - s[-1];
    const double v = dx * dx + dy * dy;
    if (c == 0 || v > best_v) {
      best_v = v;
      best_dx = dx;
      best_dy = dy;
    }
  }
  double best_dot = 0;
  int best_o = 0;
  for (int q = 0; q < 9; ++q) {
    const double dot = kUu[q] * best_dx + kVv[q] * best_dy;
    if (dot > best_dot) {
      best_dot = dot;
      best_o = q;
    } else if (-dot > best_dot) {
      best_dot = -dot;
      best_o = q + 9;
    }
  }
  bin = best_o;
  magnitude = std::sqrt(best_v);
}

// Where a pixel's vote lands along one axis: cells i and i + 1 with weights w0 (of i + 1) and w1.
struct VoteAxis {
  int i;
  double w0, w1;
};
inline VoteAxis voteAxis(int p, int sbin) {
  const double pp = (static_cast<double>(p) + 0.5) / static_cast<double>(sbin) - 0.5;
  const int ip = static_cast<int>(std::floor(pp));
  const double w0 = pp - ip;
  return {ip, w0, 1.0 - w0};
}

// The original's bilinear vote of one pixel into the four cells around it.
inline void vote(HogGrid& g, const VoteAxis& ax, const VoteAxis& ay, int bin, double v) {
  float* h = g.hist.data() + static_cast<std::size_t>(bin) * g.nb;
  const int ixp = ax.i, iyp = ay.i;
  const double vx0 = ax.w0, vx1 = ax.w1, vy0 = ay.w0, vy1 = ay.w1;
  if (ixp >= 0 && iyp >= 0) {
    float& t = h[static_cast<std::size_t>(ixp) * g.b0 + iyp];
    t = static_cast<float>(t + vx1 * vy1 * v);
  }
  if (ixp + 1 < g.b1 && iyp >= 0) {
    float& t = h[static_cast<std::size_t>(ixp + 1) * g.b0 + iyp];
    t = static_cast<float>(t + vx0 * vy1 * v);
  }
  if (ixp >= 0 && iyp + 1 < g.b0) {
    float& t = h[static_cast<std::size_t>(ixp) * g.b0 + iyp + 1];
    t = static_cast<float>(t + vx1 * vy0 * v);
  }
  if (ixp + 1 < g.b1 && iyp + 1 < g.b0) {
    float& t = h[static_cast<std::size_t>(ixp + 1) * g.b0 + iyp + 1];
    t = static_cast<float>(t + vx0 * vy0 * v);
  }
}

// The original's loop: pixels in column-major order (columns outer, rows inner), each voting as
// it comes (the votes of a cell are float sums in that order).
void votePortable(const RgbImage& im, int sbin, HogGrid& g) {
  const double* P[3] = {im.plane(0), im.plane(1), im.plane(2)};
  for (int x = 1; x < g.vis1 - 1; ++x) {
    const int xx = std::min(x, g.W - 2);
    const VoteAxis ax = voteAxis(x, sbin);
    for (int y = 1; y < g.vis0 - 1; ++y) {
      const int yy = std::min(y, g.H - 2);
      int bin;
      double v;
      pixelGradient(P, static_cast<std::size_t>(yy) * g.W + xx, g.W, bin, v);
      vote(g, ax, voteAxis(y, sbin), bin, v);
    }
  }
}

#ifdef MVREID_X86
// The SIMD variants compute the gradients of a block of kVoteColumns columns, row by row (the
// image's rows are contiguous), then vote them in the original's order. Each lane computes what
// pixelGradient does, in the same operations (no fused multiply-add, see above) and the same
// strict comparisons in the same order.
constexpr int kVoteColumns = 16;
#define MVREID_HOG_AVX2 __attribute__((target("avx2")))
#define MVREID_HOG_AVX512 __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl")))

// Gradients of the pixels at offsets o + 0 .. o + 3 (one image row, contiguous).
MVREID_HOG_AVX2 inline void gradients4Avx2(const double* const P[3], std::size_t o, int W, int32_t* bin, double* mag) {
  __m256d best_v = _mm256_setzero_pd(), best_dx = best_v, best_dy = best_v;
  for (int c = 0; c < 3; ++c) {
    const double* s = P[c] + o;
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(s + W), _mm256_loadu_pd(s - W));
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(s + 1), _mm256_loadu_pd(s - 1));
    const __m256d v = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    if (c == 0) {
      best_v = v;
      best_dx = dx;
      best_dy = dy;
    } else {
      const __m256d m = _mm256_cmp_pd(v, best_v, _CMP_GT_OQ);
      best_v = _mm256_blendv_pd(best_v, v, m);
      best_dx = _mm256_blendv_pd(best_dx, dx, m);
      best_dy = _mm256_blendv_pd(best_dy, dy, m);
    }
  }
  const __m256d sign = _mm256_set1_pd(-0.0);
  __m256d best_dot = _mm256_setzero_pd(), best_o = _mm256_setzero_pd();
  for (int q = 0; q < 9; ++q) {
    const __m256d dot = _mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(kUu[q]), best_dx),
                                      _mm256_mul_pd(_mm256_set1_pd(kVv[q]), best_dy));
    const __m256d neg = _mm256_xor_pd(dot, sign);
    const __m256d up = _mm256_cmp_pd(dot, best_dot, _CMP_GT_OQ);
    const __m256d down = _mm256_andnot_pd(up, _mm256_cmp_pd(neg, best_dot, _CMP_GT_OQ));
    best_dot = _mm256_blendv_pd(_mm256_blendv_pd(best_dot, dot, up), neg, down);
    best_o = _mm256_blendv_pd(_mm256_blendv_pd(best_o, _mm256_set1_pd(q), up), _mm256_set1_pd(q + 9), down);
  }
  _mm_storeu_si128(reinterpret_cast<__m128i*>(bin), _mm256_cvttpd_epi32(best_o));
  _mm256_storeu_pd(mag, _mm256_sqrt_pd(best_v));
}

// Gradients of the pixels at offsets o + 0 .. o + 7.
MVREID_HOG_AVX512 inline void gradients8Avx512(const double* const P[3], std::size_t o, int W, int32_t* bin,
                                               double* mag) {
  __m512d best_v = _mm512_setzero_pd(), best_dx = best_v, best_dy = best_v;
  for (int c = 0; c < 3; ++c) {
    const double* s = P[c] + o;
    const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(s + W), _mm512_loadu_pd(s - W));
    const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(s + 1), _mm512_loadu_pd(s - 1));
    const __m512d v = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    if (c == 0) {
      best_v = v;
      best_dx = dx;
      best_dy = dy;
    } else {
      const __mmask8 m = _mm512_cmp_pd_mask(v, best_v, _CMP_GT_OQ);
      best_v = _mm512_mask_blend_pd(m, best_v, v);
      best_dx = _mm512_mask_blend_pd(m, best_dx, dx);
      best_dy = _mm512_mask_blend_pd(m, best_dy, dy);
    }
  }
  __m512d best_dot = _mm512_setzero_pd();
  __m256i best_o = _mm256_setzero_si256();
  for (int q = 0; q < 9; ++q) {
    const __m512d dot = _mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(kUu[q]), best_dx),
                                      _mm512_mul_pd(_mm512_set1_pd(kVv[q]), best_dy));
    const __m512d neg = _mm512_xor_pd(dot, _mm512_set1_pd(-0.0));
    const __mmask8 up = _mm512_cmp_pd_mask(dot, best_dot, _CMP_GT_OQ);
    const __mmask8 down = static_cast<__mmask8>(~up & _mm512_cmp_pd_mask(neg, best_dot, _CMP_GT_OQ));
    best_dot = _mm512_mask_blend_pd(down, _mm512_mask_blend_pd(up, best_dot, dot), neg);
    best_o = _mm256_mask_blend_epi32(up, best_o, _mm256_set1_epi32(q));
    best_o = _mm256_mask_blend_epi32(down, best_o, _mm256_set1_epi32(q + 9));
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(bin), best_o);
  // The masked form: _mm512_sqrt_pd's undefined source trips GCC 12's -Wuninitialized here.
  _mm512_storeu_pd(mag, _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xff), best_v));
}

// Gradients of row yy at columns x0 .. x0 + n - 1 (clamped to W - 2, as the original reads them).
template <int Lanes, void (*Simd)(const double* const*, std::size_t, int, int32_t*, double*)>
void gradientRow(const double* const P[3], int W, int yy, int x0, int n, int32_t* bin, double* mag) {
  const std::size_t row = static_cast<std::size_t>(yy) * W;
  int j = 0;
  // Whole registers of pixels that need no clamping (x + Lanes - 1 <= W - 2).
  for (; j + Lanes <= n && x0 + j + Lanes - 1 <= W - 2; j += Lanes) Simd(P, row + x0 + j, W, bin + j, mag + j);
  for (; j < n; ++j) pixelGradient(P, row + std::min(x0 + j, W - 2), W, bin[j], mag[j]);
}

// Blocks of columns: their gradients row by row, then their votes in the original's order.
template <void (*Row)(const double* const*, int, int, int, int, int32_t*, double*)>
void voteBlocks(const RgbImage& im, int sbin, HogGrid& g) {
  const double* P[3] = {im.plane(0), im.plane(1), im.plane(2)};
  const int rows = g.vis0 - 2;  // y = 1 .. vis0 - 2
  if (rows <= 0) return;
  std::vector<VoteAxis> ay(static_cast<std::size_t>(rows));
  for (int y = 1; y < g.vis0 - 1; ++y) ay[y - 1] = voteAxis(y, sbin);
  std::vector<int32_t> bin(static_cast<std::size_t>(rows) * kVoteColumns);
  std::vector<double> mag(bin.size());
  for (int x0 = 1; x0 < g.vis1 - 1; x0 += kVoteColumns) {
    const int n = std::min(kVoteColumns, g.vis1 - 1 - x0);
    for (int y = 1; y < g.vis0 - 1; ++y) {
      const std::size_t at = static_cast<std::size_t>(y - 1) * kVoteColumns;
      Row(P, g.W, std::min(y, g.H - 2), x0, n, bin.data() + at, mag.data() + at);
    }
    for (int j = 0; j < n; ++j) {
      const VoteAxis ax = voteAxis(x0 + j, sbin);
      for (int y = 0; y < rows; ++y) {
        const std::size_t at = static_cast<std::size_t>(y) * kVoteColumns + j;
        vote(g, ax, ay[y], bin[at], mag[at]);
      }
    }
  }
}

void gradientRowAvx2(const double* const P[3], int W, int yy, int x0, int n, int32_t* bin, double* mag) {
  gradientRow<4, gradients4Avx2>(P, W, yy, x0, n, bin, mag);
}
void gradientRowAvx512(const double* const P[3], int W, int yy, int x0, int n, int32_t* bin, double* mag) {
  gradientRow<8, gradients8Avx512>(P, W, yy, x0, n, bin, mag);
}
#endif

// Block energies, then per cell the normalised, truncated orientation features and the texture
// features, as the original.
void cellFeatures(HogGrid& g, FeatureMap& out) {
  const std::size_t nb = g.nb;
  const int b0 = g.b0;
  for (int q = 0; q < 9; ++q) {
    const float* s1 = g.hist.data() + static_cast<std::size_t>(q) * nb;
    const float* s2 = g.hist.data() + static_cast<std::size_t>(q + 9) * nb;
    for (std::size_t i = 0; i < nb; ++i) {
      const float a = s1[i] + s2[i];
      g.norm[i] += a * a;
    }
  }
  auto blockNorm = [&](int x, int y) {
    const float* p = g.norm.data() + static_cast<std::size_t>(x) * b0 + y;
    const float s = p[0] + p[1] + p[b0] + p[b0 + 1];
    return static_cast<float>(1.0 / std::sqrt(static_cast<double>(s) + kEps));
  };
  for (int x = 0; x < out.cols; ++x) {
    for (int y = 0; y < out.rows; ++y) {
      float* dst = out.cell(y, x);
      const float n1 = blockNorm(x + 1, y + 1);
      const float n2 = blockNorm(x + 1, y);
      const float n3 = blockNorm(x, y + 1);
      const float n4 = blockNorm(x, y);
      float t1 = 0, t2 = 0, t3 = 0, t4 = 0;
      const float* src = g.hist.data() + static_cast<std::size_t>(x + 1) * b0 + (y + 1);
      for (int q = 0; q < 18; ++q) {
        const float v = src[static_cast<std::size_t>(q) * nb];
        const float h1 = fmin2(v * n1, 0.2f), h2 = fmin2(v * n2, 0.2f);
        const float h3 = fmin2(v * n3, 0.2f), h4 = fmin2(v * n4, 0.2f);
        dst[q] = static_cast<float>(0.5 * (h1 + h2 + h3 + h4));
        t1 += h1;
        t2 += h2;
        t3 += h3;
        t4 += h4;
      }
      for (int q = 0; q < 9; ++q) {
        const float sum = src[static_cast<std::size_t>(q) * nb] + src[static_cast<std::size_t>(q + 9) * nb];
        const float h1 = fmin2(sum * n1, 0.2f), h2 = fmin2(sum * n2, 0.2f);
        const float h3 = fmin2(sum * n3, 0.2f), h4 = fmin2(sum * n4, 0.2f);
        dst[18 + q] = static_cast<float>(0.5 * (h1 + h2 + h3 + h4));
      }
      dst[27] = static_cast<float>(0.2357 * t1);
      dst[28] = static_cast<float>(0.2357 * t2);
      dst[29] = static_cast<float>(0.2357 * t3);
      dst[30] = static_cast<float>(0.2357 * t4);
      dst[31] = 0.0f;
    }
  }
}

}  // namespace

FeatureMap computeHogFeatures(const RgbImage& im, int sbin) {
  HogGrid g(im.rows, im.cols, sbin);
  FeatureMap out;
  out.rows = std::max(g.b0 - 2, 0);
  out.cols = std::max(g.b1 - 2, 0);
  out.data.assign(static_cast<std::size_t>(out.rows) * out.cols * kFeatureDims, 0.0f);
  if (out.rows == 0 || out.cols == 0 || g.H < 3 || g.W < 3) return out;
  switch (activeKernelVariant()) {
#ifdef MVREID_X86
    case KernelVariant::avx512: voteBlocks<gradientRowAvx512>(im, sbin, g); break;
    case KernelVariant::avx2: voteBlocks<gradientRowAvx2>(im, sbin, g); break;
#endif
    default: votePortable(im, sbin, g); break;
  }
  cellFeatures(g, out);
  return out;
}

namespace {

FeatureMap padFeatures(const FeatureMap& f, int pady, int padx) {
  FeatureMap p;
  const int py = pady + 1, px = padx + 1;
  p.rows = f.rows + 2 * py;
  p.cols = f.cols + 2 * px;
  p.data.assign(static_cast<std::size_t>(p.rows) * p.cols * kFeatureDims, 0.0f);
  for (int y = 0; y < f.rows; ++y)
    std::copy(f.cell(y, 0), f.cell(y, 0) + static_cast<std::size_t>(f.cols) * kFeatureDims, p.cell(y + py, px));
  // Boundary occlusion feature on the padding.
  for (int y = 0; y < p.rows; ++y)
    for (int x = 0; x < p.cols; ++x)
      if (y < py || y >= p.rows - py || x < px || x >= p.cols - px) p.cell(y, x)[kFeatureDims - 1] = 1.0f;
  return p;
}

}  // namespace

FeaturePyramid buildFeaturePyramid(const RgbImage& image, const PartsModel& model, int threads) {
  FeaturePyramid pyra;
  const int interval = model.interval, sbin = model.sbin;
  pyra.padx = std::max(model.maxsizeX - 1 - 1, 0);
  pyra.pady = std::max(model.maxsizeY - 1 - 1, 0);
  pyra.imageRows = image.rows;
  pyra.imageCols = image.cols;
  pyra.interval = interval;
  const double sc = std::pow(2.0, 1.0 / interval);
  const int minSide = std::min(image.rows, image.cols);
  const int maxScale =
      minSide <= 0 ? 0 : 1 + static_cast<int>(std::floor(std::log(static_cast<double>(minSide) / (5.0 * sbin)) / std::log(sc)));
  const int count = std::max(maxScale, interval);
  pyra.levels.resize(count);
  std::vector<double> factor(count, 0.0);

  // Chain i: level i from a resize, then every interval-th level by successive reduces.
  auto chain = [&](int i) {
    RgbImage scaled = resizeImage(image, 1.0 / std::pow(sc, i));
    pyra.levels[i] = padFeatures(computeHogFeatures(scaled, sbin), pyra.pady, pyra.padx);
    factor[i] = 1.0 / std::pow(sc, i);
    for (int j = i + interval; j < maxScale; j += interval) {
      scaled = reduceImage(scaled);
      pyra.levels[j] = padFeatures(computeHogFeatures(scaled, sbin), pyra.pady, pyra.padx);
      factor[j] = 0.5 * factor[j - interval];
    }
  };
  threads = std::clamp(threads, 1, interval);
  if (threads == 1) {
    for (int i = 0; i < interval; ++i) chain(i);
  } else {
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        for (int i = next++; i < interval; i = next++) chain(i);
      });
    for (auto& t : pool) t.join();
  }
  pyra.scales.resize(count);
  for (int i = 0; i < count; ++i) pyra.scales[i] = factor[i] > 0 ? sbin / factor[i] : 0.0;
  return pyra;
}

}  // namespace mvreid
