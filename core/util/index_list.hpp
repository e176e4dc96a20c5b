#pragma once
// Lists of indices as people type them: "0-4,7,9" (ranges inclusive, ascending; no index twice).

#include <string>
#include <vector>

namespace mvreid {

// Without `available`, a list may expand to at most this many indices.
inline constexpr std::size_t kMaxIndexListEntries = 100000;

// The indices of the list, in its order. Anything that is not such a list is an Error naming
// `field`: a part like "0-2x" or "-1", a descending range, a number beyond 2147483647, an index
// listed twice or ranges that overlap, no index at all.
// With `available` (the indices that exist, e.g. a dataset's frame-sets), a range takes only the
// available indices it spans ("0-2147483647" is every one from 0) and must span one, and a single
// index must be available; `what` names an index in those messages ("frame-set").
// Without it, a list of more than kMaxIndexListEntries indices is an Error.
std::vector<int> parseIndexList(const std::string& text, const std::string& field,
                                const std::vector<int>* available = nullptr, const std::string& what = "index");

// The checks of parseIndexList that need no `available` (syntax, order, repeats), for options
// checked before their dataset is read.
void checkIndexList(const std::string& text, const std::string& field);

// "0-4,7,9-12" for sorted indices (at most `maxParts` parts, then "...").
std::string formatIndexList(std::vector<int> indices, std::size_t maxParts = 8);

}  // namespace mvreid
