#include "util/index_list.hpp"

#include <algorithm>
#include <set>

#include "util/error.hpp"

namespace mvreid {

namespace {

struct IndexRange {
  long long first = 0, last = 0;
  std::string text;
};

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// A whole non-negative number of at most 10 digits, or -1.
long long wholeNumber(const std::string& s) {
  if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(s);
}

std::vector<IndexRange> parseRanges(const std::string& text, const std::string& field) {
  std::vector<IndexRange> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = text.find(',', begin);
    const std::string part = trimmed(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    begin = comma == std::string::npos ? text.size() + 1 : comma + 1;
    if (part.empty()) continue;
    const auto bad = [&](const std::string& why) {
      throw Error("", "", field, "expected a list like 0-4,7 but got \"" + part + "\"" + (why.empty() ? "" : " (" + why + ")"));
    };
    const std::size_t dash = part.find('-');
    const long long a = wholeNumber(trimmed(part.substr(0, dash)));
    const long long b = dash == std::string::npos ? a : wholeNumber(trimmed(part.substr(dash + 1)));
    if (a < 0 || b < 0) bad("");
    if (a > 2147483647 || b > 2147483647) bad("an index beyond 2147483647");
    if (b < a) bad("a descending range");
    out.push_back({a, b, part});
  }
  if (out.empty()) throw Error("", "", field, "no index given (expected a list like 0-4,7)");
  // No index twice: ranges that share one overlap.
  std::vector<const IndexRange*> sorted;
  for (const IndexRange& r : out) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(), [](const IndexRange* x, const IndexRange* y) { return x->first < y->first; });
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i]->first <= sorted[i - 1]->last) {
      const long long shared = sorted[i]->first;
      throw Error("", "", field, sorted[i - 1]->text == sorted[i]->text
                                     ? "\"" + sorted[i]->text + "\" is listed twice"
                                     : "\"" + sorted[i - 1]->text + "\" and \"" + sorted[i]->text + "\" both hold " +
                                           std::to_string(shared));
    }
  return out;
}

}  // namespace

void checkIndexList(const std::string& text, const std::string& field) { parseRanges(text, field); }

std::string formatIndexList(std::vector<int> indices, std::size_t maxParts) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string out;
  std::size_t parts = 0;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (++parts > maxParts) {
      out += ",...";
      break;
    }
    out += (out.empty() ? "" : ",") + std::to_string(indices[i]) + (j > i ? "-" + std::to_string(indices[j]) : "");
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

std::vector<int> parseIndexList(const std::string& text, const std::string& field, const std::vector<int>* available,
                                const std::string& what) {
  const std::vector<IndexRange> ranges = parseRanges(text, field);
  std::vector<int> out;
  if (!available) {
    std::size_t total = 0;
    for (const IndexRange& r : ranges) total += static_cast<std::size_t>(r.last - r.first + 1);
    if (total > kMaxIndexListEntries)
      throw Error("", "", field, "selects " + std::to_string(total) + " indices, more than " +
                                     std::to_string(kMaxIndexListEntries));
    for (const IndexRange& r : ranges)
      for (long long i = r.first; i <= r.last; ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  std::vector<int> have = *available;
  std::sort(have.begin(), have.end());
  have.erase(std::unique(have.begin(), have.end()), have.end());
  const std::string there = " (there are " + std::to_string(have.size()) + ": " + formatIndexList(have) + ")";
  for (const IndexRange& r : ranges) {
    const auto from = std::lower_bound(have.begin(), have.end(), r.first);
    const auto to = std::upper_bound(have.begin(), have.end(), r.last);
    if (from == to) {
      if (r.first == r.last) throw Error("", "", field, what + " " + r.text + " does not exist" + there);
      throw Error("", "", field, r.text + " holds no " + what + there);
    }
    if (r.first == r.last && *from != r.first) throw Error("", "", field, what + " " + r.text + " does not exist" + there);
    out.insert(out.end(), from, to);
  }
  return out;
}

}  // namespace mvreid
