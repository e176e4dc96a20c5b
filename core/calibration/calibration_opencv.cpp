// OpenCV FileStorage YAML calibrations, OpenPTrack camera poses, EasyMocap's intri/extri pair and
// JARVIS' per-camera files (all FileStorage YAML).

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "calibration/calibration_io.hpp"
#include "geometry/rotation.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/nesting.hpp"

namespace mvreid {
namespace fs = std::filesystem;

namespace {

std::string cameraItem(const std::string& id) { return "camera \"" + id + "\""; }

// OpenCV's message without its source location: "<file>(line): what" -> "line N: what".
std::string openCvReason(const cv::Exception& e) {
  // The YAML parser puts "<file>(line): reason" into the function field.
  std::string why = e.func.find("): ") != std::string::npos ? e.func : e.err;
  while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
  const auto open = why.rfind('('), close = why.rfind("): ");
  if (open != std::string::npos && close != std::string::npos && close > open)
    return "line " + why.substr(open + 1, close - open - 1) + ": " + why.substr(close + 3);
  return why;
}

cv::FileStorage openStorage(const fs::path& path) {
  // Read through the bounded reader (a FIFO or /dev/zero cannot grow without end), parsed from memory.
  const std::string text = readFileBytes(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path.string(), "", "", "is empty");
  // OpenCV's parser dereferences null on some text cut by a NUL byte and recurses once per level
  // of nesting (fuzz findings: a stack overflow on JSON 10^5 deep); YAML is bounded text.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw Error(path.string(), "", "", "holds a NUL byte at offset " + std::to_string(nul) + ": not a YAML text file");
  checkYamlText(text, path.string());
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw Error(path.string(), "", "", "cannot open as YAML");
    return fs;
  } catch (const cv::Exception& e) {
    throw Error(path.string(), "", "", "not valid YAML: " + openCvReason(e));
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // The parser lets standard exceptions out on some broken files (a fuzz finding:
    // std::length_error from a shuffled OpenPTrack file).
    throw Error(path.string(), "", "", std::string("not valid YAML (the parser failed: ") + e.what() + ")");
  }
}

constexpr double kIntMax = 2147483647.0;
// Calibration matrices are at most 3x3, distortion at most 14 coefficients; a bound well above both.
constexpr int kMaxMatrixSide = 64;

// Whether a number read as double is a whole number in [lo, hi]: checked before converting to
// int, where a value out of range would be undefined behaviour (a fuzz finding: 1.8e308).
bool isWholeIn(double v, double lo, double hi) { return v >= lo && v <= hi && v == std::floor(v); }

// A matrix node: !!opencv-matrix, a ROS-style {rows, cols, data} map, or a plain sequence.
cv::Mat readMatrix(const cv::FileNode& node, const std::string& file, const std::string& item, const std::string& field,
                   int rows, int cols) {
  if (node.empty() || node.isNone()) throw Error(file, item, field, "missing");
  cv::Mat m;
  try {
    if (node.isMap() && !node["data"].empty() && node["dt"].empty()) {
      std::vector<double> data;
      node["data"] >> data;
      const double r = node["rows"].real(), c = node["cols"].real();
      if (!isWholeIn(r, 1, kIntMax) || !isWholeIn(c, 1, kIntMax) || r * c != static_cast<double>(data.size()))
        throw Error(file, item, field, "rows x cols does not match the data length");
      m = cv::Mat(data, true).reshape(1, static_cast<int>(r));
    } else if (node.isSeq()) {
      std::vector<double> data;
      node >> data;
      m = cv::Mat(data, true).reshape(1, 1);
    } else {
      // OpenCV allocates rows x cols before it reads the data, so a hostile size is refused first.
      if (node.isMap()) {
        if (!node["sizes"].empty()) throw Error(file, item, field, "an n-dimensional matrix is not a calibration matrix");
        for (const char* side : {"rows", "cols"}) {
          const cv::FileNode n = node[side];
          if (!n.isInt() || !isWholeIn(n.real(), 1, kMaxMatrixSide))
            throw Error(file, item, field,
                        std::string(side) + " must be a whole number from 1 to " + std::to_string(kMaxMatrixSide));
        }
      }
      node >> m;
    }
  } catch (const cv::Exception& e) {
    // A failed internal check says nothing a user can act on; the node is what is wrong.
    if (e.code == cv::Error::StsAssert) throw Error(file, item, field, "not a matrix (rows, cols, dt or data missing or unreadable)");
    throw Error(file, item, field, "not a matrix: " + openCvReason(e));
  }
  if (m.empty()) throw Error(file, item, field, "not a matrix");
  m.convertTo(m, CV_64F);
  if (rows > 0) {
    const bool exact = m.rows == rows && m.cols == cols;
    const bool flat = static_cast<int>(m.total()) == rows * cols && (m.rows == 1 || m.cols == 1);
    if (!exact && !flat)
      throw Error(file, item, field, "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix, got " +
                                         std::to_string(m.rows) + "x" + std::to_string(m.cols));
    m = m.reshape(1, rows).clone();
  }
  for (auto it = m.begin<double>(); it != m.end<double>(); ++it)
    if (!std::isfinite(*it)) throw Error(file, item, field, "holds a value that is not finite");
  return m;
}

Eigen::Matrix3d toEigen3(const cv::Mat& m) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = m.at<double>(r, c);
  return M;
}

int readInt(const cv::FileNode& node, const std::string& file, const std::string& item, const std::string& field) {
  if (node.empty() || node.isNone()) throw Error(file, item, field, "missing");
  if (!node.isInt() && !node.isReal()) throw Error(file, item, field, "expected a number");
  const double v = node.real();
  if (!isWholeIn(v, -kIntMax - 1, kIntMax)) throw Error(file, item, field, "expected an integer");
  return static_cast<int>(v);
}

double readReal(const cv::FileNode& node, const std::string& file, const std::string& item, const std::string& field) {
  if (node.empty() || node.isNone()) throw Error(file, item, field, "missing");
  if (!node.isInt() && !node.isReal()) throw Error(file, item, field, "expected a number");
  const double v = node.real();
  if (!std::isfinite(v)) throw Error(file, item, field, "not finite");
  return v;
}

std::string readString(const cv::FileNode& node) {
  if (node.isString()) return node.string();
  if (node.isInt()) return std::to_string(static_cast<int>(node.real()));
  return {};
}

void readIntrinsics(const cv::FileNode& node, Camera& cam, const std::string& file) {
  const std::string item = cameraItem(cam.id);
  cam.width = readInt(node["image_width"], file, item, "image_width");
  cam.height = readInt(node["image_height"], file, item, "image_height");
  cam.K = toEigen3(readMatrix(node["camera_matrix"], file, item, "camera_matrix", 3, 3));
  const cv::FileNode d = node["distortion_coefficients"];
  if (!d.empty() && !d.isNone()) {
    cv::Mat dm = readMatrix(d, file, item, "distortion_coefficients", 0, 0);
    cam.distortion.assign(dm.begin<double>(), dm.end<double>());
  }
}

Camera readOpenCvCamera(const cv::FileNode& node, const std::string& id, const std::string& file) {
  Camera cam;
  cam.id = id;
  const std::string item = cameraItem(id);
  readIntrinsics(node, cam, file);
  if (!node["R"].empty()) {
    cam.R = toEigen3(readMatrix(node["R"], file, item, "R", 3, 3));
  } else if (!node["rvec"].empty()) {
    const cv::Mat r = readMatrix(node["rvec"], file, item, "rvec", 3, 1);
    cam.R = rotationFromRodrigues({r.at<double>(0), r.at<double>(1), r.at<double>(2)});
  } else {
    throw Error(file, item, "R", "missing (neither R nor rvec given)");
  }
  const cv::FileNode tn = !node["t"].empty() ? node["t"] : node["tvec"];
  const cv::Mat t = readMatrix(tn, file, item, node["t"].empty() ? "tvec" : "t", 3, 1);
  cam.t = {t.at<double>(0), t.at<double>(1), t.at<double>(2)};
  return cam;
}

}  // namespace

Rig readRigOpenCv(const fs::path& path) {
  cv::FileStorage storage = openStorage(path);
  const std::string file = path.string();
  Rig rig;
  try {
    const cv::FileNode cams = storage["cameras"];
    if (!cams.empty() && cams.isSeq()) {
      for (int i = 0; i < static_cast<int>(cams.size()); ++i) {
        const cv::FileNode c = cams[i];
        const std::string id = readString(c["name"]);
        if (id.empty()) throw Error(file, "camera " + std::to_string(i), "name", "missing");
        rig.cameras.push_back(readOpenCvCamera(c, id, file));
      }
    } else if (!storage["camera_matrix"].empty()) {
      // A single-camera calibration as OpenCV's calibration sample writes it; without
      // extrinsics the camera is the world.
      const cv::FileNode root = storage.root();
      std::string id = readString(root["name"]);
      if (id.empty()) id = path.stem().string();
      if (root["R"].empty() && root["rvec"].empty()) {
        Camera cam;
        cam.id = id;
        readIntrinsics(root, cam, file);
        rig.cameras.push_back(cam);
      } else {
        rig.cameras.push_back(readOpenCvCamera(root, id, file));
      }
    } else {
      throw Error(file, "", "cameras", "missing (expected a sequence of cameras or a camera_matrix)");
    }
  } catch (const cv::Exception& e) {
    throw Error(file, "", "", "unreadable: " + openCvReason(e));
  }
  rig.source = {"opencv", "world-to-camera R, t (x_cam = R X + t)", "metres", file};
  validateRig(rig, file);
  return rig;
}

std::string rigOpenCvText(const Rig& rig) {
  cv::FileStorage out(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  out << "cameras" << "[";
  for (const auto& c : rig.cameras) {
    cv::Mat K(3, 3, CV_64F), R(3, 3, CV_64F), t(3, 1, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        K.at<double>(r, k) = c.K(r, k);
        R.at<double>(r, k) = c.R(r, k);
      }
      t.at<double>(r) = c.t(r);
    }
    out << "{" << "name" << c.id << "image_width" << c.width << "image_height" << c.height << "camera_matrix" << K;
    if (!c.distortion.empty()) out << "distortion_coefficients" << cv::Mat(c.distortion, true).reshape(1, 1);
    out << "R" << R << "t" << t << "}";
  }
  out << "]";
  return out.releaseAndGetString();
}

void writeRigOpenCv(const Rig& rig, const fs::path& path) {
  validateRig(rig, path.string());  // never write what the readers would refuse
  writeFileAtomic(path, rigOpenCvText(rig));
}

Rig readRigOpenPTrack(const fs::path& path) {
  cv::FileStorage storage = openStorage(path);
  const std::string file = path.string();
  Rig rig;
  try {
    const cv::FileNode poses = storage["poses"];
    const cv::FileNode inverse = storage["inverse_poses"];
    const cv::FileNode intrinsics = storage["intrinsics"];
    if ((poses.empty() || !poses.isMap()) && (inverse.empty() || !inverse.isMap()))
      throw Error(file, "", "poses", "missing (expected poses or inverse_poses of each camera)");
    const cv::FileNode names = !poses.empty() && poses.isMap() ? poses : inverse;
    for (auto it = names.begin(); it != names.end(); ++it) {
      const cv::FileNode node = *it;
      Camera cam;
      cam.id = node.name();
      const std::string item = cameraItem(cam.id);
      auto readPose = [&](const cv::FileNode& p, const std::string& what, Eigen::Matrix3d& R, Eigen::Vector3d& t) {
        const cv::FileNode tr = p["translation"], rot = p["rotation"];
        if (tr.empty()) throw Error(file, item, what + ".translation", "missing");
        if (rot.empty()) throw Error(file, item, what + ".rotation", "missing");
        t = {readReal(tr["x"], file, item, what + ".translation.x"), readReal(tr["y"], file, item, what + ".translation.y"),
             readReal(tr["z"], file, item, what + ".translation.z")};
        const Eigen::Vector4d q(readReal(rot["x"], file, item, what + ".rotation.x"),
                                readReal(rot["y"], file, item, what + ".rotation.y"),
                                readReal(rot["z"], file, item, what + ".rotation.z"),
                                readReal(rot["w"], file, item, what + ".rotation.w"));
        if (std::abs(q.norm() - 1.0) > 1e-3)
          throw Error(file, item, what + ".rotation", "quaternion is not unit length (norm " + std::to_string(q.norm()) + ")");
        R = rotationFromQuaternion(q, QuaternionOrder::XYZW);
      };
      Eigen::Matrix3d Rwc;
      Eigen::Vector3d twc;
      const cv::FileNode inv = !inverse.empty() && inverse.isMap() ? inverse[cam.id] : cv::FileNode();
      if (!poses.empty() && poses.isMap() && !poses[cam.id].empty()) {
        // poses: the camera's pose in the world (camera to world); invert it.
        Eigen::Matrix3d Rp;
        Eigen::Vector3d tp;
        readPose(poses[cam.id], "poses", Rp, tp);
        Rwc = Rp.transpose();
        twc = -Rp.transpose() * tp;
        if (!inv.empty()) {
          Eigen::Matrix3d Ri;
          Eigen::Vector3d ti;
          readPose(inv, "inverse_poses", Ri, ti);
          if ((Ri - Rwc).cwiseAbs().maxCoeff() > 1e-3 || (ti - twc).norm() > 1e-3)
            throw Error(file, item, "inverse_poses", "is not the inverse of poses");
        }
      } else {
        readPose(inv, "inverse_poses", Rwc, twc);
      }
      cam.R = Rwc;
      cam.t = twc;
      // Intrinsics: embedded under intrinsics/<id>, or a ROS camera_info YAML <id>.yaml beside the file.
      if (!intrinsics.empty() && !intrinsics[cam.id].empty()) {
        readIntrinsics(intrinsics[cam.id], cam, file);
      } else {
        const fs::path info = path.parent_path() / (cam.id + ".yaml");
        if (!fs::exists(info)) throw Error(file, item, "intrinsics", "missing (no intrinsics entry and no " + info.string() + ")");
        cv::FileStorage ci = openStorage(info);
        readIntrinsics(ci.root(), cam, info.string());
      }
      rig.cameras.push_back(cam);
    }
  } catch (const cv::Exception& e) {
    throw Error(file, "", "", "unreadable: " + openCvReason(e));
  }
  rig.source = {"openptrack", "camera pose in world (translation + quaternion x,y,z,w), inverted", "metres", file};
  validateRig(rig, file);
  return rig;
}

namespace {

void checkUnit(double metresPerUnit, const std::string& file) {
  if (!(metresPerUnit > 0) || !std::isfinite(metresPerUnit)) throw Error(file, "", "unit", "expected a positive unit");
}

}  // namespace

Rig readRigEasyMocap(const fs::path& path, double metresPerUnit) {
  std::error_code ec;
  const fs::path folder = fs::is_directory(path, ec) ? path : path.parent_path();
  const fs::path intriPath = folder / "intri.yml", extriPath = folder / "extri.yml";
  const std::string intriFile = intriPath.string(), extriFile = extriPath.string();
  checkUnit(metresPerUnit, intriFile);
  cv::FileStorage intri = openStorage(intriPath);
  cv::FileStorage extri = openStorage(extriPath);
  Rig rig;
  try {
    const cv::FileNode names = intri["names"];
    if (names.empty() || !names.isSeq()) throw Error(intriFile, "", "names", "missing (expected the list of cameras)");
    for (int i = 0; i < static_cast<int>(names.size()); ++i) {
      Camera cam;
      cam.id = readString(names[i]);
      if (cam.id.empty()) throw Error(intriFile, "camera " + std::to_string(i), "names", "expected a camera name");
      const std::string item = cameraItem(cam.id);
      cam.K = toEigen3(readMatrix(intri["K_" + cam.id], intriFile, item, "K_" + cam.id, 3, 3));
      const cv::FileNode d = intri["dist_" + cam.id];
      if (!d.empty() && !d.isNone()) {
        const cv::Mat dm = readMatrix(d, intriFile, item, "dist_" + cam.id, 0, 0);
        cam.distortion.assign(dm.begin<double>(), dm.end<double>());
      }
      if (!intri["H_" + cam.id].empty()) cam.height = readInt(intri["H_" + cam.id], intriFile, item, "H_" + cam.id);
      if (!intri["W_" + cam.id].empty()) cam.width = readInt(intri["W_" + cam.id], intriFile, item, "W_" + cam.id);
      if (!extri["Rot_" + cam.id].empty()) {
        cam.R = toEigen3(readMatrix(extri["Rot_" + cam.id], extriFile, item, "Rot_" + cam.id, 3, 3));
      } else {
        const cv::Mat r = readMatrix(extri["R_" + cam.id], extriFile, item, "R_" + cam.id, 3, 1);
        cam.R = rotationFromRodrigues({r.at<double>(0), r.at<double>(1), r.at<double>(2)});
      }
      const cv::Mat t = readMatrix(extri["T_" + cam.id], extriFile, item, "T_" + cam.id, 3, 1);
      cam.t = Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2)) * metresPerUnit;
      rig.cameras.push_back(std::move(cam));
    }
  } catch (const cv::Exception& e) {
    throw Error(intriFile, "", "", "unreadable: " + openCvReason(e));
  }
  rig.source = {"easymocap", "world-to-camera R (Rodrigues R_ or matrix Rot_), T", lengthUnitName(metresPerUnit), intriFile};
  validateRig(rig, intriFile);
  return rig;
}

Rig readRigJarvis(const fs::path& path, double metresPerUnit) {
  checkUnit(metresPerUnit, path.string());
  std::error_code ec;
  std::vector<fs::path> files;
  if (fs::is_directory(path, ec)) {
    for (const auto& e : fs::directory_iterator(path, ec)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  if (files.empty()) throw Error(path.string(), "", "", "no per-camera YAML files (<camera>.yaml)");
  Rig rig;
  for (const fs::path& f : files) {
    const std::string file = f.string();
    cv::FileStorage storage = openStorage(f);
    Camera cam;
    cam.id = f.stem().string();
    const std::string item = cameraItem(cam.id);
    try {
      // MATLAB's convention: K and R act on row vectors, so the file holds their transposes.
      const Eigen::Matrix3d Kt = toEigen3(readMatrix(storage["intrinsicMatrix"], file, item, "intrinsicMatrix", 3, 3));
      if ((Kt(0, 2) != 0 || Kt(1, 2) != 0) && Kt(2, 0) == 0 && Kt(2, 1) == 0)
        throw Error(file, item, "intrinsicMatrix",
                    "is not transposed (JARVIS stores K^T, with the principal point in the last row)");
      cam.K = Kt.transpose();
      const cv::FileNode d = storage["distortionCoefficients"];
      if (!d.empty() && !d.isNone()) {
        const cv::Mat dm = readMatrix(d, file, item, "distortionCoefficients", 0, 0);
        cam.distortion.assign(dm.begin<double>(), dm.end<double>());
      }
      cam.R = toEigen3(readMatrix(storage["R"], file, item, "R", 3, 3)).transpose();
      const cv::Mat t = readMatrix(storage["T"], file, item, "T", 3, 1);
      cam.t = Eigen::Vector3d(t.at<double>(0), t.at<double>(1), t.at<double>(2)) * metresPerUnit;
    } catch (const cv::Exception& e) {
      throw Error(file, item, "", "unreadable: " + openCvReason(e));
    }
    rig.cameras.push_back(std::move(cam));
  }
  rig.source = {"jarvis", "world-to-camera with K and R transposed (MATLAB row vectors)", lengthUnitName(metresPerUnit),
                path.string()};
  validateRig(rig, path.string());
  return rig;
}

}  // namespace mvreid
