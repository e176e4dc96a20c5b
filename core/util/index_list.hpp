#pragma once
// Lists of indices as people type them: "0-4,7,9" (ranges inclusive, ascending).

#include <string>
#include <vector>

namespace mvreid {

// Throws Error naming `field` for anything that is not such a list.
std::vector<int> parseIndexList(const std::string& text, const std::string& field);

}  // namespace mvreid
