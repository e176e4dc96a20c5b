// The index-list parser on arbitrary text, with and without the indices that exist: a list or
// mvreid::Error, never a crash, a hang or an unbounded expansion.

#include <cstdint>
#include <string>
#include <vector>

#include "util/error.hpp"
#include "util/index_list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mvreid;
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const std::vector<int> available = [] {
    std::vector<int> v;
    for (int i = 0; i < 40; ++i) v.push_back(i * 3);  // gaps, as datasets that dropped frame-sets have
    return v;
  }();
  try {
    const std::vector<int> picked = parseIndexList(text, "--framesets", &available, "frame-set");
    if (picked.size() > available.size()) __builtin_trap();  // clamped, no index twice
  } catch (const Error&) {
  }
  try {
    const std::vector<int> all = parseIndexList(text, "--images");
    if (all.size() > kMaxIndexListEntries) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
