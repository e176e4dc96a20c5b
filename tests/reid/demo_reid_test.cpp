// Re-identification on the built-in synthetic demo (distinct clothing, ground-truth identities).

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "synthetic/synthetic_demo.hpp"
#include "fusion/fusion_result_io.hpp"
#include "evaluation/reid_evaluation.hpp"
#include "reid/dataset_observations.hpp"
#include "reid/person_sampling.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

const DemoScene& scene() {
  static const DemoScene s = [] {
    DemoOptions o;
    o.framesets = 12;
    return generateDemoScene(o);
  }();
  return s;
}

std::vector<PersonObservation> demoObservations() {
  const DemoScene& s = scene();
  return observationsFromSkeletons(s.dataset, skeletonsFromAnnotations(s.annotations),
                                   [&s](const FrameSet& fs, const std::string& camera) {
                                     const auto pos = s.dataset.frameSetPosition(fs.index);
                                     const auto cam = s.dataset.cameraIndex(camera);
                                     return s.images[*pos][*cam];
                                   });
}

TEST(DemoReid, SpmRgbHistogramCorrelationRank1AtLeast90Percent) {
  const auto observations = demoObservations();
  ASSERT_GE(observations.size(), 40u);
  DescriptorOptions d;
  d.kind = DescriptorKind::HistRgb;
  const auto signatures = extractSignatures(observations, d);
  MatchingOptions m;
  m.strategy = MatchingStrategy::Spm;
  m.distance = DistanceKind::Correlation;
  const int first = scene().dataset.framesets.front().index;
  const ReidEvaluation ev = evaluateReid(observations, signatures, {first}, m);
  EXPECT_EQ(ev.galleryIdentities.size(), scene().dataset.persons.size());
  EXPECT_GT(ev.metrics.queries, 30);
  EXPECT_GE(ev.metrics.rank1, 0.9);
  EXPECT_DOUBLE_EQ(ev.metrics.cmc.rate.back(), 1.0);
  // Queries are the other frame-sets only.
  for (const ReidQueryResult& q : ev.queries) EXPECT_NE(q.frameset, first);
}

TEST(DemoReid, HandPickedFrameSetsPerPerson) {
  const auto observations = demoObservations();
  DescriptorOptions d;
  const auto signatures = extractSignatures(observations, d);
  const auto& fs = scene().dataset.framesets;
  const std::string text = "p1=" + std::to_string(fs[0].index) + ";p2=" + std::to_string(fs[1].index) +
                           ";p3=" + std::to_string(fs[2].index) + ";p4=" + std::to_string(fs[3].index) + "," +
                           std::to_string(fs[4].index);
  const GallerySelection g = parseGallerySelection(text);
  EXPECT_EQ(g.framesetCount(), 5);
  EXPECT_TRUE(g.contains(fs[0].index, "p1"));
  EXPECT_FALSE(g.contains(fs[0].index, "p2"));
  const ReidEvaluation ev = evaluateReid(observations, signatures, g, MatchingOptions{});
  EXPECT_EQ(ev.galleryIdentities.size(), 4u);
  for (const ReidQueryResult& q : ev.queries)
    for (int k = 0; k < 5; ++k) EXPECT_NE(q.frameset, fs[static_cast<std::size_t>(k)].index);
  EXPECT_GE(ev.metrics.rank1, 0.9);
  EXPECT_THROW(parseGallerySelection("p1=x"), Error);
  EXPECT_THROW(parseGallerySelection("=3"), Error);
  EXPECT_EQ(parseGallerySelection("0-2,7").all, (std::vector<int>{0, 1, 2, 7}));
  EXPECT_EQ(parseGallerySelection("p1:0;p2:3-4").perPerson.at("p2"), (std::vector<int>{3, 4}));
}

TEST(DemoReid, LeaveOneOutQueriesEveryObservationOnceAgainstTheOtherFrameSets) {
  const auto observations = demoObservations();
  const auto signatures = extractSignatures(observations, DescriptorOptions{});
  const GallerySelection loo = parseGallerySelection("leave-one-out");
  ASSERT_TRUE(loo.leaveOneOut);
  const ReidEvaluation ev = evaluateReid(observations, signatures, loo, MatchingOptions{});
  ASSERT_EQ(ev.queries.size(), observations.size());
  std::vector<int> seen;
  for (const ReidQueryResult& q : ev.queries) seen.push_back(q.observation);
  std::sort(seen.begin(), seen.end());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<int>(i));
  // Each query is ranked exactly as in the evaluation whose gallery is every other frame-set.
  const std::vector<int> framesets = observedFramesets(observations);
  for (int f : {framesets.front(), framesets[5]}) {
    const ReidEvaluation fold = evaluateReid(observations, signatures, loo.forQueries(f, framesets), MatchingOptions{});
    for (const ReidQueryResult& q : fold.queries) {
      const auto it = std::find_if(ev.queries.begin(), ev.queries.end(),
                                   [&](const ReidQueryResult& r) { return r.observation == q.observation; });
      ASSERT_NE(it, ev.queries.end());
      EXPECT_EQ(it->top, q.top);
      EXPECT_EQ(it->rank, q.rank);
    }
  }
  // Every demo person walks through every frame-set: all of them found again.
  EXPECT_EQ(ev.metrics.queries, static_cast<int>(observations.size()));
  EXPECT_EQ(ev.metrics.skippedQueries, 0);
  EXPECT_DOUBLE_EQ(ev.metrics.rank1, 1.0);
  EXPECT_EQ(ev.metrics.galleryIdentities, 4);
}

TEST(DemoReid, BreakdownSumsToTheRankedDistances) {
  const auto observations = demoObservations();
  DescriptorOptions d;
  d.kind = DescriptorKind::HistHsv;
  const auto signatures = extractSignatures(observations, d);
  const auto& fs = scene().dataset.framesets;
  const GallerySelection g = parseGallerySelection("p1=" + std::to_string(fs[2].index) + ";p2=0;p3=0;p4=0");
  for (MatchingStrategy strategy : {MatchingStrategy::Spm, MatchingStrategy::Fsm}) {
    MatchingOptions m;
    m.strategy = strategy;
    const ReidEvaluation ev = evaluateReid(observations, signatures, g, m);
    // The models are exactly the selected observations.
    ASSERT_EQ(ev.galleryObservations.size(), ev.galleryIdentities.size());
    for (std::size_t i = 0; i < ev.galleryIdentities.size(); ++i) {
      ASSERT_FALSE(ev.galleryObservations[i].empty());
      for (int o : ev.galleryObservations[i]) {
        EXPECT_EQ(observations[static_cast<std::size_t>(o)].person, ev.galleryIdentities[i]);
        EXPECT_TRUE(g.contains(observations[static_cast<std::size_t>(o)].frameset, ev.galleryIdentities[i]));
      }
    }
    const auto models = galleryModels(observations, signatures, g);
    int checked = 0;
    for (const ReidQueryResult& q : ev.queries) {
      ASSERT_GE(q.observation, 0);
      EXPECT_EQ(observations[static_cast<std::size_t>(q.observation)].frameset, q.frameset);
      EXPECT_EQ(observations[static_cast<std::size_t>(q.observation)].person, q.person);
      for (std::size_t k = 0; k < q.top.size(); ++k) {
        const DistanceBreakdown b =
            signatureDistanceBreakdown(signatures[static_cast<std::size_t>(q.observation)], models.at(q.top[k]), m);
        double sum = 0;
        for (double c : b.contribution)
          if (!std::isnan(c)) sum += c;
        // The gallery stores float descriptors: agreement to float precision.
        EXPECT_NEAR(sum, q.distances[k], 1e-4) << strategyName(strategy) << " " << q.person << " vs " << q.top[k];
        EXPECT_NEAR(b.total, sum, 1e-12);
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
  }
}

TEST(DemoReid, CliPrintsMetricsAndTable) {
  test::TempDir dir;
  const auto folder = (dir / "demo").string();
  const auto demo = test::runCli({"demo", "--output", folder, "--framesets", "6", "--quiet"});
  ASSERT_EQ(demo.exitCode, 0) << demo.err;
  const auto r = test::runCli({"reid", "--dataset", folder, "--gallery", "0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["descriptor"], "hist-rgb");
  EXPECT_EQ(j["strategy"], "spm");
  EXPECT_NE(j["joints_source"].get<std::string>().find("ground-truth"), std::string::npos);
  EXPECT_GE(j["rank1"].get<double>(), 0.9);
  EXPECT_EQ(j["cmc"].size(), 4u);
  EXPECT_NEAR(j["nauc"].get<double>(), (j["cmc"][0].get<double>() + j["cmc"][1].get<double>() +
                                        j["cmc"][2].get<double>() + j["cmc"][3].get<double>()) / 4.0, 1e-9);

  const auto all = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--all-methods", "--csv",
                                 (dir / "cmc.csv").string()});
  ASSERT_EQ(all.exitCode, 0) << all.err;
  EXPECT_NE(all.out.find("SPM-HIST-RGB-CORRELATION"), std::string::npos);
  EXPECT_NE(all.out.find("FSM-SURF"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "cmc.csv"));

  const auto bad = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--descriptor", "sift",
                                 "--distance", "correlation"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("--distance"), std::string::npos);
  // The run's declared options (pipeline/matching_run_options.cpp) are refused by their flags.
  const auto bins = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--bins", "65"});
  EXPECT_EQ(bins.exitCode, 1);
  EXPECT_NE(bins.err.find("--bins"), std::string::npos) << bins.err;
  const auto patches = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--patches", "circles"});
  EXPECT_EQ(patches.exitCode, 1);
  EXPECT_NE(patches.err.find("--patches"), std::string::npos) << patches.err;
  const auto frames = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--background-frames", "2"});
  EXPECT_EQ(frames.exitCode, 1);
  EXPECT_NE(frames.err.find("--background-frames"), std::string::npos) << frames.err;
  const auto noGallery = test::runCli({"reid", "--dataset", folder});
  EXPECT_NE(noGallery.exitCode, 0);
  EXPECT_NE(noGallery.err.find("--gallery"), std::string::npos) << noGallery.err;
  const auto missing = test::runCli({"reid", "--dataset", folder, "--gallery", "99"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("frame-set 99"), std::string::npos);

  // SIFT is OpenCV's, inside the plugin libmvreid_opencv_features.so (the run of every method
  // above went through it): without the plugin a SIFT run fails naming it.
  const std::string none = (dir / "none" / "libmvreid_opencv_features.so").string();
  test::ScopedEnvironment unplugged("MVREID_OPENCV_FEATURES_PLUGIN", none);
  const auto sift = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--descriptor", "sift"});
  EXPECT_EQ(sift.exitCode, 1);
  EXPECT_NE(sift.err.find("SIFT descriptors need OpenCV's features plugin libmvreid_opencv_features.so, which was not found "
                          "(looked for " + none + ")"),
            std::string::npos)
      << sift.err;
}

TEST(DemoReid, CliUsesFusedResultsWhenGiven) {
  test::TempDir dir;
  const auto folder = (dir / "demo").string(), fused = (dir / "fused.json").string();
  ASSERT_EQ(test::runCli({"demo", "--output", folder, "--framesets", "6", "--quiet"}).exitCode, 0);
  const auto f = test::runCli({"fuse", "--dataset", folder, "--detector", "simulated", "--output", fused});
  ASSERT_EQ(f.exitCode, 0) << f.err;
  const auto r = test::runCli({"reid", "--dataset", folder, "--gallery", "0", "--results", fused});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["joints_source"].get<std::string>().find("fused results"), std::string::npos);
  EXPECT_GT(j["queries"].get<int>(), 10);
  EXPECT_GE(j["rank1"].get<double>(), 0.9);

  // Identities recovered from the annotations when the results do not record them.
  const FusionResults results = loadFusionResults(fused);
  FusionResults anonymous = results;
  for (auto& fs : anonymous.framesets)
    for (auto& p : fs.people)
      for (auto& s : p.sourcePerson) s.clear();
  const Annotations annotations = loadAnnotations(std::filesystem::path(folder) / kAnnotationsFileName);
  // The method's squares, no background (nothing to load).
  PersonSamplingOptions squares;
  squares.placement = PatchPlacement::JointSquares;
  squares.background = BackgroundSource::None;
  squares.leaveOutOccluded = false;
  const Dataset dataset = loadDataset(folder);
  const auto people = [](const FusedObservations& f) {
    std::set<std::pair<int, std::string>> out;
    for (const PersonObservation& o : f.observations) out.insert({o.frameset, o.person});
    return out;
  };
  const FusedObservations named = observationsFromFusion(dataset, results, nullptr, squares);
  EXPECT_EQ(named.unidentified, 0);
  const FusedObservations recovered = observationsFromFusion(dataset, anonymous, &annotations, squares);
  EXPECT_EQ(recovered.unidentified, 0);
  EXPECT_FALSE(named.observations.empty());
  EXPECT_EQ(people(recovered), people(named));
  const FusedObservations nobody = observationsFromFusion(dataset, anonymous, nullptr, squares);
  EXPECT_TRUE(nobody.observations.empty());
  EXPECT_GT(nobody.unidentified, 0);
}

}  // namespace
}  // namespace mvreid
