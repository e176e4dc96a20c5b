#include "features/color_histogram.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace mvreid {

int histogramBins(const HistogramOptions& options) {
  if (options.binsPerDimension > 0) return options.binsPerDimension;
  return options.space == ColorSpace::Rg ? 16 : 8;
}

int histogramLength(const HistogramOptions& options) {
  const int b = histogramBins(options);
  return options.space == ColorSpace::Rg ? b * b : b * b * b;
}

std::vector<float> colorHistogram(const cv::Mat& bgr, cv::Rect patch, const HistogramOptions& options,
                                  const cv::Mat& mask) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("colorHistogram: expected an 8-bit BGR image");
  if (!mask.empty()) {
    if (mask.type() != CV_8UC1 || mask.size() != patch.size() || (patch & cv::Rect(0, 0, bgr.cols, bgr.rows)) != patch)
      throw std::invalid_argument("colorHistogram: the mask must be 8-bit, of the patch's size, the patch inside the image");
  }
  patch &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (patch.empty()) return {};
  const int b = histogramBins(options);
  std::vector<float> hist(static_cast<std::size_t>(histogramLength(options)), 0.f);
  const cv::Mat roi = bgr(patch);
  cv::Mat hsv;
  if (options.space == ColorSpace::Hsv) cv::cvtColor(roi, hsv, cv::COLOR_BGR2HSV);
  const cv::Mat& values = options.space == ColorSpace::Hsv ? hsv : roi;

  std::size_t counted = 0;
  for (int y = 0; y < values.rows; ++y) {
    const cv::Vec3b* row = values.ptr<cv::Vec3b>(y);
    const uchar* keep = mask.empty() ? nullptr : mask.ptr<uchar>(y);
    for (int x = 0; x < values.cols; ++x) {
      if (keep && !keep[x]) continue;
      ++counted;
      const cv::Vec3b& px = row[x];
      if (options.space == ColorSpace::Rgb) {
        const int r = px[2] * b >> 8, g = px[1] * b >> 8, bl = px[0] * b >> 8;
        hist[static_cast<std::size_t>((r * b + g) * b + bl)] += 1.f;
      } else if (options.space == ColorSpace::Hsv) {
        const int h = std::min(b - 1, px[0] * b / 180), s = px[1] * b >> 8, v = px[2] * b >> 8;
        hist[static_cast<std::size_t>((h * b + s) * b + v)] += 1.f;
      } else {
        const int sum = px[0] + px[1] + px[2];
        double r = 1.0 / 3.0, g = 1.0 / 3.0;
        if (sum > 0) {
          r = static_cast<double>(px[2]) / sum;
          g = static_cast<double>(px[1]) / sum;
        }
        const int ri = std::min(b - 1, static_cast<int>(r * b)), gi = std::min(b - 1, static_cast<int>(g * b));
        hist[static_cast<std::size_t>(ri * b + gi)] += 1.f;
      }
    }
  }
  if (counted == 0) return {};
  const float inv = 1.f / static_cast<float>(counted);
  for (float& v : hist) v *= inv;
  return hist;
}

double histogramDistance(std::span<const float> a, std::span<const float> b, HistogramMetric metric) {
  if (a.size() != b.size()) throw std::invalid_argument("histogramDistance: histograms of different length");
  const std::size_t n = a.size();
  switch (metric) {
    case HistogramMetric::Correlation: {
      double s1 = 0, s2 = 0, s11 = 0, s22 = 0, s12 = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = a[i], y = b[i];
        s1 += x, s2 += y, s11 += x * x, s22 += y * y, s12 += x * y;
      }
      const double scale = n ? 1.0 / static_cast<double>(n) : 0.0;
      const double num = s12 - s1 * s2 * scale;
      const double denom2 = (s11 - s1 * s1 * scale) * (s22 - s2 * s2 * scale);
      // compareHist returns 1 for a flat histogram (zero variance).
      const double corr = std::abs(denom2) > DBL_EPSILON ? num / std::sqrt(denom2) : 1.0;
      return 1.0 - corr;
    }
    case HistogramMetric::ChiSquare: {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = a[i], d = x - b[i];
        if (std::abs(x) > DBL_EPSILON) sum += d * d / x;
      }
      return sum;
    }
    case HistogramMetric::Intersection: {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) sum += std::min(a[i], b[i]);
      return 1.0 - sum;
    }
    case HistogramMetric::Bhattacharyya: {
      double s1 = 0, s2 = 0, s12 = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = a[i], y = b[i];
        s12 += std::sqrt(x * y);
        s1 += x, s2 += y;
      }
      s1 *= s2;
      s1 = std::abs(s1) > FLT_EPSILON ? 1.0 / std::sqrt(s1) : 1.0;
      return std::sqrt(std::max(1.0 - s12 * s1, 0.0));
    }
  }
  return 0.0;
}

std::string_view histogramMetricName(HistogramMetric metric) {
  switch (metric) {
    case HistogramMetric::Correlation: return "correlation";
    case HistogramMetric::ChiSquare: return "chi-square";
    case HistogramMetric::Intersection: return "intersection";
    case HistogramMetric::Bhattacharyya: return "bhattacharyya";
  }
  return "";
}

std::string_view colorSpaceName(ColorSpace space) {
  switch (space) {
    case ColorSpace::Rgb: return "rgb";
    case ColorSpace::Hsv: return "hsv";
    case ColorSpace::Rg: return "rg";
  }
  return "";
}

}  // namespace mvreid
