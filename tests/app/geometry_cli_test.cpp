// The calib, project and triangulate subcommands, run as a user runs them.

#include <gtest/gtest.h>

#include <fstream>

#include "calibration/calibration_io.hpp"
#include "geometry/projection.hpp"
#include "support/test_support.hpp"
#include "util/json_file.hpp"

using namespace mvreid;
using mvreid::test::runCli;

TEST(CalibCli, ConvertsPanopticAndPrintsCameras) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  const auto r = runCli({"calib", "--input", calib.string(), "--cameras", "00_03,00_06,00_12,00_13,00_23", "--output",
                         (tmp / "cal.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* id : {"00_03", "00_06", "00_12", "00_13", "00_23"}) EXPECT_NE(r.out.find(id), std::string::npos);
  EXPECT_NE(r.out.find("1920x1080"), std::string::npos);
  const Rig rig = readRig(tmp / "cal.json");
  ASSERT_EQ(rig.cameras.size(), 5u);
  EXPECT_EQ(rig.world, WorldFrame::FirstCamera);  // the CLI's default, as in §2.1.1
  EXPECT_LT(rig.cameras[0].t.norm(), 1e-12);
}

TEST(CalibCli, BadInputGivesOneMessageAndNoOutput) {
  test::TempDir tmp;
  std::ofstream(tmp / "bad.json") << "{\"schema\": \"mvreid.calibration\", \"version\": 1, \"cameras\": [{\"id\": \"a\"}]}";
  const auto r = runCli({"calib", "--input", (tmp / "bad.json").string(), "--output", (tmp / "out.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("bad.json: camera \"a\": width: missing"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out.json"));
  const auto unknown = runCli({"calib", "--input", (tmp / "bad.json").string(), "--format", "zzz", "--output", "x.json"});
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.err.find("unknown calibration format"), std::string::npos) << unknown.err;
}

TEST(ProjectCli, ProjectsThenTriangulatesBack) {
  MVREID_SHARED_FILE(calib, "data/campus/calibration_campus.json");
  test::TempDir tmp;
  writeJsonFileAtomic(tmp / "p3.json", Json{{"points", {{1.28, 1.84, 0.09}, {1.33, 2.10, 0.93}, {5.0, 2.0, 1.0}}}});
  const auto p = runCli({"project", "--calibration", calib.string(), "--points3d", (tmp / "p3.json").string()});
  ASSERT_EQ(p.exitCode, 0) << p.err;
  const Json projected = Json::parse(p.out);
  const Rig rig = readRig(calib);
  for (const auto& cam : rig.cameras) {
    const auto& list = projected["cameras"][cam.id];
    ASSERT_EQ(list.size(), 3u);
    const auto expected = projectPoint(cam, {1.28, 1.84, 0.09});
    EXPECT_NEAR(list[0][0].get<double>(), expected->x(), 1e-9);
    EXPECT_NEAR(list[0][1].get<double>(), expected->y(), 1e-9);
  }
  // Feed the projections back, dropping one observation of the second point.
  Json q = projected;
  q["cameras"]["1"][1] = nullptr;
  writeJsonFileAtomic(tmp / "q.json", q);
  const auto t = runCli({"triangulate", "--calibration", calib.string(), "--points2d", (tmp / "q.json").string()});
  ASSERT_EQ(t.exitCode, 0) << t.err;
  const Json tri = Json::parse(t.out);
  ASSERT_EQ(tri["points"].size(), 3u);
  EXPECT_NEAR(tri["points"][0][0].get<double>(), 1.28, 1e-6);
  EXPECT_NEAR(tri["points"][1][2].get<double>(), 0.93, 1e-6);
  EXPECT_NEAR(tri["points"][2][0].get<double>(), 5.0, 1e-6);
  EXPECT_EQ(tri["reprojection_error_px"][1].size(), 2u);
  EXPECT_LT(tri["reprojection_error_px"][0]["0"].get<double>(), 1e-6);
}

TEST(TriangulateCli, UnknownCameraAndSingleViewAreReported) {
  MVREID_SHARED_FILE(calib, "data/campus/calibration_campus.json");
  test::TempDir tmp;
  writeJsonFileAtomic(tmp / "q.json", Json{{"cameras", {{"9", {{1.0, 2.0}}}}}});
  auto r = runCli({"triangulate", "--calibration", calib.string(), "--points2d", (tmp / "q.json").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("cameras.9: camera not in the calibration"), std::string::npos) << r.err;
  writeJsonFileAtomic(tmp / "one.json", Json{{"cameras", {{"0", {{100.0, 120.0}}}, {"1", {nullptr}}}}});
  r = runCli({"triangulate", "--calibration", calib.string(), "--points2d", (tmp / "one.json").string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Json out = Json::parse(r.out);
  EXPECT_TRUE(out["points"][0].is_null());
  EXPECT_NE(out["failures"][0].get<std::string>().find("two views"), std::string::npos);
}

TEST(VersionCli, PrintsVersion) {
  const auto r = runCli({"--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("mvreid " MVREID_VERSION), std::string::npos) << r.out;
}
