#include "synthetic/synthetic_demo.hpp"

#include <algorithm>
#include <fstream>
#include <map>

#include <Eigen/LU>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "calibration/calibration_io.hpp"
#include "geometry/projection.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

// One generation shared by the tests of this file (it takes about a second).
const DemoScene& scene() {
  static const DemoScene s = generateDemoScene({});
  return s;
}

TEST(SyntheticDemo, LayoutAsSpecified) {
  const DemoScene& s = scene();
  EXPECT_EQ(s.dataset.synthetic, "synthetic demo");
  ASSERT_EQ(s.dataset.cameras.size(), 3u);
  ASSERT_EQ(s.dataset.framesets.size(), 20u);
  ASSERT_EQ(s.dataset.persons.size(), 4u);
  for (std::size_t f = 0; f < 20; ++f) {
    EXPECT_DOUBLE_EQ(s.dataset.framesets[f].timestamp, f * 0.5);
    ASSERT_EQ(s.images[f].size(), 3u);
    for (const cv::Mat& im : s.images[f]) {
      EXPECT_EQ(im.cols, 640);
      EXPECT_EQ(im.rows, 480);
      EXPECT_EQ(im.type(), CV_8UC3);
    }
  }
  for (const Camera& c : s.dataset.rig.cameras) {
    EXPECT_EQ(c.width, 640);
    EXPECT_NEAR(c.R.determinant(), 1.0, 1e-12);
  }
  EXPECT_EQ(s.truth.poses.size(), 80u);
}

TEST(SyntheticDemo, PeopleDifferInHeightAndWalk) {
  const DemoScene& s = scene();
  std::vector<double> heights;
  for (const DatasetPerson& p : s.dataset.persons) {
    const PersonPose3D* a = s.truth.find(0, p.id);
    const PersonPose3D* b = s.truth.find(19, p.id);
    ASSERT_TRUE(a && b);
    heights.push_back(a->skeleton.joints[0].z());
    // Walking: pelvis moved, feet on the floor (the lower ankle at ankle height).
    const Eigen::Vector3d ha = (a->skeleton.joints[8] + a->skeleton.joints[11]) / 2;
    const Eigen::Vector3d hb = (b->skeleton.joints[8] + b->skeleton.joints[11]) / 2;
    EXPECT_GT((ha - hb).head<2>().norm() + (s.truth.find(10, p.id)->skeleton.joints[8] - a->skeleton.joints[8]).norm(), 0.5);
    for (int f = 0; f < 20; ++f) {
      const Skeleton3D& k = s.truth.find(f, p.id)->skeleton;
      const double lower = std::min(k.joints[10].z(), k.joints[13].z());
      EXPECT_NEAR(lower, 0.04 * heights.back() / 1.0 * 1.0, 0.05) << p.id;
      EXPECT_GT(lower, 0.0);
    }
  }
  std::vector<double> sorted = heights;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) EXPECT_GT(sorted[i] - sorted[i - 1], 0.05);
  // Nobody walks through anybody else.
  for (int f = 0; f < 20; ++f) {
    const auto poses = s.truth.inFrameSet(f);
    for (std::size_t i = 0; i < poses.size(); ++i)
      for (std::size_t k = i + 1; k < poses.size(); ++k)
        EXPECT_GT((poses[i]->skeleton.joints[1] - poses[k]->skeleton.joints[1]).head<2>().norm(), 0.45);
  }
}

TEST(SyntheticDemo, PeopleAreLargeEnoughToDetect) {
  const DemoScene& s = scene();
  std::vector<double> heights;
  for (const PersonAnnotation& a : s.annotations.items) {
    double lo = 1e9, hi = -1e9;
    int labelled = 0;
    for (const JointAnnotation& j : a.joints) {
      if (!j.labelled()) continue;
      ++labelled;
      lo = std::min(lo, j.y);
      hi = std::max(hi, j.y);
    }
    if (labelled == kJointCount) heights.push_back(hi - lo);
  }
  ASSERT_GT(heights.size(), 150u);  // most people are fully inside most views
  std::sort(heights.begin(), heights.end());
  const double median = heights[heights.size() / 2];
  EXPECT_GT(median, 150.0);
  EXPECT_LT(median, 300.0);
  EXPECT_GT(heights[heights.size() / 10], 100.0);
}

TEST(SyntheticDemo, VisibilityFlagsAreConsistent) {
  const DemoScene& s = scene();
  int visible = 0, occluded = 0, outside = 0;
  for (const PersonAnnotation& a : s.annotations.items) {
    const Camera& cam = s.dataset.rig.camera(a.camera);
    for (const JointAnnotation& j : a.joints) {
      const bool inside = j.x >= -0.5 && j.y >= -0.5 && j.x < cam.width - 0.5 && j.y < cam.height - 0.5;
      if (j.visibility == Visibility::Visible) ++visible;
      if (j.visibility == Visibility::Occluded) ++occluded;
      if (!j.labelled()) ++outside;
      if (j.labelled()) {
        EXPECT_TRUE(inside);
      }
    }
  }
  // Four people crossing in three views: some self- and mutual occlusion, mostly visible.
  EXPECT_GT(occluded, visible / 50);
  EXPECT_LT(occluded, visible / 2);
  EXPECT_LT(outside, (visible + occluded) / 10);
}

TEST(SyntheticDemo, DeterministicPerSeed) {
  DemoOptions o;
  o.framesets = 3;
  const DemoScene a = generateDemoScene(o), b = generateDemoScene(o);
  o.seed = 2;
  const DemoScene c = generateDemoScene(o);
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(cv::norm(a.images[f][v], b.images[f][v], cv::NORM_INF), 0.0);
  EXPECT_EQ(a.annotations.items, b.annotations.items);
  EXPECT_GT(cv::norm(a.images[0][0], c.images[0][0], cv::NORM_L1), 0.0);
  EXPECT_NE(a.truth.poses[0].skeleton.joints[0], c.truth.poses[0].skeleton.joints[0]);
}

TEST(SyntheticDemo, CamerasSeeDifferentIllumination) {
  const DemoScene& s = scene();
  std::vector<double> means;
  for (const cv::Mat& im : s.images[0]) means.push_back(cv::mean(im)[1]);
  EXPECT_GT(std::abs(means[0] - means[1]), 5.0);
  EXPECT_GT(std::abs(means[1] - means[2]), 5.0);
}

TEST(SyntheticDemo, WrittenDatasetLoadsAndGroundTruthProjects) {
  test::TempDir tmp;
  const fs::path out = tmp / "demo";
  DemoOptions o;
  o.framesets = 4;
  writeDemoDataset(out, o);
  const Dataset d = loadDataset(out);  // validates images, sizes and calibration
  EXPECT_EQ(d.synthetic, "synthetic demo");
  EXPECT_EQ(d.framesets.size(), 4u);
  const Annotations ann = loadAnnotations(out / "annotations.json");
  EXPECT_NO_THROW(validateAnnotations(ann, d, "annotations.json"));
  const GroundTruth3D gt = loadGroundTruth3D(out / "ground_truth.json");
  EXPECT_EQ(gt.poses.size(), 16u);
  // The 3D truth projected through the calibration read back from disk lands on the 2D truth.
  int checked = 0;
  for (const PersonAnnotation& a : ann.items) {
    const PersonPose3D* p = gt.find(a.frameset, a.person);
    ASSERT_NE(p, nullptr);
    const Camera& cam = d.rig.camera(a.camera);
    for (int j = 0; j < kJointCount; ++j) {
      if (!a.joints[j].labelled()) continue;
      const auto px = projectPoint(cam, p->skeleton.joints[j]);
      ASSERT_TRUE(px);
      EXPECT_NEAR(px->x(), a.joints[j].x, 1e-6);
      EXPECT_NEAR(px->y(), a.joints[j].y, 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 4 * 3 * 4 * 10);
  // The JPEGs decode to the rendered frames (up to compression).
  const DemoScene s = generateDemoScene(o);
  const cv::Mat disk = cv::imread((out / d.framesets[1].images.at("cam2")).string());
  cv::Mat diff;
  cv::absdiff(disk, s.images[1][1], diff);
  EXPECT_LT(cv::mean(diff)[0], 4.0);
}

TEST(SyntheticDemo, NeverLeavesAHalfWrittenFolder) {
  test::TempDir tmp;
  DemoOptions o;
  o.framesets = 2;
  // A folder that is not a dataset is not replaced.
  fs::create_directories(tmp / "precious");
  std::ofstream(tmp / "precious" / "notes.txt") << "keep";
  EXPECT_THROW(writeDemoDataset(tmp / "precious", o), Error);
  EXPECT_TRUE(fs::exists(tmp / "precious" / "notes.txt"));
  // An existing dataset is replaced as a whole.
  writeDemoDataset(tmp / "demo", o);
  o.framesets = 3;
  writeDemoDataset(tmp / "demo", o);
  EXPECT_EQ(loadDataset(tmp / "demo").framesets.size(), 3u);
  // Cancelling leaves nothing behind.
  std::atomic<bool> cancel{true};
  Progress p;
  p.cancel = &cancel;
  EXPECT_THROW(writeDemoDataset(tmp / "cancelled", o, p), Cancelled);
  EXPECT_FALSE(fs::exists(tmp / "cancelled"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2);  // precious, demo: no staging folders left
}

TEST(SyntheticDemo, DefaultsAreTheClassicDemo) {
  EXPECT_EQ(scene().dataset.name, "mvreid synthetic demo (seed 1)");
  EXPECT_EQ(scene().dataset.source, "synthetic demo: seed 1");
}

// A large rig and a crowd, end to end through the generator at a lean size: everybody is seen by
// most cameras, the crowd occludes itself, and the written dataset loads and projects.
void checkLargeDemo(int cameras, int people) {
  DemoOptions o;
  o.cameras = cameras;
  o.people = people;
  o.framesets = 3;
  o.width = 320;
  o.height = 240;
  const DemoScene s = generateDemoScene(o);
  EXPECT_EQ(s.dataset.synthetic, "synthetic demo");
  EXPECT_NE(s.dataset.name.find(std::to_string(cameras) + " cameras, " + std::to_string(people) + " people"),
            std::string::npos);
  EXPECT_EQ(s.dataset.source, "synthetic demo: seed 1, cameras " + std::to_string(cameras) + ", people " +
                                  std::to_string(people) + ", size 320x240");
  ASSERT_EQ(s.dataset.cameras.size(), static_cast<std::size_t>(cameras));
  ASSERT_EQ(s.dataset.persons.size(), static_cast<std::size_t>(people));
  ASSERT_EQ(s.truth.poses.size(), static_cast<std::size_t>(people * 3));
  for (const auto& views : s.images) {
    ASSERT_EQ(views.size(), static_cast<std::size_t>(cameras));
    for (const cv::Mat& im : views) EXPECT_EQ(im.size(), cv::Size(320, 240));
  }
  std::map<std::pair<int, std::string>, int> viewsSeeing;  // (frame-set, person) -> views with most joints inside
  std::map<std::string, int> peopleSeen;                   // camera -> such people over the frame-sets
  int visible = 0, occluded = 0;
  for (const PersonAnnotation& a : s.annotations.items) {
    int inside = 0;
    for (const JointAnnotation& j : a.joints) {
      inside += j.labelled();
      visible += j.visibility == Visibility::Visible;
      occluded += j.visibility == Visibility::Occluded;
    }
    if (inside >= 10) {
      ++viewsSeeing[{a.frameset, a.person}];
      ++peopleSeen[a.camera];
    }
    // The truth projected through the camera is the annotation.
    const Skeleton3D& truth = s.truth.find(a.frameset, a.person)->skeleton;
    for (int j = 0; j < kJointCount; ++j)
      if (a.joints[j].labelled()) {
        const auto px = projectPoint(s.dataset.rig.camera(a.camera), truth.joints[j]);
        ASSERT_TRUE(px);
        EXPECT_NEAR(px->x(), a.joints[j].x, 1e-9);
      }
  }
  for (const DatasetPerson& p : s.dataset.persons)
    for (int f = 0; f < 3; ++f) EXPECT_GE((viewsSeeing[{f, p.id}]), cameras * 2 / 3) << p.id << " frame-set " << f;
  for (const std::string& c : s.dataset.cameras) EXPECT_GE(peopleSeen[c], people * 3 / 2) << c;
  EXPECT_GT(occluded, visible / 5);  // a crowd occludes itself
  EXPECT_GT(visible, occluded);
  for (int f = 0; f < 3; ++f) {
    const auto poses = s.truth.inFrameSet(f);
    for (std::size_t i = 0; i < poses.size(); ++i)
      for (std::size_t k = i + 1; k < poses.size(); ++k)
        EXPECT_GT((poses[i]->skeleton.joints[1] - poses[k]->skeleton.joints[1]).head<2>().norm(), 0.45);
  }
  test::TempDir tmp;
  o.framesets = 1;
  writeDemoDataset(tmp / "demo", o);
  const Dataset d = loadDataset(tmp / "demo");  // validates images, sizes and calibration
  EXPECT_EQ(d.cameras.size(), static_cast<std::size_t>(cameras));
  EXPECT_NO_THROW(validateAnnotations(loadAnnotations(tmp / "demo" / "annotations.json"), d, "annotations.json"));
}

TEST(SyntheticDemo, EightCamerasSixPeople) { checkLargeDemo(8, 6); }
TEST(SyntheticDemo, SixteenCamerasTenPeople) { checkLargeDemo(16, 10); }

TEST(SyntheticDemo, RefusesWhatItCannotMake) {
  auto field = [](DemoOptions o) {
    try {
      generateDemoScene(o);
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("none");
  };
  DemoOptions o;
  o.cameras = 0;
  EXPECT_EQ(field(o), "cameras");
  o.cameras = 33;
  EXPECT_EQ(field(o), "cameras");
  o = {};
  o.people = 17;
  EXPECT_EQ(field(o), "people");
  o = {};
  o.width = 32;
  EXPECT_EQ(field(o), "size");
  o = {};
  o.framesets = 0;
  EXPECT_EQ(field(o), "framesets");
}

TEST(SyntheticDemo, GroundTruthFileErrors) {
  Json j = groundTruthToJson(scene().truth);
  EXPECT_EQ(groundTruthFromJson(j, "gt.json").poses.size(), 80u);
  j["version"] = 9;
  EXPECT_THROW(groundTruthFromJson(j, "gt.json"), Error);
  j = groundTruthToJson(scene().truth);
  j["poses"][0]["joints"]["tail"] = {0, 0, 0};
  try {
    groundTruthFromJson(j, "gt.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("joints.tail: unknown joint name"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvreid
