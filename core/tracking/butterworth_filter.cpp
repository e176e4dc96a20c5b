#include "tracking/butterworth_filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "util/error.hpp"

namespace mvreid {

ButterworthLowPass::ButterworthLowPass(int order, double cutoffHz, double sampleRateHz)
    : order_(order), cutoffHz_(cutoffHz), sampleRateHz_(sampleRateHz) {
  if (order < 1) throw Error("", "", "order", "expected a filter order of at least 1, got " + std::to_string(order));
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    throw Error("", "", "sample_rate_hz", "expected a positive, finite sample rate");
  if (!(cutoffHz > 0.0 && cutoffHz < sampleRateHz / 2.0))
    throw Error("", "", "cutoff_hz",
                "expected a cut-off above 0 and below half the sample rate (" + std::to_string(sampleRateHz / 2.0) +
                    " Hz), got " + std::to_string(cutoffHz) + " Hz");
  // Pre-warped analogue cut-off in units where the bilinear transform is s = (1 - z^-1) / (1 + z^-1).
  const double K = std::tan(M_PI * cutoffHz / sampleRateHz);
  // The prototype's poles come in conjugate pairs at angles (2k + 1) pi / (2 order) from the
  // imaginary axis; a pair is the section s^2 + s / Q + 1 with Q = 1 / (2 sin(angle)).
  for (int k = 0; k < order / 2; ++k) {
    const double Q = 1.0 / (2.0 * std::sin(M_PI * (2 * k + 1) / (2.0 * order)));
    const double norm = 1.0 / (1.0 + K / Q + K * K);
    BiquadSection s;
    s.b0 = K * K * norm;
    s.b1 = 2.0 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2.0 * (K * K - 1.0) * norm;
    s.a2 = (1.0 - K / Q + K * K) * norm;
    sections_.push_back(s);
  }
  if (order % 2 == 1) {  // the real pole at -1: a first-order section
    BiquadSection s;
    s.b0 = K / (1.0 + K);
    s.b1 = s.b0;
    s.a1 = (K - 1.0) / (K + 1.0);
    sections_.push_back(s);
  }
}

int ButterworthLowPass::padding() const {
  // As SciPy's sosfiltfilt: three times the length of the whole filter's impulse-response
  // coefficients.
  return 3 * (order_ + 1);
}

double ButterworthLowPass::gain(double frequencyHz) const {
  const double ratio = std::tan(M_PI * frequencyHz / sampleRateHz_) / std::tan(M_PI * cutoffHz_ / sampleRateHz_);
  return 1.0 / std::sqrt(1.0 + std::pow(ratio * ratio, order_));
}

std::vector<double> ButterworthLowPass::filter(std::span<const double> x) const {
  std::vector<double> y(x.begin(), x.end());
  if (y.empty()) return y;
  for (const BiquadSection& s : sections_) {
    // Steady state for a constant input equal to the first sample (each section has unit DC gain).
    const double x0 = y.front();
    double z1 = (1.0 - s.b0) * x0, z2 = (s.b2 - s.a2) * x0;
    for (double& v : y) {
      const double in = v;
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      v = out;
    }
  }
  return y;
}

std::vector<double> ButterworthLowPass::filtfilt(std::span<const double> x) const {
  const int n = static_cast<int>(x.size());
  if (n < 2) return std::vector<double>(x.begin(), x.end());
  // The chord from the first sample to the last is taken out and put back: a zero-phase filter
  // with unit gain at DC keeps a straight line, and without it the ends' start-up transients
  // would bend the line where a track starts moving.
  const double slope = (x[n - 1] - x[0]) / (n - 1);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) r[i] = x[i] - (x[0] + slope * i);
  const int pad = std::min(padding(), n - 1);
  std::vector<double> ext;
  ext.reserve(n + 2 * pad);
  for (int i = pad; i >= 1; --i) ext.push_back(2.0 * r[0] - r[i]);
  ext.insert(ext.end(), r.begin(), r.end());
  for (int i = 1; i <= pad; ++i) ext.push_back(2.0 * r[n - 1] - r[n - 1 - i]);
  std::vector<double> forward = filter(ext);
  std::reverse(forward.begin(), forward.end());
  std::vector<double> backward = filter(forward);
  std::reverse(backward.begin(), backward.end());
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) out[i] = backward[pad + i] + x[0] + slope * i;
  return out;
}

}  // namespace mvreid
