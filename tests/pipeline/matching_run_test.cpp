// The matching run on the synthetic demo, checked against the demo's 3D ground truth (who is in
// which frame-set): the queries are the true people outside the gallery, the models come from the
// gallery's frame-sets, a simulated fusion run's people are everybody; options no run can use are
// refused naming the option, before any input is read.

#include "pipeline/matching_run.hpp"

#include <atomic>
#include <functional>
#include <set>

#include <gtest/gtest.h>

#include "dataset/ground_truth.hpp"
#include "pipeline/fusion_run.hpp"
#include "support/test_support.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

// The demo, written once for this file's tests (removed at exit).
const fs::path& demoFolder() {
  static test::TempDir dir;
  static const fs::path folder = [] {
    DemoOptions demo;
    demo.framesets = 4;
    writeDemoDataset(dir / "demo", demo);
    return dir / "demo";
  }();
  return folder;
}

// The demo as a run reads it, and what its ground truth says.
struct Demo {
  Dataset dataset = loadDataset(demoFolder());
  Annotations annotations = loadAnnotations(demoFolder() / kAnnotationsFileName);
  GroundTruth3D truth = loadGroundTruth3D(demoFolder() / kGroundTruthFileName);
  MatchingSource source() const {
    return {&dataset, &annotations, (demoFolder() / kAnnotationsFileName).string(), nullptr, {}};
  }
};

// Whether what `f` throws names the option `field` (Error's "...: field: reason").
bool names(const std::function<void()>& f, const std::string& field) {
  return test::errorText(f).find(field + ": ") != std::string::npos;
}

TEST(MatchingRun, QueriesAreTheTruePeopleOutsideTheGallery) {
  const Demo l;
  MatchingRunOptions o;
  o.descriptors = {DescriptorKind::HistHsv, DescriptorKind::HistRgb};
  o.gallery = std::to_string(l.dataset.framesets[0].index);
  o.breakdowns = 3;
  const MatchingRun run = matchDataset(l.source(), o);
  ASSERT_EQ(run.methods.size(), 2u);
  EXPECT_EQ(run.methods[0].method.descriptor, DescriptorKind::HistHsv);
  EXPECT_EQ(run.methods[1].method.descriptor, DescriptorKind::HistRgb);
  std::set<std::pair<int, std::string>> truth;
  for (const PersonPose3D& p : l.truth.poses)
    if (p.frameset != l.dataset.framesets[0].index) truth.insert({p.frameset, p.person});
  for (const MatchingMethodRun& m : run.methods) {
    std::set<std::pair<int, std::string>> queried;
    for (const ReidQueryResult& q : m.evaluation.queries) {
      EXPECT_TRUE(queried.insert({q.frameset, q.person}).second);
      EXPECT_EQ(run.observations[static_cast<std::size_t>(q.observation)].person, q.person);
    }
    EXPECT_EQ(queried, truth);
    // Every model is made of the gallery frame-set's observations only.
    for (const auto& used : m.evaluation.galleryObservations)
      for (int i : used) EXPECT_EQ(run.observations[static_cast<std::size_t>(i)].frameset, l.dataset.framesets[0].index);
    ASSERT_EQ(m.breakdowns.size(), m.evaluation.queries.size());
    for (std::size_t q = 0; q < m.breakdowns.size(); ++q)
      EXPECT_EQ(m.breakdowns[q].size(), std::min<std::size_t>(3, m.evaluation.queries[q].top.size()));
  }
  EXPECT_NE(run.jointsSource.find("ground-truth annotations"), std::string::npos);
}

TEST(MatchingRun, AFusionRunsPeopleAreEverybody) {
  const Demo l;
  FusionRunOptions fuse;
  fuse.fusion.method = FusionMethod::MinimumReprojectionError;
  const FusionRun fused = fuseDataset(l.dataset, fuse);
  MatchingRunOptions o;
  o.gallery = kLeaveOneOutGallery;
  o.sampling.placement = PatchPlacement::JointSquares;
  o.sampling.background = BackgroundSource::None;
  MatchingSource source = l.source();
  source.fused = &fused.results;
  source.fusedFile = "fused.json";
  std::atomic<bool> cancel{false};
  std::size_t reports = 0;
  Progress progress;
  progress.cancel = &cancel;
  progress.report = [&](std::size_t, std::size_t, const std::string&) { ++reports; };
  const MatchingRun run = matchDataset(source, o, progress);
  EXPECT_EQ(run.unidentified, 0);
  std::set<std::pair<int, std::string>> truth, observed;
  for (const PersonPose3D& p : l.truth.poses) truth.insert({p.frameset, p.person});
  for (const PersonObservation& obs : run.observations) observed.insert({obs.frameset, obs.person});
  EXPECT_EQ(observed, truth);
  EXPECT_GT(reports, 0u);
  EXPECT_NE(run.jointsSource.find("fused results (fused.json"), std::string::npos);
  cancel = true;
  EXPECT_THROW(matchDataset(source, o, progress), Cancelled);
}

TEST(MatchingRun, OptionsNoRunCanUseAreRefusedNamingTheOption) {
  const Demo l;
  MatchingRunOptions o;
  o.gallery = "0";
  o.descriptors = {DescriptorKind::HistRgb, DescriptorKind::HistHsv};
  o.distance = DistanceKind::Euclidean;  // applies to neither histogram
  EXPECT_TRUE(names([&] { checkMatchingRunOptions(o); }, "distance"));
  o.descriptors.push_back(DescriptorKind::Sift);  // applies to SIFT: the histograms keep theirs
  EXPECT_NO_THROW(checkMatchingRunOptions(o));
  o.theta = "1,2,x";
  EXPECT_TRUE(names([&] { checkMatchingRunOptions(o); }, "theta"));
  // Values outside their declaration (pipeline/matching_run_options.cpp).
  o = {};
  o.bins = 65;
  EXPECT_TRUE(names([&] { checkMatchingRunOptions(o); }, "bins"));
  o = {};
  o.patchFraction = 0;
  EXPECT_TRUE(names([&] { checkMatchingRunOptions(o); }, "patch_fraction"));
  o = {};
  EXPECT_TRUE(names([&] { matchingRunOptionSet().apply(o, {{"patches", std::string("circles")}}); }, "patches"));
  matchingRunOptionSet().apply(o, {{"patches", std::string("squares")}, {"keep_occluded", true}});
  EXPECT_EQ(o.sampling.placement, PatchPlacement::JointSquares);
  EXPECT_FALSE(o.sampling.leaveOutOccluded);
  o = {};
  o.descriptors.clear();
  EXPECT_TRUE(names([&] { checkMatchingRunOptions(o); }, "descriptor"));
  o = {};
  o.gallery = "nobody=0";
  EXPECT_TRUE(names([&] { matchDataset(l.source(), o); }, "gallery"));
  o.gallery = "99";
  EXPECT_TRUE(names([&] { matchDataset(l.source(), o); }, "gallery"));
}

}  // namespace
}  // namespace mvreid
