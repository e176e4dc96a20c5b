// The temporal filters against closed-form truth: a Butterworth filter's magnitude response
// |H(f)|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2n)) measured on sinusoids, its zero
// phase run forward and backward (no lag on a ramp or a sinusoid), and the One-Euro filter's
// documented behaviour (Casiez et al. 2012): a first-order low-pass whose cut-off grows with
// speed, so its steady lag on a ramp of slope v is v / (2 pi (fc_min + beta |v|)).

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tracking/butterworth_filter.hpp"
#include "tracking/one_euro_filter.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

// The bilinear-transform Butterworth magnitude, written out here rather than taken from the
// filter: the square-root of 1 / (1 + (warped ratio)^(2n)).
double closedFormGain(double f, double fc, double fs, int order) {
  const double ratio = std::tan(M_PI * f / fs) / std::tan(M_PI * fc / fs);
  return 1.0 / std::sqrt(1.0 + std::pow(ratio, 2 * order));
}

std::vector<double> sinusoid(double f, double fs, int n, double amplitude = 1.0, double phase = 0.3) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = amplitude * std::sin(2 * M_PI * f * i / fs + phase);
  return x;
}

// Least-squares amplitude and phase of a sinusoid of frequency f over samples [from, to).
std::pair<double, double> fitSinusoid(const std::vector<double>& y, double f, double fs, int from, int to) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (int i = from; i < to; ++i) {
    const double s = std::sin(2 * M_PI * f * i / fs), c = std::cos(2 * M_PI * f * i / fs);
    ss += s * s, sc += s * c, cc += c * c, ys += y[i] * s, yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;  // y = a sin + b cos
  return {std::hypot(a, b), std::atan2(b, a)};
}

TEST(ButterworthLowPass, ForwardBackwardGainIsTheClosedFormSquaredWithZeroPhase) {
  const double fs = 60.0, fc = 6.0;
  for (const int order : {1, 2, 3, 4}) {
    const ButterworthLowPass filter(order, fc, fs);
    for (const double f : {1.0, 3.0, 6.0, 9.0, 15.0}) {
      const std::vector<double> x = sinusoid(f, fs, 1200);
      const std::vector<double> y = filter.filtfilt(x);
      // The middle, far from both ends' transients.
      const auto [amplitude, phase] = fitSinusoid(y, f, fs, 300, 900);
      const double truth = std::pow(closedFormGain(f, fc, fs, order), 2);
      EXPECT_NEAR(amplitude, truth, 1e-4) << "order " << order << ", " << f << " Hz";
      if (truth > 1e-3) {
        EXPECT_NEAR(phase, 0.3, 1e-4) << "order " << order << ", " << f << " Hz";  // no lag
      }
      EXPECT_NEAR(filter.gain(f), closedFormGain(f, fc, fs, order), 1e-12);
    }
  }
}

TEST(ButterworthLowPass, IsMinusThreeDecibelsAtTheCutOffOnEachPass) {
  const ButterworthLowPass filter(4, 6.0, 60.0);
  const std::vector<double> y = filter.filter(sinusoid(6.0, 60.0, 1200));
  const auto [amplitude, phase] = fitSinusoid(y, 6.0, 60.0, 300, 1200);
  EXPECT_NEAR(amplitude, std::sqrt(0.5), 1e-4);
  (void)phase;
  // A Butterworth response is flat: well below the cut-off it passes, well above it stops.
  EXPECT_NEAR(filter.gain(0.5), 1.0, 1e-6);
  EXPECT_LT(filter.gain(20.0), 0.01);
}

TEST(ButterworthLowPass, OneCausalPassLagsButForwardBackwardDoesNot) {
  const ButterworthLowPass filter(4, 6.0, 60.0);
  std::vector<double> ramp(200);
  for (int i = 0; i < 200; ++i) ramp[i] = 0.01 * i - 0.4;  // 0.6 m/s at 60 Hz
  const std::vector<double> once = filter.filter(ramp), twice = filter.filtfilt(ramp);
  // Forward only: the group delay at DC shows as a constant lag behind the ramp. The analogue
  // prototype's is the sum of 1 / Q over its sections, 2 (sin(pi/8) + sin(3 pi/8)) for order 4;
  // the bilinear transform (s = j tan(w / 2) near DC) makes that 1 / (2 tan(pi fc / fs)) samples
  // per unit.
  const double lagSamples = (ramp[150] - once[150]) / 0.01;
  const double prototypeDelay = 2.0 * (std::sin(M_PI / 8) + std::sin(3 * M_PI / 8));
  EXPECT_NEAR(lagSamples, prototypeDelay / (2.0 * std::tan(M_PI * 6.0 / 60.0)), 1e-3);
  // Forward and backward: a straight line comes out as it went in, ends included.
  for (int i = 0; i < 200; ++i) EXPECT_NEAR(twice[i], ramp[i], 1e-9) << "sample " << i;
}

TEST(ButterworthLowPass, KeepsConstantsAndShortSignals) {
  const ButterworthLowPass filter(4, 6.0, 60.0);
  const std::vector<double> constant(40, 1.75);
  for (double v : filter.filtfilt(constant)) EXPECT_NEAR(v, 1.75, 1e-12);
  EXPECT_EQ(filter.filtfilt(std::vector<double>{2.5}), std::vector<double>{2.5});
  EXPECT_TRUE(filter.filtfilt(std::vector<double>{}).empty());
  const std::vector<double> three = filter.filtfilt(std::vector<double>{1.0, 2.0, 3.0});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(three[i], 1.0 + i, 1e-9);
}

TEST(ButterworthLowPass, RefusesCutOffsTheRateCannotCarry) {
  EXPECT_THROW(ButterworthLowPass(4, 30.0, 60.0), Error);
  EXPECT_THROW(ButterworthLowPass(4, 0.0, 60.0), Error);
  EXPECT_THROW(ButterworthLowPass(0, 6.0, 60.0), Error);
  try {
    ButterworthLowPass(4, 40.0, 60.0);
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "cutoff_hz");
  }
}

TEST(OneEuroFilter, FirstSamplePassesAndWithoutBetaItIsAnExponentialSmoother) {
  OneEuroOptions o;
  o.minCutoffHz = 2.0;
  o.beta = 0.0;
  const double period = 1.0 / 30.0;
  // alpha = 1 / (1 + tau / Te), tau = 1 / (2 pi fc): on a unit step y_n = 1 - (1 - alpha)^n.
  const double tau = 1.0 / (2 * M_PI * 2.0), alpha = 1.0 / (1.0 + tau / period);
  OneEuroFilter filter(o);
  EXPECT_EQ(filter(0.0, period), 0.0);
  for (int n = 1; n <= 30; ++n) EXPECT_NEAR(filter(1.0, period), 1.0 - std::pow(1.0 - alpha, n), 1e-12) << n;
  filter.reset();
  EXPECT_EQ(filter(5.0, period), 5.0);
}

TEST(OneEuroFilter, SteadyLagOnARampFallsWithSpeedAsDocumented) {
  const double rate = 60.0, slope = 1.5;  // units per second
  std::vector<double> ramp(600);
  for (int i = 0; i < 600; ++i) ramp[i] = slope * i / rate;
  for (const double beta : {0.0, 0.5, 2.0}) {
    OneEuroOptions o;
    o.minCutoffHz = 1.0;
    o.beta = beta;
    const std::vector<double> y = oneEuroFilter(ramp, rate, o);
    // Steady state: the speed estimate is the slope, so fc = fc_min + beta v and the lag of a
    // first-order smoother on a ramp is v tau.
    const double fc = 1.0 + beta * slope;
    EXPECT_NEAR(ramp.back() - y.back(), slope / (2 * M_PI * fc), 1e-6) << "beta " << beta;
  }
}

TEST(OneEuroFilter, SmoothsStillJitterMoreThanMotion) {
  // Jitter of a still joint is cut by the low minimum cut-off; a fast move raises the cut-off.
  OneEuroOptions o;
  o.minCutoffHz = 1.0;
  o.beta = 1.0;
  const std::vector<double> jitter = sinusoid(12.0, 60.0, 600, 0.01);
  const auto [still, p1] = fitSinusoid(oneEuroFilter(jitter, 60.0, o), 12.0, 60.0, 300, 600);
  EXPECT_LT(still, 0.2 * 0.01);
  (void)p1;
  EXPECT_THROW(OneEuroFilter(OneEuroOptions{.minCutoffHz = 0.0}), Error);
  EXPECT_THROW(OneEuroFilter(OneEuroOptions{.minCutoffHz = 1.0, .beta = -1.0}), Error);
}

}  // namespace
}  // namespace mvreid
