#include "dataset/dataset.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "calibration/calibration_io.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

Camera smallCamera(const std::string& id, int w, int h, double x) {
  Camera c;
  c.id = id;
  c.width = w;
  c.height = h;
  c.K << 50, 0, (w - 1) / 2.0, 0, 50, (h - 1) / 2.0, 0, 0, 1;
  c.t = Eigen::Vector3d(x, 0, 0);
  return c;
}

// A two-camera dataset with real image files (PNG for camA, JPEG for camB).
Dataset makeDataset(const fs::path& folder, int framesets = 3) {
  Dataset d;
  d.folder = folder;
  d.name = "tiny";
  d.cameras = {"camA", "camB"};
  d.rig.cameras = {smallCamera("camA", 64, 48, 0.0), smallCamera("camB", 80, 60, -0.5)};
  d.persons = {{"p1", "one"}, {"p2", "two"}};
  for (int i = 0; i < framesets; ++i) {
    FrameSet f;
    f.index = i;
    f.timestamp = 0.5 * i;
    f.images["camA"] = "images/camA/" + std::to_string(i) + ".png";
    f.images["camB"] = "images/camB/" + std::to_string(i) + ".jpg";
    for (const auto& [cam, rel] : f.images) {
      const Camera& c = d.rig.camera(cam);
      fs::create_directories((folder / rel).parent_path());
      cv::imwrite((folder / rel).string(), cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(10 * i, 40, 90)));
    }
    d.framesets.push_back(f);
  }
  saveDataset(d, folder);
  return d;
}

void editJson(const fs::path& file, const std::function<void(Json&)>& edit) {
  Json j = readJsonFile(file);
  edit(j);
  writeJsonFileAtomic(file, j);
}

std::string loadError(const fs::path& folder) {
  try {
    loadDataset(folder);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Dataset, SaveLoadRoundTrip) {
  test::TempDir tmp;
  const Dataset d = makeDataset(tmp.path());
  const Dataset back = loadDataset(tmp.path());
  EXPECT_EQ(back.name, "tiny");
  EXPECT_EQ(back.cameras, d.cameras);
  ASSERT_EQ(back.framesets.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.framesets[i].index, d.framesets[i].index);
    EXPECT_DOUBLE_EQ(back.framesets[i].timestamp, d.framesets[i].timestamp);
    EXPECT_EQ(back.framesets[i].images, d.framesets[i].images);
  }
  ASSERT_EQ(back.persons.size(), 2u);
  EXPECT_EQ(back.persons[1].id, "p2");
  EXPECT_EQ(back.persons[1].name, "two");
  ASSERT_EQ(back.rig.cameras.size(), 2u);
  EXPECT_EQ(back.rig.cameras[1].id, "camB");
  EXPECT_EQ(back.rig.cameras[1].width, 80);
  EXPECT_NEAR(back.rig.cameras[1].t.x(), -0.5, 1e-12);
  EXPECT_FALSE(back.isSynthetic());
  // Paths in the file are relative and images resolve under the folder.
  const Json j = readJsonFile(tmp / "dataset.json");
  EXPECT_EQ(j["schema"], "mvreid.dataset");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["calibration"], "calibration.json");
  EXPECT_EQ(j["framesets"][0]["images"]["camA"], "images/camA/0.png");
  const cv::Mat image = loadDatasetImage(back, back.framesets[2], "camB");
  EXPECT_EQ(image.cols, 80);
  EXPECT_EQ(image.rows, 60);
}

TEST(Dataset, SyntheticLabelAndExtraFieldsSurvive) {
  test::TempDir tmp;
  Dataset d = makeDataset(tmp.path());
  d.synthetic = kSyntheticDemoLabel;
  d.extra["results"] = {{"fused", "fused.json"}};
  saveDataset(d, tmp.path());
  const Dataset back = loadDataset(tmp.path());
  EXPECT_EQ(back.synthetic, "synthetic demo");
  EXPECT_EQ(back.extra["results"]["fused"], "fused.json");
  EXPECT_EQ(readJsonFile(tmp / "dataset.json")["synthetic"], "synthetic demo");
}

TEST(Dataset, ReadImageSizeMatchesDecoder) {
  test::TempDir tmp;
  const cv::Mat image(37, 91, CV_8UC3, cv::Scalar(1, 2, 3));
  for (const std::string ext : {".png", ".jpg", ".bmp"}) {
    const fs::path p = tmp / ("x" + ext);
    ASSERT_TRUE(cv::imwrite(p.string(), image));
    const auto size = readImageSize(p);
    ASSERT_TRUE(size) << ext;
    const cv::Mat decoded = cv::imread(p.string());
    EXPECT_EQ(size->width, decoded.cols) << ext;
    EXPECT_EQ(size->height, decoded.rows) << ext;
  }
  // A progressive JPEG has a different start-of-frame marker.
  const fs::path prog = tmp / "progressive.jpg";
  ASSERT_TRUE(cv::imwrite(prog.string(), image, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  const auto ps = readImageSize(prog);
  ASSERT_TRUE(ps);
  EXPECT_EQ(ps->width, 91);
  EXPECT_EQ(ps->height, 37);
  std::ofstream(tmp / "junk.jpg") << "not an image";
  EXPECT_FALSE(readImageSize(tmp / "junk.jpg"));
  EXPECT_FALSE(readImageSize(tmp / "missing.png"));
}

TEST(Dataset, MissingImageIsNamed) {
  test::TempDir tmp;
  makeDataset(tmp.path());
  fs::remove(tmp / "images/camB/1.jpg");
  const std::string e = loadError(tmp.path());
  EXPECT_NE(e.find("dataset.json"), std::string::npos) << e;
  EXPECT_NE(e.find("frame-set 1"), std::string::npos) << e;
  EXPECT_NE(e.find("images.camB"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
  // Without image checks it loads.
  EXPECT_NO_THROW(loadDataset(tmp.path(), {.checkImages = false}));
}

TEST(Dataset, CameraWithoutCalibration) {
  test::TempDir tmp;
  Dataset d = makeDataset(tmp.path());
  d.rig.cameras.pop_back();  // camB no longer calibrated
  saveDataset(d, tmp.path());
  const std::string e = loadError(tmp.path());
  EXPECT_NE(e.find("camera \"camB\""), std::string::npos) << e;
  EXPECT_NE(e.find("calibration"), std::string::npos) << e;
}

TEST(Dataset, ImageSizeMismatch) {
  test::TempDir tmp;
  makeDataset(tmp.path());
  cv::imwrite((tmp / "images/camA/2.png").string(), cv::Mat(48, 65, CV_8UC3, cv::Scalar::all(0)));
  const std::string e = loadError(tmp.path());
  EXPECT_NE(e.find("frame-set 2"), std::string::npos) << e;
  EXPECT_NE(e.find("65x48"), std::string::npos) << e;
  EXPECT_NE(e.find("64x48"), std::string::npos) << e;
}

TEST(Dataset, UnsortedAndDuplicateTimestamps) {
  test::TempDir tmp;
  makeDataset(tmp.path());
  editJson(tmp / "dataset.json", [](Json& j) { j["framesets"][2]["timestamp"] = 0.25; });
  std::string e = loadError(tmp.path());
  EXPECT_NE(e.find("frame-set 2"), std::string::npos) << e;
  EXPECT_NE(e.find("timestamp"), std::string::npos) << e;
  editJson(tmp / "dataset.json", [](Json& j) { j["framesets"][2]["timestamp"] = 0.5; });
  e = loadError(tmp.path());
  EXPECT_NE(e.find("sorted and unique"), std::string::npos) << e;
}

TEST(Dataset, StructuralErrors) {
  test::TempDir tmp;
  makeDataset(tmp.path());
  const Json original = readJsonFile(tmp / "dataset.json");
  auto expectError = [&](const std::function<void(Json&)>& edit, const std::string& needle) {
    Json j = original;
    edit(j);
    writeJsonFileAtomic(tmp / "dataset.json", j);
    const std::string e = loadError(tmp.path());
    EXPECT_NE(e.find(needle), std::string::npos) << "expected \"" << needle << "\" in: " << e;
  };
  expectError([](Json& j) { j["version"] = 2; }, "version: unsupported version 2");
  expectError([](Json& j) { j["schema"] = "other"; }, "schema");
  expectError([](Json& j) { j["framesets"][1]["index"] = 0; }, "index: used by more than one frame-set");
  expectError([](Json& j) { j["framesets"][0]["images"].erase("camA"); }, "no image for camera \"camA\"");
  expectError([](Json& j) { j["framesets"][0]["images"]["camZ"] = "x.png"; }, "images.camZ");
  expectError([](Json& j) { j["cameras"] = {"camA", "camA"}; }, "listed twice");
  expectError([](Json& j) { j.erase("framesets"); }, "framesets: missing");
  expectError([](Json& j) { j["calibration"] = "nope.json"; }, "calibration file not found");
  EXPECT_NE(loadError(tmp / "nothing").find("not a dataset folder"), std::string::npos);
}

}  // namespace
}  // namespace mvreid
