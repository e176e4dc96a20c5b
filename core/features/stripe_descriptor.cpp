#include "features/stripe_descriptor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "util/error.hpp"

namespace mvreid {

std::string_view illuminationName(Illumination illumination) {
  return illumination == Illumination::Retinex ? "retinex" : "none";
}

std::optional<Illumination> parseIllumination(std::string_view name) {
  if (name == "none") return Illumination::None;
  if (name == "retinex") return Illumination::Retinex;
  return std::nullopt;
}

namespace {
int scaledSide(int side, int scale) {
  for (int s = 0; s < scale; ++s) side /= 2;
  return side;
}
int windowsAlong(int side, int window, int stride) { return side < window ? 0 : (side - window) / stride + 1; }
}  // namespace

void checkStripeDescriptorOptions(const StripeDescriptorOptions& o) {
  auto fail = [](const std::string& field, const std::string& why) { throw Error("", "", field, why); };
  if (o.width < 4 || o.width > 1024) fail("width", "expected 4 to 1024 pixels");
  if (o.height < 4 || o.height > 2048) fail("height", "expected 4 to 2048 pixels");
  if (o.window < 2 || o.window > std::min(o.width, o.height)) fail("window", "expected 2 pixels up to the image's smaller side");
  if (o.stride < 1 || o.stride > o.window) fail("stride", "expected 1 up to the window side");
  if (o.scales < 1 || o.scales > 6) fail("scales", "expected 1 to 6");
  if (scaledSide(std::min(o.width, o.height), o.scales - 1) < o.window)
    fail("scales", "the smallest scale (" + std::to_string(scaledSide(o.width, o.scales - 1)) + " x " +
                       std::to_string(scaledSide(o.height, o.scales - 1)) + ") holds no window of " +
                       std::to_string(o.window) + " pixels");
  if (o.hsvBins < 1 || o.hsvBins > 16) fail("hsv_bins", "expected 1 to 16 bins per channel");
  if (!(o.siltpTau >= 0.0 && o.siltpTau < 1.0)) fail("siltp_tau", "expected 0 <= tau < 1");
  for (int r : o.siltpRadii)
    if (r < 1 || r > 32) fail("siltp_radii", "expected radii of 1 to 32 pixels");
  for (double s : o.retinexSigmas)
    if (!(s > 0.0 && s <= 200.0)) fail("retinex_sigmas", "expected Gaussian sigmas in (0, 200] pixels");
  if (o.illumination == Illumination::Retinex && o.retinexSigmas.empty())
    fail("retinex_sigmas", "Retinex needs at least one sigma");
  if (!(o.retinexClip >= 0.0 && o.retinexClip < 0.5)) fail("retinex_clip", "expected a fraction in [0, 0.5)");
}

int stripeCount(const StripeDescriptorOptions& o, int scale) {
  const int w = scaledSide(o.width, scale), h = scaledSide(o.height, scale);
  return windowsAlong(w, o.window, o.stride) > 0 ? windowsAlong(h, o.window, o.stride) : 0;
}

int stripeCount(const StripeDescriptorOptions& o) {
  int n = 0;
  for (int s = 0; s < o.scales; ++s) n += stripeCount(o, s);
  return n;
}

int stripeHsvLength(const StripeDescriptorOptions& o) { return stripeCount(o) * o.hsvBins * o.hsvBins * o.hsvBins; }
int stripeSiltpLength(const StripeDescriptorOptions& o) { return stripeCount(o) * 81; }
int stripeDescriptorLength(const StripeDescriptorOptions& o) {
  return stripeHsvLength(o) + static_cast<int>(o.siltpRadii.size()) * stripeSiltpLength(o);
}

namespace {

// Gaussian surround from the masked pixels only: blur(I * M) / blur(M).
cv::Mat maskedBlur(const cv::Mat& values, const cv::Mat& weight, double sigma) {
  cv::Mat num, den;
  const int k = 2 * static_cast<int>(std::ceil(3.0 * sigma)) + 1;
  cv::GaussianBlur(values.mul(weight), num, cv::Size(k, k), sigma, sigma, cv::BORDER_REFLECT);
  cv::GaussianBlur(weight, den, cv::Size(k, k), sigma, sigma, cv::BORDER_REFLECT);
  cv::Mat out(values.size(), CV_32F);
  for (int y = 0; y < values.rows; ++y)
    for (int x = 0; x < values.cols; ++x) {
      const float d = den.at<float>(y, x);
      out.at<float>(y, x) = d > 1e-6f ? num.at<float>(y, x) / d : values.at<float>(y, x);
    }
  return out;
}

// Value at fraction q of the sorted values.
float quantile(std::vector<float> v, double q) {
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void checkInputs(const cv::Mat& bgr, const cv::Mat& mask) {
  if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("stripeDescriptor: expected an 8-bit BGR image");
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != bgr.size()))
    throw std::invalid_argument("stripeDescriptor: the mask must be 8-bit and of the image's size");
}

// Joint-histogram counts of one window row into `pooled` (max over the row's windows).
void poolStripe(const cv::Mat& codes, const cv::Mat& mask, int y0, const StripeDescriptorOptions& o, float* pooled, std::vector<int>& counts, std::vector<int>& touched) {
  const int nx = windowsAlong(codes.cols, o.window, o.stride);
  for (int wx = 0; wx < nx; ++wx) {
    const int x0 = wx * o.stride;
    touched.clear();
    for (int y = y0; y < y0 + o.window; ++y) {
      const std::uint16_t* c = codes.ptr<std::uint16_t>(y);
      const uchar* m = mask.ptr<uchar>(y);
      for (int x = x0; x < x0 + o.window; ++x) {
        if (!m[x]) continue;
        if (counts[c[x]]++ == 0) touched.push_back(c[x]);
      }
    }
    for (int b : touched) {
      pooled[b] = std::max(pooled[b], static_cast<float>(counts[static_cast<std::size_t>(b)]));
      counts[static_cast<std::size_t>(b)] = 0;
    }
  }
}

// log(1 + c), then unit Euclidean length.
void logNormalise(float* v, std::size_t n) {
  double sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = std::log1p(v[i]);
    sq += static_cast<double>(v[i]) * v[i];
  }
  if (sq <= 0) return;
  const float inv = static_cast<float>(1.0 / std::sqrt(sq));
  for (std::size_t i = 0; i < n; ++i) v[i] *= inv;
}

// Resizes the image from its masked pixels only (each output pixel the weighted mean of the masked
// input pixels under it) and the mask with it (an output pixel is the person's when at least half
// of what it covers was), so no background colour bleeds into the person's border.
void maskedResize(cv::Mat& bgr, cv::Mat& mask, cv::Size size) {
  const int interpolation = size.height < bgr.rows ? cv::INTER_AREA : cv::INTER_LINEAR;
  cv::Mat weight, values, num, den;
  mask.convertTo(weight, CV_32F, 1.0 / 255.0);
  bgr.convertTo(values, CV_32FC(bgr.channels()));
  std::vector<cv::Mat> planes;
  cv::split(values, planes);
  for (cv::Mat& p : planes) p = p.mul(weight);
  cv::merge(planes, values);
  cv::resize(values, num, size, 0, 0, interpolation);
  cv::resize(weight, den, size, 0, 0, interpolation);
  cv::Mat out(size, bgr.type()), outMask(size, CV_8U);
  const int channels = bgr.channels();
  for (int y = 0; y < size.height; ++y) {
    const float* n = num.ptr<float>(y);
    const float* d = den.ptr<float>(y);
    uchar* o = out.ptr<uchar>(y);
    uchar* m = outMask.ptr<uchar>(y);
    for (int x = 0; x < size.width; ++x) {
      m[x] = d[x] >= 0.5f - 1e-4f ? 255 : 0;
      for (int c = 0; c < channels; ++c)
        o[x * channels + c] = d[x] > 1e-6f ? cv::saturate_cast<uchar>(n[x * channels + c] / d[x]) : 0;
    }
  }
  bgr = out;
  mask = outMask;
}

}  // namespace

cv::Mat normaliseIllumination(const cv::Mat& bgr, const cv::Mat& maskIn, const StripeDescriptorOptions& o) {
  checkInputs(bgr, maskIn);
  if (o.illumination == Illumination::None) return bgr.clone();
  const cv::Mat mask = maskIn.empty() ? cv::Mat(bgr.size(), CV_8U, cv::Scalar(255)) : maskIn;
  cv::Mat intensity(bgr.size(), CV_32F), weight(bgr.size(), CV_32F);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      intensity.at<float>(y, x) = (static_cast<float>(p[0]) + p[1] + p[2]) / 3.f;
      weight.at<float>(y, x) = mask.at<uchar>(y, x) ? 1.f : 0.f;
    }
  cv::Mat logI;
  cv::log(intensity + 1.f, logI);
  cv::Mat retinex = cv::Mat::zeros(bgr.size(), CV_32F);
  for (double sigma : o.retinexSigmas) {
    cv::Mat surround;
    cv::log(maskedBlur(intensity, weight, sigma) + 1.f, surround);
    retinex += logI - surround;
  }
  retinex /= static_cast<double>(o.retinexSigmas.size());

  std::vector<float> inside;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      if (mask.at<uchar>(y, x)) inside.push_back(retinex.at<float>(y, x));
  if (inside.empty()) return bgr.clone();
  const float lo = quantile(inside, o.retinexClip), hi = quantile(inside, 1.0 - o.retinexClip);
  const float span = hi - lo;
  cv::Mat out = bgr.clone();
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      // A flat person (no spread of the Retinex output) keeps mid grey intensity.
      const float target = span > 1e-6f ? std::clamp((retinex.at<float>(y, x) - lo) / span, 0.f, 1.f) * 255.f : 127.5f;
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const float old = intensity.at<float>(y, x);
      const float maxChannel = std::max({p[0], p[1], p[2]});
      cv::Vec3b& q = out.at<cv::Vec3b>(y, x);
      if (old < 0.5f) {
        q = cv::Vec3b(cv::saturate_cast<uchar>(target), cv::saturate_cast<uchar>(target), cv::saturate_cast<uchar>(target));
        continue;
      }
      const float gain = std::min(target / old, 255.f / maxChannel);
      for (int c = 0; c < 3; ++c) q[c] = cv::saturate_cast<uchar>(p[c] * gain);
    }
  return out;
}

cv::Mat siltpPatterns(const cv::Mat& grey, const cv::Mat& mask, int radius, double tau) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("siltpPatterns: expected an 8-bit grey image");
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != grey.size()))
    throw std::invalid_argument("siltpPatterns: the mask must be 8-bit and of the image's size");
  cv::Mat out(grey.size(), CV_16U);
  const int dx[4] = {radius, 0, -radius, 0}, dy[4] = {0, radius, 0, -radius};
  const int pow3[4] = {1, 3, 9, 27};
  const float up = static_cast<float>(1.0 + tau), down = static_cast<float>(1.0 - tau);
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const float c = grey.at<uchar>(y, x);
      int code = 0;
      for (int k = 0; k < 4; ++k) {
        const int nx = std::clamp(x + dx[k], 0, grey.cols - 1), ny = std::clamp(y + dy[k], 0, grey.rows - 1);
        if (!mask.empty() && !mask.at<uchar>(ny, nx)) continue;
        const float v = grey.at<uchar>(ny, nx);
        if (v > up * c) code += pow3[k];
        else if (v < down * c) code += 2 * pow3[k];
      }
      out.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(code);
    }
  return out;
}

std::vector<float> stripeDescriptor(const cv::Mat& bgrIn, const cv::Mat& maskIn, const StripeDescriptorOptions& o) {
  checkInputs(bgrIn, maskIn);
  checkStripeDescriptorOptions(o);
  cv::Mat bgr = bgrIn, mask = maskIn.empty() ? cv::Mat(bgrIn.size(), CV_8U, cv::Scalar(255)) : maskIn;
  maskedResize(bgr, mask, cv::Size(o.width, o.height));
  // The original grey for texture (SILTP is scale invariant), the normalised colours for HSV.
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Mat colour = normaliseIllumination(bgr, mask, o);

  const int hsvLen = stripeHsvLength(o), siltpLen = stripeSiltpLength(o);
  const int hb = o.hsvBins, colourBins = hb * hb * hb;
  std::vector<float> out(static_cast<std::size_t>(stripeDescriptorLength(o)), 0.f);
  std::vector<int> counts(static_cast<std::size_t>(std::max(colourBins, 81)), 0), touched;
  int stripe = 0;
  for (int s = 0; s < o.scales; ++s) {
    if (s > 0) {
      const cv::Size half(colour.cols / 2, colour.rows / 2);
      cv::Mat greyMask = mask.clone();
      maskedResize(colour, mask, half);
      maskedResize(grey, greyMask, half);
    }
    cv::Mat hsv;
    cv::cvtColor(colour, hsv, cv::COLOR_BGR2HSV);
    cv::Mat hsvCodes(hsv.size(), CV_16U);
    for (int y = 0; y < hsv.rows; ++y)
      for (int x = 0; x < hsv.cols; ++x) {
        const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
        const int h = std::min(hb - 1, p[0] * hb / 180), sat = p[1] * hb >> 8, v = p[2] * hb >> 8;
        hsvCodes.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>((h * hb + sat) * hb + v);
      }
    std::vector<cv::Mat> siltp;
    for (int r : o.siltpRadii) siltp.push_back(siltpPatterns(grey, mask, r, o.siltpTau));
    const int rows = stripeCount(o, s);
    for (int wy = 0; wy < rows; ++wy, ++stripe) {
      const int y0 = wy * o.stride;
      poolStripe(hsvCodes, mask, y0, o, &out[static_cast<std::size_t>(stripe * colourBins)], counts, touched);
      for (std::size_t r = 0; r < siltp.size(); ++r)
        poolStripe(siltp[r], mask, y0, o,
                   &out[static_cast<std::size_t>(hsvLen + static_cast<int>(r) * siltpLen + stripe * 81)], counts,
                   touched);
    }
  }
  logNormalise(out.data(), static_cast<std::size_t>(hsvLen));
  for (std::size_t r = 0; r < o.siltpRadii.size(); ++r)
    logNormalise(&out[static_cast<std::size_t>(hsvLen) + r * static_cast<std::size_t>(siltpLen)],
                 static_cast<std::size_t>(siltpLen));
  return out;
}

}  // namespace mvreid
