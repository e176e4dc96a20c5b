#include "pose/kernel_variant.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>

#include "util/error.hpp"

namespace mvreid {
namespace {

std::vector<KernelVariant> detectSupported() {
  std::vector<KernelVariant> v{KernelVariant::portable};
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    v.push_back(KernelVariant::avx2);
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
      v.push_back(KernelVariant::avx512);
  }
#endif
  return v;
}

std::string supportedList() {
  std::string s;
  for (KernelVariant v : supportedKernelVariants()) s += (s.empty() ? "" : ", ") + std::string(kernelVariantName(v));
  return s;
}

void checkSupported(KernelVariant v, const std::string& field) {
  const auto& s = supportedKernelVariants();
  if (std::find(s.begin(), s.end(), v) == s.end())
    throw Error("", "", field, std::string(kernelVariantName(v)) + " kernels need a CPU feature this one lacks (it runs " +
                                   supportedList() + ")");
}

KernelVariant defaultVariant() {
  const char* chosen = std::getenv("MVREID_KERNELS");
  if (!chosen || !*chosen) return supportedKernelVariants().back();
  for (KernelVariant v : {KernelVariant::portable, KernelVariant::avx2, KernelVariant::avx512})
    if (std::string(chosen) == kernelVariantName(v)) {
      checkSupported(v, "MVREID_KERNELS");
      return v;
    }
  throw Error("", "", "MVREID_KERNELS",
              "expected portable, avx2 or avx512 but got \"" + std::string(chosen) + "\"");
}

constexpr int kDefault = -1;
std::atomic<int> g_chosen{kDefault};

}  // namespace

const char* kernelVariantName(KernelVariant v) {
  switch (v) {
    case KernelVariant::avx2: return "avx2";
    case KernelVariant::avx512: return "avx512";
    case KernelVariant::portable: break;
  }
  return "portable";
}

const std::vector<KernelVariant>& supportedKernelVariants() {
  static const std::vector<KernelVariant> s = detectSupported();
  return s;
}

KernelVariant activeKernelVariant() {
  const int chosen = g_chosen.load(std::memory_order_relaxed);
  if (chosen != kDefault) return static_cast<KernelVariant>(chosen);
  static const KernelVariant fallback = defaultVariant();
  return fallback;
}

void useKernelVariant(KernelVariant v) {
  checkSupported(v, "kernel variant");
  g_chosen = static_cast<int>(v);
}

void useDefaultKernelVariant() { g_chosen = kDefault; }

}  // namespace mvreid
