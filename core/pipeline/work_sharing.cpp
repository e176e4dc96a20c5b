#include "pipeline/work_sharing.hpp"

namespace mvreid {

std::optional<std::vector<int>> LocalWorkSharing::share(std::size_t count, const Work& work, const Done& done, const ItemName&,
                                         const std::atomic<bool>* cancel, const std::vector<int>&) {
  for (std::size_t i = 0; i < count; ++i) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return std::nullopt;
    std::string bytes = work(i);
    if (done) done(i, std::move(bytes));
  }
  return std::vector<int>(count, 0);
}

}  // namespace mvreid
