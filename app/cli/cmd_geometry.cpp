// mvreid project / triangulate: the rig's geometry on points given as JSON.

#include <cmath>

#include "calibration/calibration_io.hpp"
#include "cli/command.hpp"
#include "geometry/point_files.hpp"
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
  const std::vector<Eigen::Vector3d> points = points3dFromJson(readJsonFile(o.points), o.points);
  Json out;
  out["cameras"] = Json::object();
  for (const auto& cam : rig.cameras) {
    Json list = Json::array();
    for (const auto& X : points) {
      const auto px = projectPoint(cam, X);
      list.push_back(px && px->allFinite() ? Json{px->x(), px->y()} : Json(nullptr));
    }
    out["cameras"][cam.id] = list;
  }
  emitJson(out, o.output);
}

void runTriangulate(const GeometryOptions& o) {
  const Rig rig = readRig(o.calibration);
  PixelTracks tracks = points2dFromJson(readJsonFile(o.points), o.points, rig);
  TriangulationOptions topt;
  topt.weighted = !o.weights.empty();
  if (topt.weighted) weightsFromJson(readJsonFile(o.weights), o.weights, tracks);
  Json points = Json::array(), errors = Json::array(), failures = Json::array();
  for (std::size_t i = 0; i < tracks.points(); ++i) {
    std::vector<Observation> obs;
    std::vector<std::string> obsIds;
    for (std::size_t c = 0; c < tracks.cameras.size(); ++c) {
      if (!tracks.pixels[c][i]) continue;
      Observation ob;
      ob.camera = *rig.indexOf(tracks.cameras[c]);
      ob.pixel = *tracks.pixels[c][i];
      if (topt.weighted) ob.weight = tracks.weights[c][i];
      obs.push_back(ob);
      obsIds.push_back(tracks.cameras[c]);
    }
    TriangulatedPoint tp = triangulate(rig, obs, topt);
    for (double e : tp.reprojectionErrorPx)
      if (tp && !std::isfinite(e)) tp = TriangulatedPoint{std::nullopt, "the reprojection error is not finite", {}};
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
  project->add_option("--output", po->output, "Output JSON (default stdout)")->check(outputFile());
  project->callback([po]() { runProject(*po); });

  auto to = std::make_shared<GeometryOptions>();
  auto* tri = app.add_subcommand("triangulate", "Triangulate points seen in two or more cameras (n-view algebraic method, §2.3)");
  tri->add_option("--calibration", to->calibration, "Calibration file (any supported format)")->required();
  tri->add_option("--points2d", to->points, "JSON {\"cameras\": {\"<id>\": [[x,y] or null, ...]}}")->required();
  tri->add_option("--weights", to->weights, "JSON {\"cameras\": {\"<id>\": [w, ...]}}: confidence-weighted variant");
  tri->add_option("--output", to->output, "Output JSON (default stdout)")->check(outputFile());
  tri->callback([to]() { runTriangulate(*to); });
}

}  // namespace
MVREID_CLI_COMMAND(setupGeometry);
}  // namespace mvreid::cli
