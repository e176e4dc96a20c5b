// How `mvreid detect` starts: the model from the cache in XDG_CACHE_HOME once it is there, with
// output equal to the original's reference either way.

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pose/parts_model_cache.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;
using test::runCli;
using test::ScopedEnvironment;

// First run: the .mat read, the entry written; second run: the entry read; a corrupt entry:
// rebuilt. The output is the reference's every time.
TEST(DetectStartup, OutputIsTheSameWithoutWithAndWithACorruptCache) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0125.png");
  MVREID_SHARED_FILE(ref, "pbd-reference/im0125.nms.csv");
  test::TempDir home;
  ScopedEnvironment xdg("XDG_CACHE_HOME", home.path().string());
  const std::vector<std::string> args = {"detect", "--model", model.string(), "--nms", "0.1", "--top", "0", png.string()};
  const fs::path entry = partsModelCacheEntry(home / "mvreid" / "parts-models", readFileBytes(model));
  std::vector<std::string> outputs;
  {
    ScopedEnvironment off("MVREID_NO_CACHE", "1");
    const auto r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    outputs.push_back(r.out);
    EXPECT_FALSE(fs::exists(entry));
  }
  for (int run = 0; run < 2; ++run) {
    const auto r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    outputs.push_back(r.out);
    EXPECT_TRUE(fs::is_regular_file(entry));
  }
  {
    std::ofstream(entry, std::ios::binary | std::ios::trunc) << "not a cache entry";
    const auto r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    outputs.push_back(r.out);
    EXPECT_TRUE(decodePartsModelCacheEntry(readFileBytes(entry), readFileBytes(model)));  // rebuilt
  }
  for (const auto& out : outputs) EXPECT_EQ(out, outputs.front());
  // And that output is the original's (0-based boxes and mixtures, 1e-3 on scores).
  std::stringstream got(outputs.front());
  std::ifstream want(ref);
  std::string g, w;
  int rows = 0;
  while (std::getline(want, w)) {
    ASSERT_TRUE(std::getline(got, g));
    std::stringstream gs(g), ws(w);
    std::string a, b;
    for (int col = 0; std::getline(ws, b, ','); ++col) {
      ASSERT_TRUE(std::getline(gs, a, ','));
      const bool score = col == 131, index = col % 5 == 4 || col == 130;
      const double expected = std::stod(b) - (score ? 0 : 1);
      EXPECT_NEAR(std::stod(a), expected, score ? 1e-3 : index ? 0 : 0.01) << "row " << rows << " column " << col;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

// A cache folder that cannot be made (under a regular file, which stops root too) or written
// (read-only): detect still succeeds with the output of a run without a cache, and says at most
// one line on standard error.
TEST(DetectStartup, ACacheFolderThatCannotBeWrittenStillDetects) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(png, "pbd-reference/im0125.png");
  const std::vector<std::string> args = {"detect", "--model", model.string(), "--nms", "0.1", "--top", "0", png.string()};
  std::string uncached;
  {
    ScopedEnvironment off("MVREID_NO_CACHE", "1");
    const auto r = runCli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    uncached = r.out;
  }
  test::TempDir dir;
  std::ofstream(dir / "file") << "not a folder";
  fs::create_directories(dir / "read-only");
  fs::permissions(dir / "read-only", fs::perms::owner_read | fs::perms::owner_exec);
  for (const fs::path& home : {dir / "file", dir / "read-only"}) {
    ScopedEnvironment xdg("XDG_CACHE_HOME", home.string());
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << home << ": " << r.err;
    EXPECT_EQ(r.out, uncached) << home;
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 1) << home << ": " << r.err;
  }
  fs::permissions(dir / "read-only", fs::perms::owner_all);
}

// JPEG and PNG are read without OpenCV's codecs; other formats through the plugin
// libmvreid_opencv_io.so, found in the build tree here. The same pixels as BMP, TIFF and PNG
// give the same detections; without the plugin PNG still reads and BMP fails naming the file
// and the plugin.
TEST(DetectStartup, OtherFormatsReadThroughTheCodecsPluginAndItsAbsenceIsNamed) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(reference, "pbd-reference/im0125.png");
  test::TempDir dir;
  cv::Mat small;  // small, to keep the four detections cheap
  cv::resize(cv::imread(reference.string(), cv::IMREAD_COLOR), small, cv::Size(112, 84), 0, 0, cv::INTER_AREA);
  for (const char* name : {"a.png", "a.bmp", "a.tiff"}) ASSERT_TRUE(cv::imwrite((dir / name).string(), small)) << name;
  const auto detect = [&](const char* name) {
    return runCli({"detect", "--model", model.string(), "--top", "3", (dir / name).string()});
  };
  const auto png = detect("a.png");
  ASSERT_EQ(png.exitCode, 0) << png.err;
  ASSERT_EQ(std::count(png.out.begin(), png.out.end(), '\n'), 3) << png.out;
  for (const char* name : {"a.bmp", "a.tiff"}) {
    const auto r = detect(name);
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, png.out) << name;
  }
  const std::string missing = (dir / "none" / "libmvreid_opencv_io.so").string();
  ScopedEnvironment none("MVREID_OPENCV_IO_PLUGIN", missing);
  const auto pngAlone = detect("a.png");
  EXPECT_EQ(pngAlone.exitCode, 0) << pngAlone.err;
  EXPECT_EQ(pngAlone.out, png.out);
  const auto bmp = detect("a.bmp");
  EXPECT_NE(bmp.exitCode, 0);
  EXPECT_NE(bmp.err.find((dir / "a.bmp").string() + ": a BMP image needs OpenCV's codecs plugin libmvreid_opencv_io.so, "
                                                    "which was not found (looked for " + missing + ")"),
            std::string::npos)
      << bmp.err;
}

// matio (and the HDF5 behind it) is loaded only when a .mat file is read: with the library
// missing, a detection with the model in the cache gives the output it gave with it, and one
// that must read the .mat fails naming the file and the library. The source tree's tiny model
// keeps the three runs cheap.
TEST(DetectStartup, MatioIsLoadedOnlyToReadAMatFileAndItsAbsenceIsNamed) {
  const fs::path model = test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat";
  const fs::path image = test::sourceDir() / "tests/data/malformed/dataset/valid/images/a0.jpg";
  test::TempDir home;
  ScopedEnvironment xdg("XDG_CACHE_HOME", home.path().string());
  const std::vector<std::string> args = {"detect", "--model", model.string(), "--top", "3", image.string()};
  const auto withMatio = runCli(args);  // reads the .mat, writes the cache entry
  ASSERT_EQ(withMatio.exitCode, 0) << withMatio.err;
  ASSERT_EQ(std::count(withMatio.out.begin(), withMatio.out.end(), '\n'), 3) << withMatio.out;
  const std::string missing = (home / "none" / "libmatio.so.11").string();
  ScopedEnvironment none("MVREID_MATIO_LIBRARY", missing);
  const auto cached = runCli(args);
  EXPECT_EQ(cached.exitCode, 0) << cached.err;
  EXPECT_EQ(cached.out, withMatio.out);
  ScopedEnvironment off("MVREID_NO_CACHE", "1");
  const auto uncached = runCli(args);
  EXPECT_NE(uncached.exitCode, 0);
  EXPECT_NE(uncached.err.find(model.string() + ": reading a .mat file needs the matio library " + missing +
                              ", which cannot be loaded ("),
            std::string::npos)
      << uncached.err;
}

}  // namespace
}  // namespace mvreid
