// Other tools' 2D detections of the synthetic demo: OpenPose files (BODY_25B) written from the
// demo's 3D truth projected into every view, the same as a COCO results file and as DeepLabCut
// CSVs; frames matched by the image names' numbers or by timestamp, unmatched files counted, the
// stored file read back as written, bad files refused naming file, person and field.

#include "detection/detection_import.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "detection/detection_source_io.hpp"
#include "dataset/ground_truth.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "geometry/projection.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

// BODY_25B index of each project joint (the order of the Pose2Sim data README).
constexpr std::array<int, kJointCount> kBody25b = {18, 17, 6, 8, 10, 5, 7, 9, 12, 14, 16, 11, 13, 15};

long frameOf(const Dataset& d, const FrameSet& f, const std::string& cam) {
  // The demo names its images "<frame>.png"/".jpg".
  return std::stol(fs::path(f.images.at(cam)).stem().string());
}

// Per camera and frame-set the truth's people projected, as BODY_25B keypoint triples.
std::vector<double> body25b(const Camera& cam, const Skeleton3D& s, double confidence) {
  std::vector<double> k(75, 0.0);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector2d p = projectPointUnchecked(cam, s.joints[j]);
    k[3 * kBody25b[j]] = p.x();
    k[3 * kBody25b[j] + 1] = p.y();
    k[3 * kBody25b[j] + 2] = confidence;
  }
  return k;
}

class DetectionImportTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    DemoOptions demo;
    demo.framesets = 4;
    writeDemoDataset(dir_->path() / "demo", demo);
    dataset_ = new Dataset(loadDataset(dir_->path() / "demo"));
    truth_ = new GroundTruth3D(loadGroundTruth3D(dir_->path() / "demo" / kGroundTruthFileName));
    // OpenPose: <camera>_json/<camera>_<12 digits>_keypoints.json, as OpenPose names them.
    for (const auto& cam : dataset_->rig.cameras) {
      const fs::path folder = openposeDir() / (cam.id + "_json");
      fs::create_directories(folder);
      auto write = [&](long frame, const Json& people) {
        char name[64];
        std::snprintf(name, sizeof name, "_%012ld_keypoints.json", frame);
        writeJsonFileAtomic(folder / (cam.id + name), {{"version", 1.3}, {"people", people}});
      };
      for (const auto& f : dataset_->framesets) {
        Json people = Json::array();
        for (const PersonPose3D* p : truth_->inFrameSet(f.index))
          people.push_back({{"person_id", {-1}}, {"pose_keypoints_2d", body25b(cam, p->skeleton, 0.8)}});
        write(frameOf(*dataset_, f, cam.id), people);
      }
      write(999, Json::array());  // a frame the dataset has no frame-set of
    }
  }
  static void TearDownTestSuite() {
    delete truth_;
    delete dataset_;
    delete dir_;
  }
  static fs::path openposeDir() { return dir_->path() / "pose"; }
  static DetectionImportOptions openpose() {
    DetectionImportOptions o;
    o.format = DetectionFormat::OpenPose;
    o.layout = KeypointLayout::Body25B;
    o.input = openposeDir();
    return o;
  }

  static test::TempDir* dir_;
  static Dataset* dataset_;
  static GroundTruth3D* truth_;
};
test::TempDir* DetectionImportTest::dir_ = nullptr;
Dataset* DetectionImportTest::dataset_ = nullptr;
GroundTruth3D* DetectionImportTest::truth_ = nullptr;

TEST_F(DetectionImportTest, OpenPoseFilesLandOnTheirFrameSetsWithTheirConfidences) {
  const DetectionSource s = importDetections(*dataset_, openpose());
  EXPECT_EQ(s.name, "openpose-body_25b");
  EXPECT_EQ(s.cameras, dataset_->cameras);
  ASSERT_EQ(s.framesets.size(), dataset_->framesets.size());
  for (const auto& cam : dataset_->cameras) {
    const DetectionMatchReport& r = s.report.at(cam);
    EXPECT_EQ(r.files, 5);
    EXPECT_EQ(r.matched, 4);
    EXPECT_EQ(r.unmatched, 1);
    EXPECT_EQ(r.unmatchedFrames, std::vector<int>{999});
    EXPECT_EQ(r.framesetsWithout, 0);
  }
  for (const auto& f : dataset_->framesets) {
    const auto views = s.views(f.index);
    const auto people = truth_->inFrameSet(f.index);
    for (std::size_t v = 0; v < views.size(); ++v) {
      ASSERT_EQ(views[v].size(), people.size());
      // Every projected person is one of the detections, joint for joint.
      for (const PersonPose3D* p : people) {
        const Eigen::Vector2d head = projectPointUnchecked(dataset_->rig.cameras[v], p->skeleton.joints[0]);
        bool found = false;
        for (const auto& c : views[v]) {
          if ((c.skeleton.joints[0] - head).norm() > 1e-9) continue;
          found = true;
          for (int j = 0; j < kJointCount; ++j) {
            EXPECT_NEAR((c.skeleton.joints[j] - projectPointUnchecked(dataset_->rig.cameras[v], p->skeleton.joints[j])).norm(),
                        0.0, 1e-9);
            EXPECT_DOUBLE_EQ(c.skeleton.confidence[j], 0.8);
          }
          EXPECT_DOUBLE_EQ(c.score, 0.8);
        }
        EXPECT_TRUE(found) << "frame-set " << f.index << " person " << p->person;
      }
    }
  }
}

TEST_F(DetectionImportTest, TheStoredFileReadsBackAsWritten) {
  const DetectionSource s = importDetections(*dataset_, openpose());
  const fs::path path = dir_->path() / "stored.json";
  saveDetectionSource(s, path);
  const DetectionSource back = loadDetectionSource(path);
  EXPECT_EQ(detectionSourceToJson(back), detectionSourceToJson(s));
  EXPECT_EQ(back.report.at(dataset_->cameras[0]).unmatchedFrames, std::vector<int>{999});
}

TEST_F(DetectionImportTest, TheWrongLayoutIsRefusedNamingFilePersonAndField) {
  DetectionImportOptions o = openpose();
  o.layout = KeypointLayout::Coco18;  // 18 keypoints expected, the files have 25
  try {
    importDetections(*dataset_, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.file().find("_keypoints.json"), std::string::npos) << e.what();
    EXPECT_EQ(e.item(), "person 0");
    EXPECT_EQ(e.field(), "pose_keypoints_2d");
    EXPECT_NE(e.reason().find("layout"), std::string::npos) << e.what();
  }
  o.layout.reset();
  EXPECT_THROW(importDetections(*dataset_, o), Error);  // never guessed
}

TEST_F(DetectionImportTest, ImageNamesWithoutNumbersMatchByTimestamp) {
  // The same recording with images named without numbers: frame n is at n / fps.
  Dataset d = *dataset_;
  const double fps = 25.0;
  for (auto& f : d.framesets) {
    const long frame = frameOf(*dataset_, f, d.cameras[0]);
    f.timestamp = frame / fps;
    for (auto& [cam, image] : f.images) image = "images/" + cam + "/frame.png";
  }
  DetectionImportOptions o = openpose();
  EXPECT_THROW(importDetections(d, o), Error);  // no frame rate: nothing to match with
  o.fps = fps;
  const DetectionSource s = importDetections(d, o);
  EXPECT_EQ(s.framesets.size(), d.framesets.size());
  EXPECT_EQ(s.report.at(d.cameras[0]).unmatched, 1);
}

TEST_F(DetectionImportTest, CocoResultsGiveTheSameDetections) {
  // The OpenPose people as a COCO results list: file_name "<camera>/<frame>.jpg".
  Json results = Json::array();
  for (const auto& cam : dataset_->rig.cameras)
    for (const auto& f : dataset_->framesets)
      for (const PersonPose3D* p : truth_->inFrameSet(f.index))
        results.push_back({{"file_name", cam.id + "/" + std::to_string(frameOf(*dataset_, f, cam.id)) + ".jpg"},
                           {"category_id", 1},
                           {"keypoints", body25b(cam, p->skeleton, 0.8)},
                           {"score", 0.8}});
  writeJsonFileAtomic(dir_->path() / "results.json", results);
  DetectionImportOptions o;
  o.format = DetectionFormat::Coco;
  o.layout = KeypointLayout::Body25B;
  o.input = dir_->path() / "results.json";
  const DetectionSource coco = importDetections(*dataset_, o);
  const DetectionSource op = importDetections(*dataset_, openpose());
  EXPECT_EQ(coco.name, "coco-body_25b");
  ASSERT_EQ(coco.framesets.size(), op.framesets.size());
  for (const auto& [index, views] : op.framesets)
    for (std::size_t v = 0; v < views.size(); ++v) {
      ASSERT_EQ(coco.framesets.at(index)[v].size(), views[v].size());
      for (std::size_t c = 0; c < views[v].size(); ++c)
        for (int j = 0; j < kJointCount; ++j)
          EXPECT_EQ(coco.framesets.at(index)[v][c].skeleton.joints[j], views[v][c].skeleton.joints[j]);
    }
  // image_id without the images' COCO file cannot be resolved.
  writeJsonFileAtomic(dir_->path() / "by_id.json", Json::array({{{"image_id", 3}, {"keypoints", Json::array()}}}));
  o.input = dir_->path() / "by_id.json";
  try {
    importDetections(*dataset_, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.item(), "detection 0");
    EXPECT_EQ(e.field(), "image_id");
  }
}

TEST_F(DetectionImportTest, DeepLabCutMultiAnimalCsvWithAMapping) {
  // Two individuals with body parts of their own names; the mapping puts them on joints.
  const std::string cam = dataset_->cameras[1];
  const FrameSet& f = dataset_->framesets[2];
  const long frame = frameOf(*dataset_, f, cam);
  {
    std::ofstream csv(dir_->path() / (cam + "DLC_resnet50_demoShuffle1_1000_el.csv"));
    csv << "scorer,DLC,DLC,DLC,DLC,DLC,DLC,DLC,DLC,DLC,DLC,DLC,DLC\n"
        << "individuals,ind1,ind1,ind1,ind1,ind1,ind1,ind2,ind2,ind2,ind2,ind2,ind2\n"
        << "bodyparts,crown,crown,crown,lsho,lsho,lsho,crown,crown,crown,lsho,lsho,lsho\n"
        << "coords,x,y,likelihood,x,y,likelihood,x,y,likelihood,x,y,likelihood\n"
        << frame << ",10,20,0.9,30,40,0.8,110,120,0.95,,,\n"
        << 999 << ",1,2,0.9,3,4,0.8,,,,,,\n";
  }
  writeJsonFileAtomic(dir_->path() / "mapping.json", {{"head", "crown"}, {"left_shoulder", "lsho"}});
  DetectionImportOptions o;
  o.format = DetectionFormat::Dlc;
  o.input = dir_->path();
  o.mapping = dir_->path() / "mapping.json";
  const DetectionSource s = importDetections(*dataset_, o);
  EXPECT_EQ(s.layout, "mapping");
  const auto views = s.views(f.index);
  const std::size_t v = *dataset_->cameraIndex(cam);
  ASSERT_EQ(views[v].size(), 2u);
  // Best score first: ind2 (0.95, one part found) before ind1 (mean 0.85).
  EXPECT_EQ(views[v][0].skeleton.joints[0], Eigen::Vector2d(110, 120));
  EXPECT_FALSE(views[v][0].skeleton.valid[static_cast<int>(Joint::LeftShoulder)]);
  EXPECT_EQ(views[v][1].skeleton.joints[static_cast<int>(Joint::LeftShoulder)], Eigen::Vector2d(30, 40));
  EXPECT_DOUBLE_EQ(views[v][1].skeleton.confidence[static_cast<int>(Joint::LeftShoulder)], 0.8);
  EXPECT_EQ(s.report.at(cam).unmatched, 1);
  EXPECT_EQ(s.report.at(dataset_->cameras[0]).files, 0);  // no CSV of that camera

  writeJsonFileAtomic(dir_->path() / "bad_mapping.json", {{"snout", "crown"}});
  o.mapping = dir_->path() / "bad_mapping.json";
  try {
    importDetections(*dataset_, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "snout");
  }
}

}  // namespace
}  // namespace mvreid
