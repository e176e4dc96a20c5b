#include "dataset/annotations.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

Annotations sample() {
  Annotations a;
  a.source = "manual";
  setJoint(a, 0, "camA", "p1", 0, {10.5, 20.25, Visibility::Visible});
  setJoint(a, 0, "camA", "p1", 13, {30.0, 40.0, Visibility::Occluded});
  setJoint(a, 1, "camB", "p2", 4, {5.0, 6.0, Visibility::Visible});
  return a;
}

std::string parseError(const Json& j) {
  try {
    annotationsFromJson(j, "annotations.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Annotations, JsonRoundTripAndAtomicSave) {
  test::TempDir tmp;
  const Annotations a = sample();
  saveAnnotations(a, tmp / "annotations.json");
  // Nothing but the file itself is left (the temporary file was renamed).
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  const Annotations back = loadAnnotations(tmp / "annotations.json");
  EXPECT_EQ(back.source, "manual");
  ASSERT_EQ(back.items.size(), 2u);
  EXPECT_EQ(back.items, a.items);
  const Json j = readJsonFile(tmp / "annotations.json");
  EXPECT_EQ(j["schema"], "mvreid.annotations");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["annotations"][0]["joints"]["left_ankle"][2], 1);
  EXPECT_FALSE(j["annotations"][0]["joints"].contains("neck"));  // unlabelled joints are omitted
}

TEST(Annotations, MutationsReturnWhatTheyReplaced) {
  Annotations a = sample();
  // setJoint returns the previous value; applying it again undoes the edit.
  const JointAnnotation before = setJoint(a, 0, "camA", "p1", 0, {11, 21, Visibility::Occluded});
  EXPECT_EQ(before, (JointAnnotation{10.5, 20.25, Visibility::Visible}));
  setJoint(a, 0, "camA", "p1", 0, before);
  EXPECT_EQ(a.items, sample().items);

  EXPECT_THROW(setJoint(a, 0, "camA", "p1", 14, {}), Error);
  EXPECT_THROW(setJoint(a, 0, "camA", "p1", -1, {}), Error);

  // Identity change and its inverse.
  ASSERT_TRUE(setIdentity(a, 0, "camA", "p1", "p3"));
  EXPECT_EQ(findAnnotation(a, 0, "camA", "p1"), nullptr);
  ASSERT_NE(findAnnotation(a, 0, "camA", "p3"), nullptr);
  setJoint(a, 0, "camA", "p1", 2, {1, 1, Visibility::Visible});
  EXPECT_THROW(setIdentity(a, 0, "camA", "p3", "p1"), Error);  // p1 is already in that view
  EXPECT_FALSE(setIdentity(a, 5, "camA", "p3", "p9"));

  // remove/put are inverse too.
  const auto removed = removeAnnotation(a, 0, "camA", "p3");
  ASSERT_TRUE(removed);
  EXPECT_EQ(findAnnotation(a, 0, "camA", "p3"), nullptr);
  EXPECT_FALSE(putAnnotation(a, *removed));
  EXPECT_EQ(*findAnnotation(a, 0, "camA", "p3"), *removed);
  PersonAnnotation changed = *removed;
  changed.joints[5] = {3, 3, Visibility::Visible};
  const auto previous = putAnnotation(a, changed);
  ASSERT_TRUE(previous);
  EXPECT_EQ(*previous, *removed);

  EXPECT_EQ(annotationsInView(a, 0, "camA").size(), 2u);
  EXPECT_EQ(annotationsOfPerson(a, 1, "p2").size(), 1u);
}

TEST(Annotations, SkeletonHasLabelledJointsOnly) {
  const Annotations a = sample();
  const Skeleton2D s = findAnnotation(a, 0, "camA", "p1")->skeleton();
  EXPECT_TRUE(s.valid[0]);
  EXPECT_TRUE(s.valid[13]);
  EXPECT_FALSE(s.valid[1]);
  EXPECT_DOUBLE_EQ(s.joints[0].y(), 20.25);
}

TEST(Annotations, ParseErrorsNameTheField) {
  const Json good = annotationsToJson(sample());
  Json j = good;
  j["version"] = 3;
  EXPECT_NE(parseError(j).find("version: unsupported version 3"), std::string::npos) << parseError(j);
  j = good;
  j["schema"] = "mvreid.dataset";
  EXPECT_NE(parseError(j).find("schema"), std::string::npos);
  j = good;
  j["annotations"][0]["joints"]["nose"] = {1, 2, 2};
  std::string e = parseError(j);
  EXPECT_NE(e.find("annotations.json"), std::string::npos) << e;
  EXPECT_NE(e.find("joints.nose: unknown joint name"), std::string::npos) << e;
  EXPECT_NE(e.find("camera \"camA\""), std::string::npos) << e;
  j = good;
  j["annotations"][0]["joints"]["head"] = {1, 2, 3};
  EXPECT_NE(parseError(j).find("visibility 3 out of range"), std::string::npos);
  j = good;
  j["annotations"][0]["joints"]["head"] = {1, 2};
  EXPECT_NE(parseError(j).find("expected [x, y, visibility]"), std::string::npos);
  j = good;
  j["annotations"].push_back(j["annotations"][0]);
  EXPECT_NE(parseError(j).find("annotated twice"), std::string::npos);
}

Dataset tinyDataset(const fs::path& folder) {
  Dataset d;
  d.folder = folder;
  d.cameras = {"camA", "camB"};
  for (const auto& [id, w, h] : {std::tuple{"camA", 64, 48}, std::tuple{"camB", 80, 60}}) {
    Camera c;
    c.id = id;
    c.width = w;
    c.height = h;
    d.rig.cameras.push_back(c);
  }
  d.persons = {{"p1", ""}, {"p2", ""}};
  for (int i = 0; i < 2; ++i) {
    FrameSet f;
    f.index = i;
    f.timestamp = i;
    for (const Camera& c : d.rig.cameras) {
      f.images[c.id] = c.id + "_" + std::to_string(i) + ".png";
      cv::imwrite((folder / f.images[c.id]).string(), cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar::all(0)));
    }
    d.framesets.push_back(f);
  }
  return d;
}

TEST(Annotations, ValidateAgainstDataset) {
  test::TempDir tmp;
  const Dataset d = tinyDataset(tmp.path());
  Annotations a = sample();
  EXPECT_NO_THROW(validateAnnotations(a, d, "annotations.json"));
  Annotations bad = a;
  bad.items[0].frameset = 7;
  try {
    validateAnnotations(bad, d, "annotations.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frameset: index 7 is not a frame-set"), std::string::npos) << e.what();
  }
  bad = a;
  bad.items[0].camera = "camQ";
  EXPECT_THROW(validateAnnotations(bad, d, "annotations.json"), Error);
  bad = a;
  bad.items[0].person = "stranger";
  EXPECT_THROW(validateAnnotations(bad, d, "annotations.json"), Error);
  bad = a;
  bad.items[1].joints[4].x = 80.0;  // camB is 80 wide: 79.5 is the last pixel's edge
  try {
    validateAnnotations(bad, d, "annotations.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joints.right_wrist"), std::string::npos) << e.what();
  }
}

TEST(Annotations, CocoExportUsesRealSizesAndVisibility) {
  test::TempDir tmp;
  const Dataset d = tinyDataset(tmp.path());
  const Annotations a = sample();
  const Json coco = exportCocoKeypoints(d, a);
  ASSERT_EQ(coco["images"].size(), 2u);
  EXPECT_EQ(coco["images"][0]["width"], 64);
  EXPECT_EQ(coco["images"][0]["height"], 48);
  EXPECT_EQ(coco["images"][1]["width"], 80);
  EXPECT_EQ(coco["images"][1]["file_name"], "camB_1.png");
  ASSERT_EQ(coco["annotations"].size(), 2u);
  const Json& kp = coco["annotations"][0]["keypoints"];
  ASSERT_EQ(kp.size(), 3u * kJointCount);
  EXPECT_DOUBLE_EQ(kp[0].get<double>(), 10.5);
  EXPECT_EQ(kp[2], 2);
  EXPECT_EQ(kp[3], 0);  // neck unlabelled: 0,0,0
  EXPECT_EQ(kp[5], 0);
  EXPECT_EQ(kp[3 * 13 + 2], 1);  // occluded
  EXPECT_EQ(coco["annotations"][0]["num_keypoints"], 2);
  EXPECT_EQ(coco["annotations"][0]["image_id"], coco["images"][0]["id"]);
  const Json& bbox = coco["annotations"][0]["bbox"];
  EXPECT_DOUBLE_EQ(bbox[2].get<double>(), 30.0 - 10.5);
  EXPECT_EQ(coco["categories"][0]["keypoints"].size(), static_cast<std::size_t>(kJointCount));
  EXPECT_EQ(coco["categories"][0]["skeleton"][0], Json::array({1, 2}));
}

}  // namespace
}  // namespace mvreid
