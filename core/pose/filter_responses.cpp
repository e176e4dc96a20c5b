#include "pose/filter_responses.hpp"

#include "pose/kernel_variant.hpp"

#include <algorithm>
#include <map>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define MVREID_X86 1
#endif

namespace mvreid {

PackedFilters packFilters(const std::vector<PartsFilter>& filters) {
  PackedFilters packed;
  packed.filterCount = static_cast<int>(filters.size());
  std::map<std::pair<int, int>, int> bySize;
  for (int i = 0; i < static_cast<int>(filters.size()); ++i) {
    const auto key = std::make_pair(filters[i].sizy, filters[i].sizx);
    auto it = bySize.find(key);
    if (it == bySize.end()) {
      it = bySize.emplace(key, static_cast<int>(packed.groups.size())).first;
      packed.groups.push_back({});
      packed.groups.back().sizy = key.first;
      packed.groups.back().sizx = key.second;
    }
    packed.groups[it->second].filterIds.push_back(i);
  }
  for (auto& g : packed.groups) {
    const std::size_t perBlock = static_cast<std::size_t>(g.sizy) * g.sizx * kFeatureDims * kFilterBlock;
    g.weights.assign(perBlock * g.blocks(), 0.0f);
    for (std::size_t j = 0; j < g.filterIds.size(); ++j) {
      const auto& f = filters[g.filterIds[j]];
      float* dst = g.weights.data() + (j / kFilterBlock) * perBlock + j % kFilterBlock;
      for (std::size_t e = 0; e < f.w.size(); ++e) dst[e * kFilterBlock] = f.w[e];
    }
  }
  return packed;
}

void allocateResponses(const FeatureMap& features, const PackedFilters& filters, std::vector<ResponseMap>& out) {
  out.resize(filters.filterCount);
  for (const auto& g : filters.groups)
    for (int id : g.filterIds) {
      auto& r = out[id];
      r.rows = std::max(features.rows - g.sizy + 1, 0);
      r.cols = std::max(features.cols - g.sizx + 1, 0);
      r.data.resize(static_cast<std::size_t>(r.rows) * r.cols);
    }
}

namespace {

constexpr int kStrip = 6;  // output positions per kernel call

struct KernelArgs {
  const FeatureMap* features;
  const float* weights;  // one block
  int sizy, sizx;
  int rows, cols;        // response size
  float* out[kFilterBlock];  // response planes of the block's filters (null for padding)
};

void blockPortable(const KernelArgs& a) {
  const int rowLen = a.sizx * kFeatureDims;
  for (int y = 0; y < a.rows; ++y) {
    for (int x0 = 0; x0 < a.cols; x0 += kStrip) {
      const int n = std::min(kStrip, a.cols - x0);
      float acc[kStrip][kFilterBlock] = {};
      for (int dy = 0; dy < a.sizy; ++dy) {
        const float* frow = a.features->cell(y + dy, x0);
        const float* w = a.weights + static_cast<std::size_t>(dy) * rowLen * kFilterBlock;
        for (int e = 0; e < rowLen; ++e) {
          const float* we = w + static_cast<std::size_t>(e) * kFilterBlock;
          for (int p = 0; p < n; ++p) {
            const float v = frow[p * kFeatureDims + e];
            for (int j = 0; j < kFilterBlock; ++j) acc[p][j] += v * we[j];
          }
        }
      }
      for (int j = 0; j < kFilterBlock; ++j)
        if (a.out[j])
          for (int p = 0; p < n; ++p) a.out[j][static_cast<std::size_t>(y) * a.cols + x0 + p] = acc[p][j];
    }
  }
}

#ifdef MVREID_X86
__attribute__((target("avx2,fma"))) void blockAvx2(const KernelArgs& a) {
  const int rowLen = a.sizx * kFeatureDims;
  alignas(32) float tmp[kStrip][kFilterBlock];
  for (int y = 0; y < a.rows; ++y) {
    for (int x0 = 0; x0 < a.cols; x0 += kStrip) {
      const int n = std::min(kStrip, a.cols - x0);
      // Positions past the end re-read the last valid one; their results are dropped.
      const float* base[kStrip];
      __m256 acc[kStrip][2];
      for (int p = 0; p < kStrip; ++p) {
        acc[p][0] = _mm256_setzero_ps();
        acc[p][1] = _mm256_setzero_ps();
      }
      for (int dy = 0; dy < a.sizy; ++dy) {
        for (int p = 0; p < kStrip; ++p) base[p] = a.features->cell(y + dy, x0 + std::min(p, n - 1));
        const float* w = a.weights + static_cast<std::size_t>(dy) * rowLen * kFilterBlock;
        for (int e = 0; e < rowLen; ++e) {
          const __m256 w0 = _mm256_loadu_ps(w + static_cast<std::size_t>(e) * kFilterBlock);
          const __m256 w1 = _mm256_loadu_ps(w + static_cast<std::size_t>(e) * kFilterBlock + 8);
#define MVREID_STEP(p)                                          \
  {                                                             \
    const __m256 v = _mm256_broadcast_ss(base[p] + e);          \
    acc[p][0] = _mm256_fmadd_ps(v, w0, acc[p][0]);              \
    acc[p][1] = _mm256_fmadd_ps(v, w1, acc[p][1]);              \
  }
          MVREID_STEP(0) MVREID_STEP(1) MVREID_STEP(2) MVREID_STEP(3) MVREID_STEP(4) MVREID_STEP(5)
#undef MVREID_STEP
        }
      }
      for (int p = 0; p < kStrip; ++p) {
        _mm256_store_ps(tmp[p], acc[p][0]);
        _mm256_store_ps(tmp[p] + 8, acc[p][1]);
      }
      for (int j = 0; j < kFilterBlock; ++j)
        if (a.out[j]) {
          float* o = a.out[j] + static_cast<std::size_t>(y) * a.cols + x0;
          for (int p = 0; p < n; ++p) o[p] = tmp[p][j];
        }
    }
  }
}

// Strips of S output positions, one zmm of kFilterBlock filters each, the feature broadcast
// from memory into the multiply-add. Each output sees the FMA sequence of blockAvx2 (dy, then
// e, from zero), so the two give the same floats.
template <int S>
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,fma"))) inline void stripAvx512(const KernelArgs& a, int y,
                                                                                          int x0) {
  const int rowLen = a.sizx * kFeatureDims;
  __m512 acc[S];
  for (int p = 0; p < S; ++p) acc[p] = _mm512_setzero_ps();
  for (int dy = 0; dy < a.sizy; ++dy) {
    // Cells of a row are contiguous: position p of the strip starts p cells further.
    const float* base = a.features->cell(y + dy, x0);
    const float* w = a.weights + static_cast<std::size_t>(dy) * rowLen * kFilterBlock;
    for (int e = 0; e < rowLen; ++e) {
      const __m512 we = _mm512_loadu_ps(w + static_cast<std::size_t>(e) * kFilterBlock);
      for (int p = 0; p < S; ++p) acc[p] = _mm512_fmadd_ps(_mm512_set1_ps(base[p * kFeatureDims + e]), we, acc[p]);
    }
  }
  alignas(64) float tmp[S][kFilterBlock];
  for (int p = 0; p < S; ++p) _mm512_store_ps(tmp[p], acc[p]);
  for (int j = 0; j < kFilterBlock; ++j)
    if (a.out[j]) {
      float* o = a.out[j] + static_cast<std::size_t>(y) * a.cols + x0;
      for (int p = 0; p < S; ++p) o[p] = tmp[p][j];
    }
}

// Each row in as few strips as 16 positions allow, of (nearly) equal widths: a strip of 8 or
// more keeps both FMA pipes busy (their latency needs 8 chains), so only rows narrower than 8
// run short strips.
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,fma"))) void blockAvx512(const KernelArgs& a) {
  using Strip = void (*)(const KernelArgs&, int, int);
  static constexpr Strip strips[] = {nullptr,
                                     stripAvx512<1>,
                                     stripAvx512<2>,
                                     stripAvx512<3>,
                                     stripAvx512<4>,
                                     stripAvx512<5>,
                                     stripAvx512<6>,
                                     stripAvx512<7>,
                                     stripAvx512<8>,
                                     stripAvx512<9>,
                                     stripAvx512<10>,
                                     stripAvx512<11>,
                                     stripAvx512<12>,
                                     stripAvx512<13>,
                                     stripAvx512<14>,
                                     stripAvx512<15>,
                                     stripAvx512<16>};
  const int count = (a.cols + 15) / 16;
  for (int y = 0; y < a.rows; ++y)
    for (int s = 0, x0 = 0; s < count; ++s) {
      const int width = (a.cols - x0 + (count - s) - 1) / (count - s);
      strips[width](a, y, x0);
      x0 += width;
    }
}
#endif

}  // namespace

void forcePortableKernels(bool on) {
  if (on)
    useKernelVariant(KernelVariant::portable);
  else
    useDefaultKernelVariant();
}

const char* responseKernelName() { return kernelVariantName(activeKernelVariant()); }

void computeResponseBlock(const FeatureMap& features, const PackedFilters& filters, int group, int block,
                          std::vector<ResponseMap>& out) {
  const auto& g = filters.groups[group];
  KernelArgs a{};
  a.features = &features;
  a.sizy = g.sizy;
  a.sizx = g.sizx;
  a.rows = std::max(features.rows - g.sizy + 1, 0);
  a.cols = std::max(features.cols - g.sizx + 1, 0);
  if (a.rows == 0 || a.cols == 0) return;
  const std::size_t perBlock = static_cast<std::size_t>(g.sizy) * g.sizx * kFeatureDims * kFilterBlock;
  a.weights = g.weights.data() + perBlock * block;
  for (int j = 0; j < kFilterBlock; ++j) {
    const std::size_t idx = static_cast<std::size_t>(block) * kFilterBlock + j;
    a.out[j] = idx < g.filterIds.size() ? out[g.filterIds[idx]].data.data() : nullptr;
  }
#ifdef MVREID_X86
  switch (activeKernelVariant()) {
    case KernelVariant::avx512: return blockAvx512(a);
    case KernelVariant::avx2: return blockAvx2(a);
    case KernelVariant::portable: break;
  }
#endif
  blockPortable(a);
}

std::vector<ResponseMap> computeResponses(const FeatureMap& features, const PackedFilters& filters) {
  std::vector<ResponseMap> out;
  allocateResponses(features, filters, out);
  for (int g = 0; g < static_cast<int>(filters.groups.size()); ++g)
    for (int b = 0; b < filters.groups[g].blocks(); ++b) computeResponseBlock(features, filters, g, b, out);
  return out;
}

std::vector<double> referenceResponse(const FeatureMap& features, const PartsFilter& filter) {
  const int rows = std::max(features.rows - filter.sizy + 1, 0);
  const int cols = std::max(features.cols - filter.sizx + 1, 0);
  std::vector<double> out(static_cast<std::size_t>(rows) * cols, 0.0);
  for (int c = 0; c < kFeatureDims; ++c)
    for (int x = 0; x < cols; ++x)
      for (int y = 0; y < rows; ++y) {
        double v = 0;
        for (int xp = 0; xp < filter.sizx; ++xp)
          for (int yp = 0; yp < filter.sizy; ++yp)
            v += static_cast<double>(features.cell(y + yp, x + xp)[c]) *
                 filter.w[(static_cast<std::size_t>(yp) * filter.sizx + xp) * kFeatureDims + c];
        out[static_cast<std::size_t>(y) * cols + x] += v;
      }
  return out;
}

}  // namespace mvreid
