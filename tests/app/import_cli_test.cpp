// mvreid import through the command line, on the real shared data and on bad input.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "dataset/dataset.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

TEST(ImportCli, Panoptic) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  const auto r = test::runCli({"import", "panoptic", calib.parent_path().string(), "--output", (tmp / "pan").string(),
                               "--cameras", "00_03,00_06,00_12", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["framesets"], 5);
  const Dataset d = loadDataset(tmp / "pan");
  EXPECT_EQ(d.cameras, (std::vector<std::string>{"00_03", "00_06", "00_12"}));
  EXPECT_EQ(d.framesets.size(), 5u);
}

TEST(ImportCli, Pose2Sim) {
  MVREID_SHARED_FILE(calib, "data/pose2sim-demo/multi-person/calibration/Calib.qca.txt");
  test::TempDir tmp;
  const auto r = test::runCli({"import", "pose2sim", calib.parent_path().parent_path().string(), "-o",
                               (tmp / "p2s").string(), "--every", "30", "--max-frames", "2", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Dataset d = loadDataset(tmp / "p2s");
  EXPECT_EQ(d.cameras.size(), 4u);
  EXPECT_EQ(d.framesets.size(), 2u);
  EXPECT_NEAR(d.framesets[1].timestamp, 0.5, 1e-6);  // frame 30 at 60 fps
}

TEST(ImportCli, BadInputGivesOneClearMessage) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  auto r = test::runCli({"import", "panoptic", calib.parent_path().string(), "-o", (tmp / "pan").string(), "--cameras",
                         "00_03,00_42", "-q"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("00_42"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "pan"));

  // Frame steps and counts are whole numbers (an unsigned option must not take -1 as 2^64 - 1).
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--every", "0"}, {"--every", "2.5"}, {"--max-frames", "-1"}}) {
    r = test::runCli({"import", "pose2sim", (tmp / "nowhere").string(), option, value, "-o", (tmp / "p2s").string(), "-q"});
    EXPECT_NE(r.exitCode, 0) << option << " " << value;
    EXPECT_NE(r.err.find(option + ": expected a whole number"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp / "p2s"));
  }

  // Folders whose cameras the calibration does not know.
  fs::create_directories(tmp / "rec" / "left");
  fs::create_symlink(calib.parent_path() / "00_03" / "00_03_00004500.jpg", tmp / "rec" / "left" / "f_1.jpg");
  r = test::runCli({"import", "folders", (tmp / "rec" / "left").string(), "--calibration", calib.string(), "-o",
                    (tmp / "ds").string(), "-q"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("camera \"left\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not in the calibration"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "ds"));

  // With the right id it imports (one camera, one frame).
  r = test::runCli({"import", "folders", (tmp / "rec" / "left").string(), "--camera-ids", "00_03", "--calibration",
                    calib.string(), "-o", (tmp / "ds").string(), "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(loadDataset(tmp / "ds").framesets.size(), 1u);
}

#ifdef MVREID_HAVE_ROSBAG
// librosbag and the libraries behind it live in the plugin libmvreid_rosbag_io.so, found in the
// build tree here: a bag imports through it (the corpus's valid bag: two cameras, four frames
// each at the same stamps), and without it the import fails naming the bag and the plugin,
// leaving no output folder.
TEST(ImportCli, RosbagReadsThroughItsPluginAndItsAbsenceIsNamed) {
  const fs::path bag = test::sourceDir() / "tests/data/malformed/rosbag/valid.bag";
  test::TempDir tmp;
  const auto r = test::runCli({"import", "rosbag", bag.string(), "--output", (tmp / "ds").string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Dataset d = loadDataset(tmp / "ds");
  EXPECT_EQ(d.cameras, (std::vector<std::string>{"cam1", "cam2"}));
  EXPECT_EQ(d.framesets.size(), 4u);
  const std::string missing = (tmp / "none" / "libmvreid_rosbag_io.so").string();
  test::ScopedEnvironment none("MVREID_ROSBAG_IO_PLUGIN", missing);
  const auto without = test::runCli({"import", "rosbag", bag.string(), "--output", (tmp / "ds2").string(), "--quiet"});
  EXPECT_NE(without.exitCode, 0);
  EXPECT_NE(without.err.find(bag.string() + ": a ROS bag needs the ROS bag plugin libmvreid_rosbag_io.so, which was not found "
                                            "(looked for " + missing + ")"),
            std::string::npos)
      << without.err;
  EXPECT_FALSE(fs::exists(tmp / "ds2"));
}
#endif

}  // namespace
}  // namespace mvreid
