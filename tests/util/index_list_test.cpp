#include "util/index_list.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

using namespace mvreid;

namespace {
std::string errorOf(const std::string& text, const std::vector<int>* available = nullptr) {
  try {
    parseIndexList(text, "--framesets", available, "frame-set");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(IndexList, ParsesListsAsTyped) {
  EXPECT_EQ(parseIndexList("0-4,7", "f"), (std::vector<int>{0, 1, 2, 3, 4, 7}));
  EXPECT_EQ(parseIndexList(" 9 , 2-3 ,", "f"), (std::vector<int>{9, 2, 3}));
  EXPECT_EQ(parseIndexList("5", "f"), (std::vector<int>{5}));
}

TEST(IndexList, RefusesWhatIsNoList) {
  EXPECT_EQ(errorOf("0-2x"), "--framesets: expected a list like 0-4,7 but got \"0-2x\"");
  EXPECT_EQ(errorOf("1,1"), "--framesets: \"1\" is listed twice");
  EXPECT_EQ(errorOf("0-3,2-5"), "--framesets: \"0-3\" and \"2-5\" both hold 2");
  EXPECT_EQ(errorOf("5-3"), "--framesets: expected a list like 0-4,7 but got \"5-3\" (a descending range)");
  EXPECT_EQ(errorOf("-1"), "--framesets: expected a list like 0-4,7 but got \"-1\"");
  EXPECT_EQ(errorOf("2147483648"), "--framesets: expected a list like 0-4,7 but got \"2147483648\" (an index beyond 2147483647)");
  EXPECT_EQ(errorOf(","), "--framesets: no index given (expected a list like 0-4,7)");
  // Without the dataset a list cannot expand without end.
  EXPECT_EQ(errorOf("0-2147483647"), "--framesets: selects 2147483648 indices, more than 100000");
}

TEST(IndexList, RangesAreClampedToWhatExists) {
  const std::vector<int> available = {0, 2, 4, 6, 10};
  EXPECT_EQ(parseIndexList("0-2147483647", "f", &available), available);
  EXPECT_EQ(parseIndexList("3-9,0", "f", &available), (std::vector<int>{4, 6, 0}));
  EXPECT_EQ(errorOf("3", &available), "--framesets: frame-set 3 does not exist (there are 5: 0,2,4,6,10)");
  EXPECT_EQ(errorOf("11-20", &available), "--framesets: 11-20 holds no frame-set (there are 5: 0,2,4,6,10)");
  EXPECT_EQ(formatIndexList({3, 1, 2, 7, 9, 8}), "1-3,7-9");
}
