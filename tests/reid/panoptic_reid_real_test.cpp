// Real data, real detector, real fusion: re-identification on the CMU Panoptic demo (5 HD views,
// 5 frame-sets minutes apart, 3 people each) against identity labels marked by eye
// (tests/data/panoptic-identities, README there): 10 people, 15 appearances, four people seen
// again (p01, p04, p05 twice, p06 three times).
//
// Truth: the labels (head and neck per view, identities decided by looking at the images). The
// fused people come from the README's HD fusion options; each is tied to a label by the distance
// of its reprojections to the labels (fusion/fused_person_identity.hpp), and every method is evaluated with leave-one-frame-set-out galleries,
// with the method's square patches at the reprojected joints (before) and with the patches from
// the person (after: body parts of the 3D skeleton, on the foreground against the median
// background, occluded joints left out).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "dataset/importers.hpp"
#include "geometry/projection.hpp"
#include "pipeline/fusion_run.hpp"
#include "evaluation/reid_evaluation.hpp"
#include "evaluation/crop_descriptors.hpp"
#include "reid/identity_labels.hpp"
#include "evaluation/metric_reid.hpp"
#include "reid/person_sampling.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

const char* kLabels = "tests/data/panoptic-identities";

struct PanopticReid {
  Dataset dataset;
  Annotations labels;
  FusionResults fused;
};

// The demo imported, the labels added, fused with the README's HD options (once per binary, in a
// folder that lives as long as the binary: the dataset's images are read from it).
const PanopticReid* panoptic(const std::filesystem::path& source, const std::filesystem::path& model) {
  static std::optional<PanopticReid> cached;
  if (cached) return &*cached;
  static test::TempDir dir;
  const std::filesystem::path folder = dir / "panoptic";
  PanopticImportOptions io;
  io.source = source;
  Dataset d = importPanoptic(io, folder);
  const Json persons = readJsonFile(test::sourceDir() / kLabels / "persons.json");
  for (const Json& p : persons.at("persons")) d.persons.push_back({p.at("id"), p.at("name")});
  saveDataset(d, folder);
  const auto labelsFile = test::sourceDir() / kLabels / kAnnotationsFileName;
  Annotations labels = loadAnnotations(labelsFile);
  validateAnnotations(labels, d, labelsFile.string());
  saveAnnotations(labels, folder / kAnnotationsFileName);

  FusionRunOptions run;  // mvreid fuse --method mre --detector pbd --target-width 426 --target-height 240
  run.detector = FusionDetector::Pbd;  //   --nms 0.1 --candidates 10 --flip --robust-joints
  run.model = model;
  run.pbd.targetWidth = 426;
  run.pbd.targetHeight = 240;
  run.pbd.nms = true;
  run.pbd.nmsOverlap = 0.1;
  run.pbd.topK = 10;
  run.fusion.method = FusionMethod::MinimumReprojectionError;
  run.fusion.flipAware = true;
  run.fusion.robustJoints = true;
  const auto t0 = std::chrono::steady_clock::now();
  FusionRun fused = fuseDataset(d, run);
  std::printf("detection + fusion of 25 HD images: %.1f s, %zu people\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), fused.people());
  cached = PanopticReid{loadDataset(folder), std::move(labels), std::move(fused.results)};
  return &*cached;
}

PersonSamplingOptions before() {
  PersonSamplingOptions o;
  o.placement = PatchPlacement::JointSquares;
  o.background = BackgroundSource::None;
  o.leaveOutOccluded = false;
  return o;
}

void printTable(const char* title, const std::vector<ReidMethodResult>& results) {
  std::printf("%s\n%-40s %10s %7s %7s\n", title, "method", "rank-1 %", "nAUC", "mAP");
  for (const ReidMethodResult& r : results)
    std::printf("%-40s %10.1f %7.3f %7.3f\n", reidMethodName(r.method).c_str(), 100 * r.evaluation.metrics.rank1,
                r.evaluation.metrics.nAuc, r.evaluation.metrics.mAP);
}

const ReidMethodResult& find(const std::vector<ReidMethodResult>& results, const std::string& name) {
  for (const ReidMethodResult& r : results)
    if (reidMethodName(r.method) == name) return r;
  throw std::runtime_error("no method " + name);
}

TEST(PanopticReidRealData, LabelsAreOnePersonEachAndAgreeAcrossViews) {
  MVREID_SHARED_FILE(source, "data/panoptic-demo/camera_parameters.json");
  test::TempDir dir;
  PanopticImportOptions io;
  io.source = source.parent_path();
  const Dataset d = importPanoptic(io, dir / "panoptic");
  const Annotations labels = loadAnnotations(test::sourceDir() / kLabels / kAnnotationsFileName);
  const auto located = locateAnnotatedPeople(labels, d.rig);
  ASSERT_EQ(located.size(), 15u);  // 3 people in each of 5 frame-sets
  std::set<std::string> people;
  for (const LocatedPerson& p : located) {
    people.insert(p.person);
    ASSERT_TRUE(p.joints[0] && p.joints[1]) << p.person << " in frame-set " << p.frameset;
    EXPECT_GE(p.views, 3) << p.person << " in frame-set " << p.frameset;
    // The world's y points down (data README): the head top 0.15-0.35 m above the neck.
    const double headAboveNeck = p.joints[1]->y() - p.joints[0]->y();
    EXPECT_GT(headAboveNeck, 0.15) << p.person;
    EXPECT_LT(headAboveNeck, 0.35) << p.person;
    // Every view with a head label agrees with the triangulated head within 30 px (a view whose
    // top cuts the head off has its other joints only).
    for (const PersonAnnotation* a : annotationsOfPerson(labels, p.frameset, p.person)) {
      if (!a->joints[0].labelled()) continue;
      const auto px = projectPoint(d.rig.camera(a->camera), *p.joints[0]);
      ASSERT_TRUE(px);
      EXPECT_LT((*px - Eigen::Vector2d(a->joints[0].x, a->joints[0].y)).norm(), 30.0)
          << p.person << " in frame-set " << p.frameset << ", camera " << a->camera;
    }
    // People of one frame-set stand apart.
    for (const LocatedPerson& q : located) {
      if (q.frameset == p.frameset && q.person != p.person) {
        EXPECT_GT((*q.joints[1] - *p.joints[1]).norm(), 0.4);
      }
    }
  }
  EXPECT_EQ(people.size(), 10u);
}

// Every view of an observation on its own (a query seen by one camera; a gallery model still
// gathers all views of the person's gallery observations).
std::vector<PersonObservation> singleViews(const std::vector<PersonObservation>& observations) {
  std::vector<PersonObservation> out;
  for (const PersonObservation& o : observations)
    for (const PersonView& v : o.views) out.push_back({o.frameset, o.person, {v}});
  return out;
}

// The stripe descriptor of each view's person pixels (body parts of the reprojected skeleton on
// the foreground) and the joint vectors of HSV histograms per body part, matched with a metric
// trained on the pedestrian crops (another place, other cameras, other people) or on the people
// of the other frame-sets (each leave-one-out fold trains on its own gallery, never on its
// queries); next to the thesis's best fixed distance on the same observations. Queries are the
// fused people (all their views) and, harder, each of their views alone. Called from the test
// below, which fuses the demo once for both (each test runs in a process of its own).
void learnedMetricsLeaveOneFrameSetOut(const FusedObservations& after, const std::filesystem::path& crops) {
  const GallerySelection loo = parseGallerySelection("leave-one-out");
  auto items = listCropSet(crops);
  if (test::leanRealDataTests()) items.resize(items.size() / 4);  // the sanitizer build: 15 of 62 identities
  const ViewVectorOptions stripe;
  MetricTrainingOptions xqda;
  const auto cropMetric = std::make_shared<const LearnedMetric>(
      trainMetric(describeCrops(items, stripe.stripeOptions), cropIdentityIndices(items), xqda));
  ViewVectorOptions joints;
  joints.stripe = false;
  joints.joints.kind = DescriptorKind::HistHsv;
  MetricTrainingOptions kissme;
  kissme.kind = MetricKind::Kissme;

  for (const bool single : {false, true}) {
    const std::vector<PersonObservation> obs = single ? singleViews(after.observations) : after.observations;
    const auto stripeVectors = observationVectors(obs, stripe);
    const auto jointVectors = observationVectors(obs, joints);
    for (std::size_t i = 0; i < obs.size(); ++i) {
      EXPECT_LE(stripeVectors[i].rows(), static_cast<Eigen::Index>(obs[i].views.size()));
      EXPECT_EQ(jointVectors[i].cols(), 14 * 512);
    }
    struct Row {
      const char* name;
      ReidEvaluation evaluation;
    };
    std::vector<Row> rows;
    DescriptorOptions hsv;
    hsv.kind = DescriptorKind::HistHsv;
    rows.push_back({"SPM-HIST-HSV-CORRELATION (no learning)",
                    evaluateReid(obs, extractSignatures(obs, hsv), loo, {MatchingStrategy::Spm, DistanceKind::Correlation, defaultJointTheta()})});
    rows.push_back({"STRIPE + XQDA trained on the crops", evaluateReidWithMetric(obs, stripeVectors, loo, fixedMetric(cropMetric))});
    rows.push_back({"STRIPE + XQDA trained on the other frame-sets",
                    evaluateReidWithMetric(obs, stripeVectors, loo, metricTrainedOnGallery(obs, stripeVectors, xqda))});
    rows.push_back({"STRIPE + KISSME trained on the other frame-sets",
                    evaluateReidWithMetric(obs, stripeVectors, loo, metricTrainedOnGallery(obs, stripeVectors, kissme))});
    rows.push_back({"JOINTS/HIST-HSV + XQDA trained on the other frame-sets",
                    evaluateReidWithMetric(obs, jointVectors, loo, metricTrainedOnGallery(obs, jointVectors, xqda))});
    std::printf("leave-one-frame-set-out, %s, %d queries:\n%-56s %10s %7s %7s\n",
                single ? "single-view queries" : "fused people as queries", rows.front().evaluation.metrics.queries,
                "method", "rank-1 %", "nAUC", "mAP");
    for (const Row& r : rows) {
      std::printf("%-56s %10.1f %7.3f %7.3f\n", r.name, 100 * r.evaluation.metrics.rank1, r.evaluation.metrics.nAuc,
                  r.evaluation.metrics.mAP);
      // The same people are asked for, whatever ranks them, and every distance is a number.
      EXPECT_EQ(r.evaluation.metrics.queries, rows.front().evaluation.metrics.queries) << r.name;
      for (const ReidQueryResult& q : r.evaluation.queries) {
        ASSERT_FALSE(q.distances.empty()) << r.name;
        for (double d : q.distances) ASSERT_TRUE(std::isfinite(d)) << r.name;
      }
    }
    // Which generalises: seen one view at a time, people are told apart better by a metric learned
    // on the other frame-sets of this studio than by one learned on the crops.
    if (single) EXPECT_GT(rows[2].evaluation.metrics.mAP, rows[1].evaluation.metrics.mAP);
  }
}

TEST(PanopticReidRealData, SignaturesFromThePersonReidentifyThePeopleSeenAgain) {
  MVREID_SHARED_FILE(source, "data/panoptic-demo/camera_parameters.json");
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  const PanopticReid* p = panoptic(source.parent_path(), model);
  const GallerySelection loo = parseGallerySelection("leave-one-out");

  const FusedObservations after = observationsFromFusion(p->dataset, p->fused, &p->labels, PersonSamplingOptions{});
  const FusedObservations squares = observationsFromFusion(p->dataset, p->fused, &p->labels, before());
  // The same fused people are identified whatever the sampling; one observation per label.
  ASSERT_EQ(after.observations.size(), squares.observations.size());
  std::set<std::pair<int, std::string>> seen;
  for (const PersonObservation& o : after.observations) EXPECT_TRUE(seen.insert({o.frameset, o.person}).second);
  std::printf("fused people tied to a label: %zu of 15 appearances (%d fused people without label)\n",
              after.observations.size(), after.unidentified);
  // The detector and association find most people (issue 17, item 1, is about the rest).
  EXPECT_GE(after.observations.size(), 10u);

  // What the patches sample: the share of described pixels that look like the empty studio.
  const BackgroundModel background = loadBackground(p->dataset, PersonSamplingOptions{}, &p->fused);
  const auto backgroundShare = [&](const FusedObservations& obs) {
    double onBackground = 0, total = 0;
    for (const PersonObservation& o : obs.observations)
      for (const PersonView& v : o.views) {
        const cv::Mat fg = foregroundMask(v.image, background.image(static_cast<std::size_t>(v.camera)));
        const cv::Mat described = describedPixels(v);
        total += cv::countNonZero(described);
        onBackground += cv::countNonZero(described & ~fg);
      }
    return onBackground / total;
  };
  const double squaresOnBackground = backgroundShare(squares), afterOnBackground = backgroundShare(after);
  std::printf("described pixels on the empty studio: squares %.1f %%, from the person %.1f %%\n",
              100 * squaresOnBackground, 100 * afterOnBackground);
  EXPECT_GT(squaresOnBackground, 0.1);
  EXPECT_LT(afterOnBackground, 0.01);

  const auto methodsBefore = evaluateEveryMethod(squares.observations, loo, defaultJointTheta());
  const auto methodsAfter = evaluateEveryMethod(after.observations, loo, defaultJointTheta());
  printTable("before (squares at the reprojected joints):", methodsBefore);
  printTable("after (from the person):", methodsAfter);

  // Every re-appearing person found by the fusion is a query with a true match.
  const ReidEvaluation& best = find(methodsAfter, "SPM-HIST-HSV-CORRELATION").evaluation;
  for (const ReidQueryResult& q : best.queries)
    std::printf("query %s in frame-set %d: rank %d, first %s\n", q.person.c_str(), q.frameset, q.rank,
                q.top.empty() ? "-" : q.top.front().c_str());
  EXPECT_GE(best.metrics.queries, 4);
  // The goal of issue 17: a re-appearing person ranked first at least 7 times in 8.
  EXPECT_GE(best.metrics.rank1, 7.0 / 8.0);
  EXPECT_GE(best.metrics.mAP, 0.9);

  MVREID_SHARED_FILE(crops, "data/reid-crops/train");
  learnedMetricsLeaveOneFrameSetOut(after, crops);
}

}  // namespace
}  // namespace mvreid
