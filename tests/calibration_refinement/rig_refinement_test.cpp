// Refining a rig from people, on the synthetic demo (whose calibration and 2D ground truth are
// exact): perturbed cameras are recovered to 1e-6 after the gauge (measured here with Eigen's own
// Umeyama fit of the camera centres), focal lengths with them; gross outliers are held off by
// the robust loss; bad input is an error or a named warning.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "calibration_refinement/rig_refinement.hpp"
#include "geometry/projection.hpp"
#include "calibration_refinement/refinement_fixture.hpp"
#include "support/test_support.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

const DemoScene& scene() { return test::refinementDemo(); }

std::vector<JointTrack> demoTracks() { return jointTracksFromAnnotations(scene().annotations, scene().dataset.rig); }

using Distance = test::RigDistance;
Distance afterGauge(const Rig& rig, const Rig& truth, bool gauge = true) { return test::rigDistance(rig, truth, gauge); }

RigPerturbation demoPerturbation(bool keepFirst, double focal = 0.0) {
  RigPerturbation p;
  p.rotationDegrees = 2;
  p.translationMetres = 0.05;
  p.focalFraction = focal;
  p.seed = 3;
  p.keepFirstCamera = keepFirst;
  return p;
}

TEST(RigRefinement, SyntheticDemoRigRecoveredExactlyFromPerturbedExtrinsics) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  const Rig perturbed = perturbRig(truth, demoPerturbation(true));
  ASSERT_GT(afterGauge(perturbed, truth).rotation, 0.01);
  const RigRefinement r = refineRig(perturbed, demoTracks());
  EXPECT_EQ(r.solve.status, BundleStatus::Converged) << r.solve.message;
  const Distance d = afterGauge(r.rig, truth);
  EXPECT_LT(d.centre, 1e-6);
  EXPECT_LT(d.rotation, 1e-6);
  EXPECT_EQ(r.rig.world, WorldFrame::FirstCamera);
  // The first camera is the world; the scale is the perturbed input's (the mean distance of the
  // other cameras from the first), which the images cannot tell.
  EXPECT_EQ(r.rig.cameras[0].R, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r.rig.cameras[0].t, Eigen::Vector3d::Zero());
  auto meanDistance = [](const Rig& rig) { return 0.5 * (rig.cameras[1].centre().norm() + rig.cameras[2].centre().norm()); };
  EXPECT_NEAR(meanDistance(r.rig), meanDistance(perturbed), 1e-12);
  // The report: every observation reprojects exactly after, not before; each camera turned back by
  // about the 2 degrees it was turned by.
  EXPECT_GT(r.before.medianPx, 5.0);
  EXPECT_LT(r.after.p90Px, 1e-5);
  EXPECT_EQ(r.cameras.size(), 3u);
  EXPECT_TRUE(r.cameras[0].gauge);
  for (std::size_t c = 1; c < 3; ++c) {
    EXPECT_NEAR(r.cameras[c].move.rotationDegrees, 2.0, 0.3) << c;
    EXPECT_GT(r.cameras[c].observations, 100);
    EXPECT_TRUE(r.cameras[c].sigmaKnown);
  }
  int observations = 0;
  for (const JointTrack& t : demoTracks()) observations += static_cast<int>(t.views.size());
  EXPECT_EQ(r.observations, observations);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0].code << ": " << r.warnings[0].message;
}

TEST(RigRefinement, FocalLengthsRecoveredWithThePoses) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  Rig perturbed = perturbRig(truth, demoPerturbation(true, 0.03));
  perturbed.cameras[0].K.topRows<2>() *= 0.97;  // the first camera's focal length too
  perturbed.cameras[0].K(0, 2) = truth.cameras[0].K(0, 2);
  perturbed.cameras[0].K(1, 2) = truth.cameras[0].K(1, 2);
  RigRefinementOptions o;
  o.refine = RefinedParameters::Focal;
  const RigRefinement r = refineRig(perturbed, demoTracks(), o);
  const Distance d = afterGauge(r.rig, truth);
  EXPECT_LT(d.centre, 1e-6);
  EXPECT_LT(d.rotation, 1e-6);
  EXPECT_LT(d.focal, 1e-6);
  // Each focal length went back by the 3 % it was off: 1/1.03 - 1 or 1/0.97 - 1.
  for (const CameraRefinement& c : r.cameras) EXPECT_NEAR(std::abs(c.move.focalPercent), 3.0, 0.2) << c.camera;
}

TEST(RigRefinement, DatasetWorldKeptBySimilarityFit) {
  const Rig truth = scene().dataset.rig;  // the demo's own world (z up, metres)
  const Rig perturbed = perturbRig(truth, demoPerturbation(false));
  RigRefinementOptions o;
  o.world = RefinementWorld::Dataset;
  const RigRefinement r = refineRig(perturbed, demoTracks(), o);
  EXPECT_LT(afterGauge(r.rig, truth).centre, 1e-6);
  EXPECT_LT(afterGauge(r.rig, truth).rotation, 1e-6);
  // Without a gauge the result stays where the perturbed cameras were on average: within their
  // 5 cm and 2 degrees of the truth, not in another world.
  const Distance raw = afterGauge(r.rig, truth, false);
  EXPECT_LT(raw.centre, 0.1);
  EXPECT_LT(raw.rotation, 2.5 * std::numbers::pi / 180);
  EXPECT_EQ(r.rig.world, truth.world);
}

// Noisy observations (0.5 px) with 5 % gross outliers (40-80 px): the robust losses keep the rig
// within a few millimetres and a fraction of a degree, the plain squared loss does far worse.
TEST(RigRefinement, RobustLossHoldsOffOutliers) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  std::vector<JointTrack> tracks = demoTracks();
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (JointTrack& t : tracks)
    for (Observation& v : t.views) {
      v.pixel += Eigen::Vector2d(noise(rng), noise(rng));
      if (u(rng) < 0.05) v.pixel += Eigen::Vector2d(40 + 40 * u(rng), -30 - 40 * u(rng));
    }
  const Rig perturbed = perturbRig(truth, demoPerturbation(true));
  const Distance robust = afterGauge(refineRig(perturbed, tracks).rig, truth);
  RigRefinementOptions squared;
  squared.loss = RobustLoss::Squared;
  const Distance plain = afterGauge(refineRig(perturbed, tracks, squared).rig, truth);
  RigRefinementOptions cauchyOptions;
  cauchyOptions.loss = RobustLoss::Cauchy;
  const Distance cauchy = afterGauge(refineRig(perturbed, tracks, cauchyOptions).rig, truth);
  EXPECT_LT(robust.centre, 0.005);
  EXPECT_LT(robust.rotation, 0.25 * std::numbers::pi / 180);
  EXPECT_LT(cauchy.centre, 0.005);  // 1.8 mm with clang (the sanitizer build), under 1 mm with GCC
  EXPECT_LT(cauchy.rotation, 0.1 * std::numbers::pi / 180);
  EXPECT_GT(plain.centre, 5 * robust.centre);
  EXPECT_GT(plain.rotation, 5 * robust.rotation);
}

TEST(RigRefinement, TooFewSharedObservationsIsAnError) {
  std::vector<JointTrack> tracks = demoTracks();
  tracks.resize(5);
  EXPECT_NE(test::errorText([&] { refineRig(scene().dataset.rig, tracks); }).find("too few shared observations: 5 joints"),
            std::string::npos);
}

TEST(RigRefinement, PeopleOnALineAreADegenerateConfiguration) {
  const Rig& rig = scene().dataset.rig;
  std::vector<JointTrack> tracks;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d X = Eigen::Vector3d(-1.0, 0.5, 1.0) + 0.05 * i * Eigen::Vector3d(1, 0.3, 0.1);
    JointTrack t{i, 0, 0, {}};
    for (std::size_t c = 0; c < rig.cameras.size(); ++c)
      if (const auto p = projectPoint(rig.cameras[c], X)) t.views.push_back({c, *p, 1.0});
    tracks.push_back(t);
  }
  EXPECT_NE(test::errorText([&] { refineRig(rig, tracks); }).find("degenerate configuration: the people's joints lie on a line"),
            std::string::npos);
}

TEST(RigRefinement, CameraSeenByNobodyIsKeptWithAWarning) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  const Rig perturbed = perturbRig(truth, demoPerturbation(true));
  std::vector<JointTrack> tracks = demoTracks();
  for (JointTrack& t : tracks) std::erase_if(t.views, [](const Observation& v) { return v.camera == 2; });
  const RigRefinement r = refineRig(perturbed, tracks);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings[0].code, "unobserved");
  EXPECT_EQ(r.warnings[0].camera, truth.cameras[2].id);
  EXPECT_TRUE(r.cameras[2].held);
  EXPECT_LT((r.rig.cameras[2].R - perturbed.cameras[2].R).norm(), 1e-12);
  // Camera 1 alone with the first: still recovered (up to the scale, which camera 2 no longer holds).
  EXPECT_LT(Eigen::AngleAxisd(r.rig.cameras[1].R * truth.cameras[1].R.transpose()).angle(), 1e-6);
}

TEST(RigRefinement, BarelyConstrainedCamerasAreNamed) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  for (const int kept : {8, 40}) {
    std::vector<JointTrack> tracks = demoTracks();
    int seen = 0;
    for (JointTrack& t : tracks)
      std::erase_if(t.views, [&](const Observation& v) { return v.camera == 2 && ++seen > kept; });
    const RigRefinement r = refineRig(perturbRig(truth, demoPerturbation(true)), tracks);
    const auto w = std::find_if(r.warnings.begin(), r.warnings.end(),
                                [&](const RefinementWarning& x) { return x.camera == truth.cameras[2].id; });
    ASSERT_NE(w, r.warnings.end()) << kept;
    EXPECT_EQ(w->code, kept < 12 ? "few-observations" : "barely-constrained") << w->message;
    EXPECT_EQ(r.cameras[2].held, kept < 12);
  }
}

TEST(RigRefinement, FirstCameraSeenByNobodyOrCoincidentCentresAreErrors) {
  std::vector<JointTrack> tracks = demoTracks();
  for (JointTrack& t : tracks) std::erase_if(t.views, [](const Observation& v) { return v.camera == 0; });
  EXPECT_NE(test::errorText([&] { refineRig(scene().dataset.rig, tracks); }).find("is seen by nobody"), std::string::npos);
  // With the dataset's world another camera is the anchor.
  RigRefinementOptions o;
  o.world = RefinementWorld::Dataset;
  EXPECT_EQ(test::errorText([&] { refineRig(scene().dataset.rig, tracks, o); }), "(no error)");

  Rig together = scene().dataset.rig;
  for (Camera& c : together.cameras) c.t = -c.R * Eigen::Vector3d(0, 0, 2.5);
  EXPECT_NE(test::errorText([&] { refineRig(together, demoTracks()); }).find("no scale to keep"), std::string::npos);
}

TEST(RigRefinement, CancelThrows) {
  std::atomic<bool> cancel{true};
  RigRefinementOptions o;
  o.progress.cancel = &cancel;
  EXPECT_THROW(refineRig(perturbRig(scene().dataset.rig, demoPerturbation(true)), demoTracks(), o), Cancelled);
}

TEST(RigRefinement, ReportNamesEveryCameraAndJoint) {
  const Rig truth = toCameraWorld(scene().dataset.rig, 0);
  const RigRefinement r = refineRig(perturbRig(truth, demoPerturbation(true)), demoTracks());
  const Json j = rigRefinementToJson(r);
  EXPECT_EQ(j["schema"], "mvreid.calibration_refinement");
  ASSERT_EQ(j["cameras"].size(), 3u);
  EXPECT_EQ(j["cameras"][1]["camera"], truth.cameras[1].id);
  EXPECT_EQ(j["per_joint"].size(), 14u);
  const std::string text = rigRefinementText(r);
  for (const Camera& c : truth.cameras) EXPECT_NE(text.find(c.id), std::string::npos);
  EXPECT_NE(text.find("right_ankle"), std::string::npos);
}

}  // namespace
}  // namespace mvreid
