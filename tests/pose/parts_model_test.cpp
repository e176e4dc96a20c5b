// Loading the original's models, and errors that name the field for broken files.

#include "pose/parts_model.hpp"

#include <matio.h>

#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

std::string loadError(const std::filesystem::path& p) {
  try {
    readPartsModel(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PartsModel, LoadsParseModel) {
  MVREID_SHARED_FILE(path, "models/PARSE_model.mat");
  const PartsModel m = readPartsModel(path);
  EXPECT_EQ(m.components.size(), 1u);
  ASSERT_EQ(m.partCount(), 26);
  EXPECT_EQ(m.filters.size(), 156u);
  EXPECT_EQ(m.interval, 5);
  EXPECT_EQ(m.sbin, 4);
  EXPECT_EQ(m.maxsizeY, 5);
  EXPECT_EQ(m.maxsizeX, 5);
  for (const auto& f : m.filters) {
    EXPECT_EQ(f.sizy, 5);
    EXPECT_EQ(f.sizx, 5);
    EXPECT_EQ(f.w.size(), 5u * 5 * kFeatureDims);
  }
  // The tree of ../shared/pbd-reference/README.md (1-based parents).
  const int parents[26] = {0, 1, 2, 3, 4, 5, 6, 3, 8, 9, 10, 11, 12, 13, 2, 15, 16, 17, 18, 15, 20, 21, 22, 23, 24, 25};
  for (int k = 0; k < 26; ++k) {
    EXPECT_EQ(m.components[0][k].parent, parents[k] - 1) << "part " << k + 1;
    EXPECT_EQ(m.components[0][k].mixtures(), 6);
  }
  // Mixture pairs: a deformation and a bias exactly where the file allows the pair.
  int pairs = 0;
  for (int k = 1; k < 26; ++k)
    for (std::size_t i = 0; i < m.components[0][k].defIds.size(); ++i) {
      const bool def = m.components[0][k].defIds[i] >= 0, bias = m.components[0][k].biasIds[i] >= 0;
      EXPECT_EQ(def, bias);
      pairs += def;
    }
  EXPECT_EQ(pairs, static_cast<int>(m.defs.size()));
}

TEST(PartsModel, LoadsUpperBodyModel) {
  MVREID_SHARED_FILE(path, "models/BUFFY_model.mat");
  const PartsModel m = readPartsModel(path);
  EXPECT_EQ(m.partCount(), 18);
  EXPECT_EQ(m.filters.size(), 108u);
  EXPECT_EQ(m.components[0][0].parent, -1);
}

TEST(PartsModel, MissingOrUnreadableFiles) {
  test::TempDir tmp;
  EXPECT_NE(loadError(tmp / "nope.mat").find("nope.mat"), std::string::npos);
  std::ofstream(tmp / "text.mat") << "this is not a MAT-file at all, just some text that is long enough to pass a header check "
                                     "of one hundred and twenty eight bytes for the MATLAB 5 format.............";
  const std::string e = loadError(tmp / "text.mat");
  EXPECT_NE(e.find("text.mat"), std::string::npos) << e;
}

TEST(PartsModel, TruncatedFileNamesTheModel) {
  MVREID_SHARED_FILE(path, "models/PARSE_model.mat");
  test::TempDir tmp;
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (double frac : {0.5, 0.9}) {
    const auto cut = tmp / ("cut" + std::to_string(static_cast<int>(frac * 100)) + ".mat");
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * frac));
    const std::string e = loadError(cut);
    EXPECT_NE(e.find(cut.filename().string()), std::string::npos) << e;
    EXPECT_NE(e.find("model"), std::string::npos) << e;
  }
}

// Writes a struct `model` with the given fields (each a double array) and returns the path.
class MatWriter {
public:
  explicit MatWriter(const std::filesystem::path& p) : path_(p) {
    mat_ = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  }
  static matvar_t* array(std::vector<std::size_t> dims, const std::vector<double>& v) {
    return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()), dims.data(),
                         const_cast<double*>(v.data()), 0);
  }
  static matvar_t* scalar(double x) { return array({1, 1}, {x}); }
  // A 1xn struct array whose elements have one field each from `fields` (name -> values per element).
  static matvar_t* structArray(const std::vector<std::string>& names, const std::vector<std::vector<matvar_t*>>& elems,
                               const char* varName = nullptr) {
    std::vector<const char*> cn;
    for (const auto& n : names) cn.push_back(n.c_str());
    std::size_t dims[2] = {1, elems.size()};
    matvar_t* s = Mat_VarCreateStruct(varName, 2, dims, cn.data(), static_cast<unsigned>(cn.size()));
    for (std::size_t i = 0; i < elems.size(); ++i)
      for (std::size_t f = 0; f < names.size(); ++f) Mat_VarSetStructFieldByName(s, cn[f], i, elems[i][f]);
    return s;
  }
  void write(matvar_t* model) {
    Mat_VarWrite(mat_, model, MAT_COMPRESSION_NONE);
    Mat_VarFree(model);
    Mat_Close(mat_);
  }

private:
  std::filesystem::path path_;
  mat_t* mat_;
};

// A tiny valid model: root + one child, 1 mixture each, 5x5 filters.
matvar_t* tinyModel(bool withFilters, int filterChannels) {
  using W = MatWriter;
  std::vector<double> w(5 * 5 * filterChannels, 0.01);
  auto filters = W::structArray({"w"}, {{W::array({5, 5, static_cast<std::size_t>(filterChannels)}, w)},
                                         {W::array({5, 5, static_cast<std::size_t>(filterChannels)}, w)}});
  auto bias = W::structArray({"w"}, {{W::scalar(0.5)}, {W::scalar(-0.1)}});
  auto defs = W::structArray({"w", "anchor"}, {{W::array({1, 4}, {0.01, 0, 0.01, 0}), W::array({1, 3}, {1, 3, 0})}});
  auto parts = W::structArray({"biasid", "filterid", "defid", "parent"},
                              {{W::scalar(1), W::scalar(1), W::array({0, 0}, {}), W::scalar(0)},
                               {W::scalar(2), W::scalar(2), W::scalar(1), W::scalar(1)}});
  std::size_t one[2] = {1, 1};
  matvar_t* cell = Mat_VarCreate(nullptr, MAT_C_CELL, MAT_T_CELL, 2, one, nullptr, 0);
  Mat_VarSetCell(cell, 0, parts);
  std::vector<std::string> names = {"bias", "defs", "components", "maxsize", "interval", "sbin", "thresh"};
  std::vector<matvar_t*> values = {bias, defs, cell, W::array({1, 2}, {5, 5}), W::scalar(5), W::scalar(4), W::scalar(-1)};
  if (withFilters) {
    names.push_back("filters");
    values.push_back(filters);
  } else {
    Mat_VarFree(filters);
  }
  return W::structArray(names, {values}, "model");
}

TEST(PartsModel, ReadsAWrittenModel) {
  test::TempDir tmp;
  MatWriter(tmp / "tiny.mat").write(tinyModel(true, kFeatureDims));
  const PartsModel m = readPartsModel(tmp / "tiny.mat");
  ASSERT_EQ(m.partCount(), 2);
  EXPECT_EQ(m.components[0][1].parent, 0);
  EXPECT_EQ(m.components[0][1].defIds, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(m.biases[1], -0.1);
  EXPECT_EQ(m.defs[0].anchorY, 3);
}

TEST(PartsModel, MissingFieldIsNamed) {
  test::TempDir tmp;
  MatWriter(tmp / "nofilters.mat").write(tinyModel(false, kFeatureDims));
  const std::string e = loadError(tmp / "nofilters.mat");
  EXPECT_NE(e.find("model.filters"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(PartsModel, WrongFilterShapeIsNamed) {
  test::TempDir tmp;
  MatWriter(tmp / "shape.mat").write(tinyModel(true, 31));
  const std::string e = loadError(tmp / "shape.mat");
  EXPECT_NE(e.find("model.filters(1).w"), std::string::npos) << e;
  EXPECT_NE(e.find("5x5x31"), std::string::npos) << e;
}

TEST(PartsModel, ValidationRejectsACycleInTheTree) {
  // Built in memory (not read from a file, whose reader already insists on parents first): the
  // validation must still see a loop and name it rather than recurse forever.
  const PartsModel good = readPartsModel(test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat");
  ASSERT_EQ(good.partCount(), 3);
  EXPECT_NO_THROW(validatePartsModel(good));
  PartsModel bad = good;
  bad.components[0][1].parent = 2;  // part 2 -> part 3 -> part 2
  try {
    validatePartsModel(bad);
    ADD_FAILURE() << "a cycle was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("components{1}(2).parent: the tree has a cycle (parent chain 2 -> 3 -> 2)"),
              std::string::npos)
        << e.what();
  }
}

TEST(PartsModel, ValidationBoundsWhatSizesTheDetector) {
  // Fields the detector turns into pyramid levels, padding and shifts: out-of-range values are
  // refused naming the field, and the published models' values are far inside the bounds.
  const PartsModel good = readPartsModel(test::sourceDir() / "tests/data/malformed/model/valid_tiny.mat");
  ASSERT_FALSE(good.defs.empty());
  auto expectRefused = [&](const std::function<void(PartsModel&)>& spoil, const std::string& field) {
    PartsModel bad = good;
    spoil(bad);
    try {
      validatePartsModel(bad);
      ADD_FAILURE() << field << " out of range was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field + ": must be from"), std::string::npos) << e.what();
    }
  };
  expectRefused([](PartsModel& m) { m.interval = 1000000; }, "model.interval");
  expectRefused([](PartsModel& m) { m.sbin = 100000; }, "model.sbin");
  expectRefused([](PartsModel& m) { m.maxsizeX = 1 << 20; }, "model.maxsize");
  expectRefused([](PartsModel& m) { m.defs[0].anchorX = -100000; }, "model.defs(1).anchor");
  expectRefused([](PartsModel& m) { m.defs[0].anchorScale = 40; }, "model.defs(1).anchor");  // 1 << 40
  expectRefused([](PartsModel& m) { m.defs[0].anchorScale = -1; }, "model.defs(1).anchor");
}

}  // namespace
}  // namespace mvreid
