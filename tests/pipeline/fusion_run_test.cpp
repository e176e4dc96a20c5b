// The shared fusion run on the synthetic demo with the simulated detector, checked against the
// demo's 2D annotations and 3D ground truth; cancellation and bad input against the file left.

#include "pipeline/fusion_run.hpp"

#include <optional>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "dataset/ground_truth.hpp"
#include "synthetic/synthetic_demo.hpp"
#include "evaluation/fusion_evaluation.hpp"
#include "fusion/fusion_result_io.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"
#include "util/file_io.hpp"
#include "util/json_file.hpp"

namespace mvreid {
namespace {

namespace fs = std::filesystem;

class FusionRunTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    DemoOptions demo;
    demo.framesets = 4;
    writeDemoDataset(folder(), demo);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path folder() { return dir_->path() / "demo"; }
  static fs::path outputPath(const std::string& name) { return dir_->path() / name; }

  static FusionRunOptions mre() {
    FusionRunOptions o;
    o.fusion.method = FusionMethod::MinimumReprojectionError;
    o.fusion.flipAware = true;
    o.fusion.k = 6;
    return o;
  }

private:
  static test::TempDir* dir_;
};
test::TempDir* FusionRunTest::dir_ = nullptr;

TEST_F(FusionRunTest, MreOnTheDemoBeatsTheSingleCameraAndLandsOnThe3dTruth) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions o = mre();
  o.output = outputPath("mre.json");
  std::vector<int> seen;
  std::vector<std::size_t> reported;
  Progress progress;
  progress.report = [&](std::size_t done, std::size_t total, const std::string&) {
    EXPECT_EQ(total, dataset.framesets.size());
    reported.push_back(done);
  };
  const FusionRun run = fuseDataset(dataset, o, progress, nullptr, [&](const FrameSetFusionRecord& r) {
    seen.push_back(r.frameset);
  });
  EXPECT_FALSE(run.cancelled);
  ASSERT_TRUE(run.results.complete);
  EXPECT_EQ(run.results.detector, kSimulatedDetectorName);
  ASSERT_EQ(run.results.framesets.size(), dataset.framesets.size());
  EXPECT_EQ(reported, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  for (std::size_t i = 0; i < dataset.framesets.size(); ++i) EXPECT_EQ(seen[i], dataset.framesets[i].index);

  // The file holds the same run.
  const FusionResults saved = loadFusionResults(o.output);
  EXPECT_TRUE(saved.complete);
  ASSERT_EQ(saved.framesets.size(), run.results.framesets.size());
  EXPECT_EQ(run.people(), [&] {
    std::size_t n = 0;
    for (const auto& f : saved.framesets) n += f.people.size();
    return n;
  }());

  // Against the 2D annotations: MRE's mean joint error below the single camera's best detection.
  const Annotations truth = loadAnnotations(folder() / kAnnotationsFileName);
  const auto report = evaluateFusionResults(truth, {saved}).evaluation.report(30.0);
  const SeriesSummary* single = report.find(kSingleCameraSeries);
  const SeriesSummary* fused = report.find("mre+flip");
  ASSERT_NE(single, nullptr);
  ASSERT_NE(fused, nullptr);
  EXPECT_GT(fused->poses, 0);
  EXPECT_LT(fused->meanJointErrorPx, single->meanJointErrorPx);

  // Against the 3D truth: each fused person whose views all came from one demo person is within
  // a few centimetres of that person on average over the joints.
  const GroundTruth3D gt = loadGroundTruth3D(folder() / kGroundTruthFileName);
  int compared = 0;
  for (const auto& f : saved.framesets)
    for (const auto& p : f.people) {
      std::set<std::string> sources;
      for (const auto& s : p.sourcePerson)
        if (!s.empty()) sources.insert(s);
      if (sources.size() != 1) continue;
      const PersonPose3D* t = gt.find(f.frameset, *sources.begin());
      ASSERT_NE(t, nullptr);
      double sum = 0.0;
      int n = 0;
      for (int j = 0; j < kJointCount; ++j)
        if (p.pose.skeleton.valid[j] && t->skeleton.valid[j]) {
          sum += (p.pose.skeleton.joints[j] - t->skeleton.joints[j]).norm();
          ++n;
        }
      ASSERT_GT(n, 0);
      EXPECT_LT(sum / n, 0.10) << "frame-set " << f.frameset << " person " << *sources.begin();
      ++compared;
    }
  EXPECT_GE(compared, static_cast<int>(saved.framesets.size()));
}

// The demo's people all stand on its floor (room frame, z up, floor z = 0): fused again on the
// floor found under them, every one of them stays, and the floor is level along the world's up.
TEST_F(FusionRunTest, TheFloorPassKeepsPeopleWhoStandOnTheFloor) {
  const Dataset dataset = loadDataset(folder());
  const FusionRun once = fuseDataset(dataset, mre());
  FusionRunOptions o = mre();
  o.floorPass = true;
  o.up = Eigen::Vector3d::UnitZ();
  std::vector<int> seen;
  const FusionRun twice = fuseDataset(dataset, o, {}, nullptr, [&](const FrameSetFusionRecord& r) { seen.push_back(r.frameset); });
  ASSERT_TRUE(twice.results.complete);
  EXPECT_FALSE(once.results.floorPass);
  EXPECT_TRUE(twice.results.floorPass);
  EXPECT_EQ(twice.results.up, o.up);
  ASSERT_EQ(twice.results.framesets.size(), once.results.framesets.size());
  EXPECT_EQ(seen.size(), dataset.framesets.size());  // each frame-set once, from the second fusion
  for (std::size_t i = 0; i < once.results.framesets.size(); ++i)
    EXPECT_EQ(twice.results.framesets[i].people.size(), once.results.framesets[i].people.size()) << i;
  ASSERT_TRUE(twice.results.floor);
  EXPECT_EQ(twice.results.floor->normal, Eigen::Vector3d::UnitZ());
  // The ankle plane: the demo's ankles are a few centimetres above z = 0.
  EXPECT_GT(-twice.results.floor->offset, 0.0);
  EXPECT_LT(-twice.results.floor->offset, 0.15);
}

TEST_F(FusionRunTest, AnnotationsInMemoryGiveTheSameRunAsTheFile) {
  const Dataset dataset = loadDataset(folder());
  const Annotations truth = loadAnnotations(folder() / kAnnotationsFileName);
  FusionRunOptions o = mre();
  o.fusion.method = FusionMethod::BestDetections;
  o.framesets = {dataset.framesets[1].index};
  const FusionRun fromFile = fuseDataset(dataset, o);
  const FusionRun fromMemory = fuseDataset(dataset, o, {}, &truth);
  EXPECT_EQ(fusionResultsToJson(fromFile.results), fusionResultsToJson(fromMemory.results));
  ASSERT_EQ(fromFile.results.framesets.size(), 1u);
  EXPECT_EQ(fromFile.results.framesets[0].frameset, dataset.framesets[1].index);
}

TEST_F(FusionRunTest, CancellingLeavesAValidPartialFile) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions o = mre();
  o.output = outputPath("cancelled.json");
  std::atomic<bool> cancel{false};
  Progress progress;
  progress.cancel = &cancel;
  // Cancel as the third frame-set starts: two are done and saved.
  progress.report = [&](std::size_t done, std::size_t, const std::string&) {
    if (done == 2) cancel.store(true);
  };
  const FusionRun run = fuseDataset(dataset, o, progress);
  EXPECT_TRUE(run.cancelled);
  EXPECT_FALSE(run.results.complete);
  EXPECT_EQ(run.selected, dataset.framesets.size());
  ASSERT_EQ(run.results.framesets.size(), 2u);
  const FusionResults saved = loadFusionResults(o.output);
  EXPECT_FALSE(saved.complete);
  ASSERT_EQ(saved.framesets.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(saved.framesets[i].frameset, dataset.framesets[i].index);
    EXPECT_FALSE(saved.framesets[i].people.empty());
  }
}

// The file a run leaves is, byte for byte, what saveFusionResults writes of the run's results
// (the writer serialises each frame-set once and may skip saves while the run is fast): a plain
// run, a floor pass (every frame-set fused twice) and a tracked one (tracks added at the end).
TEST_F(FusionRunTest, TheResultsFileHoldsTheRunsResultsByteForByte) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions floor = mre();
  floor.floorPass = true;
  floor.up = Eigen::Vector3d::UnitZ();
  FusionRunOptions tracked = mre();
  tracked.tracking.enabled = true;
  int n = 0;
  for (FusionRunOptions o : {mre(), floor, tracked}) {
    o.output = outputPath("bytes" + std::to_string(n) + ".json");
    const FusionRun run = fuseDataset(dataset, o);
    ASSERT_TRUE(run.results.complete);
    const fs::path saved = outputPath("saved" + std::to_string(n) + ".json");
    saveFusionResults(run.results, saved);
    EXPECT_EQ(readFileBytes(o.output), readFileBytes(saved)) << "run " << n;
    ++n;
  }
}

// The floor pass fuses the first pass's detections again: it never detects (nor reads an image)
// a second time. Once the second fusion has started the images are gone; the parts detector would
// fail on the next frame-set had it to detect it again.
TEST_F(FusionRunTest, TheFloorPassReusesTheFirstPassDetections) {
  MVREID_SHARED_FILE(model, "models/PARSE_model.mat");
  test::TempDir dir;
  DemoOptions demo;
  demo.framesets = 2;
  demo.width = 320;
  demo.height = 240;
  writeDemoDataset(dir / "demo", demo);
  const Dataset dataset = loadDataset(dir / "demo");
  FusionRunOptions o = mre();
  o.detector = FusionDetector::Pbd;
  o.model = model;
  o.pbd.topK = 20;
  o.floorPass = true;
  o.up = Eigen::Vector3d::UnitZ();
  const fs::path images = dir / "demo" / "images", away = dir / "images-away";
  std::vector<int> seen;
  const FusionRun run = fuseDataset(dataset, o, {}, nullptr, [&](const FrameSetFusionRecord& r) {
    if (seen.empty()) fs::rename(images, away);
    seen.push_back(r.frameset);
  });
  EXPECT_TRUE(fs::exists(away));
  EXPECT_TRUE(run.results.complete);
  EXPECT_EQ(seen.size(), 2u);
}

// Rank 0 of a job of three whose workers finish the frame-sets in reverse order, one worker
// failing one of them as MPI reports it: the run's one loop without mpirun.
class ReversedRanks final : public WorkSharing {
public:
  std::optional<std::size_t> failing;  // an item whose worker fails
  int rank() const override { return 0; }
  int ranks() const override { return 3; }
  std::optional<std::vector<int>> share(std::size_t count, const Work& work, const Done& done, const ItemName& itemName,
                                        const std::atomic<bool>* cancel, const std::vector<int>& pinned) override {
    std::vector<int> owner(count);
    for (std::size_t i = 0; i < count; ++i) owner[i] = pinned.empty() ? 1 + static_cast<int>(i % 2) : pinned[i];
    if (!pinned.empty()) EXPECT_EQ(pinned, owners_) << "the floor pass's frame-sets go where their detections are";
    for (std::size_t k = count; k-- > 0;) {
      if (cancel && cancel->load()) return std::nullopt;
      if (failing && *failing == k)
        throw Error("", "rank " + std::to_string(owner[k]) + ", " + itemName(k), "", "the worker failed");
      std::string bytes = work(k);
      EXPECT_FALSE(bytes.empty()) << "between ranks a frame-set travels as bytes";
      done(k, std::move(bytes));
    }
    owners_ = owner;
    return owner;
  }
  std::string broadcast(const std::string& bytes) override { return bytes; }

private:
  std::vector<int> owners_;
};

TEST_F(FusionRunTest, SharedAmongRanksTheRunWritesTheSingleProcessFile) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions o = mre();
  o.floorPass = true;  // a floor from every frame-set, each fused again where it was detected
  o.tracking.enabled = true;
  o.output = outputPath("local.json");
  const FusionRun local = fuseDataset(dataset, o);
  ASSERT_TRUE(local.results.complete);
  ReversedRanks ranks;
  o.output = outputPath("ranks.json");
  std::vector<int> seen;
  const FusionRun shared = fuseDataset(dataset, o, ranks, {}, nullptr, [&](const FrameSetFusionRecord& r) {
    seen.push_back(r.frameset);
  });
  ASSERT_TRUE(shared.results.complete);
  EXPECT_EQ(seen.size(), dataset.framesets.size());
  Json a = readJsonFile(outputPath("local.json")), b = readJsonFile(outputPath("ranks.json"));
  EXPECT_EQ(b["ranks"], 3);
  b.erase("ranks");
  EXPECT_EQ(a, b);
}

TEST_F(FusionRunTest, AFailingRankFailsTheRunAndLeavesTheFrameSetsFinishedInOrder) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions o = mre();
  o.output = outputPath("failed.json");
  ReversedRanks ranks;
  ranks.failing = 1;  // after 3 and 2: nothing is finished in order from the first
  try {
    fuseDataset(dataset, o, ranks, {});
    FAIL() << "the run went on";
  } catch (const Error& e) {
    EXPECT_EQ(e.item(), "rank 2, frame-set " + std::to_string(dataset.framesets[1].index));
  }
  const FusionResults left = loadFusionResults(o.output);
  EXPECT_FALSE(left.complete);
  EXPECT_TRUE(left.framesets.empty());
  EXPECT_EQ(left.ranks, 3);
}

TEST_F(FusionRunTest, BadInputThrowsAndWritesNothing) {
  const Dataset dataset = loadDataset(folder());
  FusionRunOptions o = mre();
  o.output = outputPath("never.json");
  o.framesets = {dataset.framesets[0].index, 999};
  EXPECT_THROW(fuseDataset(dataset, o), Error);
  o.framesets.clear();
  o.fusion.k = 0;
  EXPECT_THROW(fuseDataset(dataset, o), Error);
  o.fusion.k = 5;
  o.detector = FusionDetector::Pbd;
  EXPECT_THROW(fuseDataset(dataset, o), Error);  // no model
  o.model = outputPath("missing_model.mat");
  EXPECT_THROW(fuseDataset(dataset, o), Error);
  EXPECT_FALSE(fs::exists(o.output));
  EXPECT_THROW(fusionDetectorFromName("openpose"), Error);
  EXPECT_EQ(fusionDetectorFromName("pbd"), FusionDetector::Pbd);
}

}  // namespace
}  // namespace mvreid
