// Rig comparison: the similarity a rig is moved by leaves every projection as it was (closed-form
// geometry), alignRigs finds a known similarity back, perturbRig moves each camera by exactly the
// amounts asked.

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "calibration_refinement/rig_comparison.hpp"
#include "geometry/projection.hpp"
#include "support/look_at_camera.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

Rig threeCameras() {
  Eigen::Matrix3d K;
  K << 900, 0, 639.5, 0, 905, 360.25, 0, 0, 1;
  Rig rig;
  rig.cameras.push_back(test::lookAtCamera("a", {4, 0, 2.5}, {0, 0, 1}, K, 1280, 720));
  rig.cameras.push_back(test::lookAtCamera("b", {-2, 3.5, 2.2}, {0, 0, 1}, K, 1280, 720));
  rig.cameras.push_back(test::lookAtCamera("c", {-1.5, -3.8, 2.8}, {0.2, 0, 1}, K, 1280, 720));
  rig.cameras[1].distortion = {-0.1, 0.02, 0.001, 0, 0};
  return rig;
}

Similarity3 someSimilarity() {
  Similarity3 S;
  S.scale = 1.37;
  S.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  S.translation = Eigen::Vector3d(0.3, -1.2, 2.0);
  return S;
}

TEST(RigComparison, TransformedRigProjectsMovedPointsWhereTheOriginalProjectedThem) {
  const Rig rig = threeCameras();
  const Similarity3 S = someSimilarity();
  const Rig moved = transformRig(rig, S);
  for (const Eigen::Vector3d& X : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.5, -0.3, 1.7), Eigen::Vector3d(-0.8, 0.4, 0.1)})
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
      const Eigen::Vector2d a = projectPointUnchecked(rig.cameras[c], X), b = projectPointUnchecked(moved.cameras[c], S.apply(X));
      EXPECT_LT((a - b).norm(), 1e-9) << rig.cameras[c].id;
      // The centre moves as a point does.
      EXPECT_LT((moved.cameras[c].centre() - S.apply(rig.cameras[c].centre())).norm(), 1e-12);
    }
}

TEST(RigComparison, AlignFindsTheSimilarityBetweenTwoRigs) {
  const Rig rig = threeCameras();
  const Similarity3 S = someSimilarity();
  const Similarity3 found = alignRigs(transformRig(rig, S), rig);  // back: the inverse of S
  EXPECT_NEAR(found.scale, 1.0 / S.scale, 1e-12);
  EXPECT_LT((found.rotation - S.rotation.transpose()).norm(), 1e-12);
  const Eigen::Vector3d X(0.2, 0.1, 1.5);
  EXPECT_LT((found.apply(S.apply(X)) - X).norm(), 1e-12);
  const auto moves = cameraMoves(rig, transformRig(transformRig(rig, S), found));
  for (const auto& m : moves) {
    EXPECT_LT(m.centreMetres, 1e-12) << m.camera;
    EXPECT_LT(m.rotationDegrees, 1e-6) << m.camera;
  }
}

TEST(RigComparison, AlignRefusesRigsOfOtherCamerasOrWithoutScale) {
  Rig rig = threeCameras();
  Rig other = rig;
  other.cameras[1].id = "z";
  EXPECT_NE(test::errorText([&] { alignRigs(rig, other); }).find("camera \"b\""), std::string::npos);
  Rig point = rig;
  for (auto& c : point.cameras) c.t = -c.R * Eigen::Vector3d(1, 1, 1);
  EXPECT_NE(test::errorText([&] { alignRigs(point, rig); }).find("centres coincide"), std::string::npos);
}

TEST(RigComparison, PerturbationMovesEveryCameraByExactlyTheAmountsAsked) {
  const Rig rig = threeCameras();
  RigPerturbation p;
  p.rotationDegrees = 2;
  p.translationMetres = 0.05;
  p.focalFraction = 0.03;
  p.seed = 7;
  const Rig moved = perturbRig(rig, p);
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const Camera &a = rig.cameras[c], &b = moved.cameras[c];
    EXPECT_NEAR((b.centre() - a.centre()).norm(), 0.05, 1e-12);
    EXPECT_NEAR(Eigen::AngleAxisd(b.R * a.R.transpose()).angle() * 180 / std::numbers::pi, 2.0, 1e-9);
    EXPECT_NEAR(std::abs(b.K(0, 0) / a.K(0, 0) - 1), 0.03, 1e-12);
    EXPECT_NEAR(b.K(1, 1) / a.K(1, 1), b.K(0, 0) / a.K(0, 0), 1e-12);
  }
  p.keepFirstCamera = true;
  const Rig kept = perturbRig(rig, p);
  EXPECT_EQ(kept.cameras[0].R, rig.cameras[0].R);
  EXPECT_EQ(kept.cameras[0].t, rig.cameras[0].t);
  EXPECT_EQ(kept.cameras[1].t, moved.cameras[1].t);  // the same draws for the others
}

}  // namespace
}  // namespace mvreid
