#include "cli/process_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace mvreid::cli {

void prepareProcessHeap() {
  constexpr std::size_t kStep = std::size_t{64} << 20;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  // Worker threads allocate from the main arena too, so their buffers share its huge pages.
  mallopt(M_ARENA_MAX, 1);
  // Blocks up to 32 MB (glibc's largest threshold) from the arena, not from fresh mappings.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, static_cast<int>(kStep));
  // Memory given back would come again as fresh small pages.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  void* probe = std::malloc(1 << 20);  // from the arena, which grows by a step for it
  if (!probe) return;
  const auto start = (reinterpret_cast<std::uintptr_t>(probe) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(::sbrk(0)) & ~(kHugePage - 1);
  // Advice only: where the kernel gives no huge pages the heap stays as it was.
  if (end > start) ::madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
  std::free(probe);
}

}  // namespace mvreid::cli
