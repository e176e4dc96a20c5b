#include "util/path_name.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "util/error.hpp"

using namespace mvreid;

TEST(PathName, OnePlainNameOnly) {
  for (const std::string& good : std::vector<std::string>{"cam1", "00_03", "0(", "left camera", ".hidden", "caméra"})
    EXPECT_EQ(pathNameProblem(good), "") << good;
  for (const std::string& bad : std::vector<std::string>{"", ".", "..", "../../victim", "a/b", "a\\b", std::string("a\nb"), std::string(300, 'x')})
    EXPECT_NE(pathNameProblem(bad), "") << bad;
  try {
    checkPathName("../../victim", "rig.json", "camera \"../../victim\"", "id");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("rig.json: camera \"../../victim\": id: \"../../victim\" holds a \"/\"", 0), 0u) << e.what();
  }
}

TEST(PathName, RelativePathsStayInsideTheirFolder) {
  EXPECT_NO_THROW(checkRelativePath("images/cam1/0001.jpg", "d.json", "", "images"));
  EXPECT_NO_THROW(checkRelativePath("./images//a.jpg", "d.json", "", "images"));
  EXPECT_THROW(checkRelativePath("../outside.jpg", "d.json", "", "images"), Error);
  EXPECT_THROW(checkRelativePath("images/../../outside.jpg", "d.json", "", "images"), Error);
  EXPECT_THROW(checkRelativePath("/etc/passwd", "d.json", "", "images"), Error);
  EXPECT_THROW(checkRelativePath("", "d.json", "", "images"), Error);
}
