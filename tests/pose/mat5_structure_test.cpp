// The MATLAB 5 structure check that runs before matio: everything matio itself writes passes,
// dimensions that the bytes cannot back are named before anything is allocated for them.

#include "pose/mat5_structure.hpp"

#include <matio.h>

#include <cstring>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace mvreid {
namespace {

// One of each array class matio writes, so the walker is checked against matio's own writer.
void writeEveryClass(const std::filesystem::path& path, matio_compression compression) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  const auto write = [&](matvar_t* v) {
    ASSERT_NE(v, nullptr);
    ASSERT_EQ(Mat_VarWrite(mat, v, compression), 0);
    Mat_VarFree(v);
  };
  std::size_t d23[2] = {2, 3}, d11[2] = {1, 1}, d12[2] = {1, 2}, d0[2] = {0, 0}, d15[2] = {1, 5};
  double six[6] = {1, 2, 3, 4, 5, 6};
  write(Mat_VarCreate("numbers", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d23, six, 0));
  std::int16_t shorts[6] = {1, -2, 3, -4, 5, -6};
  write(Mat_VarCreate("shorts", MAT_C_INT16, MAT_T_INT16, 2, d23, shorts, 0));
  write(Mat_VarCreate("empty", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d0, nullptr, 0));
  char text[] = "model";
  write(Mat_VarCreate("text", MAT_C_CHAR, MAT_T_UINT8, 2, d15, text, 0));
  double re[2] = {1, 2}, im[2] = {3, 4};
  mat_complex_split_t split{re, im};
  write(Mat_VarCreate("complex", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d12, &split, MAT_F_COMPLEX));

  const char* fields[2] = {"w", "name"};
  matvar_t* s = Mat_VarCreateStruct("model", 2, d12, fields, 2);
  double w[2] = {0, 1};
  for (std::size_t i = 0; i < 2; ++i) {
    Mat_VarSetStructFieldByName(s, "w", i, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d11, &w[i], 0));
    Mat_VarSetStructFieldByName(s, "name", i, Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, d15, text, 0));
  }
  write(s);

  matvar_t* cell = Mat_VarCreate("cell", MAT_C_CELL, MAT_T_CELL, 2, d12, nullptr, 0);
  for (std::size_t i = 0; i < 2; ++i)
    Mat_VarSetCell(cell, static_cast<int>(i), Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d23, six, MAT_F_DONT_COPY_DATA));
  write(cell);

  mat_uint32_t ir[2] = {0, 1}, jc[3] = {0, 1, 2};
  double values[2] = {7, 8};
  mat_sparse_t sparse{};
  sparse.nzmax = 2;
  sparse.ir = ir;
  sparse.nir = 2;
  sparse.jc = jc;
  sparse.njc = 3;
  sparse.ndata = 2;
  sparse.data = values;
  std::size_t d22[2] = {2, 2};
  write(Mat_VarCreate("sparse", MAT_C_SPARSE, MAT_T_DOUBLE, 2, d22, &sparse, MAT_F_DONT_COPY_DATA));
  Mat_Close(mat);
}

std::vector<char> bytesOf(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::filesystem::path& p, const std::vector<char>& b) {
  std::ofstream(p, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

void putU32(std::vector<char>& b, std::size_t at, std::uint32_t v) { std::memcpy(&b[at], &v, 4); }

// Offset of the first occurrence of a 32-bit little-endian value at or after `from`.
std::size_t findU32(const std::vector<char>& b, std::uint32_t v, std::size_t from) {
  for (std::size_t i = from; i + 4 <= b.size(); i += 4) {
    std::uint32_t x;
    std::memcpy(&x, &b[i], 4);
    if (x == v) return i;
  }
  return std::string::npos;
}

TEST(Mat5Structure, AcceptsEveryClassMatioWrites) {
  test::TempDir dir;
  for (const auto c : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
    const auto p = dir.path() / (c == MAT_COMPRESSION_NONE ? "plain.mat" : "zlib.mat");
    writeEveryClass(p, c);
    EXPECT_EQ(mat5StructureProblem(p), "") << p;
  }
}

TEST(Mat5Structure, AcceptsTheShippedModels) {
  MVREID_SHARED_FILE(parse, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(buffy, "models/BUFFY_model.mat");
  EXPECT_EQ(mat5StructureProblem(parse), "");
  EXPECT_EQ(mat5StructureProblem(buffy), "");
}

TEST(Mat5Structure, NamesDimensionsTheBytesCannotBack) {
  test::TempDir dir;
  const auto p = dir.path() / "plain.mat";
  writeEveryClass(p, MAT_COMPRESSION_NONE);
  std::vector<char> b = bytesOf(p);
  // The first array is "numbers", 2 x 3: its dimensions follow the int32 tag (5, 8).
  const std::size_t dims = findU32(b, 5, 128);
  ASSERT_NE(dims, std::string::npos);
  putU32(b, dims + 8, 100000);
  putU32(b, dims + 12, 100000);
  writeBytes(p, b);
  EXPECT_NE(mat5StructureProblem(p).find("declares a 100000x100000 array"), std::string::npos) << mat5StructureProblem(p);

  // The same file as matio reads it: proof that this is a shape matio would allocate for.
  mat_t* mat = Mat_Open(p.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  matvar_t* info = Mat_VarReadNextInfo(mat);
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->dims[0] * info->dims[1], 10000000000ull);
  Mat_VarFree(info);
  Mat_Close(mat);
}

TEST(Mat5Structure, NamesCountMismatchAndCorruptCompression) {
  test::TempDir dir;
  const auto plain = dir.path() / "plain.mat";
  writeEveryClass(plain, MAT_COMPRESSION_NONE);
  std::vector<char> b = bytesOf(plain);
  const std::size_t dims = findU32(b, 5, 128);
  putU32(b, dims + 12, 4);  // 2 x 4 declared, 6 values stored
  writeBytes(plain, b);
  EXPECT_NE(mat5StructureProblem(plain).find("8 elements with 6 values"), std::string::npos) << mat5StructureProblem(plain);

  const auto zipped = dir.path() / "zlib.mat";
  writeEveryClass(zipped, MAT_COMPRESSION_ZLIB);
  std::vector<char> z = bytesOf(zipped);
  for (std::size_t i = 140; i < 150; ++i) z[i] = static_cast<char>(~z[i]);  // inside the first deflate stream
  writeBytes(zipped, z);
  EXPECT_NE(mat5StructureProblem(zipped).find("compressed variable at byte 128"), std::string::npos) << mat5StructureProblem(zipped);
}

TEST(Mat5Structure, NamesATruncatedFile) {
  test::TempDir dir;
  const auto p = dir.path() / "plain.mat";
  writeEveryClass(p, MAT_COMPRESSION_NONE);
  std::vector<char> b = bytesOf(p);
  b.resize(200);
  writeBytes(p, b);
  EXPECT_NE(mat5StructureProblem(p).find("is truncated (an element at byte 128 needs"), std::string::npos);
}

TEST(Mat5Structure, TellsMatlab5FromMatlab4) {
  test::TempDir dir;
  const auto v5 = dir.path() / "v5.mat";
  writeEveryClass(v5, MAT_COMPRESSION_NONE);
  EXPECT_TRUE(isMat5File(v5));

  const auto v4 = dir.path() / "v4.mat";
  mat_t* mat = Mat_CreateVer(v4.c_str(), nullptr, MAT_FT_MAT4);
  ASSERT_NE(mat, nullptr);
  std::size_t d23[2] = {2, 3};
  double six[6] = {1, 2, 3, 4, 5, 6};
  matvar_t* v = Mat_VarCreate("numbers", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d23, six, 0);
  ASSERT_EQ(Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(v);
  Mat_Close(mat);
  EXPECT_FALSE(isMat5File(v4));
  EXPECT_NE(mat5StructureProblem(v4), "");
}

}  // namespace
}  // namespace mvreid
