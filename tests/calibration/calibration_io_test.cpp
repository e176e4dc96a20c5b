#include "calibration/calibration_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <Eigen/Dense>
#include <matio.h>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

using namespace mvreid;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

void expectSameRig(const Rig& a, const Rig& b, double tol = 0.0) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    const Camera &x = a.cameras[i], &y = b.cameras[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    EXPECT_LE((x.K - y.K).cwiseAbs().maxCoeff(), tol);
    EXPECT_LE((x.R - y.R).cwiseAbs().maxCoeff(), tol);
    EXPECT_LE((x.t - y.t).cwiseAbs().maxCoeff(), tol);
    ASSERT_EQ(x.distortion.size(), y.distortion.size());
    for (std::size_t k = 0; k < x.distortion.size(); ++k) EXPECT_LE(std::abs(x.distortion[k] - y.distortion[k]), tol);
  }
}

// Least-squares point nearest to all optical axes, and each axis' distance to it.
std::pair<Eigen::Vector3d, std::vector<double>> axesMeetingPoint(const Rig& rig) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& c : rig.cameras) {
    const Eigen::Vector3d d = c.opticalAxis();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    A += P;
    b += P * c.centre();
  }
  const Eigen::Vector3d X = A.ldlt().solve(b);
  std::vector<double> dist;
  for (const auto& c : rig.cameras) {
    const Eigen::Vector3d v = X - c.centre();
    dist.push_back((v - v.dot(c.opticalAxis()) * c.opticalAxis()).norm());
    EXPECT_GT(v.dot(c.opticalAxis()), 0.5) << "camera " << c.id << " looks away from the capture volume";
  }
  return {X, dist};
}

// The point projects inside every camera's image.
void expectInsideEveryImage(const Rig& rig, const Eigen::Vector3d& X) {
  for (const auto& c : rig.cameras) {
    const auto px = projectPoint(c, X);
    ASSERT_TRUE(px) << c.id;
    EXPECT_GT(px->x(), 0) << c.id;
    EXPECT_LT(px->x(), c.width) << c.id;
    EXPECT_GT(px->y(), 0) << c.id;
    EXPECT_LT(px->y(), c.height) << c.id;
  }
}


// actorsGT.mat of the Campus set: actor3D{actor}{frame} 14x3 metres, actor2D{actor}{frame}{camera} 14x2 px.
struct CampusTruth {
  struct Pose {
    Eigen::Matrix<double, 14, 3> X;
    std::array<Eigen::Matrix<double, 14, 2>, 3> x;
    std::array<bool, 3> integerValued{};
  };
  std::vector<Pose> poses;
};

double matValue(const matvar_t* v, std::size_t i) {
  switch (v->class_type) {
    case MAT_C_DOUBLE: return static_cast<const double*>(v->data)[i];
    case MAT_C_SINGLE: return static_cast<const float*>(v->data)[i];
    case MAT_C_UINT8: return static_cast<const uint8_t*>(v->data)[i];
    case MAT_C_INT8: return static_cast<const int8_t*>(v->data)[i];
    case MAT_C_UINT16: return static_cast<const uint16_t*>(v->data)[i];
    case MAT_C_INT16: return static_cast<const int16_t*>(v->data)[i];
    case MAT_C_INT32: return static_cast<const int32_t*>(v->data)[i];
    default: throw std::runtime_error("unexpected class in actorsGT.mat");
  }
}

CampusTruth readCampusTruth(const fs::path& path) {
  CampusTruth truth;
  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!mat) throw std::runtime_error("cannot open " + path.string());
  matvar_t* a3 = Mat_VarRead(mat, "actor3D");
  matvar_t* a2 = Mat_VarRead(mat, "actor2D");
  if (!a3 || !a2) throw std::runtime_error("actor3D/actor2D missing");
  const std::size_t actors = a3->dims[0] * a3->dims[1];
  for (std::size_t a = 0; a < actors; ++a) {
    matvar_t* frames3 = Mat_VarGetCell(a3, static_cast<int>(a));
    matvar_t* frames2 = Mat_VarGetCell(a2, static_cast<int>(a));
    const std::size_t frames = frames3->dims[0] * frames3->dims[1];
    for (std::size_t f = 0; f < frames; ++f) {
      matvar_t* X = Mat_VarGetCell(frames3, static_cast<int>(f));
      if (!X || X->dims[0] != 14 || X->dims[1] != 3) continue;  // actor absent in this frame
      CampusTruth::Pose pose;
      for (int j = 0; j < 14; ++j)
        for (int k = 0; k < 3; ++k) pose.X(j, k) = matValue(X, j + 14 * k);
      matvar_t* cams = Mat_VarGetCell(frames2, static_cast<int>(f));
      for (int c = 0; c < 3; ++c) {
        matvar_t* x = Mat_VarGetCell(cams, c);
        pose.integerValued[c] = x->class_type != MAT_C_DOUBLE && x->class_type != MAT_C_SINGLE;
        for (int j = 0; j < 14; ++j)
          for (int k = 0; k < 2; ++k) pose.x[c](j, k) = matValue(x, j + 14 * k);
      }
      truth.poses.push_back(pose);
    }
  }
  Mat_VarFree(a3);
  Mat_VarFree(a2);
  Mat_Close(mat);
  return truth;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

TEST(CampusCalibration, ProjectingGroundTruth3DLandsOn2D) {
  MVREID_SHARED_FILE(calib, "data/campus/calibration_campus.json");
  MVREID_SHARED_FILE(gt, "data/campus/actorsGT.mat");
  const Rig rig = readRig(calib);
  EXPECT_EQ(rig.source.format, "campus");
  ASSERT_EQ(rig.ids(), (std::vector<std::string>{"0", "1", "2"}));
  const CampusTruth truth = readCampusTruth(gt);
  ASSERT_FALSE(truth.poses.empty());
  std::array<std::vector<double>, 3> errors;
  for (const auto& pose : truth.poses)
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < 14; ++j) {
        const auto px = projectPoint(rig.cameras[c], pose.X.row(j).transpose());
        ASSERT_TRUE(px);
        errors[c].push_back((*px - pose.x[c].row(j).transpose()).norm());
      }
  for (int c = 0; c < 3; ++c) {
    bool integer = truth.poses.front().integerValued[c];
    // Where the file stores exact projections (camera 2, doubles) the median error is sub-0.1 px;
    // cameras 0 and 1 hold whole-pixel hand clicks (integer arrays) from which the 3D was made,
    // so about a pixel remains there.
    if (!integer) {
      EXPECT_LT(median(errors[c]), 0.1) << "camera " << c;
    } else {
      EXPECT_LT(median(errors[c]), 1.5) << "camera " << c;
    }
  }
}

TEST(CampusCalibration, TriangulatingGroundTruth2DRecovers3D) {
  MVREID_SHARED_FILE(calib, "data/campus/calibration_campus.json");
  MVREID_SHARED_FILE(gt, "data/campus/actorsGT.mat");
  const Rig rig = readRig(calib);
  const CampusTruth truth = readCampusTruth(gt);
  std::vector<double> errs;
  for (const auto& pose : truth.poses)
    for (int j = 0; j < 14; ++j) {
      std::vector<Observation> obs;
      for (std::size_t c = 0; c < 3; ++c) obs.push_back({c, pose.x[c].row(j).transpose(), 1.0});
      const auto p = triangulate(rig, obs);
      ASSERT_TRUE(p) << p.failure;
      errs.push_back((*p.point - pose.X.row(j).transpose()).norm());
    }
  EXPECT_LT(median(errs), 0.01);
}

TEST(PanopticCalibration, CamerasLookIntoTheDomeAtMetreScale) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  const Rig all = readRig(calib);
  EXPECT_EQ(all.cameras.size(), 31u);
  EXPECT_EQ(all.source.units, "centimetres");
  CalibrationReadOptions opt;
  opt.cameras = {"00_03", "00_06", "00_12", "00_13", "00_23"};
  const Rig rig = readRig(calib, opt);
  ASSERT_EQ(rig.ids(), opt.cameras);
  for (const auto& c : rig.cameras) {
    EXPECT_EQ(c.width, 1920);
    EXPECT_EQ(c.height, 1080);
    // The Panoptic dome has a radius of about 2.5-3.5 m around the capture volume.
    EXPECT_GT(c.centre().norm(), 1.5);
    EXPECT_LT(c.centre().norm(), 6.0);
  }
  const auto [X, dist] = axesMeetingPoint(rig);
  for (double d : dist) EXPECT_LT(d, 1.0);
  expectInsideEveryImage(rig, X);
}

TEST(QualisysCalibration, CamerasLookIntoTheCaptureVolume) {
  for (const char* name : {"single-person", "multi-person"}) {
    MVREID_SHARED_FILE(calib, std::string("data/pose2sim-demo/") + name + "/calibration/Calib.qca.txt");
    const Rig rig = readRig(calib);
    EXPECT_EQ(rig.source.format, "qualisys");
    ASSERT_EQ(rig.ids(), (std::vector<std::string>{"cam01", "cam02", "cam03", "cam04"}));
    for (const auto& c : rig.cameras) {
      EXPECT_EQ(c.width, 1088);
      EXPECT_EQ(c.height, 1920);
      EXPECT_GT(c.centre().norm(), 1.0);
      EXPECT_LT(c.centre().norm(), 10.0);
      // Portrait cameras stand upright: the image's down direction points down in the world (z up).
      EXPECT_LT(c.R.row(1).z(), -0.5) << c.id;
    }
    const auto [X, dist] = axesMeetingPoint(rig);
    for (double d : dist) EXPECT_LT(d, 0.5);
    expectInsideEveryImage(rig, X);
  }
}

TEST(CalibrationRoundTrip, OwnJsonIsExactForEveryRealFormat) {
  test::TempDir tmp;
  for (const char* rel : {"data/panoptic-demo/camera_parameters.json", "data/campus/calibration_campus.json",
                          "data/pose2sim-demo/single-person/calibration/Calib.qca.txt"}) {
    MVREID_SHARED_FILE(calib, rel);
    for (WorldFrame world : {WorldFrame::Source, WorldFrame::FirstCamera}) {
      CalibrationReadOptions opt;
      opt.world = world;
      const Rig rig = readRig(calib, opt);
      writeRigJson(rig, tmp / "cal.json");
      const Rig back = readRig(tmp / "cal.json");
      expectSameRig(rig, back, 0.0);
      EXPECT_EQ(back.world, world);
      EXPECT_EQ(back.source.format, rig.source.format);
      // OpenCV YAML keeps about 16 significant digits.
      writeRigOpenCv(rig, tmp / "cal.yaml");
      expectSameRig(rig, readRig(tmp / "cal.yaml"), 1e-12);
    }
  }
}

TEST(CalibrationWorldFrame, FirstCameraIsIdentityAndProjectionsAreUnchanged) {
  MVREID_SHARED_FILE(calib, "data/panoptic-demo/camera_parameters.json");
  CalibrationReadOptions opt;
  opt.cameras = {"00_03", "00_06", "00_12"};
  const Rig source = readRig(calib, opt);
  opt.world = WorldFrame::FirstCamera;
  const Rig local = readRig(calib, opt);
  EXPECT_LT((local.cameras[0].R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(local.cameras[0].t.norm(), 1e-12);
  const Eigen::Vector3d X(0.2, -0.9, 0.4);
  const Eigen::Vector3d Xlocal = source.cameras[0].R * X + source.cameras[0].t;
  // Panoptic's rotations are orthonormal to about 1e-10 only, so composing them moves pixels by ~1e-8.
  for (std::size_t i = 0; i < source.cameras.size(); ++i)
    EXPECT_LT((*projectPoint(source.cameras[i], X) - *projectPoint(local.cameras[i], Xlocal)).norm(), 1e-6);
}

TEST(OpenPTrackCalibration, PosesAreInvertedAndCheckedAgainstInversePoses) {
  test::TempDir tmp;
  // Camera at (1, 2, 3) in the world, rotated 90 degrees about z.
  const double s = std::sqrt(0.5);
  writeText(tmp / "camera_poses.yaml",
            "%YAML:1.0\n"
            "poses:\n"
            "  kinect_a:\n"
            "    translation: {x: 1.0, y: 2.0, z: 3.0}\n"
            "    rotation: {x: 0.0, y: 0.0, z: " + std::to_string(s) + ", w: " + std::to_string(s) + "}\n"
            "intrinsics:\n"
            "  kinect_a:\n"
            "    image_width: 640\n"
            "    image_height: 480\n"
            "    camera_matrix: {rows: 3, cols: 3, data: [525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0]}\n"
            "    distortion_coefficients: {rows: 1, cols: 5, data: [0.1, -0.2, 0.0, 0.0, 0.0]}\n");
  const Rig rig = readRig(tmp / "camera_poses.yaml");
  EXPECT_EQ(rig.source.format, "openptrack");
  ASSERT_EQ(rig.cameras.size(), 1u);
  const Camera& c = rig.cameras[0];
  EXPECT_LT((c.centre() - Eigen::Vector3d(1, 2, 3)).norm(), 1e-5);
  // The camera's x axis is the world's y axis after a 90 degree turn about z.
  EXPECT_LT((c.R.row(0).transpose() - Eigen::Vector3d(0, 1, 0)).norm(), 1e-5);
  EXPECT_EQ(c.width, 640);
  EXPECT_DOUBLE_EQ(c.K(0, 0), 525.0);
  EXPECT_DOUBLE_EQ(c.distortion[1], -0.2);

  writeText(tmp / "bad.yaml",
            "%YAML:1.0\n"
            "poses:\n"
            "  kinect_a:\n"
            "    translation: {x: 1.0, y: 2.0, z: 3.0}\n"
            "    rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n"
            "inverse_poses:\n"
            "  kinect_a:\n"
            "    translation: {x: 1.0, y: 2.0, z: 3.0}\n"
            "    rotation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n"
            "intrinsics:\n"
            "  kinect_a:\n"
            "    image_width: 640\n"
            "    image_height: 480\n"
            "    camera_matrix: {rows: 3, cols: 3, data: [525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0]}\n");
  const std::string msg = test::errorText([&] { readRig(tmp / "bad.yaml", CalibrationReadOptions{CalibrationFormat::OpenPTrack, WorldFrame::Source, {}}); });
  EXPECT_NE(msg.find("camera \"kinect_a\": inverse_poses: is not the inverse of poses"), std::string::npos) << msg;
}

TEST(CalibrationErrors, NameFileCameraAndField) {
  test::TempDir tmp;
  auto camera = [](const std::string& id, const std::string& K, const std::string& R, const std::string& t) {
    return "{\"id\": \"" + id + "\", \"width\": 640, \"height\": 480, \"K\": " + K + ", \"distortion\": [0,0,0,0,0], \"R\": " + R +
           ", \"t\": " + t + "}";
  };
  const std::string K = "[[500,0,320],[0,500,240],[0,0,1]]", I = "[[1,0,0],[0,1,0],[0,0,1]]";
  auto own = [&](const std::string& cams) {
    return "{\"schema\": \"mvreid.calibration\", \"version\": 1, \"cameras\": [" + cams + "]}";
  };
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"missing_field.json", own("{\"id\": \"a\", \"width\": 640, \"height\": 480, \"R\": " + I + ", \"t\": [0,0,0]}"),
       "camera \"a\": K: missing"},
      {"wrong_shape.json", own(camera("a", "[[500,0,320],[0,500,240]]", I, "[0,0,0]")), "camera \"a\": K: expected a 3x3 matrix"},
      {"not_rotation.json", own(camera("cam2", K, "[[1,0,0],[0,1,0],[0,0,-1]]", "[0,0,0]")),
       "camera \"cam2\": R: is not a rotation (det = -1.00"},
      {"nan.json", own(camera("a", K, I, "[0,\"NaN\",0]")), "camera \"a\": t: expected numbers"},
      {"negative_focal.json", own(camera("a", "[[-500,0,320],[0,500,240],[0,0,1]]", I, "[0,0,0]")),
       "camera \"a\": K: focal lengths must be positive"},
      {"duplicate.json", own(camera("a", K, I, "[0,0,0]") + "," + camera("a", K, I, "[1,0,0]")), "camera \"a\": id: appears twice"},
      {"kilometres.json", own(camera("a", K, I, "[0,0,5000]")), "camera \"a\": t: puts the camera 5000 m from the origin"},
      {"schema.json", "{\"schema\": \"other\", \"version\": 1, \"cameras\": []}", "schema: expected \"mvreid.calibration\""},
      {"truncated.json", own(camera("a", K, I, "[0,0,0]")).substr(0, 60), "not valid JSON at line 1"},
  };
  for (const auto& c : cases) {
    writeText(tmp / c.name, c.text);
    const std::string msg = test::errorText([&] { readRig(tmp / c.name, CalibrationReadOptions{CalibrationFormat::Json, WorldFrame::Source, {}}); });
    EXPECT_NE(msg.find((tmp / c.name).string()), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
  }
  // An unknown camera name asked for.
  writeText(tmp / "ok.json", own(camera("a", K, I, "[0,0,0]")));
  CalibrationReadOptions opt;
  opt.cameras = {"zz"};
  const std::string msg = test::errorText([&] { readRig(tmp / "ok.json", opt); });
  EXPECT_NE(msg.find("camera \"zz\": not in the calibration (it has a)"), std::string::npos) << msg;
}

TEST(CalibrationErrors, QualisysAndPanopticMalformed) {
  test::TempDir tmp;
  writeText(tmp / "trunc.qca.txt",
            "<?xml version='1.0'?>\n<calibration>\n <cameras>\n  <camera serial=\"cam01\">\n"
            "   <transform r11=\"1\" r12=\"0\" r13=\"0\" r21=\"0\" r22=\"1\" r23=\"0\" r31=\"0\" r32=\"0\" r33=\"1\" x=\"0\" y=\"0\" z=\"0\"/>\n");
  std::string msg = test::errorText([&] { readRig(tmp / "trunc.qca.txt"); });
  EXPECT_NE(msg.find("never closed"), std::string::npos) << msg;
  writeText(tmp / "nofocal.qca.txt",
            "<calibration><cameras><camera serial=\"cam01\"><fov_video left=\"0\" right=\"99\" top=\"0\" bottom=\"49\"/>"
            "<transform r11=\"1\" r12=\"0\" r13=\"0\" r21=\"0\" r22=\"1\" r23=\"0\" r31=\"0\" r32=\"0\" r33=\"1\" x=\"0\" y=\"0\" z=\"0\"/>"
            "<intrinsic centerPointU=\"64\" centerPointV=\"64\" focalLengthV=\"6400\"/></camera></cameras></calibration>");
  msg = test::errorText([&] { readRig(tmp / "nofocal.qca.txt"); });
  EXPECT_NE(msg.find("camera \"cam01\": intrinsic.focalLengthU: missing"), std::string::npos) << msg;
  writeText(tmp / "pan.json", "{\"calibDataSource\": \"x\", \"cameras\": [{\"name\": \"00_01\", \"resolution\": [1920, 1080], "
                              "\"K\": [[1,0,0],[0,1,0],[0,0,1]], \"distCoef\": [0,0,0,0,0], \"R\": [[1,0,0],[0,1,0]], \"t\": [[0],[0],[0]]}]}");
  msg = test::errorText([&] { readRig(tmp / "pan.json"); });
  EXPECT_NE(msg.find("camera \"00_01\": R: expected a 3x3 matrix"), std::string::npos) << msg;
  msg = test::errorText([&] { readRig(tmp / "does-not-exist.json"); });
  EXPECT_NE(msg.find("does-not-exist.json: not found"), std::string::npos) << msg;
}
