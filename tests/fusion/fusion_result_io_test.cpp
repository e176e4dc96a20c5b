#include "fusion/fusion_result_io.hpp"

#include <random>

#include <gtest/gtest.h>

#include "fusion/synthetic_rig.hpp"
#include "support/test_support.hpp"
#include "util/error.hpp"

namespace mvreid {
namespace {

FusionResults sampleResults() {
  const Rig rig = test::circleRig(3);
  std::mt19937 rng(6);
  std::vector<ViewCandidates> cands(3);
  for (int v = 0; v < 3; ++v)
    cands[v] = test::noisyCandidates(test::projectSkeleton(rig.cameras[v], test::standingPerson()), 4, 3, 0.2, 0.05, rng);
  cands[1][2].skeleton.valid[7] = false;
  FrameSetFusionOptions o;
  o.fusion.flipAware = true;
  FusionResults res;
  res.dataset = "unit";
  res.detector = "simulated";
  res.detectorOptions = {{"noise_px", 3}};
  res.options = o.fusion;
  res.cameras = rig.ids();
  const auto people = fuseFrameSet(rig, cands, o);
  EXPECT_EQ(people.size(), 1u);
  FrameSetFusionRecord f;
  f.frameset = 7;
  f.timestamp = 3.5;
  for (std::size_t i = 0; i < people.size(); ++i) f.people.push_back(makePersonRecord(static_cast<int>(i), people[i]));
  f.people.front().sourcePerson[0] = "p1";
  res.framesets.push_back(f);
  res.complete = true;
  res.floor = FloorPlane{Eigen::Vector3d(0.6, 0.0, 0.8), -0.07, 5};
  return res;
}

TEST(FusionResultIo, RoundTripsThroughAFile) {
  const FusionResults res = sampleResults();
  test::TempDir dir;
  saveFusionResults(res, dir / "fused.json");
  const FusionResults back = loadFusionResults(dir / "fused.json");
  EXPECT_EQ(back.detector, "simulated");
  EXPECT_TRUE(back.complete);
  EXPECT_EQ(back.cameras, res.cameras);
  EXPECT_TRUE(back.options.flipAware);
  ASSERT_TRUE(back.floor);
  EXPECT_EQ(back.floor->normal, res.floor->normal);
  EXPECT_EQ(back.floor->offset, -0.07);
  EXPECT_EQ(back.floor->support, 5);
  ASSERT_NE(back.find(7), nullptr);
  EXPECT_EQ(back.find(7)->timestamp, 3.5);
  ASSERT_EQ(back.find(7)->people.size(), 1u);
  const auto& a = res.framesets[0].people[0];
  const auto& b = back.find(7)->people[0];
  EXPECT_EQ(b.pose.method, FusionMethod::MinimumReprojectionError);
  EXPECT_DOUBLE_EQ(b.pose.totalErrorPx, a.pose.totalErrorPx);
  EXPECT_EQ(b.sourcePerson[0], "p1");
  EXPECT_EQ(back.options.search, MreSearchMode::Auto);
  EXPECT_EQ(b.pose.search, MreSearchMode::Pruned);  // auto on a small space: the exact search
  EXPECT_TRUE(b.pose.searchCertified);
  EXPECT_EQ(b.pose.tuplesTotal, a.pose.tuplesTotal);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(b.pose.skeleton.valid[j], a.pose.skeleton.valid[j]);
    EXPECT_EQ(b.pose.skeleton.joints[j], a.pose.skeleton.joints[j]);
  }
  for (int v = 0; v < 3; ++v) {
    EXPECT_EQ(b.pose.chosen[v].index, a.pose.chosen[v].index);
    EXPECT_EQ(b.pose.chosen[v].mirrored, a.pose.chosen[v].mirrored);
    EXPECT_EQ(b.pose.viewUsed[v], a.pose.viewUsed[v]);
    ASSERT_TRUE(b.bestDetection[v]);
    for (int j = 0; j < kJointCount; ++j) {
      EXPECT_EQ(b.pose.reprojected[v].joints[j], a.pose.reprojected[v].joints[j]);
      EXPECT_EQ(b.pose.observed[v].valid[j], a.pose.observed[v].valid[j]);
      EXPECT_EQ(std::isfinite(b.pose.errorPx[v][j]), std::isfinite(a.pose.errorPx[v][j]));
      EXPECT_EQ(b.bestDetection[v]->joints[j], a.bestDetection[v]->joints[j]);
    }
  }
}

// A fast search that could not prove its answer keeps the gap; files without the search's
// strategy (written before the fast search) read as exact and certified.
TEST(FusionResultIo, KeepsTheSearchOutcome) {
  FusionResults res = sampleResults();
  res.options.search = MreSearchMode::Fast;
  FusedPose& pose = res.framesets[0].people[0].pose;
  pose.search = MreSearchMode::Fast;
  pose.searchCertified = false;
  pose.searchGapPx = 123.25;
  test::TempDir dir;
  saveFusionResults(res, dir / "fused.json");
  const FusionResults back = loadFusionResults(dir / "fused.json");
  EXPECT_EQ(back.options.search, MreSearchMode::Fast);
  const FusedPose& b = back.find(7)->people[0].pose;
  EXPECT_EQ(b.search, MreSearchMode::Fast);
  EXPECT_FALSE(b.searchCertified);
  EXPECT_EQ(b.searchGapPx, 123.25);

  Json old = readJsonFile(dir / "fused.json");
  old["fusion"]["search"] = "pruned";
  Json& search = old["framesets"][0]["people"][0]["search"];
  search.erase("strategy");
  search.erase("certified");
  search.erase("gap_px");
  writeJsonFileAtomic(dir / "old.json", old);
  const FusionResults earlier = loadFusionResults(dir / "old.json");
  EXPECT_EQ(earlier.options.search, MreSearchMode::Pruned);
  EXPECT_EQ(earlier.find(7)->people[0].pose.search, MreSearchMode::Pruned);
  EXPECT_TRUE(earlier.find(7)->people[0].pose.searchCertified);

  old["framesets"][0]["people"][0]["search"]["strategy"] = "guess";
  writeJsonFileAtomic(dir / "bad.json", old);
  try {
    loadFusionResults(dir / "bad.json");
    ADD_FAILURE() << "accepted strategy \"guess\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "search.strategy");
    EXPECT_NE(std::string(e.what()).find("person 0"), std::string::npos) << e.what();
  }
}

// A run fused on the floor says so, with the up axis and minimum views it was given; files
// written before these existed read as a run without them, and a broken up axis is refused.
TEST(FusionResultIo, KeepsTheFloorPassUpAndMinimumViews) {
  FusionResults res = sampleResults();
  res.floorPass = true;
  res.up = -Eigen::Vector3d::UnitY();
  res.minViews = 2;
  res.hiddenPairs = false;
  test::TempDir dir;
  saveFusionResults(res, dir / "fused.json");
  const FusionResults back = loadFusionResults(dir / "fused.json");
  EXPECT_TRUE(back.floorPass);
  ASSERT_TRUE(back.up);
  EXPECT_EQ(*back.up, -Eigen::Vector3d::UnitY());
  EXPECT_EQ(back.minViews, 2);
  EXPECT_FALSE(back.hiddenPairs);

  Json old = readJsonFile(dir / "fused.json");
  old["fusion"].erase("floor_pass");
  old["fusion"].erase("up");
  old["fusion"].erase("min_views");
  old["fusion"].erase("hidden_pairs");
  writeJsonFileAtomic(dir / "old.json", old);
  const FusionResults earlier = loadFusionResults(dir / "old.json");
  EXPECT_FALSE(earlier.floorPass);
  EXPECT_FALSE(earlier.up);
  EXPECT_EQ(earlier.minViews, 0);
  EXPECT_TRUE(earlier.hiddenPairs);
  old["fusion"]["hidden_pairs"] = "no";
  writeJsonFileAtomic(dir / "bad.json", old);
  try {
    loadFusionResults(dir / "bad.json");
    ADD_FAILURE() << "accepted hidden_pairs \"no\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.field(), "hidden_pairs") << e.what();
  }
  old["fusion"].erase("hidden_pairs");

  for (const Json& bad : {Json{0.0, 2.0, 0.0}, Json{0.0, 1.0}, Json("-y")}) {
    old["fusion"]["up"] = bad;
    writeJsonFileAtomic(dir / "bad.json", old);
    try {
      loadFusionResults(dir / "bad.json");
      ADD_FAILURE() << "accepted up " << bad.dump();
    } catch (const Error& e) {
      EXPECT_EQ(e.field(), "up") << e.what();
    }
  }
}

// Results name their cameras, frame-sets and the times these were taken: read against another
// dataset they fail, naming what does not fit.
TEST(FusionResultIo, ResultsOfAnotherRecordingAreRefused) {
  FusionResults res = sampleResults();
  Dataset d;
  d.folder = "/data/recording";
  d.name = res.dataset;  // the dataset the run recorded
  d.cameras = res.cameras;
  for (int i : {6, 7}) d.framesets.push_back({i, 0.5 * i, {}});
  auto message = [&] {
    try {
      checkFusionResultsMatchDataset(res, d, "fused.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(), "no error");
  d.framesets[1].timestamp = 9.5;
  EXPECT_NE(message().find("fused.json: frame-set 7: timestamp: 3.500000 s, but the frame-set of the dataset "
                           "/data/recording was taken at 9.500000 s"), std::string::npos) << message();
  res.framesets[0].timestamp.reset();  // a file from before timestamps were recorded
  EXPECT_EQ(message(), "no error");
  d.framesets.pop_back();
  EXPECT_NE(message().find("frame-set 7: frameset: not a frame-set of the dataset"), std::string::npos) << message();
  d.framesets.push_back({7, 3.5, {}});
  d.cameras.back() = "camX";
  EXPECT_NE(message().find("camera \"" + res.cameras.back() + "\": cameras: not a camera"), std::string::npos) << message();
  // Another recording of the same rig at the same times (two demos of other seeds): its name.
  d.cameras = res.cameras;
  d.name = "another";
  EXPECT_EQ(message(), "fused.json: dataset: \"" + res.dataset +
                           "\", but the dataset /data/recording is \"another\": results of another recording?");
  d.name.clear();  // a dataset without a name is known by its folder's
  EXPECT_NE(message().find("the dataset /data/recording is \"recording\""), std::string::npos) << message();
}

TEST(FusionResultIo, BadFilesNameTheField) {
  const Json good = fusionResultsToJson(sampleResults());
  auto message = [](const Json& j) {
    try {
      fusionResultsFromJson(j, "fused.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Json j = good;
  j["schema"] = "other";
  EXPECT_NE(message(j).find("schema"), std::string::npos);
  j = good;
  j["framesets"][0]["people"][0]["skeleton3d"]["tail"] = {0, 0, 0};
  EXPECT_NE(message(j).find("unknown joint \"tail\""), std::string::npos);
  j = good;
  j["framesets"][0]["people"][0]["views"]["cam9"] = j["framesets"][0]["people"][0]["views"]["cam1"];
  EXPECT_NE(message(j).find("cam9"), std::string::npos);
  j = good;
  j["fusion"]["method"] = "median";
  EXPECT_NE(message(j).find("method"), std::string::npos);
  EXPECT_NE(message(j).find("fused.json"), std::string::npos);
  j = good;
  j["floor"]["normal"] = {0, 0, 2};
  EXPECT_NE(message(j).find("floor"), std::string::npos);
  EXPECT_NE(message(j).find("unit vector"), std::string::npos);
  j = good;
  j["floor"].erase("offset_m");
  EXPECT_NE(message(j).find("offset_m"), std::string::npos);
  j = good;
  j.erase("floor");  // a partial file has none
  EXPECT_EQ(message(j), "no error");
}

TEST(FusionResultIo, ObservedConfidencesOfImportedDetectionsRoundTrip) {
  FusionResults res = sampleResults();
  Skeleton2D& observed = res.framesets[0].people[0].pose.observed[1];
  observed.confidence.fill(0.75);
  observed.confidence[3] = 0.4;
  test::TempDir dir;
  saveFusionResults(res, dir / "fused.json");
  const FusionResults back = loadFusionResults(dir / "fused.json");
  const auto& pose = back.find(7)->people[0].pose;
  for (int j = 0; j < kJointCount; ++j)
    if (observed.valid[j]) {
      EXPECT_DOUBLE_EQ(pose.observed[1].confidence[j], j == 3 ? 0.4 : 0.75);
    }
  // Views of detectors without confidences keep 1 and write none.
  EXPECT_EQ(pose.observed[0].confidence, Skeleton2D::uniformConfidence());
  EXPECT_FALSE(fusionResultsToJson(res)["framesets"][0]["people"][0]["views"][res.cameras[0]].contains("observed_confidence"));
}

}  // namespace
}  // namespace mvreid

namespace mvreid {
namespace {

std::string fileBytes(const std::filesystem::path& p) { return readFileBytes(p); }

// The writer's file is, byte for byte, what saveFusionResults writes for the same results: with no
// frame-set, one, several, after a frame-set changed (the floor pass), and with tracks and a floor.
TEST(FusionResultsWriter, WritesTheBytesSaveFusionResultsWrites) {
  test::TempDir dir;
  const FusionResults sample = sampleResults();
  FusionResults res = sample;
  res.framesets.clear();
  res.complete = false;
  res.floor.reset();
  FusionResultsWriter writer(dir / "written.json", 1.0);  // every save due
  const auto same = [&](const char* when) {
    saveFusionResults(res, dir / "saved.json");
    EXPECT_EQ(fileBytes(dir / "written.json"), fileBytes(dir / "saved.json")) << when;
  };
  ASSERT_TRUE(writer.save(res));
  same("no frame-set");
  for (int i = 0; i < 3; ++i) {
    FrameSetFusionRecord f = sample.framesets[0];
    f.frameset = 7 + i;
    f.timestamp = 3.5 + 0.5 * i;
    res.framesets.push_back(f);
    ASSERT_TRUE(writer.save(res));
    same("frame-sets appended");
  }
  res.framesets[1].people.clear();
  writer.changed(1);
  ASSERT_TRUE(writer.save(res));
  same("a frame-set fused again");
  res.framesets[0].people[0].track = 4;
  res.framesets[2].people[0].filled = true;
  res.tracking = Json{{"filter", "none"}};
  res.complete = true;
  res.floor = sample.floor;
  writer.changedAll();
  ASSERT_TRUE(writer.save(res));
  same("tracked and complete");
}

// A save that is not due leaves the file as it was (valid, the earlier frame-sets) until a save
// is due or forced; maxShare 0 makes no unforced save due after the first.
TEST(FusionResultsWriter, SkipsSavesThatAreNotDueUntilForced) {
  test::TempDir dir;
  FusionResults res = sampleResults();
  FusionResultsWriter writer(dir / "written.json", 0.0);
  ASSERT_TRUE(writer.save(res));
  const std::string first = fileBytes(dir / "written.json");
  FrameSetFusionRecord f = res.framesets[0];
  f.frameset = 8;
  res.framesets.push_back(f);
  EXPECT_FALSE(writer.save(res));
  EXPECT_TRUE(writer.pending());
  EXPECT_EQ(fileBytes(dir / "written.json"), first);
  EXPECT_EQ(loadFusionResults(dir / "written.json").framesets.size(), 1u);
  ASSERT_TRUE(writer.save(res, true));
  EXPECT_FALSE(writer.pending());
  saveFusionResults(res, dir / "saved.json");
  EXPECT_EQ(fileBytes(dir / "written.json"), fileBytes(dir / "saved.json"));
}

// A person's facing and its evidence round-trip; a file without them (written before facing was
// decided) reads with none; a bad cue or confidence names the field.
TEST(FusionResultIo, KeepsEachPersonsFacingAndItsEvidence) {
  FusionResults res = sampleResults();
  PersonFacing facing;
  facing.direction = Eigen::Vector3d(0.6, -0.8, 0.0);
  facing.confidence = 0.82;
  facing.swapped = true;
  FacingEvidence face;
  face.cue = FacingCue::Face;
  face.view = "cam2";
  face.detail = "frontal 3.4";
  face.direction = Eigen::Vector3d(0.0, -1.0, 0.0);
  face.weight = 1.5;
  FacingEvidence motion;
  motion.cue = FacingCue::Motion;
  motion.detail = "0.90 m/s";
  motion.direction = Eigen::Vector3d(0.8, -0.6, 0.0);
  motion.weight = 1.25;
  facing.evidence = {face, motion};
  res.framesets[0].people[0].facing = facing;
  res.facing = {{"cues", "all"}};
  const Json json = fusionResultsToJson(res);
  const FusionResults back = fusionResultsFromJson(json, "fused.json");
  EXPECT_EQ(back.facing, res.facing);
  ASSERT_TRUE(back.framesets[0].people[0].facing);
  const PersonFacing& f = *back.framesets[0].people[0].facing;
  EXPECT_EQ(f.direction, facing.direction);
  EXPECT_EQ(f.confidence, 0.82);
  EXPECT_TRUE(f.swapped);
  ASSERT_EQ(f.evidence.size(), 2u);
  EXPECT_EQ(f.evidence[0].cue, FacingCue::Face);
  EXPECT_EQ(f.evidence[0].view, "cam2");
  EXPECT_EQ(f.evidence[0].detail, "frontal 3.4");
  EXPECT_EQ(f.evidence[0].direction, face.direction);
  EXPECT_EQ(f.evidence[1].cue, FacingCue::Motion);
  EXPECT_TRUE(f.evidence[1].view.empty());
  EXPECT_EQ(f.evidence[1].weight, 1.25);

  Json old = json;
  old.erase("facing");
  old["framesets"][0]["people"][0].erase("facing");
  const FusionResults before = fusionResultsFromJson(old, "old.json");
  EXPECT_TRUE(before.facing.is_null());
  EXPECT_FALSE(before.framesets[0].people[0].facing);

  Json bad = json;
  bad["framesets"][0]["people"][0]["facing"]["evidence"][0]["cue"] = "smell";
  EXPECT_THROW(
      {
        try {
          fusionResultsFromJson(bad, "fused.json");
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("evidence.cue"), std::string::npos) << e.what();
          EXPECT_NE(std::string(e.what()).find("smell"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  bad = json;
  bad["framesets"][0]["people"][0]["facing"]["confidence"] = 1.5;
  EXPECT_THROW(fusionResultsFromJson(bad, "fused.json"), Error);
}

}  // namespace
}  // namespace mvreid
