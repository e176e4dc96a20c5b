#pragma once
// The annotation tool: the user's state while marking ground truth (frame-set, the view under
// the mouse, the person, the armed joint, sequence mode, carry-forward, a picked detection)
// and the rules every edit follows, over a document of annotations and persons with its undo
// history. Qt-free; the studio's panel and camera views are thin widgets over it (the split
// of MITK's mitkPaintbrushTool and QmitkPaintbrushToolGUI).
//
// The rules:
// - a joint is only placed on an image that is shown, inside its extent, for a listed person;
// - a drag moves a joint and is one edit, clamped to the image;
// - a person is annotated at most once per view (identityTaken);
// - proposals come from two or more marked views (or the previous frame-set carried forward)
//   and land on the image; accepting many at once leaves out those above the warning threshold;
// - every edit records where it was made, and undo and redo go back there.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "annotation/annotation_history.hpp"
#include "annotation/annotation_progress.hpp"
#include "annotation/joint_proposals.hpp"
#include "dataset/dataset.hpp"

namespace mvreid {

enum class ToolStatus {
  Done,
  NoDataset,       // nothing open
  NoPerson,        // no current person (add one first)
  NoView,          // no such view
  NoImage,         // the view's image is missing or unreadable
  OutsideImage,    // the click was not on the image
  NotLabelled,     // the joint is not marked in that view
  NoProposal,      // nothing proposed there
  NothingToCopy,   // the previous frame-set has nothing this one lacks (or there is none)
  NothingPicked,   // no detection picked
  IdentityTaken,   // the identity is already annotated in that view (camera names it)
  Unchanged,       // the edit would change nothing
  Refused,         // a persons rule; message says which
};

struct ToolResult {
  ToolResult() = default;
  explicit ToolResult(ToolStatus s) : status(s) {}

  ToolStatus status = ToolStatus::Done;
  int count = 0;        // joints or views changed
  int skipped = 0;      // proposals left out for their warning
  std::string camera;   // the view concerned (IdentityTaken)
  std::string person;   // the person concerned
  std::string message;  // Refused: the rule's own words
  explicit operator bool() const { return status == ToolStatus::Done; }
};

// A joint's state in one view, as the joint list shows it.
enum class JointState { Missing, Visible, Occluded, Proposed, ProposedWarning, NoImage };

// A detection picked in a view (Shift+click): its skeleton there and, for a fused skeleton,
// its reprojection in every view (index = rig camera).
struct PickedSkeleton {
  int frameset = -1;
  std::size_t camera = 0;
  Skeleton2D skeleton;
  std::vector<std::optional<Skeleton2D>> everyView;  // empty for a single-view detection
};

class AnnotationTool {
public:
  // Starts on `dataset` (its persons are edited in place) with `annotations`; clears history.
  void open(Dataset* dataset, Annotations annotations);
  void close();
  bool isOpen() const { return dataset_ != nullptr; }
  const Dataset* dataset() const { return dataset_; }
  const Annotations& annotations() const { return document_.annotations; }
  const Persons& persons() const { return document_.persons; }

  // --- state ---------------------------------------------------------------------------------
  void setFrameSet(int frameset);
  int frameset() const { return frameset_; }
  // The view keys act on: the one under the mouse (or the last one clicked).
  void setCamera(int camera);
  int camera() const { return camera_; }
  const std::string& cameraId() const;
  // Any id; only a listed person can be annotated.
  void setPerson(const std::string& person);
  const std::string& person() const { return person_; }
  bool personListed() const;
  void armJoint(int joint);
  int armedJoint() const { return armed_; }
  void setSequenceMode(bool on) { sequence_ = on; }
  bool sequenceMode() const { return sequence_; }
  void setCarryForward(bool on) { carryForward_ = on; }
  bool carryForward() const { return carryForward_; }
  void setWarningThresholdPx(double px) { warningPx_ = px; }
  double warningThresholdPx() const { return warningPx_; }
  // Views whose image cannot be shown (missing, unreadable): nothing is placed or accepted there.
  void setImageUnavailable(int frameset, std::size_t camera, bool unavailable);
  bool imageAvailable(int frameset, std::size_t camera) const;

  // --- marking (the current frame-set and person) ----------------------------------------------
  // Places the armed joint at `pixel` in `camera` (a joint already there moves); in sequence
  // mode the next joint missing in that view is armed afterwards.
  ToolResult place(std::size_t camera, const Eigen::Vector2d& pixel);
  // Moves a placed joint (the end of a drag), clamped to the image.
  ToolResult move(std::size_t camera, int joint, const Eigen::Vector2d& pixel);
  // The joint under the mouse, else the armed one.
  ToolResult clear(std::size_t camera, std::optional<int> joint = std::nullopt);
  ToolResult toggleVisibility(std::size_t camera, std::optional<int> joint = std::nullopt);
  ToolResult swapLeftRight(std::size_t camera);

  // --- proposals -------------------------------------------------------------------------------
  std::vector<JointProposal> proposals() const;
  // The proposal of `joint` (default the armed one) in `camera`.
  ToolResult acceptProposal(std::size_t camera, std::optional<int> joint = std::nullopt);
  // Every proposal of the person in one view, or in every view; those with a warning stay.
  ToolResult acceptViewProposals(std::size_t camera);
  ToolResult acceptAllProposals();
  // Fills the joints the previous frame-set has and this one lacks, for every person and view.
  ToolResult copyPrevious();
  // The frame-set before the current one in time, if any.
  std::optional<int> previousFrameSet() const;

  // --- identities ------------------------------------------------------------------------------
  void pick(PickedSkeleton picked) { picked_ = std::move(picked); }
  void clearPick() { picked_.reset(); }
  const std::optional<PickedSkeleton>& picked() const { return picked_; }
  // Gives `identity` to the picked detection (it becomes that person's annotation in its view,
  // or in every view for a fused skeleton with `everyView`), else to the current person's
  // annotation in the current view (or every view). Continues with that identity.
  ToolResult assignIdentity(const std::string& identity, bool everyView);
  // A new person (id from nextPersonId when empty), current from now on; with a detection
  // picked, it is their annotation at once (one edit).
  ToolResult addPerson(DatasetPerson person, bool fromPicked = false, bool everyView = false);
  ToolResult namePerson(const std::string& id, const std::string& name);
  ToolResult describePerson(const std::string& id, const std::string& description);
  ToolResult changePersonId(const std::string& id, const std::string& newId);
  ToolResult mergePersons(const std::string& from, const std::string& into);
  ToolResult removePerson(const std::string& id);

  // --- what the lists show ---------------------------------------------------------------------
  // Per view (rig index) and joint, for the current person and frame-set.
  std::vector<PerJoint<JointState>> jointStates() const;
  FrameSetProgress progress(int frameset) const;
  std::map<int, FrameSetProgress> progress() const;
  // The next frame-set after `frameset` (in time, wrapping) that is not complete.
  std::optional<int> nextIncomplete(int frameset) const;

  // --- history ---------------------------------------------------------------------------------
  const AnnotationHistory& history() const { return history_; }
  // Both go back to where the edit was made: frame-set, view, person and joint become current.
  const AnnotationEdit* undo();
  const AnnotationEdit* redo();
  // Undoes or redoes until `position` edits are applied; returns the last edit it crossed.
  const AnnotationEdit* jumpTo(std::size_t position);

  // --- saving ----------------------------------------------------------------------------------
  bool modified() const { return history_.revision() != savedRevision_; }
  // Writes the annotations (and the dataset's persons when they changed) as one edit of the
  // dataset store (locked, all or nothing). When another process changed them on disk since they
  // were opened or last saved here, its changes are merged in first (mergeAnnotatedDatasets,
  // field by field): they join the open document and the edits here are kept; returns how many
  // people and views came from it. Where both changed the same field, or one removed what the
  // other changed, nothing is written: an Error naming the dataset folder, the first conflict's
  // person or view and its field; the edits here stay unsaved (modified()).
  int save(const std::filesystem::path& annotationsFile);

private:
  bool viewReady(std::size_t camera, ToolResult& result) const;
  PersonAnnotation current(std::size_t camera) const;
  ToolResult commit(AnnotationEdit edit);
  ToolResult setJointEdit(EditAction action, std::size_t camera, int joint, const JointAnnotation& value);
  ToolResult acceptEdit(EditAction action, std::optional<std::size_t> camera, std::optional<int> joint, bool keepWarnings);
  // Adds the picked skeleton as `identity`'s annotation to `edit` (its view, or every view).
  ToolResult addPickedViews(const std::string& identity, bool everyView, AnnotationEdit& edit) const;
  template <typename Change>
  ToolResult personsEdit(EditAction action, const std::string& id, const std::string& argument, Change change);
  void goTo(const AnnotationEdit& edit);
  // One undo or redo, then to where its edit was made.
  const AnnotationEdit* travel(const AnnotationEdit* (AnnotationHistory::*step)(AnnotationDocument&));
  int nextMissing(std::size_t camera, int after) const;

  Dataset* dataset_ = nullptr;
  AnnotationDocument document_;
  AnnotationHistory history_;
  std::uint64_t savedRevision_ = 0;
  Persons savedPersons_;
  Annotations savedAnnotations_;       // as opened or last saved: the base of a merge
  std::filesystem::path savedFile_;    // the file they are the contents of (empty: not known)
  int frameset_ = -1;
  int camera_ = 0;
  std::string person_;
  int armed_ = 0;
  bool sequence_ = true;
  bool carryForward_ = false;
  double warningPx_ = ProposalOptions{}.warningPx;
  std::set<std::pair<int, std::size_t>> unavailable_;
  std::optional<PickedSkeleton> picked_;
};

}  // namespace mvreid
