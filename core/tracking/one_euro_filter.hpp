#pragma once
// The One-Euro filter (Casiez, Roussel and Vogel, CHI 2012) for live use: a causal first-order
// low-pass whose cut-off rises with the signal's speed, so a still joint is smoothed strongly
// (little jitter) and a moving one lightly (little lag). Per sample, with Te the sampling
// period: the derivative (x - x_prev) / Te is smoothed with the fixed derivativeCutoffHz, then
// fc = minCutoffHz + beta |smoothed derivative| and x_hat = x_hat_prev + alpha (x - x_hat_prev)
// with alpha = 1 / (1 + tau / Te), tau = 1 / (2 pi fc). The first sample passes unchanged.
// Unlike the Butterworth filtfilt it lags: on a ramp of slope v the steady lag is
// v / (2 pi (minCutoffHz + beta |v|)).

#include <optional>
#include <span>
#include <vector>

namespace mvreid {

struct OneEuroOptions {
  double minCutoffHz = 1.0;         // cut-off of a still signal
  // Cut-off added per unit of speed (Hz per unit/s). For joints in metres: a joint moving at
  // 1 m/s is followed with a 21 Hz cut-off (a lag under a centimetre), a still one with 1 Hz.
  double beta = 20.0;
  double derivativeCutoffHz = 1.0;  // cut-off of the speed estimate
  bool operator==(const OneEuroOptions&) const = default;
};

// Throws Error naming the field for a non-positive cut-off or a negative beta.
void checkOneEuroOptions(const OneEuroOptions& options);

class OneEuroFilter {
public:
  explicit OneEuroFilter(const OneEuroOptions& options = {});
  // The filtered value of a sample `period` seconds after the previous one (period > 0).
  double operator()(double x, double period);
  void reset();

  // The smoothing factor of a first-order low-pass with cut-off `cutoffHz` at this period.
  static double alpha(double cutoffHz, double period);

private:
  OneEuroOptions options_;
  std::optional<double> raw_;  // the previous sample as it came
  double filtered_ = 0.0, derivative_ = 0.0;
};

// A whole evenly sampled signal filtered causally, sample by sample.
std::vector<double> oneEuroFilter(std::span<const double> signal, double sampleRateHz, const OneEuroOptions& options = {});

}  // namespace mvreid
