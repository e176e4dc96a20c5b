// mvreid calib refine | from-people | perturb | compare on `mvreid demo`: the demo's calibration
// perturbed by `calib perturb`, refined from its annotations (exact projections), is the demo's
// own calibration to 1e-6 after the gauge (Eigen's Umeyama fit, in the test); found from its
// intrinsics likewise; bad input fails with one message naming what is wrong.

#include <filesystem>

#include <gtest/gtest.h>

#include "calibration/calibration_io.hpp"
#include "calibration_refinement/refinement_fixture.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

class CalibPeopleCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    const auto r = test::runCli({"demo", "--output", demo(), "--framesets", "4", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string demo() { return (*dir_ / "demo").string(); }
  static std::string file(const std::string& name) { return (*dir_ / name).string(); }
  static test::TempDir* dir_;
};
test::TempDir* CalibPeopleCli::dir_ = nullptr;

TEST_F(CalibPeopleCli, RefineRecoversThePerturbedDemoRig) {
  const std::string truth = demo() + "/calibration.json";
  auto r = test::runCli({"calib", "perturb", "--input", truth, "--rotation", "2", "--translation", "0.05", "--seed", "4",
                         "--output", file("perturbed.json")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_GT(test::rigDistance(readRig(file("perturbed.json")), readRig(truth)).rotation, 0.01);
  r = test::runCli({"calib", "refine", "--dataset", demo(), "--annotations", "--calibration", file("perturbed.json"),
                    "--world", "dataset", "--output", file("refined.json"), "--report", file("report.json"), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Refined extrinsics of 3 cameras"), std::string::npos) << r.out;
  const test::RigDistance d = test::rigDistance(readRig(file("refined.json")), readRig(truth));
  EXPECT_LT(d.centre, 1e-6);
  EXPECT_LT(d.rotation, 1e-6);
  const Json report = readJsonFile(file("report.json"));
  EXPECT_EQ(report["schema"], "mvreid.calibration_refinement");
  EXPECT_EQ(report["cameras"].size(), 3u);
  EXPECT_LT(report["after"]["median_px"].get<double>(), 1e-5);
  EXPECT_GT(report["before"]["median_px"].get<double>(), 1.0);

  // compare: the refined calibration against the demo's, after the gauge, as JSON.
  r = test::runCli({"calib", "compare", "--reference", truth, "--input", file("refined.json"), "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LT(Json::parse(r.out)["largest_cm"].get<double>(), 1e-4);
}

TEST_F(CalibPeopleCli, FromPeopleFindsTheDemoRigFromItsIntrinsics) {
  const std::string truth = demo() + "/calibration.json";
  const auto r = test::runCli({"calib", "from-people", "--dataset", demo(), "--annotations", "--intrinsics", truth,
                               "--person-height", "1.6", "--output", file("found.json"), "--report", "-", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["schema"], "mvreid.calibration_from_people");
  EXPECT_NEAR(report["scale"]["median"].get<double>(), 1.6, 1e-9);
  const test::RigDistance d = test::rigDistance(readRig(file("found.json")), toCameraWorld(readRig(truth), 0));
  EXPECT_LT(d.centre, 1e-6);
  EXPECT_LT(d.rotation, 1e-6);
}

TEST_F(CalibPeopleCli, BadInputFailsNamingWhatIsWrong) {
  const std::string truth = demo() + "/calibration.json";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"calib", "refine", "--dataset", demo(), "--output", file("x.json")}, "give either --results or --annotations"},
      {{"calib", "refine", "--dataset", demo(), "--annotations", "--joints", "elbow", "--output", file("x.json")},
       "--joints: no joint \"elbow\""},
      {{"calib", "refine", "--dataset", demo(), "--annotations", "--refine", "everything", "--output", file("x.json")},
       "--refine: expected extrinsics, focal or intrinsics"},
      {{"calib", "refine", "--dataset", demo(), "--annotations", "--loss-scale", "0", "--output", file("x.json")},
       "--loss-scale"},
      {{"calib", "from-people", "--dataset", demo(), "--annotations", "--intrinsics", truth, "--output", file("x.json")},
       "--person-height: a rig found from people has no scale of its own"},
      {{"calib", "from-people", "--dataset", demo(), "--annotations", "--intrinsics", truth, "--bone-length", "shin=0.4",
        "--output", file("x.json")},
       "--bone-length: no bone \"shin\""},
      {{"calib", "--output", file("x.json")}, "--input is required"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = test::runCli(args);
    EXPECT_NE(r.exitCode, 0) << args[1];
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(file("x.json")));
  }
  // Without the solvers' plugin the refinement says which plugin it needs.
  test::ScopedEnvironment missing("MVREID_CALIBRATION_SOLVERS_PLUGIN", file("no-such-plugin.so"));
  const auto r = test::runCli({"calib", "refine", "--dataset", demo(), "--annotations", "--output", file("x.json")});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("needs the calibration solvers plugin"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("x.json")));
}

}  // namespace
}  // namespace mvreid
