// Calibrations of other tools: aniposelib TOML (Pose2Sim, anipose, Caliscope), EasyMocap's
// intri/extri pair, JARVIS' per-camera YAML. Files written by hand from a known rig project as
// cv::projectPoints projects that rig; the real Qualisys calibration survives a TOML round trip.

#include <fstream>

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "calibration/calibration_io.hpp"
#include "geometry/projection.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A known rig, as numbers: per camera K (fx, fy, cx, cy), distortion, Rodrigues vector, t (metres).
struct KnownCamera {
  const char* name;
  double fx, fy, cx, cy;
  std::vector<double> dist;
  cv::Vec3d rvec, tvec;
};
const std::vector<KnownCamera> kRig = {
    {"cam01", 1680.5, 1679.2, 541.3, 963.8, {-0.046, 0.049, -0.0009, 0.0014}, {1.68, 0.65, -0.69}, {0.59, 0.93, 4.41}},
    {"cam02", 1650.0, 1652.1, 545.0, 955.5, {-0.05, 0.06, 0.001, -0.002}, {1.32, -1.37, 1.05}, {-0.31, 0.88, 4.02}},
    {"cam03", 1702.3, 1700.0, 538.9, 960.1, {-0.04, 0.03, 0.0, 0.0}, {0.72, -2.12, 1.81}, {0.12, 0.95, 3.85}},
};

// Points in front of every camera of kRig (around the world origin, where they look).
std::vector<cv::Point3d> scenePoints() {
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(0.05 * (i % 5) - 0.1, 0.08 * (i / 5) - 0.15, 0.03 * (i % 3));
  return pts;
}

void expectProjectsAsKnownRig(const Rig& rig, double unitScale = 1.0) {
  ASSERT_EQ(rig.cameras.size(), kRig.size());
  for (std::size_t c = 0; c < kRig.size(); ++c) {
    const KnownCamera& k = kRig[c];
    EXPECT_EQ(rig.cameras[c].id, k.name);
    const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(scenePoints(), k.rvec, k.tvec, K, k.dist, expected);
    const auto pts = scenePoints();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto p = projectPoint(rig.cameras[c], Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z) * unitScale);
      ASSERT_TRUE(p) << k.name;
      EXPECT_NEAR(p->x(), expected[i].x, 1e-6) << k.name;
      EXPECT_NEAR(p->y(), expected[i].y, 1e-6) << k.name;
    }
  }
}

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : " ") + cv::format("%.10g", v[i]);
  return s + ",]";
}

// Pose2Sim's Calib.toml layout, in its own spelling (trailing commas, floats for the size).
std::string pose2simToml(double translationScale) {
  std::string s;
  for (const auto& k : kRig) {
    s += std::string("[") + k.name + "]\nname = \"" + k.name + "\"\nsize = [ 1088.0, 1920.0,]\n";
    s += "matrix = [ " + list({k.fx, 0.0, k.cx}) + ", " + list({0.0, k.fy, k.cy}) + ", " + list({0.0, 0.0, 1.0}) + ",]\n";
    s += "distortions = " + list(k.dist) + "\n";
    s += "rotation = " + list({k.rvec[0], k.rvec[1], k.rvec[2]}) + "\n";
    s += "translation = " +
         list({k.tvec[0] * translationScale, k.tvec[1] * translationScale, k.tvec[2] * translationScale}) + "\n";
    s += "fisheye = false\n\n";
  }
  return s + "[metadata]\nadjusted = false\nerror = 0.0\n";
}

TEST(TomlCalibration, APose2SimFileWrittenByHandProjectsAsItsRig) {
  test::TempDir dir;
  writeText(dir / "Calib.toml", pose2simToml(1.0));
  const Rig rig = readRig(dir / "Calib.toml");  // found by its extension
  EXPECT_EQ(rig.source.format, "toml");
  EXPECT_EQ(rig.source.units, "metres");
  EXPECT_EQ(rig.cameras[0].width, 1088);
  EXPECT_EQ(rig.cameras[0].height, 1920);
  expectProjectsAsKnownRig(rig);
}

TEST(TomlCalibration, AniposeMillimetresNeedTheirUnit) {
  test::TempDir dir;
  writeText(dir / "calibration.toml", pose2simToml(1000.0));
  // Read as metres the cameras are kilometres away, and the error says what to do.
  try {
    readRig(dir / "calibration.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("give the unit, e.g. mm"), std::string::npos) << e.what();
  }
  CalibrationReadOptions o;
  o.metresPerUnit = lengthUnitFromName("mm");
  const Rig rig = readRig(dir / "calibration.toml", o);
  EXPECT_EQ(rig.source.units, "millimetres");
  expectProjectsAsKnownRig(rig);
  // Formats that state their unit refuse one.
  o.format = CalibrationFormat::Json;
  EXPECT_THROW(readRig(dir / "calibration.toml", o), Error);
}

TEST(TomlCalibration, QualisysConvertedToTomlReadsBackAsTheDirectImport) {
  MVREID_SHARED_FILE(qca, "data/pose2sim-demo/single-person/calibration/Calib.qca.txt");
  test::TempDir dir;
  const Rig direct = readRig(qca);
  writeRigToml(direct, dir / "Calib.toml");
  const Rig back = readRigToml(dir / "Calib.toml");
  ASSERT_EQ(back.cameras.size(), direct.cameras.size());
  for (std::size_t c = 0; c < direct.cameras.size(); ++c) {
    const Camera &a = direct.cameras[c], &b = back.cameras[c];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_LT((a.K - b.K).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.t - b.t).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(a.distortion, b.distortion);
  }
  // In millimetres too.
  writeRigToml(direct, dir / "Calib_mm.toml", 0.001);
  const Rig mm = readRigToml(dir / "Calib_mm.toml", 0.001);
  for (std::size_t c = 0; c < direct.cameras.size(); ++c)
    EXPECT_LT((direct.cameras[c].t - mm.cameras[c].t).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TomlCalibration, TwelveCamerasKeepTheirOrder) {
  Rig rig;
  for (int i = 0; i < 12; ++i) {
    Camera c;
    c.id = "c" + std::to_string(i);
    c.K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
    c.t = {0.1 * i, 0, 0};
    rig.cameras.push_back(c);
  }
  test::TempDir dir;
  writeRigToml(rig, dir / "rig.toml");
  EXPECT_EQ(readRigToml(dir / "rig.toml").ids(), rig.ids());  // cam_10 after cam_9, not after cam_1
}

TEST(TomlCalibration, BadFilesNameFileCameraAndField) {
  test::TempDir dir;
  writeText(dir / "broken.toml", "[cam_0]\nname = \"a\"\nmatrix = [[1, 0\n");
  try {
    readRigToml(dir / "broken.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "broken.toml").string());
    EXPECT_NE(e.reason().find("line"), std::string::npos) << e.what();
  }
  std::string fisheye = pose2simToml(1.0);
  fisheye.replace(fisheye.find("fisheye = false"), 15, "fisheye = true");
  writeText(dir / "fisheye.toml", fisheye);
  try {
    readRigToml(dir / "fisheye.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.item(), "camera \"cam01\"");
    EXPECT_EQ(e.field(), "fisheye");
  }
  writeText(dir / "no_matrix.toml", "[cam_0]\nname = \"a\"\nrotation = [0, 0, 0]\ntranslation = [0, 0, 1]\ndistortions = []\n");
  try {
    readRigToml(dir / "no_matrix.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "matrix");
    EXPECT_EQ(e.reason(), "missing");
  }
}

std::string opencvMatrix(int rows, int cols, const std::vector<double>& data) {
  std::string s = "!!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " + std::to_string(cols) +
                  "\n   dt: d\n   data: [";
  for (std::size_t i = 0; i < data.size(); ++i) s += (i ? ", " : " ") + cv::format("%.12g", data[i]);
  return s + " ]\n";
}

TEST(EasyMocapCalibration, IntriAndExtriWrittenByHandProjectAsTheirRig) {
  test::TempDir dir;
  std::string intri = "%YAML:1.0\n---\nnames:\n", extri = "%YAML:1.0\n---\nnames:\n";
  for (const auto& k : kRig) {
    intri += std::string("  - \"") + k.name + "\"\n";
    extri += std::string("  - \"") + k.name + "\"\n";
  }
  for (std::size_t c = 0; c < kRig.size(); ++c) {
    const KnownCamera& k = kRig[c];
    std::vector<double> d = k.dist;
    d.push_back(0.0);  // EasyMocap writes five coefficients
    intri += std::string("K_") + k.name + ": " + opencvMatrix(3, 3, {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1});
    intri += std::string("dist_") + k.name + ": " + opencvMatrix(1, 5, d);
    extri += std::string("R_") + k.name + ": " + opencvMatrix(3, 1, {k.rvec[0], k.rvec[1], k.rvec[2]});
    // One camera with the matrix form, as newer EasyMocap versions add it.
    if (c == 1) {
      cv::Matx33d R;
      cv::Rodrigues(k.rvec, R);
      extri += std::string("Rot_") + k.name + ": " +
               opencvMatrix(3, 3, {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
    }
    extri += std::string("T_") + k.name + ": " + opencvMatrix(3, 1, {k.tvec[0], k.tvec[1], k.tvec[2]});
  }
  writeText(dir / "intri.yml", intri);
  writeText(dir / "extri.yml", extri);
  const Rig rig = readRig(dir.path());  // a folder with intri.yml
  EXPECT_EQ(rig.source.format, "easymocap");
  expectProjectsAsKnownRig(rig);
  fs::remove(dir / "extri.yml");
  EXPECT_THROW(readRigEasyMocap(dir / "intri.yml"), Error);
}

TEST(JarvisCalibration, TransposedMatricesWrittenByHandProjectAsTheirRig) {
  test::TempDir dir;
  for (const auto& k : kRig) {
    cv::Matx33d R;
    cv::Rodrigues(k.rvec, R);
    std::vector<double> d = k.dist;
    d.push_back(0.0);
    // K^T and R^T (MATLAB's row vectors), T in millimetres.
    const std::string text =
        "%YAML:1.0\n---\nintrinsicMatrix: " + opencvMatrix(3, 3, {k.fx, 0, 0, 0, k.fy, 0, k.cx, k.cy, 1}) +
        "distortionCoefficients: " + opencvMatrix(1, 5, d) + "R: " +
        opencvMatrix(3, 3, {R(0, 0), R(1, 0), R(2, 0), R(0, 1), R(1, 1), R(2, 1), R(0, 2), R(1, 2), R(2, 2)}) +
        "T: " + opencvMatrix(3, 1, {1000 * k.tvec[0], 1000 * k.tvec[1], 1000 * k.tvec[2]});
    writeText(dir / (std::string(k.name) + ".yaml"), text);
  }
  CalibrationReadOptions o;
  o.format = CalibrationFormat::Jarvis;
  const Rig rig = readRig(dir.path(), o);
  EXPECT_EQ(rig.source.units, "millimetres");
  expectProjectsAsKnownRig(rig);
  // An untransposed K is refused rather than read as a different camera.
  writeText(dir / "cam01.yaml", "%YAML:1.0\n---\nintrinsicMatrix: " +
                                    opencvMatrix(3, 3, {1000, 0, 500, 0, 1000, 400, 0, 0, 1}) +
                                    "R: " + opencvMatrix(3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1}) +
                                    "T: " + opencvMatrix(3, 1, {0, 0, 0}));
  try {
    readRigJarvis(dir.path());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "intrinsicMatrix");
  }
}

}  // namespace
}  // namespace mvreid
