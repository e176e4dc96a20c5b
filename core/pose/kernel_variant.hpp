#pragma once
// Which SIMD variant the detector's kernels (feature pyramid, filter responses, distance
// transforms) run: chosen at run time from what the CPU supports, the fastest by default. Every
// variant gives the same detections; all three give bit-identical feature pyramids (the
// original's operations, no fused multiply-add), avx2 and avx512 bit-identical responses and
// messages (the same fused multiply-adds per output), portable differs from them only in the
// rounding of the responses.

#include <string>
#include <vector>

namespace mvreid {

enum class KernelVariant { portable, avx2, avx512 };

// "portable", "avx2" (AVX2 + FMA), "avx512" (AVX-512 F, BW, DQ, VL).
const char* kernelVariantName(KernelVariant v);

// The variants this CPU can run, portable first, the fastest last.
const std::vector<KernelVariant>& supportedKernelVariants();

// The variant in use: the one set by useKernelVariant, else MVREID_KERNELS (a variant's name),
// else the fastest supported. Throws Error naming MVREID_KERNELS when that names no variant or
// one this CPU cannot run.
KernelVariant activeKernelVariant();

// Runs the kernels in `v` (throws Error if the CPU cannot), for tests and benchmarks.
void useKernelVariant(KernelVariant v);
// Back to the default choice (MVREID_KERNELS or the fastest).
void useDefaultKernelVariant();

}  // namespace mvreid
