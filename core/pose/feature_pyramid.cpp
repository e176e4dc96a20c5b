#include "pose/feature_pyramid.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"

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

}  // namespace

RgbImage resizeImage(const RgbImage& src, double scale) {
  if (scale > 1) throw Error("", "", "scale", "resize factor must be at most 1");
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

namespace {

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

}  // namespace

RgbImage reduceImage(const RgbImage& src) {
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

namespace {
// Unit vectors of the 9 orientation bins (as printed in the original, 4 decimals).
constexpr double kUu[9] = {1.0000, 0.9397, 0.7660, 0.500, 0.1736, -0.1736, -0.5000, -0.7660, -0.9397};
constexpr double kVv[9] = {0.0000, 0.3420, 0.6428, 0.8660, 0.9848, 0.9848, 0.8660, 0.6428, 0.3420};
constexpr double kEps = 0.0001;
inline float fmin2(float a, float b) { return a <= b ? a : b; }
}  // namespace

FeatureMap computeHogFeatures(const RgbImage& im, int sbin) {
  const int H = im.rows, W = im.cols;
  const int b0 = static_cast<int>(std::round(static_cast<double>(H) / static_cast<double>(sbin)));
  const int b1 = static_cast<int>(std::round(static_cast<double>(W) / static_cast<double>(sbin)));
  FeatureMap out;
  out.rows = std::max(b0 - 2, 0);
  out.cols = std::max(b1 - 2, 0);
  out.data.assign(static_cast<std::size_t>(out.rows) * out.cols * kFeatureDims, 0.0f);
  if (out.rows == 0 || out.cols == 0 || H < 3 || W < 3) return out;

  // Histograms [orientation][x][y] and energies [x][y], float as in the original.
  const std::size_t nb = static_cast<std::size_t>(b0) * b1;
  std::vector<float> hist(nb * 18, 0.0f), norm(nb, 0.0f);
  const int vis0 = b0 * sbin, vis1 = b1 * sbin;
  const double* P[3] = {im.plane(0), im.plane(1), im.plane(2)};
  for (int x = 1; x < vis1 - 1; ++x) {
    const int xx = std::min(x, W - 2);
    const double xp = (static_cast<double>(x) + 0.5) / static_cast<double>(sbin) - 0.5;
    const int ixp = static_cast<int>(std::floor(xp));
    const double vx0 = xp - ixp, vx1 = 1.0 - vx0;
    for (int y = 1; y < vis0 - 1; ++y) {
      const int yy = std::min(y, H - 2);
      const std::size_t o = static_cast<std::size_t>(yy) * W + xx;
      double best_v = 0, best_dx = 0, best_dy = 0;
      for (int c = 0; c < 3; ++c) {
        const double* s = P[c] + o;
        const double dy = s[W] - s[-W];
        const double dx = s[1] - s[-1];
        const double v = dx * dx + dy * dy;
        // Strongest channel; earlier channels (R before G before B) win ties.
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
      const double yp = (static_cast<double>(y) + 0.5) / static_cast<double>(sbin) - 0.5;
      const int iyp = static_cast<int>(std::floor(yp));
      const double vy0 = yp - iyp, vy1 = 1.0 - vy0;
      const double v = std::sqrt(best_v);
      float* h = hist.data() + static_cast<std::size_t>(best_o) * nb;
      if (ixp >= 0 && iyp >= 0) {
        float& t = h[static_cast<std::size_t>(ixp) * b0 + iyp];
        t = static_cast<float>(t + vx1 * vy1 * v);
      }
      if (ixp + 1 < b1 && iyp >= 0) {
        float& t = h[static_cast<std::size_t>(ixp + 1) * b0 + iyp];
        t = static_cast<float>(t + vx0 * vy1 * v);
      }
      if (ixp >= 0 && iyp + 1 < b0) {
        float& t = h[static_cast<std::size_t>(ixp) * b0 + iyp + 1];
        t = static_cast<float>(t + vx1 * vy0 * v);
      }
      if (ixp + 1 < b1 && iyp + 1 < b0) {
        float& t = h[static_cast<std::size_t>(ixp + 1) * b0 + iyp + 1];
        t = static_cast<float>(t + vx0 * vy0 * v);
      }
    }
  }
  for (int q = 0; q < 9; ++q) {
    const float* s1 = hist.data() + static_cast<std::size_t>(q) * nb;
    const float* s2 = hist.data() + static_cast<std::size_t>(q + 9) * nb;
    for (std::size_t i = 0; i < nb; ++i) {
      const float a = s1[i] + s2[i];
      norm[i] += a * a;
    }
  }
  auto blockNorm = [&](int x, int y) {
    const float* p = norm.data() + static_cast<std::size_t>(x) * b0 + y;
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
      const float* src = hist.data() + static_cast<std::size_t>(x + 1) * b0 + (y + 1);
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
