// Exports of fused people checked against their formats' rules: OpenSim's TRC (the header lines,
// tab separation, Frame#/Time columns, one X/Y/Z triple per marker, metres, Y up, the rate of
// the frame-sets, empty fields for a missing marker), anipose's CSV (NaN for missing values),
// EasyMocap's keypoints3d and COCO results.

#include "fusion/fusion_export.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "fusion/floor_plane.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    cells.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return cells;
    start = tab + 1;
  }
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// A person standing on the world's z = 0 floor, 1.7 m tall, at x = shift (z up).
FusedPersonRecord standing(int index, double shift) {
  FusedPersonRecord p;
  p.person = index;
  const double heights[kJointCount] = {1.70, 1.50, 1.45, 1.18, 0.95, 1.45, 1.17, 0.93, 0.95, 0.52, 0.08, 0.95, 0.51, 0.08};
  for (int j = 0; j < kJointCount; ++j) {
    p.pose.skeleton.joints[j] = {shift, 0.1 * (j % 3), heights[j]};
    p.pose.skeleton.valid[j] = true;
  }
  p.pose.observed.assign(2, Skeleton2D{});
  p.pose.reprojected.assign(2, Skeleton2D{});
  p.pose.errorPx.assign(2, PerJoint<double>{});
  p.pose.viewUsed = {true, true};
  for (int v = 0; v < 2; ++v)
    for (int j = 0; j < kJointCount; ++j) {
      p.pose.observed[v].valid[j] = true;
      p.pose.reprojected[v].joints[j] = {100.0 + j, 200.0 + v};
      p.pose.reprojected[v].valid[j] = true;
      p.pose.errorPx[v][j] = 1.0 + v;  // mean 1.5 px over the two views
    }
  return p;
}

// Three frame-sets 1/30 s apart (the second one 2/30 s later: a frame-set was skipped), the
// last without its left wrist; the floor is z = 0 with z up.
FusionResults results() {
  FusionResults r;
  r.cameras = {"a", "b"};
  r.complete = true;
  const double times[] = {10.0, 10.0 + 1 / 30.0, 10.0 + 3 / 30.0, 10.0 + 4 / 30.0};
  for (int i = 0; i < 4; ++i) {
    FrameSetFusionRecord f;
    f.frameset = i;
    f.timestamp = times[i];
    f.people.push_back(standing(0, 0.1 * i));
    r.framesets.push_back(f);
  }
  r.framesets[3].people[0].pose.skeleton.valid[static_cast<int>(Joint::LeftWrist)] = false;
  FloorPlane floor;
  floor.normal = Eigen::Vector3d::UnitZ();
  floor.offset = 0.0;
  r.floor = floor;
  return r;
}

TEST(TrcExport, FollowsOpenSimsTrcRules) {
  const FusionResults r = results();
  TrcOptions o;
  o.fileName = "walk.trc";
  const std::vector<std::string> l = lines(toTrc(r, o));
  // Header: 5 lines, a blank line, then one row per frame-set.
  ASSERT_EQ(l.size(), 6u + r.framesets.size());
  EXPECT_EQ(splitTabs(l[0]), (std::vector<std::string>{"PathFileType", "4", "(X/Y/Z)", "walk.trc"}));
  EXPECT_EQ(splitTabs(l[1]), (std::vector<std::string>{"DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units",
                                                        "OrigDataRate", "OrigDataStartFrame", "OrigNumFrames"}));
  const auto values = splitTabs(l[2]);
  ASSERT_EQ(values.size(), 8u);
  EXPECT_NEAR(std::stod(values[0]), 30.0, 1e-3);  // the median interval of the timestamps
  EXPECT_NEAR(std::stod(values[1]), 30.0, 1e-3);
  EXPECT_EQ(values[2], "4");
  EXPECT_EQ(values[3], std::to_string(kJointCount));
  EXPECT_EQ(values[4], "m");
  EXPECT_EQ(values[6], "1");
  EXPECT_EQ(values[7], "4");
  // Marker names: Frame#, Time, then each name over its three columns.
  const auto names = splitTabs(l[3]);
  ASSERT_EQ(names.size(), 2u + 3 * kJointCount);
  EXPECT_EQ(names[0], "Frame#");
  EXPECT_EQ(names[1], "Time");
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(names[2 + 3 * j], std::string(jointName(j)));
    EXPECT_EQ(names[3 + 3 * j], "");
    EXPECT_EQ(names[4 + 3 * j], "");
  }
  const auto axes = splitTabs(l[4]);
  ASSERT_EQ(axes.size(), 2u + 3 * kJointCount);
  EXPECT_EQ(axes[0], "");
  EXPECT_EQ(axes[1], "");
  EXPECT_EQ(axes[2], "X1");
  EXPECT_EQ(axes[3], "Y1");
  EXPECT_EQ(axes[4], "Z1");
  EXPECT_EQ(axes[1 + 3 * kJointCount], "Z" + std::to_string(kJointCount));
  EXPECT_EQ(l[5], "");
  // Rows: Frame# at the rate (frame 3 skipped), Time from 0, 2 + 3 x 14 fields.
  const int frames[] = {1, 2, 4, 5};
  const double times[] = {0.0, 1 / 30.0, 3 / 30.0, 4 / 30.0};
  for (std::size_t i = 0; i < r.framesets.size(); ++i) {
    const auto row = splitTabs(l[6 + i]);
    ASSERT_EQ(row.size(), 2u + 3 * kJointCount) << "row " << i;
    EXPECT_EQ(row[0], std::to_string(frames[i]));
    EXPECT_NEAR(std::stod(row[1]), times[i], 1e-6);
    // Y up: the head's Y is its height above the floor, the ankles' near 0; X, Z horizontal.
    EXPECT_NEAR(std::stod(row[2 + 1]), 1.70, 1e-6);
    EXPECT_NEAR(std::stod(row[2 + 3 * static_cast<int>(Joint::LeftAnkle) + 1]), 0.08, 1e-6);
    const double x = std::stod(row[2]), z = std::stod(row[4]);
    EXPECT_NEAR(std::hypot(x, z), std::hypot(0.1 * i, 0.0), 1e-6);
  }
  // The missing wrist: three empty fields, not zeros.
  const auto last = splitTabs(l[6 + 3]);
  const int w = 2 + 3 * static_cast<int>(Joint::LeftWrist);
  EXPECT_EQ(last[w], "");
  EXPECT_EQ(last[w + 1], "");
  EXPECT_EQ(last[w + 2], "");
}

TEST(TrcExport, WithoutAFloorTheCameraFrameIsTurnedYUp) {
  FusionResults r = results();
  r.floor.reset();
  // Camera frame (y down): a point at y = -1.7 is 1.7 m up.
  EXPECT_NEAR(trcCoordinates(r, {0.2, -1.7, 3.0}).y(), 1.7, 1e-12);
  EXPECT_NEAR(trcCoordinates(r, {0.2, -1.7, 3.0}).z(), -3.0, 1e-12);
  FusionResults empty;
  EXPECT_THROW(toTrc(empty), Error);
}

TEST(CsvExport, AniposeColumnsWithNaNForMissingJoints) {
  const std::vector<std::string> l = lines(toAniposeCsv(results()));
  ASSERT_EQ(l.size(), 5u);
  std::vector<std::string> header;
  std::stringstream hs(l[0]);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  ASSERT_EQ(header.size(), 5u * kJointCount + 3);
  EXPECT_EQ(header[0], "head_x");
  EXPECT_EQ(header[3], "head_error");
  EXPECT_EQ(header[4], "head_ncams");
  EXPECT_EQ(header.back(), "time");
  std::vector<std::string> last;
  std::stringstream ls(l[4]);
  for (std::string c; std::getline(ls, c, ',');) last.push_back(c);
  ASSERT_EQ(last.size(), header.size());
  const int w = 5 * static_cast<int>(Joint::LeftWrist);
  EXPECT_EQ(last[w], "NaN");
  EXPECT_EQ(last[w + 3], "NaN");
  EXPECT_EQ(last[w + 4], "0");
  EXPECT_DOUBLE_EQ(std::stod(last[3]), 1.5);  // the head's mean error over its two views
  EXPECT_EQ(last[4], "2");
}

TEST(JsonExport, EasyMocapKeypoints3dPerFrameSet) {
  const auto files = toEasyMocapKeypoints3d(results());
  ASSERT_EQ(files.size(), 4u);
  const Json& f = files.at("000003.json");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0]["id"], 0);
  ASSERT_EQ(f[0]["keypoints3d"].size(), static_cast<std::size_t>(kJointCount));
  EXPECT_EQ(f[0]["keypoints3d"][0].size(), 4u);
  EXPECT_DOUBLE_EQ(f[0]["keypoints3d"][0][2].get<double>(), 1.70);
  EXPECT_DOUBLE_EQ(f[0]["keypoints3d"][0][3].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(f[0]["keypoints3d"][static_cast<int>(Joint::LeftWrist)][3].get<double>(), 0.0);
}

TEST(CocoExport, ReprojectionsWithTheGroundTruthsImageIds) {
  Dataset d;
  d.cameras = {"a", "b"};
  for (int i = 0; i < 4; ++i) {
    FrameSet f;
    f.index = i;
    f.images = {{"a", "images/a/" + std::to_string(i) + ".jpg"}, {"b", "images/b/" + std::to_string(i) + ".jpg"}};
    d.framesets.push_back(f);
  }
  const Json gt = {{"images", {{{"id", 7}, {"file_name", "images/b/2.jpg"}}}}};
  const Json out = toCocoResults(results(), d, gt);
  ASSERT_EQ(out.size(), 8u);  // 4 frame-sets x 2 views
  for (const auto& r : out) {
    EXPECT_EQ(r["keypoints"].size(), 3u * kJointCount);
    if (r["file_name"] == "images/b/2.jpg") {
      EXPECT_EQ(r["image_id"], 7);
    } else {
      EXPECT_GT(r["image_id"].get<int>(), 7);
    }
  }
  EXPECT_DOUBLE_EQ(out[1]["keypoints"][0].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(out[1]["keypoints"][1].get<double>(), 201.0);
}

}  // namespace
}  // namespace mvreid
