// The parts-model cache: what it holds is the model read from the .mat, number for number, and
// detections with it match the original's reference outputs; a stale, truncated or corrupt
// entry is never used but rebuilt; an unusable cache folder only costs the speed.

#include "pose/parts_model_cache.hpp"

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "pose/parts_detector.hpp"
#include "support/pbd_reference.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

void expectSameModel(const PartsModel& a, const PartsModel& b) {
  EXPECT_EQ(a.biases, b.biases);
  ASSERT_EQ(a.filters.size(), b.filters.size());
  for (std::size_t i = 0; i < a.filters.size(); ++i) {
    EXPECT_EQ(a.filters[i].sizy, b.filters[i].sizy);
    EXPECT_EQ(a.filters[i].sizx, b.filters[i].sizx);
    EXPECT_EQ(a.filters[i].w, b.filters[i].w) << "filter " << i;
  }
  ASSERT_EQ(a.defs.size(), b.defs.size());
  for (std::size_t i = 0; i < a.defs.size(); ++i) {
    EXPECT_EQ(a.defs[i].w, b.defs[i].w);
    EXPECT_EQ(a.defs[i].anchorX, b.defs[i].anchorX);
    EXPECT_EQ(a.defs[i].anchorY, b.defs[i].anchorY);
    EXPECT_EQ(a.defs[i].anchorScale, b.defs[i].anchorScale);
  }
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t c = 0; c < a.components.size(); ++c) {
    ASSERT_EQ(a.components[c].size(), b.components[c].size());
    for (std::size_t k = 0; k < a.components[c].size(); ++k) {
      const auto &p = a.components[c][k], &q = b.components[c][k];
      EXPECT_EQ(p.filterIds, q.filterIds);
      EXPECT_EQ(p.parent, q.parent);
      EXPECT_EQ(p.defIds, q.defIds);
      EXPECT_EQ(p.biasIds, q.biasIds);
      EXPECT_EQ(p.parentMixtures, q.parentMixtures);
    }
  }
  EXPECT_EQ(a.interval, b.interval);
  EXPECT_EQ(a.sbin, b.sbin);
  EXPECT_EQ(a.maxsizeY, b.maxsizeY);
  EXPECT_EQ(a.maxsizeX, b.maxsizeX);
  EXPECT_EQ(a.thresh, b.thresh);
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(PartsModelCache, HoldsTheModelOfTheFileNumberForNumber) {
  for (const char* name : {"models/PARSE_model.mat", "models/BUFFY_model.mat"}) {
    MVREID_SHARED_FILE(model, name);
    const std::string bytes = readFileBytes(model);
    const PartsModel read = readPartsModel(model);
    const auto decoded = decodePartsModelCacheEntry(encodePartsModelCacheEntry(read, bytes), bytes);
    ASSERT_TRUE(decoded) << name;
    expectSameModel(read, *decoded);

    test::TempDir cache;
    const PartsModel first = loadPartsModel(model, cache.path());  // reads the .mat, writes the entry
    const fs::path entry = partsModelCacheEntry(cache.path(), bytes);
    EXPECT_TRUE(fs::is_regular_file(entry));
    const PartsModel second = loadPartsModel(model, cache.path());  // from the entry
    expectSameModel(read, first);
    expectSameModel(read, second);
    EXPECT_EQ(second.source, model.string());
  }
}

// Detection with the cached model, on two of the original's reference images: the NMS output of
// the original, and every candidate equal to those of the model read from the .mat.
TEST(PartsModelCache, DetectionsWithTheCachedModelMatchTheReference) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir cache;
  loadPartsModel(model, cache.path());
  const PartsDetector cached(loadPartsModel(model, cache.path()));
  const PartsDetector direct(readPartsModel(model));
  for (const std::string name : {"im0111", "im0124"}) {
    MVREID_SHARED_FILE(png, "pbd-reference/" + name + ".png");
    MVREID_SHARED_FILE(nmsCsv, "pbd-reference/" + name + ".nms.csv");
    const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty());
    const auto a = cached.detectAll(rgbImageFromMat(image), -1.0, 2);
    const auto b = direct.detectAll(rgbImageFromMat(image), -1.0, 2);
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].score, b[i].score) << name << " candidate " << i;
      EXPECT_EQ(a[i].parts.front().x1, b[i].parts.front().x1) << name << " candidate " << i;
    }
    const auto reference = test::readReferenceCsv(nmsCsv);
    const auto pick = nonMaximumSuppression(a, 0.1);
    ASSERT_EQ(pick.size(), reference.size()) << name;
    for (std::size_t i = 0; i < pick.size(); ++i) {
      std::string why;
      EXPECT_TRUE(test::sameAsReference(a[pick[i]], reference[i], &why)) << name << " NMS " << i << ": " << why;
    }
  }
}

// A changed model file has another key, and an entry that does not belong to its bytes (copied
// over, another file's) is refused by its header: either way the new file's model is read.
TEST(PartsModelCache, StaleEntriesAreNotUsed) {
  MVREID_SHARED_FILE(parse, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(buffy, "models/BUFFY_model.mat");
  test::TempDir dir;
  const fs::path cache = dir / "cache", model = dir / "model.mat";
  fs::copy_file(parse, model);
  loadPartsModel(model, cache);
  const fs::path parseEntry = partsModelCacheEntry(cache, readFileBytes(parse));
  ASSERT_TRUE(fs::is_regular_file(parseEntry));

  // The file is replaced by another model: its own entry, its own model.
  fs::copy_file(buffy, model, fs::copy_options::overwrite_existing);
  const PartsModel replaced = loadPartsModel(model, cache);
  expectSameModel(readPartsModel(buffy), replaced);
  const fs::path buffyEntry = partsModelCacheEntry(cache, readFileBytes(buffy));
  EXPECT_NE(buffyEntry, parseEntry);

  // PARSE's entry under BUFFY's name: refused (key and size), the entry rebuilt from the file.
  fs::copy_file(parseEntry, buffyEntry, fs::copy_options::overwrite_existing);
  expectSameModel(readPartsModel(buffy), loadPartsModel(model, cache));
  EXPECT_TRUE(decodePartsModelCacheEntry(readFileBytes(buffyEntry), readFileBytes(buffy)));
}

TEST(PartsModelCache, CorruptEntriesAreRebuilt) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  const std::string bytes = readFileBytes(model);
  const PartsModel truth = readPartsModel(model);
  const std::string good = encodePartsModelCacheEntry(truth, bytes);
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;  // one bit of one filter weight
  std::string version = good;
  version[8] ^= 0x7f;  // another format version
  std::string grown = good + std::string(4, '\0');
  const std::vector<std::pair<std::string, std::string>> corrupt = {
      {"empty", ""}, {"header only", good.substr(0, 56)}, {"truncated", good.substr(0, good.size() - 3)},
      {"one bit flipped", flipped}, {"other version", version}, {"trailing bytes", grown}, {"not an entry", "{}\n"}};
  for (const auto& [what, entryBytes] : corrupt) {
    EXPECT_FALSE(decodePartsModelCacheEntry(entryBytes, bytes)) << what;
    test::TempDir cache;
    const fs::path entry = partsModelCacheEntry(cache.path(), bytes);
    writeBytes(entry, entryBytes);
    expectSameModel(truth, loadPartsModel(model, cache.path()));
    EXPECT_EQ(readFileBytes(entry), good) << what << ": the entry is rewritten";
  }
}

// An entry that passes every check is used as it is: a model written by hand under the file's key
// (another threshold) is what loading returns, so the checks are all that stands between a
// corrupt entry and a detection.
TEST(PartsModelCache, AnEntryThatPassesTheChecksIsUsed) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  const std::string bytes = readFileBytes(model);
  PartsModel marked = readPartsModel(model);
  marked.thresh = 42.0;
  test::TempDir cache;
  writeBytes(partsModelCacheEntry(cache.path(), bytes), encodePartsModelCacheEntry(marked, bytes));
  EXPECT_EQ(loadPartsModel(model, cache.path()).thresh, 42.0);
  // A model that fails validation is refused even with a correct checksum.
  marked.components[0][1].parent = 5;
  writeBytes(partsModelCacheEntry(cache.path(), bytes), encodePartsModelCacheEntry(marked, bytes));
  EXPECT_EQ(loadPartsModel(model, cache.path()).thresh, readPartsModel(model).thresh);
}

TEST(PartsModelCache, AFolderThatCannotBeWrittenOnlyCostsTheSpeed) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir dir;
  writeBytes(dir / "file", "not a folder");
  expectSameModel(readPartsModel(model), loadPartsModel(model, dir / "file" / "cache"));
}

// Bad model files fail as they do without a cache, and leave no entry.
TEST(PartsModelCache, BadModelsFailAsWithoutACacheAndAreNotCached) {
  test::TempDir dir;
  const fs::path cache = dir / "cache", bad = dir / "bad.mat";
  writeBytes(bad, "MATLAB 5.0 MAT-file, but nothing after the header");
  std::string withCache, without;
  try {
    loadPartsModel(bad, cache);
  } catch (const Error& e) {
    withCache = e.what();
  }
  try {
    readPartsModel(bad);
  } catch (const Error& e) {
    without = e.what();
  }
  EXPECT_FALSE(without.empty());
  EXPECT_EQ(withCache, without);
  EXPECT_TRUE(!fs::exists(cache) || fs::is_empty(cache));
  EXPECT_THROW(loadPartsModel(dir / "missing.mat", cache), Error);
}

TEST(PartsModelCache, FolderFollowsXdgCacheHome) {
  const char* savedXdg = std::getenv("XDG_CACHE_HOME");
  const char* savedHome = std::getenv("HOME");
  const char* savedOff = std::getenv("MVREID_NO_CACHE");
  const std::string xdg = savedXdg ? savedXdg : "", home = savedHome ? savedHome : "", off = savedOff ? savedOff : "";
  ::unsetenv("MVREID_NO_CACHE");
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg-cache", 1);
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(partsModelCacheFolder(), fs::path("/tmp/xdg-cache/mvreid/parts-models"));
  ::setenv("XDG_CACHE_HOME", "relative/cache", 1);  // not absolute: ignored, as the spec says
  EXPECT_EQ(partsModelCacheFolder(), fs::path("/home/someone/.cache/mvreid/parts-models"));
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(partsModelCacheFolder(), fs::path("/home/someone/.cache/mvreid/parts-models"));
  ::setenv("MVREID_NO_CACHE", "1", 1);
  EXPECT_TRUE(partsModelCacheFolder().empty());
  savedXdg ? ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1) : ::unsetenv("XDG_CACHE_HOME");
  savedHome ? ::setenv("HOME", home.c_str(), 1) : ::unsetenv("HOME");
  savedOff ? ::setenv("MVREID_NO_CACHE", off.c_str(), 1) : ::unsetenv("MVREID_NO_CACHE");
}

TEST(PartsModelCache, ContentHashSeesEveryByte) {
  std::string bytes(1000, 'a');
  const ContentHash h = contentHash(bytes);
  for (std::size_t i : {std::size_t{0}, std::size_t{7}, std::size_t{8}, std::size_t{500}, std::size_t{999}}) {
    std::string changed = bytes;
    changed[i] = 'b';
    EXPECT_NE(contentHash(changed), h) << "byte " << i;
  }
  EXPECT_NE(contentHash(bytes + '\0'), h);  // the length counts
  EXPECT_EQ(contentHash(bytes), h);
}

}  // namespace
}  // namespace mvreid
