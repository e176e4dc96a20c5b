#pragma once
// Independent items worked on by a few threads, with progress, cancel and the first error.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "util/progress.hpp"

namespace mvreid {

// Calls work(i) for every i in [0, count) on `threads` threads (this one among them), each item
// once, in no set order; reports each item done under `label`. The first exception (Cancelled
// included) stops the items not yet started and is rethrown here once every thread has stopped.
template <class Work>
void forEachItem(std::size_t count, int threads, const Progress& progress, const std::string& label, Work work) {
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex mutex;
  auto run = [&] {
    try {
      for (std::size_t i = next++; i < count; i = next++) {
        progress.throwIfCancelled();
        work(i);
        const std::size_t k = ++done;
        std::lock_guard<std::mutex> lock(mutex);
        progress(k, count, label);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(run);
  run();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace mvreid
