#include "selftest_edits.hpp"

#include <algorithm>

#include "skeleton/skeleton.hpp"
#include "util/error.hpp"

namespace mvreid {

SelftestEdit selftestEdit(const Dataset& dataset, long n) {
  if (dataset.framesets.empty() || dataset.cameras.empty() || dataset.persons.empty())
    throw Error("", "self-test", "dataset", "needs a frame-set, a camera and a person");
  const auto pick = [n](std::size_t size) { return static_cast<std::size_t>(n % static_cast<long>(size)); };
  SelftestEdit e;
  e.frameset = dataset.framesets[pick(std::min<std::size_t>(dataset.framesets.size(), 3))].index;
  e.camera = dataset.cameras[pick(dataset.cameras.size())];
  e.person = dataset.persons[pick(dataset.persons.size())].id;
  e.joint = static_cast<int>(n % kJointCount);
  // Quarter pixels: exact in binary and in the JSON text.
  e.x = 20.0 + static_cast<double>((n * 37) % 600) + 0.25 * static_cast<double>(n % 4);
  e.y = 20.0 + static_cast<double>((n * 53) % 440) + 0.25 * static_cast<double>((n / 4) % 4);
  return e;
}

}  // namespace mvreid
