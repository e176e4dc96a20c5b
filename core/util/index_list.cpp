#include "util/index_list.hpp"

#include <sstream>
#include <stdexcept>

#include "util/error.hpp"

namespace mvreid {

std::vector<int> parseIndexList(const std::string& text, const std::string& field) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    if (part.empty()) continue;
    try {
      // A leading '-' is a sign, not a range.
      const std::size_t dash = part.find('-', 1);
      std::size_t used = 0;
      if (dash == std::string::npos) {
        out.push_back(std::stoi(part, &used));
        if (used != part.size()) throw std::invalid_argument(part);
      } else {
        const int a = std::stoi(part.substr(0, dash)), b = std::stoi(part.substr(dash + 1));
        if (b < a) throw std::invalid_argument(part);
        for (int i = a; i <= b; ++i) out.push_back(i);
      }
    } catch (const std::exception&) {
      throw Error("", "", field, "expected a list like 0-4,7 but got \"" + part + "\"");
    }
  }
  return out;
}

}  // namespace mvreid
