#include "features/surf.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace mvreid {

cv::Mat surfGrey(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = image;
  }
  cv::Mat out;
  grey.convertTo(out, CV_32F);
  return out;
}

namespace {

// Box sums over a replicate-padded integral image.
struct PaddedIntegral {
  cv::Mat sum;  // CV_64F, (h + 2m + 1) x (w + 2m + 1)
  int margin = 0;

  // Sum of pixels x in [x0, x1), y in [y0, y1) of the original image coordinates.
  double box(int x0, int y0, int x1, int y1) const {
    x0 += margin, x1 += margin, y0 += margin, y1 += margin;
    const double* r0 = sum.ptr<double>(y0);
    const double* r1 = sum.ptr<double>(y1);
    return r1[x1] - r1[x0] - r0[x1] + r0[x0];
  }
};

constexpr double kZeroTolerance = 1e-6;

int haarSide(float s) { return std::max(2, 2 * static_cast<int>(std::lround(s))); }

}  // namespace

std::vector<std::vector<float>> computeSurf(const cv::Mat& image, const std::vector<SurfKeypoint>& keypoints,
                                            bool extended) {
  std::vector<std::vector<float>> out;
  out.reserve(keypoints.size());
  if (keypoints.empty() || image.empty()) {
    out.resize(keypoints.size(), std::vector<float>(extended ? 128 : 64, 0.f));
    return out;
  }
  const cv::Mat grey = surfGrey(image);

  // Margin large enough for every sample and its wavelet, and for keypoints off the image.
  int margin = 2;
  for (const SurfKeypoint& kp : keypoints) {
    const float s = std::max(kp.scale, 1e-3f);
    const double reach = 10.0 * s + haarSide(s) / 2.0 + 2.0;
    const double off = std::max({0.0, -static_cast<double>(kp.center.x), -static_cast<double>(kp.center.y),
                                 kp.center.x - (grey.cols - 1.0), kp.center.y - (grey.rows - 1.0)});
    margin = std::max(margin, static_cast<int>(std::ceil(reach + off)));
  }
  margin = std::min(margin, 4096);
  cv::Mat padded;
  cv::copyMakeBorder(grey, padded, margin, margin, margin, margin, cv::BORDER_REPLICATE);
  PaddedIntegral integral;
  integral.margin = margin;
  cv::integral(padded, integral.sum, CV_64F);

  for (const SurfKeypoint& kp : keypoints) {
    const float s = std::max(kp.scale, 1e-3f);
    const int L = haarSide(s), h = L / 2;
    const double sigma = 3.3 * s;
    std::array<double, 20> offset{}, weight1d{};
    for (int i = 0; i < 20; ++i) {
      offset[i] = (i - 9.5) * s;
      weight1d[i] = std::exp(-offset[i] * offset[i] / (2.0 * sigma * sigma));
    }
    std::vector<double> v(extended ? 128 : 64, 0.0);
    const int limit = integral.margin - h - 1;
    for (int k = 0; k < 20; ++k) {
      const int cy = std::clamp(static_cast<int>(std::lround(kp.center.y + offset[k])), -limit, grey.rows - 1 + limit);
      for (int i = 0; i < 20; ++i) {
        const int cx =
            std::clamp(static_cast<int>(std::lround(kp.center.x + offset[i])), -limit, grey.cols - 1 + limit);
        const double w = weight1d[i] * weight1d[k];
        const double left = integral.box(cx - h, cy - h, cx, cy + h), right = integral.box(cx, cy - h, cx + h, cy + h);
        const double top = integral.box(cx - h, cy - h, cx + h, cy), bottom = integral.box(cx - h, cy, cx + h, cy + h);
        // Responses within rounding noise of zero count as zero, so that a brightness or
        // contrast change cannot flip them between the sign-split bins of SURF-128.
        const double tiny = kZeroTolerance * (std::abs(left) + std::abs(right));
        double dx = right - left, dy = bottom - top;
        if (std::abs(dx) <= tiny) dx = 0;
        if (std::abs(dy) <= tiny) dy = 0;
        dx *= w, dy *= w;
        const int region = (k / 5) * 4 + i / 5;
        if (!extended) {
          double* r = &v[static_cast<std::size_t>(region) * 4];
          r[0] += dx, r[1] += dy, r[2] += std::abs(dx), r[3] += std::abs(dy);
        } else {
          double* r = &v[static_cast<std::size_t>(region) * 8];
          if (dy < 0) {
            r[0] += dx, r[1] += std::abs(dx);
          } else {
            r[2] += dx, r[3] += std::abs(dx);
          }
          if (dx < 0) {
            r[4] += dy, r[5] += std::abs(dy);
          } else {
            r[6] += dy, r[7] += std::abs(dy);
          }
        }
      }
    }
    double norm = 0;
    for (double x : v) norm += x * x;
    norm = std::sqrt(norm);
    std::vector<float> d(v.size(), 0.f);
    if (norm > 1e-12)
      for (std::size_t i = 0; i < v.size(); ++i) d[i] = static_cast<float>(v[i] / norm);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace mvreid
