#pragma once
// The edits of the studio's hidden --selftest-edit-loop (used by the studio kill test): edit n
// (n >= 1) places one joint, a pure function of n and the dataset, so the test can replay the
// state after any number of edits with the core annotation store.

#include <string>

#include "dataset/dataset.hpp"

namespace mvreid {

struct SelftestEdit {
  int frameset = 0;
  std::string camera;
  std::string person;
  int joint = 0;
  double x = 0.0, y = 0.0;  // image pixels
};

// Requires at least one frame-set, camera and person.
SelftestEdit selftestEdit(const Dataset& dataset, long n);

}  // namespace mvreid
