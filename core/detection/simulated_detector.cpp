#include "detection/simulated_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/error.hpp"

namespace mvreid {

namespace {

std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t hashString(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// A small portable generator (std distributions differ between standard libraries).
class Rng {
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  double uniform() { return static_cast<double>(splitmix(state_) >> 11) * (1.0 / 9007199254740992.0); }
  double gaussian() {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

private:
  std::uint64_t state_;
};

}  // namespace

void checkSimulatedDetectorOptions(const SimulatedDetectorOptions& o) {
  const auto probability = [](double value, const char* option) {
    if (!(value >= 0 && value <= 1))
      throw Error("", "", option, "expected a probability in [0, 1] but got " + std::to_string(value));
  };
  if (!(o.noisePixels >= 0) || !std::isfinite(o.noisePixels))
    throw Error("", "", "noise_pixels", "expected a finite number of pixels >= 0 but got " + std::to_string(o.noisePixels));
  probability(o.swapProbability, "swap_probability");
  probability(o.outlierProbability, "outlier_probability");
}

const OptionSet<SimulatedDetectorOptions>& simulatedDetectorOptionSet() {
  static const OptionSet<SimulatedDetectorOptions> set = [] {
    OptionSet<SimulatedDetectorOptions> s;
    const std::string g = MVREID_OPTION_TEXT("options", "Detector");
    s.add(option("noise_pixels", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Noise"),
                 MVREID_OPTION_TEXT("options", "Pixel noise (standard deviation)"))
              .withUnit("px")
              .inRange(0, std::nullopt)
              .onCommandLine("noise")
              .recordedIn("detector_options")
              .describedAs("noise %1 px", true),
          [](auto& o) -> auto& { return o.noisePixels; });
    s.add(option("swap_probability", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Left/right swaps"),
                 MVREID_OPTION_TEXT("options", "Left/right swap probability"))
              .inRange(0, 1)
              .onCommandLine("swap")
              .recordedIn("detector_options"),
          [](auto& o) -> auto& { return o.swapProbability; });
    s.add(option("outlier_probability", OptionKind::Number, g, MVREID_OPTION_TEXT("options", "Outliers"),
                 MVREID_OPTION_TEXT("options", "Outlier probability per joint"))
              .inRange(0, 1)
              .onCommandLine("outlier")
              .recordedIn("detector_options"),
          [](auto& o) -> auto& { return o.outlierProbability; });
    s.add(option("seed", OptionKind::Integer, g, MVREID_OPTION_TEXT("options", "Seed"),
                 MVREID_OPTION_TEXT("options", "Random seed"))
              .inRange(0, std::nullopt)
              .recordedIn("detector_options")
              .describedAs("seed %1", true),
          [](auto& o) -> auto& { return o.seed; });
    return s;
  }();
  return set;
}

Json simulatedDetectorOptionsToJson(const SimulatedDetectorOptions& o) {
  return {{"detector", kSimulatedDetectorName},
          {"k", o.k},
          {"noise_pixels", o.noisePixels},
          {"swap_probability", o.swapProbability},
          {"outlier_probability", o.outlierProbability},
          {"outlier_pixels", o.outlierPixels},
          {"seed", o.seed}};
}

std::uint64_t simulatedStreamKey(int frameset, const std::string& camera, const std::string& person) {
  std::uint64_t s = static_cast<std::uint64_t>(static_cast<std::int64_t>(frameset)) * 0x100000001B3ull;
  std::uint64_t h = splitmix(s) ^ hashString(camera);
  h = splitmix(h) ^ (hashString(person) * 31);
  return splitmix(h);
}

ViewCandidates simulateCandidates(const Skeleton2D& truth, const SimulatedDetectorOptions& o, std::uint64_t stream) {
  std::uint64_t mix = o.seed ^ 0xA0761D6478BD642Full;
  Rng rng(splitmix(mix) ^ stream);
  ViewCandidates out;
  const int k = std::max(0, o.k);
  out.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    PoseCandidate c;
    c.skeleton = truth;
    for (int j = 0; j < kJointCount; ++j) {
      // Draw every random number even for invalid joints so the sequence does not depend on validity.
      const double nx = rng.gaussian() * o.noisePixels, ny = rng.gaussian() * o.noisePixels;
      const bool outlier = rng.uniform() < o.outlierProbability;
      const double angle = rng.uniform() * 2.0 * std::numbers::pi;
      const double radius = (0.5 + 0.5 * rng.uniform()) * o.outlierPixels;
      if (!truth.valid[j]) continue;
      if (outlier) {
        c.skeleton.joints[j] += Eigen::Vector2d(std::cos(angle), std::sin(angle)) * radius;
      } else {
        c.skeleton.joints[j] += Eigen::Vector2d(nx, ny);
      }
    }
    if (rng.uniform() < o.swapProbability) c.skeleton = c.skeleton.mirrored();
    c.score = 1.0 - 0.05 * i - 0.02 * rng.uniform();
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<PersonCandidates> simulateViewCandidatesByPerson(const Annotations& truth, int frameset,
                                                             const std::string& camera,
                                                             const SimulatedDetectorOptions& options) {
  std::vector<PersonCandidates> out;
  for (const PersonAnnotation* p : annotationsInView(truth, frameset, camera)) {
    const Skeleton2D s = p->skeleton();
    if (std::none_of(s.valid.begin(), s.valid.end(), [](bool v) { return v; })) continue;
    out.push_back({p->person, simulateCandidates(s, options, simulatedStreamKey(frameset, camera, p->person))});
  }
  return out;
}

ViewCandidates simulateViewCandidates(const Annotations& truth, int frameset, const std::string& camera,
                                      const SimulatedDetectorOptions& options) {
  ViewCandidates all;
  for (PersonCandidates& p : simulateViewCandidatesByPerson(truth, frameset, camera, options))
    for (PoseCandidate& c : p.candidates) all.push_back(std::move(c));
  std::stable_sort(all.begin(), all.end(), [](const PoseCandidate& a, const PoseCandidate& b) { return a.score > b.score; });
  return all;
}

}  // namespace mvreid
