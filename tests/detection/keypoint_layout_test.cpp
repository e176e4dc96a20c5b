// Keypoint layouts onto the 14 joints: each layout's order as its documentation gives it (written
// out here independently of the code), the head/neck rules and confidence handling.

#include "detection/keypoint_layout.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace mvreid {
namespace {

// Keypoint i at (i, 10 i) with confidence 0.5 + i / 100, so a mapped joint tells its source index.
std::vector<Keypoint> indexed(int n) {
  std::vector<Keypoint> k;
  for (int i = 0; i < n; ++i) k.push_back({static_cast<double>(i), 10.0 * i, 0.5 + i / 100.0});
  return k;
}

// The source keypoint index of each joint (-1: derived), from a mapped `indexed` detection.
void expectSources(const Skeleton2D& s, const std::array<int, kJointCount>& expected) {
  for (int j = 0; j < kJointCount; ++j) {
    if (expected[j] < 0) continue;
    ASSERT_TRUE(s.valid[j]) << jointName(j);
    EXPECT_DOUBLE_EQ(s.joints[j].x(), expected[j]) << jointName(j);
    EXPECT_DOUBLE_EQ(s.confidence[j], 0.5 + expected[j] / 100.0) << jointName(j);
  }
}

// Project order: head, neck, r shoulder, r elbow, r wrist, l shoulder, l elbow, l wrist, r hip,
// r knee, r ankle, l hip, l knee, l ankle.
TEST(KeypointLayout, Body25bFromThePose2SimDataReadme) {
  // 0 nose, 1-4 eyes/ears, 5 l shoulder, 6 r shoulder, 7 l elbow, 8 r elbow, 9 l wrist, 10 r wrist,
  // 11 l hip, 12 r hip, 13 l knee, 14 r knee, 15 l ankle, 16 r ankle, 17 upper neck, 18 head top.
  expectSources(mapKeypoints(KeypointLayout::Body25B, indexed(25)),
                {18, 17, 6, 8, 10, 5, 7, 9, 12, 14, 16, 11, 13, 15});
}

TEST(KeypointLayout, Body25HasTheSameCountAndAnotherOrder) {
  // OpenPose BODY_25: 0 nose, 1 neck, 2-4 right arm, 5-7 left arm, 8 mid hip, 9-11 right leg,
  // 12-14 left leg, 15 r eye, 16 l eye, 17 r ear, 18 l ear, 19-24 feet.
  const Skeleton2D s = mapKeypoints(KeypointLayout::Body25, indexed(25));
  expectSources(s, {-1, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14});
  // No head top: the ears' midpoint, with the smaller confidence.
  EXPECT_DOUBLE_EQ(s.joints[0].x(), (17 + 18) / 2.0);
  EXPECT_DOUBLE_EQ(s.confidence[0], 0.5 + 17 / 100.0);
  EXPECT_NE(mapKeypoints(KeypointLayout::Body25B, indexed(25)).joints[2].x(), s.joints[2].x());
}

TEST(KeypointLayout, Coco18AndHalpe26AndCoco17) {
  // OpenPose COCO: 0 nose, 1 neck, 2-4 r arm, 5-7 l arm, 8-10 r leg, 11-13 l leg, 14/15 eyes, 16/17 ears.
  expectSources(mapKeypoints(KeypointLayout::Coco18, indexed(18)), {-1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13});
  // Halpe: COCO's 17, then 17 head, 18 neck, 19 hip, 20-25 feet.
  expectSources(mapKeypoints(KeypointLayout::Halpe26, indexed(26)), {17, 18, 6, 8, 10, 5, 7, 9, 12, 14, 16, 11, 13, 15});
  // COCO 17: no neck, so the shoulders' midpoint; no head top, so the ears' midpoint.
  const Skeleton2D c = mapKeypoints(KeypointLayout::Coco17, indexed(17));
  expectSources(c, {-1, -1, 6, 8, 10, 5, 7, 9, 12, 14, 16, 11, 13, 15});
  EXPECT_DOUBLE_EQ(c.joints[1].x(), (5 + 6) / 2.0);
  EXPECT_DOUBLE_EQ(c.joints[1].y(), 10.0 * (5 + 6) / 2.0);
  EXPECT_DOUBLE_EQ(c.joints[0].x(), (3 + 4) / 2.0);
}

TEST(KeypointLayout, KeypointsNotFoundNeverMap) {
  std::vector<Keypoint> k = indexed(17);
  k[3].confidence = 0;   // left ear missing: the head falls back to the eyes
  k[6].confidence = 0;   // right shoulder missing: no neck either on coco_17
  const Skeleton2D s = mapKeypoints(KeypointLayout::Coco17, k);
  EXPECT_DOUBLE_EQ(s.joints[0].x(), (1 + 2) / 2.0);
  EXPECT_FALSE(s.valid[static_cast<int>(Joint::RightShoulder)]);
  EXPECT_FALSE(s.valid[static_cast<int>(Joint::Neck)]);
  EXPECT_EQ(s.confidence[static_cast<int>(Joint::Neck)], 0.0);
}

TEST(KeypointLayout, NamesAndCountsAreChecked) {
  EXPECT_EQ(keypointLayoutFromName("body_25b"), KeypointLayout::Body25B);
  EXPECT_EQ(keypointCount(KeypointLayout::Halpe26), 26);
  EXPECT_EQ(keypointNames(KeypointLayout::Body25B)[18], "head_top");
  try {
    keypointLayoutFromName("body25", "--layout");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "--layout");
    EXPECT_NE(std::string(e.what()).find("body_25b"), std::string::npos);
  }
  EXPECT_THROW(mapKeypoints(KeypointLayout::Body25, indexed(18)), Error);
}

TEST(KeypointLayout, NamedMappingTakesMidpoints) {
  KeypointMapping m;
  m.sources[static_cast<int>(Joint::Head)] = {"snout"};
  m.sources[static_cast<int>(Joint::Neck)] = {"left_shoulder", "right_shoulder"};
  const std::vector<std::string> names = {"snout", "left_shoulder", "right_shoulder"};
  const Skeleton2D s = mapNamedKeypoints(m, names, {{1, 2, 0.9}, {10, 0, 0.8}, {20, 4, 0.7}});
  EXPECT_DOUBLE_EQ(s.joints[0].x(), 1);
  EXPECT_DOUBLE_EQ(s.joints[1].x(), 15);
  EXPECT_DOUBLE_EQ(s.joints[1].y(), 2);
  EXPECT_DOUBLE_EQ(s.confidence[1], 0.7);
  EXPECT_FALSE(s.valid[static_cast<int>(Joint::LeftAnkle)]);
}

}  // namespace
}  // namespace mvreid
