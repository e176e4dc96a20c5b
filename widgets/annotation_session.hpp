#pragma once
// The user's state while annotating: the dataset's annotations with an undo stack around every
// edit, autosave (atomic, through core's saveAnnotations) shortly after each change, and
// triangulated proposals for a joint marked in two or more views.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QTimer>
#include <QUndoStack>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"
#include "widgets/camera_view.hpp"

namespace mvreid {

struct ViewProposal {
  std::size_t camera = 0;  // rig index
  JointProposal proposal;
};

class AnnotationSession : public QObject {
  Q_OBJECT
public:
  explicit AnnotationSession(QObject* parent = nullptr);

  // Starts editing `annotations` of `dataset`, saved to `file`; clears the undo history.
  void open(const Dataset* dataset, Annotations annotations, std::filesystem::path file);
  void close();
  bool isOpen() const { return dataset_ != nullptr; }

  const Annotations& annotations() const { return annotations_; }
  const std::filesystem::path& file() const { return file_; }
  QUndoStack* undoStack() { return &undo_; }

  // Edits, each one undoable. `person` must be non-empty.
  void setJoint(int frameset, const std::string& camera, const std::string& person, int joint, QPointF pixel);
  void clearJoint(int frameset, const std::string& camera, const std::string& person, int joint);
  void toggleVisibility(int frameset, const std::string& camera, const std::string& person, int joint);
  void swapLeftRight(int frameset, const std::string& camera, const std::string& person);
  // Copies every annotation of `from` that `to` lacks (one undo step); returns how many.
  int copyFromFrameSet(int from, int to);
  void assignIdentity(int frameset, const std::string& camera, const std::string& person, const std::string& newPerson);
  // Annotates `person` in one view with a detection's valid joints (as visible); one undo step.
  void annotateFromSkeleton(int frameset, const std::string& camera, const std::string& person, const Skeleton2D& skeleton);
  // Accepts the proposals of one joint in every view lacking it (one undo step); returns how many.
  int acceptProposals(int frameset, const std::string& person, int joint);

  // Where joint `joint` of `person` lands in the views that lack it, triangulated from the views
  // where it is marked (at least two); empty otherwise.
  std::vector<ViewProposal> proposals(int frameset, const std::string& person, int joint) const;

  // Writes now (also called by the autosave timer). Returns false and emits saveFailed on error.
  bool saveNow();
  bool hasUnsavedChanges() const { return dirty_; }
  // The autosave runs this long after the first unsaved change (not the last: a stream of
  // edits must not postpone it), so at most about this much work is lost to a crash.
  static constexpr int kAutosaveDelayMs = 1000;
  void setAutosaveDelay(int ms) { autosave_.setInterval(ms); }

signals:
  void changed(int frameset);
  void saved(const QString& path);
  void saveFailed(const QString& message);

private:
  friend class AnnotationEditCommand;
  void replace(int frameset, const std::string& camera, const std::string& person,
               const std::optional<PersonAnnotation>& value);
  void edit(int frameset, const std::string& camera, const std::string& person, const PersonAnnotation& after,
            const QString& text);
  PersonAnnotation current(int frameset, const std::string& camera, const std::string& person) const;
  void touched(int frameset);

  const Dataset* dataset_ = nullptr;
  Annotations annotations_;
  std::filesystem::path file_;
  QUndoStack undo_;
  QTimer autosave_;
  bool dirty_ = false;
};

}  // namespace mvreid
