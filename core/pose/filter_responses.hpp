#pragma once
// Part filter responses (valid cross-correlation of HOG filters with a feature map), the
// detector's hot loop. Filters of one size are packed in blocks of kFilterBlock so that one
// pass over the features serves a whole block (a matrix product over an implicit im2col
// layout); the kernel has AVX-512, AVX2+FMA and portable variants (pose/kernel_variant.hpp).

#include <vector>

#include "pose/feature_pyramid.hpp"
#include "pose/parts_model.hpp"

namespace mvreid {

constexpr int kFilterBlock = 16;

struct PackedFilterGroup {
  int sizy = 0, sizx = 0;
  std::vector<int> filterIds;  // filters of this size, in model order
  // Per block of kFilterBlock filters: [dy][dx][channel][kFilterBlock] floats (zeros for padding).
  std::vector<float> weights;
  int blocks() const { return static_cast<int>((filterIds.size() + kFilterBlock - 1) / kFilterBlock); }
};

struct PackedFilters {
  std::vector<PackedFilterGroup> groups;
  int filterCount = 0;
};

PackedFilters packFilters(const std::vector<PartsFilter>& filters);

// Response of one filter on one level: (rows - sizy + 1) x (cols - sizx + 1), row-major.
struct ResponseMap {
  int rows = 0, cols = 0;
  std::vector<float> data;
};

// Sizes out[filter] for `features` (one entry per model filter).
void allocateResponses(const FeatureMap& features, const PackedFilters& filters, std::vector<ResponseMap>& out);

// Fills out[...] for the filters of one block of one group.
void computeResponseBlock(const FeatureMap& features, const PackedFilters& filters, int group, int block,
                          std::vector<ResponseMap>& out);

// All responses of one level (single thread).
std::vector<ResponseMap> computeResponses(const FeatureMap& features, const PackedFilters& filters);

// Straightforward double-precision reference (for tests).
std::vector<double> referenceResponse(const FeatureMap& features, const PartsFilter& filter);

// Use the portable kernels even where SIMD ones run (to test them), for responses and
// transforms; false goes back to the default variant (useKernelVariant chooses any).
void forcePortableKernels(bool on);

// Name of the kernel variant in use ("avx512", "avx2" or "portable").
const char* responseKernelName();

}  // namespace mvreid
