// mvreid project / triangulate: the rig's geometry on points given as JSON.

#include "calibration/calibration_io.hpp"
#include "cli/command.hpp"
#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"
#include "util/json_file.hpp"

namespace mvreid::cli {
namespace {

struct GeometryOptions {
  std::string calibration, points, weights, output;
};

void runProject(const GeometryOptions& o) {
  const Rig rig = readRig(o.calibration);
  const Json j = readJsonFile(o.points);
  JsonReader r(o.points);
  const Json& pts = r.require(j, "points");
  if (!pts.is_array()) r.fail("points", "expected an array of [X, Y, Z]");
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Json& p = pts[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      r.fail("points[" + std::to_string(i) + "]", "expected [X, Y, Z] in metres");
    points.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!points.back().allFinite()) r.fail("points[" + std::to_string(i) + "]", "not finite");
  }
  Json out;
  out["cameras"] = Json::object();
  for (const auto& cam : rig.cameras) {
    Json list = Json::array();
    for (const auto& X : points) {
      const auto px = projectPoint(cam, X);
      list.push_back(px ? Json{px->x(), px->y()} : Json(nullptr));
    }
    out["cameras"][cam.id] = list;
  }
  emitJson(out, o.output);
}

void runTriangulate(const GeometryOptions& o) {
  const Rig rig = readRig(o.calibration);
  const Json j = readJsonFile(o.points);
  JsonReader r(o.points);
  const Json& cams = r.require(j, "cameras");
  if (!cams.is_object()) r.fail("cameras", "expected an object of camera id -> [[x, y] or null, ...]");
  Json weights = Json::object();
  if (!o.weights.empty()) weights = readJsonFile(o.weights).value("cameras", Json::object());
  std::size_t count = 0;
  bool first = true;
  for (const auto& [id, list] : cams.items()) {
    if (!rig.indexOf(id)) r.fail("cameras." + id, "camera not in the calibration " + o.calibration);
    if (!list.is_array()) r.fail("cameras." + id, "expected an array");
    if (!first && list.size() != count) r.fail("cameras." + id, "has " + std::to_string(list.size()) + " points, others " + std::to_string(count));
    count = list.size();
    first = false;
  }
  Json points = Json::array(), errors = Json::array(), failures = Json::array();
  TriangulationOptions topt;
  topt.weighted = !o.weights.empty();
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<Observation> obs;
    std::vector<std::string> obsIds;
    for (const auto& [id, list] : cams.items()) {
      const Json& p = list[i];
      if (p.is_null()) continue;
      const std::string field = "cameras." + id + "[" + std::to_string(i) + "]";
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) r.fail(field, "expected [x, y] or null");
      Observation ob;
      ob.camera = *rig.indexOf(id);
      ob.pixel = {p[0].get<double>(), p[1].get<double>()};
      if (topt.weighted) {
        const Json& w = weights.value(id, Json::array());
        ob.weight = i < w.size() && w[i].is_number() ? w[i].get<double>() : 1.0;
      }
      obs.push_back(ob);
      obsIds.push_back(id);
    }
    const TriangulatedPoint tp = triangulate(rig, obs, topt);
    Json err = Json::object();
    if (tp) {
      points.push_back({tp.point->x(), tp.point->y(), tp.point->z()});
      for (std::size_t k = 0; k < obs.size(); ++k) err[obsIds[k]] = tp.reprojectionErrorPx[k];
      failures.push_back(nullptr);
    } else {
      points.push_back(nullptr);
      failures.push_back(tp.failure);
    }
    errors.push_back(err);
  }
  emitJson({{"points", points}, {"reprojection_error_px", errors}, {"failures", failures}}, o.output);
}

void setupGeometry(CLI::App& app) {
  auto po = std::make_shared<GeometryOptions>();
  auto* project = app.add_subcommand("project", "Project 3D points (metres) into every camera (pixels, distortion applied)");
  project->add_option("--calibration", po->calibration, "Calibration file (any supported format)")->required();
  project->add_option("--points3d", po->points, "JSON {\"points\": [[X,Y,Z], ...]}")->required();
  project->add_option("--output", po->output, "Output JSON (default stdout)");
  project->callback([po]() { runProject(*po); });

  auto to = std::make_shared<GeometryOptions>();
  auto* tri = app.add_subcommand("triangulate", "Triangulate points seen in two or more cameras (n-view algebraic method, §2.3)");
  tri->add_option("--calibration", to->calibration, "Calibration file (any supported format)")->required();
  tri->add_option("--points2d", to->points, "JSON {\"cameras\": {\"<id>\": [[x,y] or null, ...]}}")->required();
  tri->add_option("--weights", to->weights, "JSON {\"cameras\": {\"<id>\": [w, ...]}}: confidence-weighted variant");
  tri->add_option("--output", to->output, "Output JSON (default stdout)");
  tri->callback([to]() { runTriangulate(*to); });
}

}  // namespace
MVREID_CLI_COMMAND(setupGeometry);
}  // namespace mvreid::cli
