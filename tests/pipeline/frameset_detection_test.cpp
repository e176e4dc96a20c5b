// detectFrameSet and the fusion run with imported detections: OpenPose-style detections of the
// synthetic demo made from its 3D truth (exact projections) fuse back onto that truth; joints
// under the confidence floor are left out; a low-confidence view weighs less in triangulation;
// a stray detection in one view is no person; the detector is named in the results.

#include "pipeline/frameset_detection.hpp"

#include <gtest/gtest.h>

#include "detection/detection_source.hpp"
#include "detection/detection_source_io.hpp"
#include "dataset/ground_truth.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "fusion/fused_pose.hpp"
#include "geometry/projection.hpp"
#include "pipeline/fusion_run.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

class FrameSetDetectionTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    DemoOptions demo;
    demo.framesets = 3;
    writeDemoDataset(folder(), demo);
    const Dataset d = loadDataset(folder());
    const GroundTruth3D truth = loadGroundTruth3D(folder() / kGroundTruthFileName);
    // The truth projected into every view, confidence 0.9, as an import would store it; one
    // joint of one view is unsure (0.1), and view 0 of the first frame-set sees a stray person.
    DetectionSource s;
    s.name = "tool-body_25";
    s.format = "openpose";
    s.layout = "body_25";
    s.cameras = d.cameras;
    for (const auto& f : d.framesets) {
      std::vector<ViewCandidates> views(d.cameras.size());
      for (std::size_t v = 0; v < d.cameras.size(); ++v)
        for (const PersonPose3D* p : truth.inFrameSet(f.index)) {
          PoseCandidate c;
          for (int j = 0; j < kJointCount; ++j) {
            c.skeleton.joints[j] = projectPointUnchecked(d.rig.cameras[v], p->skeleton.joints[j]);
            c.skeleton.valid[j] = true;
            c.skeleton.confidence[j] = 0.9;
          }
          c.score = 0.9;
          views[v].push_back(c);
        }
      views[1][0].skeleton.confidence[static_cast<int>(Joint::LeftWrist)] = 0.1;
      if (f.index == d.framesets.front().index) {
        PoseCandidate stray = views[0][0];
        for (auto& p : stray.skeleton.joints) p = 0.3 * p + Eigen::Vector2d(400, 20);
        stray.score = 0.95;
        views[0].push_back(stray);
      }
      s.framesets[f.index] = views;
    }
    saveDetectionSource(s, detectionSourcePath(d, s.name));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path folder() { return dir_->path() / "demo"; }
  static FusionRunOptions imported() {
    FusionRunOptions o;
    o.detector = FusionDetector::Imported;
    o.fusion.method = FusionMethod::BestDetections;
    return o;
  }

private:
  static test::TempDir* dir_;
};
test::TempDir* FrameSetDetectionTest::dir_ = nullptr;

TEST_F(FrameSetDetectionTest, JointsUnderTheConfidenceFloorAreLeftOut) {
  const Dataset d = loadDataset(folder());
  const FrameSetDetector detector(d, imported());
  EXPECT_EQ(detector.spec().source, "tool-body_25");  // the only source
  EXPECT_EQ(detector.name(), "imported:tool-body_25");
  EXPECT_EQ(detector.options()["min_confidence"], kDefaultMinConfidence);
  const FrameSetDetections det = detectFrameSet(d, d.framesets[1], detector);
  ASSERT_EQ(det.views.size(), d.cameras.size());
  const int wrist = static_cast<int>(Joint::LeftWrist);
  EXPECT_FALSE(det.views[1][0].skeleton.valid[wrist]);
  EXPECT_TRUE(det.views[0][0].skeleton.valid[wrist]);
  DetectorSpec all = imported();
  all.minConfidence = 0.0;
  EXPECT_TRUE(detectFrameSet(d, d.framesets[1], FrameSetDetector(d, all)).views[1][0].skeleton.valid[wrist]);
}

TEST_F(FrameSetDetectionTest, ImportedDetectionsFuseOntoThe3dTruth) {
  const Dataset d = loadDataset(folder());
  const GroundTruth3D truth = loadGroundTruth3D(folder() / kGroundTruthFileName);
  const FusionRun run = fuseDataset(d, imported());
  EXPECT_EQ(run.results.detector, "imported:tool-body_25");
  ASSERT_EQ(run.results.framesets.size(), d.framesets.size());
  for (const auto& f : run.results.framesets) {
    const auto people = truth.inFrameSet(f.frameset);
    // The stray detection of view 0 is seen in one view only: no person.
    EXPECT_EQ(f.people.size(), people.size()) << "frame-set " << f.frameset;
    for (const PersonPose3D* p : people) {
      double best = 1e9;
      for (const auto& fused : f.people) {
        double worst = 0.0;
        for (int j = 0; j < kJointCount; ++j) {
          ASSERT_TRUE(fused.pose.skeleton.valid[j]);
          worst = std::max(worst, (fused.pose.skeleton.joints[j] - p->skeleton.joints[j]).norm());
        }
        best = std::min(best, worst);
      }
      EXPECT_LT(best, 1e-6) << "frame-set " << f.frameset << " person " << p->person;
    }
  }
}

TEST_F(FrameSetDetectionTest, ALowConfidenceViewWeighsLess) {
  const Dataset d = loadDataset(folder());
  const GroundTruth3D truth = loadGroundTruth3D(folder() / kGroundTruthFileName);
  const PersonPose3D& p = *truth.inFrameSet(d.framesets[0].index).front();
  std::vector<Skeleton2D> observed(d.cameras.size());
  for (std::size_t v = 0; v < observed.size(); ++v)
    for (int j = 0; j < kJointCount; ++j) {
      observed[v].joints[j] = projectPointUnchecked(d.rig.cameras[v], p.skeleton.joints[j]);
      observed[v].valid[j] = true;
    }
  // View 0 is 15 px off on every joint.
  for (auto& q : observed[0].joints) q += Eigen::Vector2d(15, 0);
  auto meanError = [&](const FusedPose& f) {
    double sum = 0;
    for (int j = 0; j < kJointCount; ++j) sum += (f.skeleton.joints[j] - p.skeleton.joints[j]).norm();
    return sum / kJointCount;
  };
  const double even = meanError(triangulateSkeletons(d.rig, observed));
  observed[0].confidence.fill(0.05);
  const double weighted = meanError(triangulateSkeletons(d.rig, observed));
  EXPECT_GT(even, 0.005);
  EXPECT_LT(weighted, 0.3 * even);
}

TEST_F(FrameSetDetectionTest, ChoosingASourceAndItsErrors) {
  const Dataset d = loadDataset(folder());
  DetectorSpec spec = imported();
  spec.source = "nothing-here";
  try {
    FrameSetDetector detector(d, spec);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "source");
    EXPECT_NE(e.reason().find("tool-body_25"), std::string::npos) << e.what();
  }
  spec.source.clear();
  spec.minConfidence = 1.5;
  EXPECT_THROW(checkDetectorSpec(spec), Error);
  EXPECT_EQ(fusionDetectorFromName("imported"), FusionDetector::Imported);
}

TEST_F(FrameSetDetectionTest, TheSimulatedDetectorKeepsWhoseEachCandidateIs) {
  const Dataset d = loadDataset(folder());
  const Annotations truth = loadAnnotations(folder() / kAnnotationsFileName);
  DetectorSpec spec;
  spec.simulated.k = 3;
  const FrameSetDetections det = detectFrameSet(d, d.framesets[0], FrameSetDetector(d, spec, &truth));
  for (std::size_t v = 0; v < d.cameras.size(); ++v) {
    const auto inView = simulateViewCandidatesByPerson(truth, d.framesets[0].index, d.cameras[v], spec.simulated);
    ASSERT_EQ(det.views[v].size(), 3 * inView.size());
    for (std::size_t i = 0; i < det.views[v].size(); ++i) EXPECT_EQ(det.owner[v][i], inView[i / 3].person);
  }
}

}  // namespace
}  // namespace mvreid
