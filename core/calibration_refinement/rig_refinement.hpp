#pragma once
// Refining a calibrated rig from the people in the scene: a bundle adjustment over the cameras
// and the people's 3D joints, from the 2D joints they were triangulated from, with a robust loss
// and the detector's confidences as weights (calibration_solvers.hpp: Ceres behind a plugin).
//
// The gauge: reprojections cannot tell the world's position, orientation and scale. One camera
// is held (the first, whose frame is the world as the method defines it, §2.1.1), a coordinate
// of another camera's translation is held during the solve, and the scale is then set back to
// the original calibration's (the mean distance of the cameras from the held one). With the
// dataset's world kept, the result is laid onto the original cameras by the similarity that
// fits them best (alignRigs), so that world, origin and scale stay the dataset's.
//
// The report says, per camera and per joint, how far the joints reproject from their
// observations before and after (each joint triangulated with the calibration measured, as
// fusion does), how far each camera moved, how many observations it had, and warns where a
// camera is barely constrained.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "calibration_refinement/calibration_solvers.hpp"
#include "calibration_refinement/joint_tracks.hpp"
#include "calibration_refinement/rig_comparison.hpp"
#include "geometry/camera.hpp"
#include "util/json_file.hpp"
#include "util/progress.hpp"

namespace mvreid {

// What the refinement may change: the cameras' poses; also their focal lengths (one factor per
// camera, the aspect ratio kept); also the principal point and the first two radial coefficients.
enum class RefinedParameters { Extrinsics, Focal, Intrinsics };
std::string refinedParametersName(RefinedParameters p);  // "extrinsics", "focal", "intrinsics"
RefinedParameters refinedParametersFromName(const std::string& name, const std::string& field = "refine");
std::string robustLossName(RobustLoss loss);  // "squared", "huber", "cauchy"
RobustLoss robustLossFromName(const std::string& name, const std::string& field = "loss");

// The world of the refined calibration: the first camera's frame (§2.1.1) or the dataset's own.
enum class RefinementWorld { FirstCamera, Dataset };

struct RigRefinementOptions {
  RefinedParameters refine = RefinedParameters::Extrinsics;
  RobustLoss loss = RobustLoss::Huber;
  double lossScalePx = 4.0;
  bool confidenceWeights = true;  // false: every observation weighs 1
  RefinementWorld world = RefinementWorld::FirstCamera;
  int maxIterations = 100;
  int threads = 1;
  // A camera with fewer observations is held as it is (warning "few-observations"); one with
  // fewer than warnObservations, or whose observations cover less than minCoverage of its image,
  // or whose pose's standard deviation after the solve exceeds warnCentreSigmaMetres or
  // warnRotationSigmaDegrees, is "barely-constrained".
  int minObservations = 12;
  int warnObservations = 100;
  double minCoverage = 0.05;
  double warnCentreSigmaMetres = 0.01;
  double warnRotationSigmaDegrees = 0.1;
  // Fewer joint tracks than this in two views or more: Error (too few shared observations).
  int minTracks = 20;
  Progress progress;  // triangulation, the solve's iterations, measuring; cancel throws Cancelled
};

// Throws Error naming the option for values no refinement can use.
void checkRigRefinementOptions(const RigRefinementOptions& options);

struct ReprojectionStats {
  int count = 0;
  double medianPx = 0, p90Px = 0;  // NaN without observations
};
// Of a list of errors (pixels).
ReprojectionStats reprojectionStats(std::vector<double> errorsPx);

// A named warning: "unobserved", "few-observations", "collinear-view", "barely-constrained",
// "not-converged", "planar-points", "worse".
struct RefinementWarning {
  std::string code;
  std::string camera;  // empty for the whole rig
  std::string message;
};

struct CameraRefinement {
  std::string camera;
  int observations = 0;
  double coverage = 0;  // fraction of the image within the bounding box of its observations
  bool held = false;    // not refined (the gauge's camera, or too little to refine it by)
  bool gauge = false;   // held as the world's anchor
  ReprojectionStats before, after;
  CameraMove move;  // refined against original, in the refined calibration's world
  bool sigmaKnown = false;
  double centreSigmaMetres = 0, rotationSigmaDegrees = 0;  // largest axis' standard deviation
};

struct JointRefinement {
  int joint = 0;
  ReprojectionStats before, after;
};

struct RigRefinement {
  Rig rig;       // refined, in the world asked for
  Rig original;  // the input in that world (what `move` compares against)
  RigRefinementOptions options;
  int tracks = 0;        // joint tracks used (triangulated by the original calibration)
  int observations = 0;  // their observations
  ReprojectionStats before, after;
  std::vector<CameraRefinement> cameras;  // in rig order
  std::vector<JointRefinement> joints;    // joints with observations, in joint order
  std::vector<RefinementWarning> warnings;
  BundleSolveSummary solve;
  double scale = 1.0;  // applied after the solve to keep the original's scale
  // The people's median height (peopleHeights) with the original and the refined calibration;
  // NaN when nobody has the joints it needs. What a scale kept looks like.
  double heightBefore = 0, heightAfter = 0;
  // The 3D joints as solved (before the scale and world), per track used; for drawing.
  std::vector<Eigen::Vector3d> points;
};

// Throws Error for input no refinement can use: too few tracks in two views or more, the
// people's joints on a line, the first camera seen by nobody with the first camera's world, a
// rig whose cameras' centres coincide (no scale to keep); Cancelled when cancelled.
RigRefinement refineRig(const Rig& rig, const std::vector<JointTrack>& tracks, const RigRefinementOptions& options = {});

// Per observation of every track: its error (pixels) after triangulating the track with `rig`
// (weighted by confidence, as fusion does); tracks that cannot be triangulated give none.
struct TrackErrors {
  std::vector<std::vector<double>> perCamera;  // [camera][...]
  std::vector<std::vector<double>> perJoint;   // [joint][...]
  std::vector<double> all;
  int triangulated = 0;
};
TrackErrors measureTracks(const Rig& rig, const std::vector<JointTrack>& tracks);

// The report as JSON (schema "mvreid.calibration_refinement") and as text for a terminal.
Json rigRefinementToJson(const RigRefinement& r);
std::string rigRefinementText(const RigRefinement& r);

}  // namespace mvreid
