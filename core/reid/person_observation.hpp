#pragma once
// One person in one frame-set as re-identification sees it: the views where the person is.

#include <string>
#include <vector>

#include "reid/skeleton_signature.hpp"

namespace mvreid {

// One person seen in one frame-set: its views (image + 2D skeleton per camera).
struct PersonObservation {
  int frameset = 0;
  std::string person;  // identity
  std::vector<PersonView> views;
};

}  // namespace mvreid
