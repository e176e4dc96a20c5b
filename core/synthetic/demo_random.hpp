#pragma once
// The synthetic demo's random numbers: a splitmix64 stream, so that a seed gives the same demo
// with every standard library (its distributions are implementation-defined).

#include <cstdint>

namespace mvreid::synthetic {

class DemoRng {
public:
  explicit DemoRng(std::uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo = 0.0, double hi = 1.0) {
    return lo + (hi - lo) * (static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0));
  }

private:
  std::uint64_t s_;
};

}  // namespace mvreid::synthetic
