#pragma once
// Progress and cancellation for long work: the core never prints, it reports.

#include <atomic>
#include <functional>
#include <string>

#include "util/error.hpp"

namespace mvreid {

struct Progress {
  // done/total units and a short label; may be empty.
  std::function<void(std::size_t done, std::size_t total, const std::string& label)> report;
  const std::atomic<bool>* cancel = nullptr;

  void operator()(std::size_t done, std::size_t total, const std::string& label = {}) const {
    if (report) report(done, total, label);
  }
  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (cancelled()) throw Cancelled();
  }
};

}  // namespace mvreid
