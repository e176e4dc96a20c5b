// Run files of the studio: names from the start time, method and detector, never overwriting,
// listed back in time order; and the one-line description of a run.

#include "pipeline/fusion_run_files.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "fusion/fusion_result_io.hpp"
#include "tracking/tracking_options.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

TEST(FusionRunFiles, NamesAreUniqueAndListedInTimeOrder) {
  test::TempDir dir;
  const auto folder = defaultFusionRunsFolder(dir.path());
  EXPECT_EQ(folder, dir.path() / "runs");
  EXPECT_TRUE(listFusionRunFiles(folder).empty());  // no folder yet
  std::filesystem::create_directories(folder);
  FusionResults r;
  r.detector = "pbd";
  r.options.method = FusionMethod::MinimumReprojectionError;
  r.options.flipAware = true;
  std::tm t{};
  t.tm_year = 124, t.tm_mon = 2, t.tm_mday = 5, t.tm_hour = 14, t.tm_min = 3, t.tm_sec = 9, t.tm_isdst = -1;
  const std::time_t when = std::mktime(&t);
  const auto first = newFusionRunPath(folder, r, when);
  EXPECT_EQ(first.filename(), "fusion-20240305-140309-mre-flip-pbd.json");
  saveFusionResults(r, first);
  const auto second = newFusionRunPath(folder, r, when);
  EXPECT_EQ(second.filename(), "fusion-20240305-140309-mre-flip-pbd-2.json");
  saveFusionResults(r, second);
  const auto earlier = newFusionRunPath(folder, r, when - 3600);
  saveFusionResults(r, earlier);
  std::ofstream(folder / "notes.txt") << "not a run";
  const auto listed = listFusionRunFiles(folder);
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_EQ(listed[0], earlier);
  EXPECT_EQ(listed[1], first);
  EXPECT_EQ(listed[2], second);
}

TEST(FusionRunFiles, DescriptionNamesMethodDetectorAndOptions) {
  FusionResults r;
  r.detector = "pbd";
  r.options.method = FusionMethod::MinimumReprojectionError;
  r.options.k = 10;
  r.options.flipAware = true;
  r.options.robustJoints = true;
  r.detectorOptions = {{"model", "PARSE_model.mat"}, {"target_width", 426}, {"target_height", 240},
                       {"nms", 0.1}, {"candidates", 10}};
  EXPECT_EQ(describeFusionRun(r), "mre+flip+robust-joints k=10, pbd PARSE_model.mat 426x240 nms 0.1 10 candidates");
  r.detectorOptions["nms"] = nullptr;
  EXPECT_NE(describeFusionRun(r).find(" no nms "), std::string::npos);
  r.detectorOptions["scales"] = {1.0};
  EXPECT_EQ(describeFusionRun(r).find("scales"), std::string::npos);
  r.detectorOptions["scales"] = {1.0, 1.5, 2.0};
  EXPECT_NE(describeFusionRun(r).find(" 426x240 scales 1,1.5,2 "), std::string::npos) << describeFusionRun(r);
  FusionResults s;
  s.detector = "simulated";
  s.options.method = FusionMethod::BestDetections;
  s.detectorOptions = {{"noise_pixels", 4.0}, {"seed", 1}};
  EXPECT_EQ(describeFusionRun(s), "best, simulated noise 4 px seed 1");
  // Fused on the floor, with the world's up and a minimum of views: what sets the run apart.
  r.detectorOptions.erase("scales");
  r.detectorOptions["nms"] = 0.1;
  r.floorPass = true;
  r.up = -Eigen::Vector3d::UnitY();
  r.minViews = 2;
  EXPECT_EQ(describeFusionRun(r),
            "mre+flip+floor+robust-joints k=10 up -y min views 2, pbd PARSE_model.mat 426x240 nms 0.1 10 candidates");
  // Tracked, smoothed, without people of two views: said before the detector.
  r.minViews = 0;
  r.hiddenPairs = false;
  TrackingOptions t;
  t.enabled = true;
  t.filter = TemporalFilter::Butterworth;
  t.bonePrior = true;
  r.tracking = trackingOptionsToJson(t);
  EXPECT_EQ(describeFusionRun(r), "mre+flip+floor+robust-joints k=10 up -y no hidden pairs tracked butterworth bone prior, pbd "
                                  "PARSE_model.mat 426x240 nms 0.1 10 candidates");
  t.filter = TemporalFilter::None;
  t.bonePrior = false;
  t.consistentFacing = true;
  r.tracking = trackingOptionsToJson(t);
  EXPECT_NE(describeFusionRun(r).find(" tracked consistent facing, "), std::string::npos) << describeFusionRun(r);
}

}  // namespace
}  // namespace mvreid
