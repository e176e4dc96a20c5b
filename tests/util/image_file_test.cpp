#include "util/image_file.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/limits.hpp"

using namespace mvreid;

namespace {
std::string errorOf(const std::filesystem::path& p, ImageReadOptions o = {}) {
  try {
    readColourImage(p, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
const std::filesystem::path kImages = test::sourceDir() / "tests/data/malformed/images";

// What OpenCV's own reader makes of the file as colour (orientation left alone, as ours).
cv::Mat openCvColour(const std::filesystem::path& p) {
  return cv::imread(p.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
}

void expectSameAsOpenCv(const std::filesystem::path& p) {
  const cv::Mat mine = readColourImage(p);
  const cv::Mat theirs = openCvColour(p);
  ASSERT_EQ(mine.type(), CV_8UC3) << p;
  ASSERT_EQ(mine.size(), theirs.size()) << p;
  EXPECT_EQ(cv::norm(mine, theirs, cv::NORM_INF), 0.0) << p;
}

// Deterministic, non-trivial pixels (each channel different).
cv::Mat pattern(int type) {
  cv::Mat m(37, 53, type);
  cv::RNG rng(7);
  rng.fill(m, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return m;
}
}  // namespace

TEST(ImageFile, ReadsRealColourImagesLikeOpenCv) {
  MVREID_SHARED_FILE(jpg, "data/parse/im0101.jpg");
  MVREID_SHARED_FILE(hd, "data/panoptic-demo/00_03/00_03_00004500.jpg");
  MVREID_SHARED_FILE(crop, "data/reid-crops/val");
  expectSameAsOpenCv(jpg);
  expectSameAsOpenCv(hd);
  // The crops hold JPEG data under .png names: the content decides.
  int crops = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(crop)) {
    if (!entry.is_regular_file() || crops >= 5) continue;
    expectSameAsOpenCv(entry.path());
    ++crops;
  }
  EXPECT_EQ(crops, 5);
}

TEST(ImageFile, RejectsBrokenImagesWithTheReason) {
  EXPECT_NE(errorOf(kImages / "truncated.jpg").find("truncated.jpg: JPEG data is truncated"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "zero_size.jpg").find("zero_size.jpg: is empty"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "not_an_image.png").find("is not an image this program reads"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "one_pixel.png").find("is 1x1 pixels, too small"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "missing.png").find("missing.png: not found"), std::string::npos);
  // What OpenCV alone would decode into something wrong, silently or with a warning on stderr.
  EXPECT_NE(errorOf(kImages / "scan_cut.jpg").find("scan_cut.jpg: JPEG data is corrupt"), std::string::npos);
  EXPECT_FALSE(openCvColour(kImages / "scan_cut.jpg").empty());
  EXPECT_NE(errorOf(kImages / "corrupt_data.png").find("corrupt_data.png: PNG data is corrupt"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "cut_in_data.png").find("cut_in_data.png: PNG data is corrupt"), std::string::npos);
}

TEST(ImageFile, DeclaredSizesBeyondTheLimitsAreRefusedFromTheHeader) {
  EXPECT_NE(errorOf(kImages / "declares_20000x20000.png").find("size: declares 20000x20000 pixels, more than"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "declares_30000x30000.jpg").find("size: declares 30000x30000 pixels, more than"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "declares_0x0.png").find("size: declares 0x0 pixels"), std::string::npos);
  // The header alone is enough: a prefix says it as well.
  const std::vector<unsigned char> head = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                           0, 0, 0x04, 0x01, 0, 0, 0x00, 0x10, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  const ImageHeader h = readImageHeader(head.data(), head.size(), "head.png");
  EXPECT_EQ(h.format, "PNG");
  EXPECT_EQ(h.width, 0x0401);
  EXPECT_EQ(h.height, 16);
  EXPECT_THROW(checkImageSize(kMaxImageSide + 1, 1, "x"), Error);
  EXPECT_THROW(checkImageSize(8193, 8193, "x"), Error);
  EXPECT_NO_THROW(checkImageSize(8192, 8192, "x"));
}

TEST(ImageFile, GreySixteenBitAndAlphaAreConvertedAsOpenCvDoes) {
  // Issue 17: the original detector's users feed grey, 16-bit and RGBA files; they read as
  // OpenCV's IMREAD_COLOR reads them (grey replicated, alpha dropped, 16-bit to its high byte).
  test::TempDir dir;
  const struct {
    const char* name;
    int type;
  } kinds[] = {{"grey8.png", CV_8UC1},  {"grey16.png", CV_16UC1}, {"bgr16.png", CV_16UC3},   {"bgra8.png", CV_8UC4},
               {"bgra16.png", CV_16UC4}, {"grey8.jpg", CV_8UC1},  {"grey.bmp", CV_8UC1},     {"bgra.tiff", CV_8UC4},
               {"grey16.tiff", CV_16UC1}, {"grey.pgm", CV_8UC1}};
  for (const auto& k : kinds) {
    const std::filesystem::path p = dir / k.name;
    const cv::Mat source = pattern(k.type);
    ASSERT_TRUE(cv::imwrite(p.string(), source)) << k.name;
    expectSameAsOpenCv(p);
    // And against the conversion spelled out: the first channel of a grey file is its value
    // (its high byte for 16 bits); a lossless colour file keeps its colour channels.
    if (std::string(k.name).find(".jpg") != std::string::npos) continue;
    const cv::Mat mine = readColourImage(p);
    cv::Mat eight;
    if (CV_MAT_DEPTH(k.type) == CV_16U) {
      cv::Mat shifted = source.clone().reshape(1);
      shifted.forEach<unsigned short>([](unsigned short& v, const int*) { v = static_cast<unsigned short>(v >> 8); });
      shifted.convertTo(eight, CV_8U);
      eight = eight.reshape(source.channels());
    } else {
      eight = source;
    }
    std::vector<cv::Mat> expected, got;
    cv::split(eight, expected);
    cv::split(mine, got);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(cv::norm(got[c], expected[std::min(c, static_cast<int>(expected.size()) - 1)], cv::NORM_INF), 0.0)
          << k.name << " channel " << c;
  }
  // The corpus' grey and 16-bit files (refused before issue 17) read too.
  expectSameAsOpenCv(kImages / "grey.png");
  expectSameAsOpenCv(kImages / "sixteen_bit.png");
}

TEST(ImageFile, HeadersOfEveryFormatGiveTheSize) {
  test::TempDir dir;
  for (const char* name : {"a.png", "a.jpg", "a.bmp", "a.tiff", "a.ppm", "a.webp"}) {
    const std::filesystem::path p = dir / name;
    if (!cv::imwrite(p.string(), pattern(CV_8UC3))) continue;  // a codec this OpenCV lacks
    const ImageHeader h = readImageFileHeader(p);
    EXPECT_EQ(h.width, 53) << name;
    EXPECT_EQ(h.height, 37) << name;
    expectSameAsOpenCv(p);
  }
}

TEST(ImageFile, JpegIsWrittenAsOpenCvWritesIt) {
  // The importers and the demo wrote their JPEGs with cv::imencode; the same libjpeg with the
  // same settings gives the same bytes, so datasets and the demo's figures do not change.
  cv::Mat big(120, 161, CV_8UC3);
  cv::RNG rng(11);
  rng.fill(big, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(big, big, cv::Size(5, 5), 1.5);  // some structure for the quantiser to keep
  const cv::Mat roi = big(cv::Rect(3, 5, 97, 61));    // rows not contiguous
  cv::Mat grey;
  cv::cvtColor(big, grey, cv::COLOR_BGR2GRAY);
  for (const cv::Mat& image : {big, roi, grey})
    for (int quality : {93, 95, 50}) {
      std::vector<unsigned char> theirs;
      ASSERT_TRUE(cv::imencode(".jpg", image, theirs, {cv::IMWRITE_JPEG_QUALITY, quality}));
      const std::string mine = encodeJpeg(image, quality, "x.jpg");
      EXPECT_EQ(mine, std::string(theirs.begin(), theirs.end())) << image.size() << " quality " << quality;
    }
  EXPECT_NE(test::errorText([] { encodeJpeg(cv::Mat(4, 4, CV_16UC3), 95, "x.jpg"); }).find("x.jpg: cannot be written as JPEG"),
            std::string::npos);
}
