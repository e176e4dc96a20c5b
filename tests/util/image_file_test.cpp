#include "util/image_file.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "support/test_support.hpp"
#include "util/error.hpp"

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
}  // namespace

TEST(ImageFile, ReadsRealColourImagesLikeOpenCv) {
  MVREID_SHARED_FILE(jpg, "data/parse/im0101.jpg");
  const cv::Mat mine = readColourImage(jpg);
  const cv::Mat cv = cv::imread(jpg.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(mine.size(), cv.size());
  EXPECT_EQ(cv::norm(mine, cv, cv::NORM_INF), 0.0);
}

TEST(ImageFile, RejectsBrokenImagesWithTheReason) {
  EXPECT_NE(errorOf(kImages / "truncated.jpg").find("truncated.jpg: JPEG data is truncated"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "zero_size.jpg").find("zero_size.jpg: is empty"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "not_an_image.png").find("cannot be decoded"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "one_pixel.png").find("is 1x1 pixels, too small"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "sixteen_bit.png").find("16-bit"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "grey.png").find("grey image"), std::string::npos);
  EXPECT_NE(errorOf(kImages / "missing.png").find("cannot open"), std::string::npos);
}

TEST(ImageFile, GreyIsConvertedWhenAllowed) {
  ImageReadOptions o;
  o.allowGrey = true;
  const cv::Mat img = readColourImage(kImages / "grey.png", o);
  EXPECT_EQ(img.channels(), 3);
  const cv::Mat grey = cv::imread((kImages / "grey.png").string(), cv::IMREAD_GRAYSCALE);
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  EXPECT_EQ(cv::norm(ch[1], grey, cv::NORM_INF), 0.0);
}
