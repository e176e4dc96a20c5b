// Nesting limits of JSON and TOML text, checked before parsing: deep text is refused with the
// line and column where it passes the limit; ordinary text passes; a NUL byte is refused.

#include "util/nesting.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

TEST(Nesting, JsonDeeperThanTheLimitIsRefusedWithItsPosition) {
  const std::string atLimit = std::string(kMaxNestingDepth, '[') + std::string(kMaxNestingDepth, ']');
  EXPECT_NO_THROW(checkJsonText(atLimit, "f.json"));
  EXPECT_NO_THROW(parseJson(atLimit, "f.json"));
  const std::string deeper = "{\"a\":\n" + std::string(kMaxNestingDepth, '[') + "]";
  EXPECT_EQ(test::errorText([&] { parseJson(deeper, "f.json"); }),
            "f.json: nested deeper than 64 levels at line 2, column 64 (refused before parsing: no file of mvreid needs that)");
  // A million levels: refused, not a stack overflow.
  const std::string million(1000000, '[');
  EXPECT_NE(test::errorText([&] { parseJson(million, "deep.json"); }).find("deeper than 64 levels"), std::string::npos);
  // Brackets inside strings are text, escaped quotes do not end them.
  const std::string inString = "[\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"]";
  EXPECT_NO_THROW(parseJson(inString, "s.json"));
}

TEST(Nesting, JsonWithANulByteIsRefused) {
  const std::string text = std::string("{\"a\": 1}\n") + '\0' + "garbage";
  EXPECT_EQ(test::errorText([&] { parseJson(text, "nul.json"); }),
            "nul.json: holds a NUL byte at line 2, column 1: not a text file (or text with garbage after it)");
}

TEST(Nesting, TomlDottedKeysHeadersAndNestedArraysAreBounded) {
  const std::string ordinary =
      "# a comment [[[[ with brackets\n[cam_0]\nname = \"a.b.c[\"\nsize = [ 1920, 1080,]\nmatrix = [ [ 1.5, 0.0, 960.0,], "
      "[ 0.0, 1.0, 540.0,], [ 0.0, 0.0, 1.0,],]\n[metadata]\nadjusted = false\nerror = 0.0\nt = {a.b = {c = [[1]]}, d = {}}\n"
      "s = '''[[[[\n]]]]'''\n";
  EXPECT_NO_THROW(checkTomlText(ordinary, "c.toml"));
  std::string dotted = "k";
  for (int i = 0; i < 100000; ++i) dotted += ".k";
  EXPECT_EQ(test::errorText([&] { checkTomlText(dotted + " = 1\n", "d.toml"); }),
            "d.toml: a dotted key deeper than 64 levels at line 1, column 128 (refused before parsing: no file of mvreid needs that)");
  EXPECT_NE(test::errorText([&] { checkTomlText("[" + dotted + "]\n", "h.toml"); }).find("a dotted key deeper"), std::string::npos);
  EXPECT_NE(test::errorText([&] { checkTomlText("x = {" + dotted + " = 1}\n", "i.toml"); }).find("a dotted key deeper"),
            std::string::npos);
  EXPECT_NE(test::errorText([&] { checkTomlText("x = " + std::string(100000, '['), "a.toml"); }).find("nested deeper than 64"),
            std::string::npos);
  // 64 parts and 64 levels are allowed.
  std::string sixtyFour = "k";
  for (int i = 1; i < kMaxNestingDepth; ++i) sixtyFour += ".k";
  EXPECT_NO_THROW(checkTomlText(sixtyFour + " = " + std::string(kMaxNestingDepth, '[') + std::string(kMaxNestingDepth, ']') + "\n", "ok.toml"));
}

TEST(Nesting, YamlFlowAndBlockLevelsAreBounded) {
  // An OpenCV calibration: block mappings, a tagged matrix with a flow sequence, comments, quotes.
  const std::string ordinary =
      "%YAML:1.0\n---\nnames:\n  - \"cam [0\"\n  - 'cam {1'\nK_cam0: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
      "   dt: d\n   data: [ 1000., 0., 960., # [[[[ a comment\n       0., 1000., 540., 0., 0., 1. ]\nnote: |\n"
      "  - - - - - - text of a block scalar, [[[[[[[[[[\nlast: 1\n";
  EXPECT_NO_THROW(checkYamlText(ordinary, "c.yaml"));
  // JSON is YAML: a hundred thousand '[' are refused where they pass the limit, not parsed.
  EXPECT_EQ(test::errorText([&] { checkYamlText("a: " + std::string(100000, '['), "f.yaml"); }),
            "f.yaml: nested deeper than 64 levels at line 1, column 67 (refused before parsing: no file of mvreid needs that)");
  // Block levels by indentation, and sequences nested on one line.
  std::string indented;
  for (int level = 0; level < 100; ++level) indented += std::string(level, ' ') + "k:\n";
  EXPECT_NE(test::errorText([&] { checkYamlText(indented, "i.yaml"); }).find("deeper than 64 levels at line 65"),
            std::string::npos);
  std::string dashes;
  for (int level = 0; level < 100; ++level) dashes += "- ";
  EXPECT_NE(test::errorText([&] { checkYamlText(dashes + "x\n", "d.yaml"); }).find("deeper than 64 levels"),
            std::string::npos);
  // 63 levels by indentation under the root's are allowed.
  std::string sixtyFour;
  for (int level = 0; level < kMaxNestingDepth; ++level) sixtyFour += std::string(level, ' ') + "k:\n";
  EXPECT_NO_THROW(checkYamlText(sixtyFour, "ok.yaml"));
}

}  // namespace
}  // namespace mvreid
