// Single-view re-identification on the real pedestrian crop set (val split), the parts
// detector giving the joints. A subset of identities keeps the test short.

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "evaluation/crop_reid.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kIdentities = {"004", "012", "017", "018"};

std::vector<CropItem> subset(const std::vector<CropItem>& all) {
  std::vector<CropItem> out;
  for (const CropItem& c : all)
    if (std::find(kIdentities.begin(), kIdentities.end(), c.identity) != kIdentities.end()) out.push_back(c);
  return out;
}

TEST(CropReid, CmcMonotoneReachesOneAndRank1WellAboveChance) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(queryDir, "data/reid-crops/val/query");
  MVREID_SHARED_FILE(galleryDir, "data/reid-crops/val/gallery");
  const PartsDetector detector(readPartsModel(model));
  const auto query = subset(listCropSet(queryDir)), gallery = subset(listCropSet(galleryDir));
  ASSERT_GE(query.size(), 10u);
  ASSERT_GE(gallery.size(), 50u);
  CropReidOptions o;
  const CropReidResult r = evaluateCropReid(detector, query, gallery, o);
  ASSERT_EQ(r.metrics.galleryIdentities, static_cast<int>(kIdentities.size()));
  ASSERT_EQ(r.metrics.cmc.rate.size(), kIdentities.size());
  EXPECT_EQ(r.metrics.queries, static_cast<int>(query.size()));
  for (std::size_t i = 1; i < r.metrics.cmc.rate.size(); ++i) EXPECT_LE(r.metrics.cmc.rate[i - 1], r.metrics.cmc.rate[i]);
  EXPECT_DOUBLE_EQ(r.metrics.cmc.rate.back(), 1.0);
  const double chance = 1.0 / static_cast<double>(kIdentities.size());
  std::printf("crop subset: rank-1 %.3f (chance %.3f) nAUC %.3f mAP %.3f\n", r.metrics.rank1, chance,
              r.metrics.nAuc, r.metrics.mAP);
  EXPECT_GE(r.metrics.rank1, 2.0 * chance);
  EXPECT_GT(r.metrics.mAP, chance);
  EXPECT_EQ(r.undetected, 0);
}

TEST(CropReid, DetectedJointsLieOnTheScaledCrop) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  MVREID_SHARED_FILE(crop, "data/reid-crops/val/query/004/01_1.png");
  const PartsDetector detector(readPartsModel(model));
  const cv::Mat image = cv::imread(crop.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.rows, 128);
  const CropDetection d = detectCropSkeleton(detector, image);
  ASSERT_TRUE(d.detected);
  EXPECT_EQ(d.image.rows, 150);
  int valid = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!d.skeleton.valid[j]) continue;
    ++valid;
    EXPECT_GE(d.skeleton.joints[j].x(), 0.0);
    EXPECT_LE(d.skeleton.joints[j].x(), d.image.cols - 1.0);
  }
  EXPECT_GE(valid, 10);
  // Head above ankles in an upright pedestrian crop.
  if (d.skeleton.valid[0] && d.skeleton.valid[10]) {
    EXPECT_LT(d.skeleton.joints[0].y(), d.skeleton.joints[10].y());
  }
}

TEST(CropReid, ListsIdentitiesAndCameras) {
  MVREID_SHARED_FILE(queryDir, "data/reid-crops/val/query");
  const auto items = listCropSet(queryDir);
  EXPECT_EQ(items.size(), 28u);
  for (const CropItem& c : items) {
    EXPECT_TRUE(c.camera == 1 || c.camera == 2) << c.path;
    EXPECT_EQ(c.path.parent_path().filename().string(), c.identity);
  }
  test::TempDir empty;
  EXPECT_THROW(listCropSet(empty.path()), Error);
}

}  // namespace
}  // namespace mvreid
