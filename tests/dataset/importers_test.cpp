#include "dataset/importers.hpp"

#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "calibration/calibration_io.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {
namespace fs = std::filesystem;

int entriesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}


// --- Panoptic ------------------------------------------------------------------------------------

TEST(ImportPanoptic, FiveCamerasFiveFrameSets) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  const fs::path src = calib.parent_path();
  test::TempDir tmp;
  PanopticImportOptions o;
  o.source = src;
  const Dataset d = importPanoptic(o, tmp / "pan");
  EXPECT_EQ(d.cameras, (std::vector<std::string>{"00_03", "00_06", "00_12", "00_13", "00_23"}));
  ASSERT_EQ(d.framesets.size(), 5u);
  // Reloaded and validated: every image exists and is 1920x1080 as calibrated.
  const Dataset back = loadDataset(tmp / "pan");
  ASSERT_EQ(back.framesets.size(), 5u);
  const int frames[] = {4500, 5514, 6859, 9348, 13007};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(back.framesets[i].timestamp, frames[i] / 29.97, 1e-9);
    for (const std::string& cam : back.cameras) {
      const fs::path p = back.imagePath(back.framesets[i], cam);
      EXPECT_TRUE(fs::is_symlink(p));
      EXPECT_EQ(fs::canonical(p), fs::canonical(src / cam / (cam + "_" + cv::format("%08d", frames[i]) + ".jpg")));
    }
  }
  // The calibration is the Panoptic one, converted (metres) and stored in the project's JSON.
  CalibrationReadOptions ro;
  ro.format = CalibrationFormat::Panoptic;
  const Rig reference = readRig(calib, ro);
  for (const Camera& c : back.rig.cameras) {
    const Camera& r = reference.camera(c.id);
    EXPECT_EQ(c.width, 1920);
    EXPECT_EQ(c.height, 1080);
    EXPECT_LT((c.K - r.K).norm(), 1e-9);
    EXPECT_LT((c.R - r.R).norm(), 1e-9);
    EXPECT_LT((c.t - r.t).norm(), 1e-9);
  }
  EXPECT_EQ(readJsonFile(tmp / "pan" / "calibration.json")["schema"], "mvreid.calibration");
}

TEST(ImportPanoptic, ChosenCamerasCopied) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  PanopticImportOptions o;
  o.source = calib.parent_path();
  o.cameras = {"00_12", "00_03"};
  o.images = ImageMode::Copy;
  const Dataset d = importPanoptic(o, tmp / "pan");
  const Dataset back = loadDataset(tmp / "pan");
  EXPECT_EQ(back.cameras, (std::vector<std::string>{"00_12", "00_03"}));
  EXPECT_EQ(back.rig.cameras[0].id, "00_12");
  const fs::path p = back.imagePath(back.framesets[0], "00_12");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(p)));
  EXPECT_EQ(fs::file_size(p), fs::file_size(calib.parent_path() / "00_12" / "00_12_00004500.jpg"));
}

TEST(ImportPanoptic, MissingCameraNothingWritten) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  test::TempDir tmp;
  PanopticImportOptions o;
  o.source = calib.parent_path();
  o.cameras = {"00_03", "00_09"};  // calibrated, but no images here
  std::string e = test::errorText([&] { importPanoptic(o, tmp / "pan"); });
  EXPECT_NE(e.find("camera \"00_09\""), std::string::npos) << e;

  // A camera folder with images but no calibration.
  const fs::path fake = tmp / "fake";
  fs::create_directories(fake / "00_03");
  fs::create_directories(fake / "99_99");
  fs::create_symlink(calib, fake / "camera_parameters.json");
  for (const char* f : {"00_03_00004500.jpg", "00_03_00005514.jpg"}) {
    fs::create_symlink(calib.parent_path() / "00_03" / f, fake / "00_03" / f);
    fs::create_symlink(calib.parent_path() / "00_03" / f, fake / "99_99" / (std::string("99_99") + (f + 5)));
  }
  o.source = fake;
  o.cameras.clear();
  e = test::errorText([&] { importPanoptic(o, tmp / "pan"); });
  EXPECT_NE(e.find("camera_parameters.json"), std::string::npos) << e;
  EXPECT_NE(e.find("camera \"99_99\""), std::string::npos) << e;
  EXPECT_NE(e.find("not in the calibration"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(tmp / "pan"));
  EXPECT_EQ(entriesIn(tmp.path()), 1);  // only "fake": no staging folder left
}

// --- Pose2Sim ------------------------------------------------------------------------------------

TEST(ImportPose2Sim, EveryNthFrameDecoded) {
  MVREID_SHARED_FILE(calib, "data/pose2sim-demo/single-person/calibration/Calib.qca.txt");
  const fs::path src = calib.parent_path().parent_path();
  test::TempDir tmp;
  Pose2SimImportOptions o;
  o.source = src;
  o.every = 20;
  o.maxFrames = 3;
  const Dataset d = importPose2Sim(o, tmp / "p2s");
  EXPECT_EQ(d.cameras, (std::vector<std::string>{"cam01", "cam02", "cam03", "cam04"}));
  const Dataset back = loadDataset(tmp / "p2s");  // sizes checked against the Qualisys calibration
  ASSERT_EQ(back.framesets.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.framesets[i].timestamp, 20.0 * i / 60.0, 1e-6);
  // Frame 20 of cam02 decoded independently matches the stored JPEG.
  cv::VideoCapture cap((src / "videos" / "cam02.mp4").string());
  ASSERT_TRUE(cap.isOpened());
  cv::Mat frame;
  for (int i = 0; i <= 20; ++i) ASSERT_TRUE(cap.read(frame));
  const cv::Mat stored = loadDatasetImage(back, back.framesets[1], "cam02");
  ASSERT_EQ(stored.size(), frame.size());
  cv::Mat diff;
  cv::absdiff(stored, frame, diff);
  EXPECT_LT(cv::mean(diff)[0], 3.0);
  EXPECT_EQ(back.rig.camera("cam01").width, frame.cols);  // the decoded size (the calibration says 1088)
  EXPECT_EQ(back.rig.camera("cam01").height, frame.rows);
}

TEST(ImportPose2Sim, BadSource) {
  test::TempDir tmp;
  Pose2SimImportOptions o;
  o.source = tmp / "nothing";
  EXPECT_NE(test::errorText([&] { importPose2Sim(o, tmp / "out"); }).find("not found"), std::string::npos);
  fs::create_directories(tmp / "rec" / "videos");
  o.source = tmp / "rec";
  EXPECT_NE(test::errorText([&] { importPose2Sim(o, tmp / "out"); }).find("no videos"), std::string::npos);
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

// --- image folders -------------------------------------------------------------------------------

struct FolderFixture {
  test::TempDir tmp;
  fs::path calibration;
  std::vector<fs::path> folders;

  // Two cameras at about 10 fps for 3 s; camB starts 4 ms later and jitters.
  FolderFixture(int width = 32, int height = 24) {
    Rig rig;
    for (const char* id : {"camA", "camB"}) {
      Camera c;
      c.id = id;
      c.width = 32;
      c.height = 24;
      c.K << 30, 0, 15.5, 0, 30, 11.5, 0, 0, 1;
      rig.cameras.push_back(c);
    }
    calibration = tmp / "rig.json";
    writeRigJson(rig, calibration);
    for (const char* id : {"camA", "camB"}) {
      folders.push_back(tmp / "rec" / id);
      fs::create_directories(folders.back());
      for (int i = 0; i < 30; ++i) {
        const int ms = i * 100 + (std::string(id) == "camB" ? 4 + (i % 3) : 0);
        cv::imwrite((folders.back() / cv::format("frame_%06d.png", ms)).string(),
                    cv::Mat(height, width, CV_8UC3, cv::Scalar(i, 0, 0)));
      }
    }
  }
};

TEST(ImportFolders, TimestampsFromFileNames) {
  FolderFixture fx;
  FolderImportOptions o;
  o.cameraFolders = fx.folders;
  o.calibration = fx.calibration;
  o.timeScale = 1e-3;
  o.sync.tolerance = 0.01;
  o.sync.targetRate = 2.0;
  const Dataset d = importFolders(o, fx.tmp / "ds");
  const Dataset back = loadDataset(fx.tmp / "ds");
  ASSERT_EQ(back.framesets.size(), 6u);  // 0, 0.5, ..., 2.5 s
  for (std::size_t i = 0; i < back.framesets.size(); ++i) {
    EXPECT_NEAR(back.framesets[i].timestamp, 0.5 * i, 1e-9);
    EXPECT_EQ(back.framesets[i].images.at("camA"), cv::format("images/camA/frame_%06d.png", static_cast<int>(500 * i)));
    EXPECT_EQ(fs::path(back.framesets[i].images.at("camB")).filename().string().substr(0, 10),
              cv::format("frame_%04d", static_cast<int>(5 * i)));
  }
}

TEST(ImportFolders, TimestampsFromCsvAndFileTimes) {
  FolderFixture fx;
  // CSV: only three frames per camera, in seconds.
  {
    std::ofstream csv(fx.tmp / "times.csv");
    csv << "camera,file,timestamp\n";
    for (int i = 0; i < 3; ++i) {
      csv << "camA," << cv::format("frame_%06d.png", i * 100) << "," << 10 + i << "\n";
      csv << "camB," << cv::format("frame_%06d.png", i * 100 + 4 + i % 3) << "," << 10.002 + i << "\n";
    }
  }
  FolderImportOptions o;
  o.cameraFolders = fx.folders;
  o.calibration = fx.calibration;
  o.timestamps = "csv";
  o.timestampsCsv = fx.tmp / "times.csv";
  o.sync.targetRate = 0;
  const Dataset d = importFolders(o, fx.tmp / "csv");
  ASSERT_EQ(d.framesets.size(), 3u);
  EXPECT_DOUBLE_EQ(d.framesets[2].timestamp, 12.0);
  EXPECT_EQ(d.framesets[1].images.at("camB"), "images/camB/frame_000105.png");

  // File times: set them one second apart.
  const auto base = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const fs::path& folder : fx.folders) {
    int i = 0;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) fs::last_write_time(f, base + std::chrono::seconds(i++));
  }
  o.timestamps = "mtime";
  o.sync.targetRate = 0;
  const Dataset m = importFolders(o, fx.tmp / "mtime");
  EXPECT_EQ(m.framesets.size(), 30u);
  EXPECT_NEAR(m.framesets[1].timestamp - m.framesets[0].timestamp, 1.0, 1e-6);
}

TEST(ImportFolders, BadInputLeavesNothing) {
  FolderFixture fx;
  FolderImportOptions o;
  o.cameraFolders = fx.folders;
  o.calibration = fx.calibration;
  o.timeScale = 1.0;  // milliseconds read as seconds: frames 100 s apart, B off by 4-6 s
  o.sync.tolerance = 0.01;
  std::string e = test::errorText([&] { importFolders(o, fx.tmp / "ds"); });
  EXPECT_NE(e.find("unsynchronisable"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(fx.tmp / "ds"));

  // A time scale that turns the numbers into no time, or runs time backwards.
  for (double scale : {0.0, -1e-3, std::numeric_limits<double>::infinity()}) {
    o.timeScale = scale;
    e = test::errorText([&] { importFolders(o, fx.tmp / "ds"); });
    EXPECT_NE(e.find("time-scale"), std::string::npos) << scale << ": " << e;
    EXPECT_FALSE(fs::exists(fx.tmp / "ds"));
  }

  // A camera the calibration does not know.
  o.timeScale = 1e-3;
  o.cameraIds = {"camA", "camZ"};
  e = test::errorText([&] { importFolders(o, fx.tmp / "ds"); });
  EXPECT_NE(e.find("camera \"camZ\""), std::string::npos) << e;
  EXPECT_NE(e.find("not in the calibration"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(fx.tmp / "ds"));

  // Images that do not match the calibrated size fail validation before anything lands.
  FolderFixture wrong(40, 24);
  FolderImportOptions w;
  w.cameraFolders = wrong.folders;
  w.calibration = wrong.calibration;
  w.timeScale = 1e-3;
  e = test::errorText([&] { importFolders(w, wrong.tmp / "ds"); });
  EXPECT_NE(e.find("40x24"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(wrong.tmp / "ds"));
  EXPECT_EQ(entriesIn(wrong.tmp.path()), 2);  // rig.json and rec only

  // A file name without a number.
  cv::imwrite((fx.folders[0] / "cover.png").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0)));
  o.cameraIds.clear();
  e = test::errorText([&] { importFolders(o, fx.tmp / "ds"); });
  EXPECT_NE(e.find("cover.png"), std::string::npos) << e;
  EXPECT_NE(e.find("no number"), std::string::npos) << e;
}

}  // namespace
}  // namespace mvreid
