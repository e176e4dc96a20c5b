#pragma once
// Zero-lag low-pass filtering of evenly sampled signals: a digital Butterworth filter (analogue
// prototype through the bilinear transform, cut-off pre-warped so the digital filter is exactly
// -3 dB there), as second-order sections, run forward and then backward over the signal (as
// MATLAB's and SciPy's filtfilt do): no phase shift, so no lag, and the magnitude response
// squared: |H(f)|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2 order)).

#include <span>
#include <vector>

namespace mvreid {

// One second-order section in direct form II transposed:
// y = b0 x + z1, z1 <- b1 x - a1 y + z2, z2 <- b2 x - a2 y (a0 = 1).
struct BiquadSection {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

class ButterworthLowPass {
public:
  // Throws Error unless order >= 1 and 0 < cutoffHz < sampleRateHz / 2.
  ButterworthLowPass(int order, double cutoffHz, double sampleRateHz);

  int order() const { return order_; }
  const std::vector<BiquadSection>& sections() const { return sections_; }

  // The forward-backward filtered signal, as long as `signal`. The line from the first sample
  // to the last is taken out before and put back after, the rest is extended at the ends by odd
  // reflection (2 x0 - x[i]) and each pass starts from the steady state of its first sample, so
  // a constant or a straight line comes out as it went in, ends included. Signals of one sample
  // are returned as they are.
  std::vector<double> filtfilt(std::span<const double> signal) const;
  // One causal pass from the steady state of the first sample (the forward half of filtfilt).
  std::vector<double> filter(std::span<const double> signal) const;

  // Samples added at each end by filtfilt (fewer for short signals: at most length - 1).
  int padding() const;
  // |H(f)| of one pass at frequency f (Hz); filtfilt's gain is its square.
  double gain(double frequencyHz) const;

private:
  int order_;
  double cutoffHz_, sampleRateHz_;
  std::vector<BiquadSection> sections_;
};

}  // namespace mvreid
