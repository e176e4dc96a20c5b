#include "reid/gallery.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numeric>
#include <thread>

#include "util/error.hpp"

namespace mvreid {
namespace {

// 8 float lanes; GCC/Clang lower this to AVX where the clone allows it, else to SSE pairs.
typedef float v8f __attribute__((vector_size(32)));

inline v8f load8(const float* p) {
  v8f v;
  __builtin_memcpy(&v, p, sizeof(v));
  return v;
}
inline float hsum(v8f v) { return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7])); }

#define MVREID_CLONES __attribute__((target_clones("avx2", "default")))

MVREID_CLONES float dotKernel(const float* a, const float* b, int n) {
  v8f s0 = {}, s1 = {};
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    s0 += load8(a + i) * load8(b + i);
    s1 += load8(a + i + 8) * load8(b + i + 8);
  }
  float s = hsum(s0 + s1);
  for (; i < n; ++i) s += a[i] * b[i];
  return s;
}

MVREID_CLONES float l2sqKernel(const float* a, const float* b, int n) {
  v8f s0 = {}, s1 = {};
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const v8f d0 = load8(a + i) - load8(b + i), d1 = load8(a + i + 8) - load8(b + i + 8);
    s0 += d0 * d0;
    s1 += d1 * d1;
  }
  float s = hsum(s0 + s1);
  for (; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

MVREID_CLONES float minSumKernel(const float* a, const float* b, int n) {
  v8f s0 = {}, s1 = {};
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const v8f a0 = load8(a + i), b0 = load8(b + i), a1 = load8(a + i + 8), b1 = load8(b + i + 8);
    s0 += a0 < b0 ? a0 : b0;
    s1 += a1 < b1 ? a1 : b1;
  }
  float s = hsum(s0 + s1);
  for (; i < n; ++i) s += std::min(a[i], b[i]);
  return s;
}

// sum (q - g)^2 w with w = 1/q where q > 0 and 0 elsewhere (compareHist's chi-square).
MVREID_CLONES float chiKernel(const float* q, const float* w, const float* g, int n) {
  v8f s0 = {}, s1 = {};
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const v8f d0 = load8(q + i) - load8(g + i), d1 = load8(q + i + 8) - load8(g + i + 8);
    s0 += d0 * d0 * load8(w + i);
    s1 += d1 * d1 * load8(w + i + 8);
  }
  float s = hsum(s0 + s1);
  for (; i < n; ++i) s += (q[i] - g[i]) * (q[i] - g[i]) * w[i];
  return s;
}

// A descriptor in the form its distance is computed from.
float prepare(DistanceKind kind, const std::vector<float>& in, float* out) {
  const std::size_t n = in.size();
  switch (kind) {
    case DistanceKind::Correlation: {
      double s = 0;
      for (float v : in) s += v;
      const double mean = n ? s / static_cast<double>(n) : 0.0;
      double var = 0;
      for (float v : in) var += (v - mean) * (v - mean);
      const double inv = var > 0 ? 1.0 / std::sqrt(var) : 0.0;
      for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>((in[i] - mean) * inv);
      return static_cast<float>(var);
    }
    case DistanceKind::Bhattacharyya: {
      double s = 0;
      for (std::size_t i = 0; i < n; ++i) {
        out[i] = std::sqrt(std::max(in[i], 0.f));
        s += in[i];
      }
      return static_cast<float>(s);
    }
    default:
      std::copy(in.begin(), in.end(), out);
      return 0.f;
  }
}

inline double pairDistance(DistanceKind kind, const float* q, const float* qw, float qs, const float* g, float gs,
                           int n) {
  switch (kind) {
    case DistanceKind::Correlation: {
      const double denom2 = static_cast<double>(qs) * gs;
      return denom2 > DBL_EPSILON ? 1.0 - dotKernel(q, g, n) : 0.0;
    }
    case DistanceKind::Bhattacharyya: {
      const double s = static_cast<double>(qs) * gs;
      const double f = std::abs(s) > FLT_EPSILON ? 1.0 / std::sqrt(s) : 1.0;
      return std::sqrt(std::max(1.0 - dotKernel(q, g, n) * f, 0.0));
    }
    case DistanceKind::Intersection: return 1.0 - minSumKernel(q, g, n);
    case DistanceKind::ChiSquare: return chiKernel(q, qw, g, n);
    case DistanceKind::Euclidean: return std::sqrt(l2sqKernel(q, g, n));
  }
  return 0.0;
}

}  // namespace

void Gallery::reserve(std::size_t entries, std::size_t descriptorsPerEntry, int dimension) {
  entries_.reserve(entries);
  models_.reserve(entries);
  descriptors_.reserve(entries * descriptorsPerEntry);
  data_.reserve(entries * descriptorsPerEntry * static_cast<std::size_t>(std::max(dimension, 0)));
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
      Descriptor desc;
      desc.offset = data_.size();
      desc.view = d.view;
      desc.camera = d.camera;
      data_.resize(data_.size() + static_cast<std::size_t>(dim_));
      desc.scalar = prepare(distance_, d.values, data_.data() + desc.offset);
      descriptors_.push_back(desc);
    }
  }
  m.jointBegin[kJointCount] = descriptors_.size();
  models_.push_back(std::move(m));
  entries_.push_back({identity, std::move(label)});
  return static_cast<int>(entries_.size()) - 1;
}

void Gallery::distanceRange(const std::vector<Descriptor>& qd, const std::vector<float>& qdata,
                            const std::vector<float>& qweight, const Model& qm, MatchingStrategy strategy,
                            const JointTheta& theta, std::size_t begin, std::size_t end, double* out) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int n = dim_;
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
        for (std::size_t qi = q0; qi < q1; ++qi) {
          const Descriptor& a = qd[qi];
          const float* qp = qdata.data() + a.offset;
          const float* qw = qweight.empty() ? nullptr : qweight.data() + a.offset;
          for (std::size_t gi = g0; gi < g1; ++gi) {
            const Descriptor& b = descriptors_[gi];
            best = std::min(best, pairDistance(distance_, qp, qw, a.scalar, data_.data() + b.offset, b.scalar, n));
          }
        }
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
      for (std::size_t qi = qm.jointBegin[j]; qi < qm.jointBegin[j + 1]; ++qi) {
        const Descriptor& a = qd[qi];
        const float* qp = qdata.data() + a.offset;
        const float* qw = qweight.empty() ? nullptr : qweight.data() + a.offset;
        for (std::size_t gi = gm.jointBegin[j]; gi < gm.jointBegin[j + 1]; ++gi) {
          const Descriptor& b = descriptors_[gi];
          if (strategy == MatchingStrategy::FsmSameCamera && a.camera != b.camera) continue;
          const std::size_t p = static_cast<std::size_t>(a.view) * static_cast<std::size_t>(gm.views) +
                                static_cast<std::size_t>(b.view);
          acc[p] += t * pairDistance(distance_, qp, qw, a.scalar, data_.data() + b.offset, b.scalar, n);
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
  // The query in the gallery's prepared form.
  std::vector<Descriptor> qd;
  std::vector<float> qdata, qweight;
  Model qm;
  qm.views = query.viewCount();
  for (int j = 0; j < kJointCount; ++j) {
    qm.jointBegin[j] = qd.size();
    for (const SignatureDescriptor& d : query.joints[static_cast<std::size_t>(j)]) {
      if (dim_ != 0 && static_cast<int>(d.values.size()) != dim_)
        throw Error("", "query signature", "descriptor",
                    "length " + std::to_string(d.values.size()) + " but the gallery holds " + std::to_string(dim_));
      Descriptor desc;
      desc.offset = qdata.size();
      desc.view = d.view;
      desc.camera = d.camera;
      qdata.resize(qdata.size() + d.values.size());
      desc.scalar = prepare(distance_, d.values, qdata.data() + desc.offset);
      if (distance_ == DistanceKind::ChiSquare) {
        qweight.resize(qdata.size());
        for (std::size_t i = 0; i < d.values.size(); ++i)
          qweight[desc.offset + i] = std::abs(d.values[i]) > DBL_EPSILON ? 1.f / d.values[i] : 0.f;
      }
      qd.push_back(desc);
    }
  }
  qm.jointBegin[kJointCount] = qd.size();

  std::vector<double> out(entries_.size(), std::numeric_limits<double>::infinity());
  const std::size_t n = entries_.size();
  const int t = std::clamp(threads, 1, 64);
  if (t == 1 || n < 64) {
    distanceRange(qd, qdata, qweight, qm, strategy, theta, 0, n, out.data());
    return out;
  }
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + static_cast<std::size_t>(t) - 1) / static_cast<std::size_t>(t);
  for (int k = 1; k < t; ++k) {
    const std::size_t b = std::min(n, chunk * static_cast<std::size_t>(k)), e = std::min(n, b + chunk);
    if (b < e)
      workers.emplace_back([&, b, e] { distanceRange(qd, qdata, qweight, qm, strategy, theta, b, e, out.data() + b); });
  }
  distanceRange(qd, qdata, qweight, qm, strategy, theta, 0, std::min(n, chunk), out.data());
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
