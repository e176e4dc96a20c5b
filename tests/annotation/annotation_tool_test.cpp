#include "annotation/annotation_tool.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "annotation/annotation_fixture.hpp"
#include "dataset/persons.hpp"
#include "geometry/triangulation.hpp"
#include "support/test_support.hpp"

namespace mvreid {
namespace {

class AnnotationToolTest : public ::testing::Test {
protected:
  void SetUp() override {
    dataset_ = test::annotationDataset();
    tool_.open(&dataset_, {});
    tool_.setSequenceMode(false);
  }
  const Camera& cam(std::size_t c) const { return dataset_.rig.cameras[c]; }
  const JointAnnotation* joint(int frameset, std::size_t c, const std::string& person, int j) const {
    const PersonAnnotation* a = findAnnotation(tool_.annotations(), frameset, cam(c).id, person);
    return a && a->joints[static_cast<std::size_t>(j)].labelled() ? &a->joints[static_cast<std::size_t>(j)] : nullptr;
  }
  // Marks every joint of `s` in views `views` of the current frame-set with sequence mode on.
  void markAll(const Skeleton3D& s, std::initializer_list<std::size_t> views) {
    tool_.setSequenceMode(true);
    for (std::size_t c : views) {
      tool_.armJoint(0);
      for (int j = 0; j < kJointCount; ++j) ASSERT_TRUE(tool_.place(c, test::seen(dataset_.rig, c, s, j)));
    }
    tool_.setSequenceMode(false);
  }

  Dataset dataset_;
  AnnotationTool tool_;
};

TEST_F(AnnotationToolTest, OpensOnTheFirstFrameSetAndPerson) {
  EXPECT_EQ(tool_.frameset(), 10);
  EXPECT_EQ(tool_.person(), "A");
  EXPECT_TRUE(tool_.personListed());
  EXPECT_FALSE(tool_.modified());
  // A fresh import lists nobody: the tool waits for a person instead of inventing one.
  Dataset empty = test::annotationDataset();
  empty.persons.clear();
  AnnotationTool tool;
  tool.open(&empty, {});
  EXPECT_EQ(tool.person(), "");
  EXPECT_EQ(tool.place(0, {100, 100}).status, ToolStatus::NoPerson);
  tool.setPerson("p1");
  EXPECT_EQ(tool.place(0, {100, 100}).status, ToolStatus::NoPerson);  // not a listed person
  EXPECT_TRUE(tool.annotations().items.empty());
  EXPECT_EQ(tool.history().size(), 0u);
}

TEST_F(AnnotationToolTest, ClicksOffTheImageNeverPlace) {
  tool_.armJoint(3);
  const double w = cam(1).width, h = cam(1).height;
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(-0.6, 10), Eigen::Vector2d(10, -3), Eigen::Vector2d(w - 0.4, 10),
                                    Eigen::Vector2d(10, h), Eigen::Vector2d(-209.7, 300)}) {
    const ToolResult r = tool_.place(1, px);
    EXPECT_EQ(r.status, ToolStatus::OutsideImage) << px.transpose();
    EXPECT_EQ(r.camera, cam(1).id);
  }
  EXPECT_TRUE(tool_.annotations().items.empty());
  EXPECT_EQ(tool_.history().size(), 0u);
  // The extent's own border is on the image (pixel centres are integers).
  EXPECT_TRUE(tool_.place(1, {-0.5, h - 0.5}));
  EXPECT_EQ(*joint(10, 1, "A", 3), (JointAnnotation{-0.5, h - 0.5, Visibility::Visible}));
}

TEST_F(AnnotationToolTest, SequenceModeArmsTheNextMissingJointOfTheView) {
  tool_.setSequenceMode(true);
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {100, 100}));
  EXPECT_EQ(tool_.armedJoint(), 1);
  tool_.armJoint(5);
  ASSERT_TRUE(tool_.place(0, {120, 100}));
  EXPECT_EQ(tool_.armedJoint(), 6);
  // Head and neck... placed: from the last joint the search wraps and skips the placed ones.
  tool_.armJoint(13);
  ASSERT_TRUE(tool_.place(0, {130, 400}));
  EXPECT_EQ(tool_.armedJoint(), 1);
  // Another view starts from its own first missing joint after the armed one.
  ASSERT_TRUE(tool_.place(1, {100, 100}));
  EXPECT_EQ(tool_.armedJoint(), 2);
  EXPECT_EQ(tool_.camera(), 1);
}

TEST_F(AnnotationToolTest, DragIsOneMoveClampedToTheImage) {
  tool_.armJoint(2);
  ASSERT_TRUE(tool_.place(0, {100, 100}));
  ASSERT_TRUE(tool_.toggleVisibility(0));
  const ToolResult r = tool_.move(0, 2, {-50, 5000});
  ASSERT_TRUE(r);
  EXPECT_EQ(*joint(10, 0, "A", 2), (JointAnnotation{-0.5, cam(0).height - 0.5, Visibility::Occluded}));
  ASSERT_EQ(tool_.history().size(), 3u);
  EXPECT_EQ(tool_.history().edits().back().action, EditAction::Move);
  EXPECT_EQ(tool_.move(0, 7, {10, 10}).status, ToolStatus::NotLabelled);  // nothing to drag
  EXPECT_EQ(tool_.move(0, 2, {-50, 5000}).status, ToolStatus::Unchanged);
}

TEST_F(AnnotationToolTest, KeysActOnTheViewAndJointGiven) {
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));
  ASSERT_TRUE(tool_.place(1, {20, 20}));
  tool_.armJoint(4);
  ASSERT_TRUE(tool_.place(1, {30, 30}));
  // Delete in view 0 with the mouse over the head: the head of view 0 goes, view 1 keeps it.
  ASSERT_TRUE(tool_.clear(0, 0));
  EXPECT_FALSE(joint(10, 0, "A", 0));
  EXPECT_TRUE(joint(10, 1, "A", 0));
  // Without a joint under the mouse the armed one: the wrist in view 1.
  ASSERT_TRUE(tool_.toggleVisibility(1));
  EXPECT_EQ(joint(10, 1, "A", 4)->visibility, Visibility::Occluded);
  EXPECT_EQ(tool_.clear(0).status, ToolStatus::NotLabelled);
  // M swaps the person's sides in that view only.
  ASSERT_TRUE(tool_.swapLeftRight(1));
  EXPECT_FALSE(joint(10, 1, "A", 4));
  EXPECT_EQ(joint(10, 1, "A", static_cast<int>(Joint::LeftWrist))->x, 30);
}

TEST_F(AnnotationToolTest, UndoAndRedoGoBackToWhereTheEditWasMade) {
  tool_.armJoint(static_cast<int>(Joint::LeftWrist));
  ASSERT_TRUE(tool_.place(2, {200, 300}));
  tool_.setFrameSet(12);
  tool_.setCamera(0);
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.addPerson({}));
  EXPECT_EQ(tool_.person(), "C");
  ASSERT_TRUE(tool_.place(3, {50, 60}));

  const AnnotationEdit* e = tool_.undo();  // the head of C in frame-set 12
  ASSERT_TRUE(e);
  EXPECT_EQ(e->action, EditAction::Place);
  EXPECT_EQ(tool_.frameset(), 12);
  EXPECT_EQ(tool_.camera(), 3);
  ASSERT_TRUE(tool_.undo());  // adding C: C is gone, the tool goes on with a listed person
  EXPECT_FALSE(findPerson(tool_.persons(), "C"));
  EXPECT_FALSE(findPerson(dataset_.persons, "C"));
  EXPECT_TRUE(tool_.personListed());
  e = tool_.undo();  // the left wrist of A in frame-set 10, view 2
  ASSERT_TRUE(e);
  EXPECT_EQ(tool_.frameset(), 10);
  EXPECT_EQ(tool_.camera(), 2);
  EXPECT_EQ(tool_.person(), "A");
  EXPECT_EQ(tool_.armedJoint(), static_cast<int>(Joint::LeftWrist));
  EXPECT_TRUE(tool_.annotations().items.empty());
  EXPECT_FALSE(tool_.undo());

  tool_.setFrameSet(11);
  ASSERT_TRUE(tool_.redo());
  EXPECT_EQ(tool_.frameset(), 10);
  EXPECT_EQ(joint(10, 2, "A", static_cast<int>(Joint::LeftWrist))->x, 200);
  EXPECT_EQ(tool_.jumpTo(3)->action, EditAction::Place);
  EXPECT_EQ(tool_.person(), "C");
  EXPECT_EQ(tool_.frameset(), 12);
  EXPECT_TRUE(joint(12, 3, "C", 0));
  tool_.jumpTo(0);
  EXPECT_TRUE(tool_.annotations().items.empty());
  EXPECT_EQ(dataset_.persons.size(), 2u);
}

TEST_F(AnnotationToolTest, ProposalsAreAcceptedOneByOnePerViewOrEverywhere) {
  const Skeleton3D s = test::standingSkeleton();
  markAll(s, {0, 1});
  // The right wrist is marked in view 2 too, where the left one is: its proposal warns.
  const int wrist = static_cast<int>(Joint::RightWrist);
  tool_.armJoint(wrist);
  ASSERT_TRUE(tool_.place(2, test::seen(dataset_.rig, 2, s, static_cast<int>(Joint::LeftWrist))));
  auto props = tool_.proposals();
  ASSERT_EQ(props.size(), 2u * kJointCount - 1);
  for (const JointProposal& p : props) EXPECT_EQ(p.warning, p.joint == wrist) << p.joint;

  // A: the armed joint in one view.
  tool_.armJoint(0);
  ToolResult r = tool_.acceptProposal(2);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.count, 1);
  EXPECT_LT((Eigen::Vector2d(joint(10, 2, "A", 0)->x, joint(10, 2, "A", 0)->y) - test::seen(dataset_.rig, 2, s, 0)).norm(), 1e-6);
  EXPECT_EQ(tool_.acceptProposal(2).status, ToolStatus::NoProposal);
  // A view: everything but the warned wrist.
  r = tool_.acceptViewProposals(3);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.count, kJointCount - 1);
  EXPECT_EQ(r.skipped, 1);
  EXPECT_FALSE(joint(10, 3, "A", wrist));
  EXPECT_EQ(tool_.acceptViewProposals(3).skipped, 1);
  // A on the warned one accepts it: the user looked at it.
  EXPECT_TRUE(tool_.acceptProposal(3, wrist));
  // Everywhere: the rest of view 2.
  r = tool_.acceptAllProposals();
  ASSERT_TRUE(r);
  EXPECT_EQ(r.count, kJointCount - 2);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_EQ(tool_.history().edits().back().action, EditAction::AcceptAllProposals);
  // Each accepted joint is the core's triangulation of the marks, projected by the core.
  for (int j = 0; j < kJointCount; ++j) {
    if (j == wrist) continue;
    std::vector<Observation> obs;
    for (std::size_t c : {0u, 1u}) obs.push_back({c, Eigen::Vector2d(joint(10, c, "A", j)->x, joint(10, c, "A", j)->y), 1.0});
    const auto point = triangulate(dataset_.rig, obs);
    ASSERT_TRUE(point);
    for (std::size_t c : {2u, 3u}) {
      const Eigen::Vector2d expected = *projectPoint(cam(c), *point.point);
      EXPECT_LT((Eigen::Vector2d(joint(10, c, "A", j)->x, joint(10, c, "A", j)->y) - expected).norm(), 1e-9) << j;
    }
  }
  // Undo takes the whole acceptance back in one step.
  tool_.undo();
  EXPECT_EQ(findAnnotation(tool_.annotations(), 10, cam(2).id, "A")->joints[5].visibility, Visibility::Unlabelled);
}

TEST_F(AnnotationToolTest, ViewsWithoutAnImageTakeNothing) {
  const Skeleton3D s = test::standingSkeleton();
  markAll(s, {0, 1});
  tool_.setImageUnavailable(10, 2, true);
  EXPECT_EQ(tool_.place(2, {100, 100}).status, ToolStatus::NoImage);
  EXPECT_EQ(tool_.acceptViewProposals(2).status, ToolStatus::NoImage);
  ASSERT_TRUE(tool_.acceptAllProposals());
  EXPECT_FALSE(findAnnotation(tool_.annotations(), 10, cam(2).id, "A"));
  EXPECT_TRUE(findAnnotation(tool_.annotations(), 10, cam(3).id, "A"));
  EXPECT_EQ(tool_.jointStates()[2][0], JointState::NoImage);
  tool_.setImageUnavailable(10, 2, false);
  EXPECT_EQ(tool_.jointStates()[2][0], JointState::Proposed);
}

TEST_F(AnnotationToolTest, CopyPreviousFillsOnlyMissingJoints) {
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));
  tool_.armJoint(1);
  ASSERT_TRUE(tool_.place(0, {10, 30}));
  tool_.setPerson("B");
  ASSERT_TRUE(tool_.place(1, {40, 30}));
  tool_.setFrameSet(11);
  tool_.setPerson("A");
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {15, 12}));  // the head moved: it stays where it is now
  const ToolResult r = tool_.copyPrevious();
  ASSERT_TRUE(r);
  EXPECT_EQ(r.count, 2);  // A's neck in view 0 and B's neck in view 1
  EXPECT_EQ(joint(11, 0, "A", 0)->x, 15);
  EXPECT_EQ(joint(11, 0, "A", 1)->y, 30);
  EXPECT_EQ(joint(11, 1, "B", 1)->x, 40);
  EXPECT_EQ(tool_.copyPrevious().status, ToolStatus::NothingToCopy);
  tool_.setFrameSet(10);
  EXPECT_EQ(tool_.copyPrevious().status, ToolStatus::NothingToCopy);  // the first has no previous
}

TEST_F(AnnotationToolTest, CarryForwardProposesThePreviousSkeleton) {
  const Skeleton3D s = test::standingSkeleton();
  markAll(s, {0, 1});
  tool_.setFrameSet(11);
  EXPECT_TRUE(tool_.proposals().empty());
  tool_.setCarryForward(true);
  EXPECT_EQ(tool_.proposals().size(), 4u * kJointCount);
  ASSERT_TRUE(tool_.acceptAllProposals());
  EXPECT_EQ(tool_.progress(11).joints, 4 * kJointCount);
  EXPECT_LT((Eigen::Vector2d(joint(11, 2, "A", 7)->x, joint(11, 2, "A", 7)->y) - test::seen(dataset_.rig, 2, s, 7)).norm(), 1e-6);
}

TEST_F(AnnotationToolTest, OneIdentityPerView) {
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));
  ASSERT_TRUE(tool_.place(1, {20, 10}));
  tool_.setPerson("B");
  ASSERT_TRUE(tool_.place(1, {60, 10}));
  tool_.setPerson("A");
  tool_.setCamera(0);
  // B is in view 1 already: A cannot become B in every view, nor anywhere (nothing changes).
  ToolResult r = tool_.assignIdentity("B", true);
  EXPECT_EQ(r.status, ToolStatus::IdentityTaken);
  EXPECT_EQ(r.camera, cam(1).id);
  EXPECT_EQ(tool_.history().size(), 3u);
  // In view 0 alone it can; the tool goes on with B.
  ASSERT_TRUE(tool_.assignIdentity("B", false));
  EXPECT_TRUE(joint(10, 0, "B", 0));
  EXPECT_FALSE(findAnnotation(tool_.annotations(), 10, cam(0).id, "A"));
  EXPECT_EQ(tool_.person(), "B");
  EXPECT_EQ(tool_.assignIdentity("Nobody", false).status, ToolStatus::Refused);
  tool_.undo();
  EXPECT_EQ(tool_.person(), "A");
  EXPECT_TRUE(joint(10, 0, "A", 0));
}

TEST_F(AnnotationToolTest, PickedDetectionsBecomeAnnotationsOnTheImageOnly) {
  const Skeleton3D s = test::standingSkeleton();
  PickedSkeleton picked;
  picked.frameset = 10;
  picked.camera = 2;
  for (int j = 0; j < kJointCount; ++j) {
    picked.skeleton.joints[static_cast<std::size_t>(j)] = test::seen(dataset_.rig, 2, s, j);
    picked.skeleton.valid[static_cast<std::size_t>(j)] = true;
  }
  picked.skeleton.joints[13] = Eigen::Vector2d(-40, 200);  // a detection's ankle off the image
  tool_.pick(picked);
  // A new person straight from the detection: one edit.
  const ToolResult r = tool_.addPerson({"", "", "grey coat"}, true);
  ASSERT_TRUE(r);
  EXPECT_EQ(tool_.person(), "C");
  EXPECT_EQ(tool_.history().size(), 1u);
  const PersonAnnotation* a = findAnnotation(tool_.annotations(), 10, cam(2).id, "C");
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->joints[13].labelled());
  EXPECT_EQ(a->joints[0].x, picked.skeleton.joints[0].x());
  EXPECT_FALSE(tool_.picked());
  // The same detection again for C in the same view is refused by the identity rule.
  tool_.pick(picked);
  EXPECT_EQ(tool_.assignIdentity("C", false).status, ToolStatus::IdentityTaken);
  // A fused skeleton, with every view: A takes all of them.
  picked.everyView.resize(4);
  for (std::size_t c = 0; c < 4; ++c) {
    Skeleton2D v;
    for (int j = 0; j < kJointCount; ++j) {
      v.joints[static_cast<std::size_t>(j)] = test::seen(dataset_.rig, c, s, j);
      v.valid[static_cast<std::size_t>(j)] = true;
    }
    picked.everyView[c] = v;
  }
  tool_.pick(picked);
  ASSERT_TRUE(tool_.assignIdentity("A", true));
  EXPECT_EQ(tool_.progress(10).annotatedViews, 4);
  EXPECT_EQ(tool_.history().edits().back().action, EditAction::AnnotateFromDetection);
  EXPECT_EQ(tool_.person(), "A");
}

TEST_F(AnnotationToolTest, PersonsEditsAreUndoable) {
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));
  tool_.setPerson("B");
  ASSERT_TRUE(tool_.place(1, {20, 10}));
  ASSERT_TRUE(tool_.namePerson("B", "Bea"));
  ASSERT_TRUE(tool_.describePerson("B", "red coat"));
  EXPECT_EQ(dataset_.persons[1], (DatasetPerson{"B", "Bea", "red coat"}));
  ASSERT_TRUE(tool_.mergePersons("B", "A"));
  EXPECT_EQ(tool_.person(), "A");
  EXPECT_EQ(dataset_.persons.size(), 1u);
  EXPECT_TRUE(joint(10, 1, "A", 0));
  EXPECT_EQ(tool_.removePerson("Q").status, ToolStatus::Refused);
  ASSERT_TRUE(tool_.removePerson("A"));
  EXPECT_TRUE(tool_.annotations().items.empty());
  EXPECT_EQ(tool_.person(), "");
  tool_.undo();
  tool_.undo();
  EXPECT_EQ(dataset_.persons.size(), 2u);
  EXPECT_TRUE(joint(10, 1, "B", 0));
  EXPECT_TRUE(joint(10, 0, "A", 0));
  ASSERT_TRUE(tool_.changePersonId("B", "bea"));
  EXPECT_TRUE(joint(10, 1, "bea", 0));
}

TEST_F(AnnotationToolTest, ProgressAndNextIncomplete) {
  const Skeleton3D s = test::standingSkeleton();
  EXPECT_EQ(tool_.nextIncomplete(10), 11);
  markAll(s, {0, 1});
  FrameSetProgress p = tool_.progress(10);
  EXPECT_EQ(p.views, 4);
  EXPECT_EQ(p.annotatedViews, 2);
  EXPECT_EQ(p.persons, 1);
  EXPECT_EQ(p.joints, 2 * kJointCount);
  EXPECT_EQ(p.expectedJoints, 4 * kJointCount);
  EXPECT_FALSE(p.complete());
  ASSERT_TRUE(tool_.acceptAllProposals());
  EXPECT_TRUE(tool_.progress(10).complete());
  EXPECT_EQ(tool_.nextIncomplete(12), 11);  // wraps, and skips the complete one
  EXPECT_EQ(tool_.nextIncomplete(11), 12);
  // All joints of every view are in the list's states.
  const auto states = tool_.jointStates();
  ASSERT_EQ(states.size(), 4u);
  for (const auto& view : states)
    for (JointState st : view) EXPECT_EQ(st, JointState::Visible);
}

TEST_F(AnnotationToolTest, SaveWritesAnnotationsAndPersons) {
  test::TempDir tmp;
  dataset_.folder = tmp.path();
  ASSERT_TRUE(tool_.addPerson({"", "Carl", ""}));
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));
  EXPECT_TRUE(tool_.modified());
  tool_.save(tmp / kAnnotationsFileName);
  EXPECT_FALSE(tool_.modified());
  const Annotations onDisk = loadAnnotations(tmp / kAnnotationsFileName);
  EXPECT_EQ(onDisk.items, tool_.annotations().items);
  const Dataset d = datasetFromJson(readJsonFile(tmp / kDatasetFileName), "dataset.json");
  EXPECT_EQ(d.persons, tool_.persons());
  tool_.undo();
  EXPECT_TRUE(tool_.modified());
}

// Another process (the CLI) edits the dataset while it is open here: its people, views and joints
// join the document at the next save and the edits here are kept, both on disk; the same joint
// changed on both sides is not written over, and the edit here stays unsaved.
TEST_F(AnnotationToolTest, SaveMergesAnotherProcesssEditsAndRefusesConflicts) {
  test::TempDir tmp;
  const std::filesystem::path file = tmp / kAnnotationsFileName;
  dataset_.folder = tmp.path();
  saveDataset(dataset_, tmp.path());
  tool_.open(&dataset_, {});  // what the folder holds: no annotations yet
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {10, 10}));  // person A's head, frame-set 10, the first camera
  const JointAnnotation headHere = findAnnotation(tool_.annotations(), 10, cam(0).id, "A")->joints[0];
  // The other process's edit goes through the store as the CLI's does (locked, read, written).
  auto otherProcess = [&](const std::function<void(Dataset&, Annotations&)>& edit) {
    Dataset other = loadDataset(tmp.path(), {.checkImages = false, .checkImageSizes = false});
    const Persons before = other.persons;
    Annotations a = std::filesystem::exists(file) ? loadAnnotations(file) : Annotations{};
    edit(other, a);
    saveAnnotatedDataset(other, before, a, file);
  };
  const JointAnnotation neckThere{15, 15, Visibility::Occluded};
  otherProcess([&](Dataset& d, Annotations& a) {
    addPerson(d.persons, {"C", "", "red coat"});
    setJoint(a, 11, cam(1).id, "C", 3, {20, 20, Visibility::Visible});
    setJoint(a, 10, cam(0).id, "A", 1, neckThere);  // the view annotated here, another joint
  });
  EXPECT_EQ(tool_.save(file), 3);  // person C, C's view, A's view with the neck
  EXPECT_FALSE(tool_.modified());
  const Annotations onDisk = loadAnnotations(file);
  EXPECT_EQ(onDisk.items, tool_.annotations().items);
  ASSERT_TRUE(findAnnotation(onDisk, 11, cam(1).id, "C"));
  EXPECT_EQ(findAnnotation(onDisk, 11, cam(1).id, "C")->joints[3], (JointAnnotation{20, 20, Visibility::Visible}));
  const PersonAnnotation* a = findAnnotation(onDisk, 10, cam(0).id, "A");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->joints[0], headHere);
  EXPECT_EQ(a->joints[1], neckThere);
  const Dataset reloaded = loadDataset(tmp.path(), {.checkImages = false, .checkImageSizes = false});
  ASSERT_TRUE(reloaded.findPerson("C"));
  EXPECT_EQ(reloaded.findPerson("C")->description, "red coat");
  EXPECT_EQ(reloaded.persons, tool_.persons());

  // Both move A's head in that view: refused, naming the dataset, the view's person and the joint.
  tool_.armJoint(0);
  ASSERT_TRUE(tool_.place(0, {12, 12}));
  const JointAnnotation headThere{30, 30, Visibility::Visible};
  otherProcess([&](Dataset&, Annotations& a) { setJoint(a, 10, cam(0).id, "A", 0, headThere); });
  EXPECT_EQ(test::errorText([&] { tool_.save(file); }),
            tmp.path().string() + ": frame-set 10, camera \"" + cam(0).id +
                "\", person \"A\": joints.head: changed here and by another process: nothing written over the "
                "other edit; the edits here are kept, unsaved");
  EXPECT_TRUE(tool_.modified());
  EXPECT_EQ(findAnnotation(loadAnnotations(file), 10, cam(0).id, "A")->joints[0], headThere);
  EXPECT_NE(findAnnotation(tool_.annotations(), 10, cam(0).id, "A")->joints[0], headThere);
}

}  // namespace
}  // namespace mvreid
