#include "geometry/point_files.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

using namespace mvreid;

namespace {
Rig twoCameras() {
  Rig r;
  for (const char* id : {"a", "b"}) {
    Camera c;
    c.id = id;
    r.cameras.push_back(c);
  }
  return r;
}
}  // namespace

TEST(PointFiles, ReadsPointsTracksAndWeights) {
  const auto points = points3dFromJson(Json::parse(R"({"points": [[0, 0, 3], [0.5, -0.2, 4]]})"), "p.json");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], Eigen::Vector3d(0.5, -0.2, 4));
  PixelTracks t = points2dFromJson(Json::parse(R"({"cameras": {"a": [[1, 2], null], "b": [[3, 4], [5, 6]]}})"), "q.json", twoCameras());
  ASSERT_EQ(t.points(), 2u);
  EXPECT_FALSE(t.pixels[0][1]);
  weightsFromJson(Json::parse(R"({"cameras": {"a": [0.5, null], "b": [1, 2]}})"), "w.json", t);
  EXPECT_EQ(t.weights[0][0], 0.5);
  EXPECT_EQ(t.weights[1][1], 2.0);
}

TEST(PointFiles, NothingBecomesASilentDefault) {
  const Rig rig = twoCameras();
  const Json tracks = Json::parse(R"({"cameras": {"a": [[1, 2], [3, 4]], "b": [[3, 4], null]}})");
  const auto weights = [&](const char* text) {
    return test::errorText([&] {
      PixelTracks t = points2dFromJson(tracks, "q.json", rig);
      weightsFromJson(Json::parse(text), "w.json", t);
    });
  };
  EXPECT_EQ(weights(R"({"cameras": {"a": [1], "b": [1, null]}})"), "w.json: cameras.a: has 1 weights for 2 points");
  EXPECT_EQ(weights(R"({"cameras": {"a": ["high", 1], "b": [1, null]}})"), "w.json: cameras.a[0]: expected a number");
  EXPECT_EQ(weights(R"({"cameras": {"a": [1, 1], "b": [1, null], "c": [1, 1]}})"), "w.json: cameras.c: camera not in the points file");
  EXPECT_EQ(weights(R"({"cameras": {"a": [1, 1]}})"), "w.json: cameras.b: missing: every camera of the points file needs its weights");
  EXPECT_EQ(weights(R"({"cameras": {"a": [1, -2], "b": [1, null]}})"), "w.json: cameras.a[1]: expected a finite weight >= 0, got -2");
  EXPECT_EQ(weights(R"({"cameras": {"a": [1, null], "b": [1, null]}})"), "w.json: cameras.a[1]: no weight for an observed point");
  EXPECT_EQ(test::errorText([&] { points2dFromJson(Json::parse(R"({"cameras": {"a": [[1e308, 0]]}})"), "q.json", rig); }),
            "q.json: cameras.a[0]: 1e+308 is beyond 1e+06 pixels");
  EXPECT_EQ(test::errorText([&] { points2dFromJson(Json::parse(R"({"cameras": {"z": [[1, 0]]}})"), "q.json", rig); }),
            "q.json: cameras.z: camera not in the calibration");
  EXPECT_EQ(test::errorText([&] { points3dFromJson(Json::parse(R"({"points": [[1e308, 0, 1]]})"), "p.json"); }),
            "p.json: points[0]: 1e+308 is beyond 1e+06 m");
}
