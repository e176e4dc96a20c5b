#include "reid/gallery.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <thread>

#include "util/error.hpp"

namespace mvreid {
namespace {

// 8 float lanes; GCC/Clang lower this to AVX where the clone allows it, else to SSE pairs.
typedef float v8f __attribute__((vector_size(32)));

// No helper functions take or return v8f: clang rejects 256-bit vector arguments in the
// "default" clone, whose ABI has no AVX.
__attribute__((target_clones("avx2", "default"))) float l2sqKernel(const float* a, const float* b, int n) {
  v8f s0 = {}, s1 = {};
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    v8f a0, b0, a1, b1;
    __builtin_memcpy(&a0, a + i, sizeof a0);
    __builtin_memcpy(&b0, b + i, sizeof b0);
    __builtin_memcpy(&a1, a + i + 8, sizeof a1);
    __builtin_memcpy(&b1, b + i + 8, sizeof b1);
    const v8f d0 = a0 - b0, d1 = a1 - b1;
    s0 += d0 * d0;
    s1 += d1 * d1;
  }
  const v8f t = s0 + s1;
  float s = ((t[0] + t[1]) + (t[2] + t[3])) + ((t[4] + t[5]) + (t[6] + t[7]));
  for (; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

struct Stats {
  double sum = 0, var = 0, positive = 0;
};

Stats stats(const std::vector<float>& v) {
  Stats s;
  for (float x : v) {
    s.sum += x;
    if (std::abs(x) > DBL_EPSILON) s.positive += x;
  }
  const double mean = v.empty() ? 0.0 : s.sum / static_cast<double>(v.size());
  for (float x : v) s.var += (x - mean) * (x - mean);
  return s;
}

}  // namespace

// The query in the form the kernels read: per descriptor dense arrays (the raw values, or
// square roots for Bhattacharyya; for chi-square 1/q and the mask q > 0 as a second array).
struct Gallery::Query {
  std::vector<Descriptor> desc;
  std::vector<float> a, b;
  Model model;
};

double Gallery::pair(const Query& q, std::size_t qi, const Descriptor& g) const {
  const Descriptor& d = q.desc[qi];
  const float* qa = q.a.data() + d.offset;
  if (!sparse()) return std::sqrt(l2sqKernel(qa, data_.data() + g.offset, dim_));
  const std::uint16_t* idx = index_.data() + g.offset;
  const float* val = data_.data() + g.offset;
  const std::uint32_t n = g.count;
  switch (distance_) {
    case DistanceKind::Correlation: {
      // sum (q - mq)(g - mg) = sum q g - sq sg / n, and compareHist's flat-histogram rule.
      const double denom2 = static_cast<double>(d.var) * g.var;
      if (!(std::abs(denom2) > DBL_EPSILON)) return 0.0;
      float dot = 0;
      for (std::uint32_t k = 0; k < n; ++k) dot += qa[idx[k]] * val[k];
      const double num = dot - static_cast<double>(d.sum) * g.sum / dim_;
      return 1.0 - num / std::sqrt(denom2);
    }
    case DistanceKind::Intersection: {
      float s = 0;
      for (std::uint32_t k = 0; k < n; ++k) s += std::min(qa[idx[k]], val[k]);
      return 1.0 - s;
    }
    case DistanceKind::Bhattacharyya: {
      float s = 0;  // values are square roots on both sides
      for (std::uint32_t k = 0; k < n; ++k) s += qa[idx[k]] * val[k];
      const double p = static_cast<double>(d.sum) * g.sum;
      const double f = std::abs(p) > FLT_EPSILON ? 1.0 / std::sqrt(p) : 1.0;
      return std::sqrt(std::max(1.0 - s * f, 0.0));
    }
    case DistanceKind::ChiSquare: {
      // sum_{q>0} (q - g)^2 / q = sum_{q>0} q + sum_g g (g / q - 2) over q > 0.
      const float* qm = q.b.data() + d.offset;
      float s = 0;
      for (std::uint32_t k = 0; k < n; ++k) s += val[k] * (val[k] * qa[idx[k]] - 2.f * qm[idx[k]]);
      return std::max(0.0, static_cast<double>(d.positive) + s);
    }
    case DistanceKind::Euclidean: break;
  }
  return 0.0;
}

void Gallery::reserve(std::size_t entries, std::size_t descriptorsPerEntry, int dimension) {
  entries_.reserve(entries);
  models_.reserve(entries);
  descriptors_.reserve(entries * descriptorsPerEntry);
  if (!sparse()) data_.reserve(entries * descriptorsPerEntry * static_cast<std::size_t>(std::max(dimension, 0)));
}

int Gallery::add(int identity, const SkeletonSignature& model, std::string label) {
  Model m;
  m.views = model.viewCount();
  m.viewCameras = model.viewCameras();
  for (int j = 0; j < kJointCount; ++j) {
    m.jointBegin[j] = descriptors_.size();
    for (const SignatureDescriptor& d : model.joints[static_cast<std::size_t>(j)]) {
      if (dim_ == 0) dim_ = static_cast<int>(d.values.size());
      if (static_cast<int>(d.values.size()) != dim_)
        throw Error("", "gallery model \"" + label + "\"", "descriptor",
                    "length " + std::to_string(d.values.size()) + " but the gallery holds " + std::to_string(dim_));
      if (sparse() && dim_ > 65536)
        throw Error("", "gallery model \"" + label + "\"", "descriptor", "histograms above 65536 bins");
      Descriptor desc;
      desc.offset = data_.size();
      desc.view = d.view;
      desc.camera = d.camera;
      const Stats st = stats(d.values);
      desc.sum = static_cast<float>(st.sum);
      desc.var = static_cast<float>(st.var);
      if (sparse()) {
        for (int i = 0; i < dim_; ++i) {
          const float v = d.values[static_cast<std::size_t>(i)];
          if (v < 0)
            throw Error("", "gallery model \"" + label + "\"", "descriptor", "histogram with a negative bin");
          if (v == 0) continue;
          index_.push_back(static_cast<std::uint16_t>(i));
          data_.push_back(distance_ == DistanceKind::Bhattacharyya ? std::sqrt(v) : v);
        }
        desc.count = static_cast<std::uint32_t>(data_.size() - desc.offset);
      } else {
        data_.insert(data_.end(), d.values.begin(), d.values.end());
        desc.count = static_cast<std::uint32_t>(dim_);
      }
      descriptors_.push_back(desc);
    }
  }
  m.jointBegin[kJointCount] = descriptors_.size();
  models_.push_back(std::move(m));
  entries_.push_back({identity, std::move(label)});
  return static_cast<int>(entries_.size()) - 1;
}

void Gallery::distanceRange(const Query& q, MatchingStrategy strategy, const JointTheta& theta, std::size_t begin,
                            std::size_t end, double* out) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Model& qm = q.model;
  std::vector<double> acc, wacc;
  for (std::size_t e = begin; e < end; ++e) {
    const Model& gm = models_[e];
    if (strategy == MatchingStrategy::Spm) {
      double sum = 0, weight = 0;
      for (int j = 0; j < kJointCount; ++j) {
        const double t = theta[static_cast<std::size_t>(j)];
        const std::size_t q0 = qm.jointBegin[j], q1 = qm.jointBegin[j + 1];
        const std::size_t g0 = gm.jointBegin[j], g1 = gm.jointBegin[j + 1];
        if (t <= 0 || q0 == q1 || g0 == g1) continue;
        double best = inf;
        for (std::size_t gi = g0; gi < g1; ++gi)
          for (std::size_t qi = q0; qi < q1; ++qi) best = std::min(best, pair(q, qi, descriptors_[gi]));
        sum += t * best;
        weight += t;
      }
      out[e - begin] = weight > 0 ? sum / weight : inf;
      continue;
    }
    const std::size_t pairs = static_cast<std::size_t>(qm.views) * static_cast<std::size_t>(gm.views);
    acc.assign(pairs, 0.0);
    wacc.assign(pairs, 0.0);
    for (int j = 0; j < kJointCount; ++j) {
      const double t = theta[static_cast<std::size_t>(j)];
      if (t <= 0) continue;
      for (std::size_t gi = gm.jointBegin[j]; gi < gm.jointBegin[j + 1]; ++gi) {
        const Descriptor& b = descriptors_[gi];
        for (std::size_t qi = qm.jointBegin[j]; qi < qm.jointBegin[j + 1]; ++qi) {
          const Descriptor& a = q.desc[qi];
          if (strategy == MatchingStrategy::FsmSameCamera && a.camera != b.camera) continue;
          const std::size_t p = static_cast<std::size_t>(a.view) * static_cast<std::size_t>(gm.views) +
                                static_cast<std::size_t>(b.view);
          acc[p] += t * pair(q, qi, b);
          wacc[p] += t;
        }
      }
    }
    double best = inf;
    for (std::size_t p = 0; p < pairs; ++p)
      if (wacc[p] > 0) best = std::min(best, acc[p] / wacc[p]);
    out[e - begin] = best;
  }
}

std::vector<double> Gallery::distances(const SkeletonSignature& query, MatchingStrategy strategy,
                                       const JointTheta& theta, int threads) const {
  Query q;
  q.model.views = query.viewCount();
  for (int j = 0; j < kJointCount; ++j) {
    q.model.jointBegin[j] = q.desc.size();
    for (const SignatureDescriptor& d : query.joints[static_cast<std::size_t>(j)]) {
      if (dim_ != 0 && static_cast<int>(d.values.size()) != dim_)
        throw Error("", "query signature", "descriptor",
                    "length " + std::to_string(d.values.size()) + " but the gallery holds " + std::to_string(dim_));
      Descriptor desc;
      desc.offset = q.a.size();
      desc.view = d.view;
      desc.camera = d.camera;
      const Stats st = stats(d.values);
      desc.sum = static_cast<float>(st.sum);
      desc.var = static_cast<float>(st.var);
      desc.positive = static_cast<float>(st.positive);
      for (float v : d.values) {
        if (sparse() && v < 0) throw Error("", "query signature", "descriptor", "histogram with a negative bin");
        if (distance_ == DistanceKind::Bhattacharyya) {
          q.a.push_back(std::sqrt(v));
        } else if (distance_ == DistanceKind::ChiSquare) {
          const bool on = std::abs(v) > DBL_EPSILON;
          q.a.push_back(on ? 1.f / v : 0.f);
          q.b.push_back(on ? 1.f : 0.f);
        } else {
          q.a.push_back(v);
        }
      }
      q.desc.push_back(desc);
    }
  }
  q.model.jointBegin[kJointCount] = q.desc.size();

  std::vector<double> out(entries_.size(), std::numeric_limits<double>::infinity());
  const std::size_t n = entries_.size();
  if (q.desc.empty() || dim_ == 0) return out;
  const int t = std::clamp(threads, 1, 64);
  if (t == 1 || n < 64) {
    distanceRange(q, strategy, theta, 0, n, out.data());
    return out;
  }
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + static_cast<std::size_t>(t) - 1) / static_cast<std::size_t>(t);
  for (int k = 1; k < t; ++k) {
    const std::size_t b = std::min(n, chunk * static_cast<std::size_t>(k)), e = std::min(n, b + chunk);
    if (b < e) workers.emplace_back([&, b, e] { distanceRange(q, strategy, theta, b, e, out.data() + b); });
  }
  distanceRange(q, strategy, theta, 0, std::min(n, chunk), out.data());
  for (std::thread& w : workers) w.join();
  return out;
}

std::vector<GalleryMatch> Gallery::rank(const SkeletonSignature& query, MatchingStrategy strategy,
                                        const JointTheta& theta, int threads) const {
  const std::vector<double> d = distances(query, strategy, theta, threads);
  std::vector<GalleryMatch> out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) out[i] = {static_cast<int>(i), entries_[i].identity, d[i]};
  std::stable_sort(out.begin(), out.end(),
                   [](const GalleryMatch& a, const GalleryMatch& b) { return a.distance < b.distance; });
  return out;
}

}  // namespace mvreid
