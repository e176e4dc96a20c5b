#include "tracking/one_euro_filter.hpp"

#include <cmath>

#include "util/error.hpp"

namespace mvreid {

void checkOneEuroOptions(const OneEuroOptions& o) {
  if (!(o.minCutoffHz > 0.0) || !std::isfinite(o.minCutoffHz))
    throw Error("", "", "min_cutoff_hz", "expected a positive, finite cut-off in Hz");
  if (!(o.beta >= 0.0) || !std::isfinite(o.beta)) throw Error("", "", "beta", "expected a finite beta of 0 or more");
  if (!(o.derivativeCutoffHz > 0.0) || !std::isfinite(o.derivativeCutoffHz))
    throw Error("", "", "derivative_cutoff_hz", "expected a positive, finite cut-off in Hz");
}

OneEuroFilter::OneEuroFilter(const OneEuroOptions& options) : options_(options) { checkOneEuroOptions(options); }

double OneEuroFilter::alpha(double cutoffHz, double period) {
  const double tau = 1.0 / (2.0 * M_PI * cutoffHz);
  return 1.0 / (1.0 + tau / period);
}

double OneEuroFilter::operator()(double x, double period) {
  if (!raw_) {
    raw_ = filtered_ = x;
    derivative_ = 0.0;
    return x;
  }
  const double rawDerivative = (x - *raw_) / period;
  raw_ = x;
  derivative_ += alpha(options_.derivativeCutoffHz, period) * (rawDerivative - derivative_);
  const double cutoff = options_.minCutoffHz + options_.beta * std::abs(derivative_);
  filtered_ += alpha(cutoff, period) * (x - filtered_);
  return filtered_;
}

void OneEuroFilter::reset() {
  raw_.reset();
  filtered_ = derivative_ = 0.0;
}

std::vector<double> oneEuroFilter(std::span<const double> signal, double sampleRateHz, const OneEuroOptions& options) {
  if (!(sampleRateHz > 0.0) || !std::isfinite(sampleRateHz))
    throw Error("", "", "sample_rate_hz", "expected a positive, finite sample rate");
  OneEuroFilter filter(options);
  std::vector<double> out;
  out.reserve(signal.size());
  for (double x : signal) out.push_back(filter(x, 1.0 / sampleRateHz));
  return out;
}

}  // namespace mvreid
