#pragma once
// A stripe descriptor of a whole person image, in the spirit of LOMO (Liao et al., "Person
// re-identification by local maximal occurrence representation and metric learning", CVPR 2015):
//
//   1. the image (and its person mask) is resized to width x height and its illumination
//      normalised (see Illumination);
//   2. windows of window x window pixels slide over it with `stride`; each window gets a joint
//      HSV histogram (hsvBins^3 bins) and, per SILTP radius, a histogram of the 3^4 = 81
//      scale-invariant local ternary patterns of its pixels;
//   3. in each horizontal stripe of windows (one window row) every bin keeps its largest count
//      over the stripe's windows (max pooling: the occurrence of a colour or texture anywhere
//      along the stripe, whatever the person's horizontal position or viewpoint);
//   4. the image is halved with 2 x 2 averaging and 2.-3. repeat, `scales` times in all;
//   5. every count c becomes log(1 + c) and each block (HSV, each SILTP radius) is scaled to unit
//      Euclidean length.
//
// Layout of the vector: the HSV block (scale 0 stripes top to bottom, then scale 1, ...; bin
// index (h * b + s) * b + v with OpenCV's 8-bit HSV, H in [0,180)), then one SILTP block per
// radius in the same stripe order (pattern index sum_k code_k 3^k over the neighbours right,
// down, left, up; code 0 = within tau of the centre, 1 = brighter, 2 = darker).
//
// With a mask only the person's pixels count: a window's histograms count its masked pixels, a
// SILTP neighbour outside the mask counts as equal to the centre, and the illumination is
// normalised from masked pixels alone, so nothing outside the mask changes the descriptor.

#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace mvreid {

enum class Illumination {
  None,
  // Replaces LOMO's multi-scale Retinex with colour restoration (its authors ship it as a
  // compiled binary only): a multi-scale Retinex of the intensity I = (R + G + B) / 3 (the mean
  // over `retinexSigmas` of log(1 + I) - log(1 + G_sigma * I), the Gaussian surround computed
  // from masked pixels only), stretched to [0, 255] between its 1st and 99th percentile over the
  // person's pixels, and every pixel's B, G, R scaled by the ratio of its new intensity to its old
  // one (clipped so no channel exceeds 255). Hue and saturation stay as they were; a global gain
  // or a slow shading of the light cancels out.
  Retinex,
};
std::string_view illuminationName(Illumination illumination);  // "none", "retinex"
std::optional<Illumination> parseIllumination(std::string_view name);

struct StripeDescriptorOptions {
  int width = 48, height = 128;  // the person image is resized to this first
  int window = 10, stride = 5;   // sliding window side and step, pixels (at every scale)
  int scales = 3;                // the image and two halvings
  int hsvBins = 8;               // per channel: 8^3 = 512 colour bins
  double siltpTau = 0.3;         // SILTP tolerance: |I_k - I_c| <= tau I_c is "equal"
  std::vector<int> siltpRadii = {3, 5};
  Illumination illumination = Illumination::Retinex;
  std::vector<double> retinexSigmas = {5.0, 20.0};
  double retinexClip = 0.01;     // fraction of the person's pixels clipped at each end
};

// Throws Error naming the field ("width", "window", "siltp_radii", ...) of options no image can use.
void checkStripeDescriptorOptions(const StripeDescriptorOptions& options);

// Window rows (stripes) at scale s (0 = full size), and in all scales.
int stripeCount(const StripeDescriptorOptions& options, int scale);
int stripeCount(const StripeDescriptorOptions& options);
int stripeHsvLength(const StripeDescriptorOptions& options);    // HSV block
int stripeSiltpLength(const StripeDescriptorOptions& options);  // one SILTP block (one radius)
int stripeDescriptorLength(const StripeDescriptorOptions& options);

// The descriptor of `bgr` (8-bit BGR, the person's box); `mask` 8-bit of the image's size
// (non-zero = the person) or empty for every pixel. An image whose mask keeps no pixel after
// resizing gives all zeros. Throws std::invalid_argument for a wrong type or mask size.
std::vector<float> stripeDescriptor(const cv::Mat& bgr, const cv::Mat& mask = {},
                                    const StripeDescriptorOptions& options = {});

// The illumination step alone on the image at its own size (exposed to test and show it).
cv::Mat normaliseIllumination(const cv::Mat& bgr, const cv::Mat& mask, const StripeDescriptorOptions& options);

// The SILTP pattern (0..80) of every pixel of an 8-bit grey image at `radius` (neighbours right,
// down, left, up, replicated at the borders; a neighbour outside the mask counts as equal).
cv::Mat siltpPatterns(const cv::Mat& grey, const cv::Mat& mask, int radius, double tau);

}  // namespace mvreid
