#pragma once
// The studio's side of the annotation tool: it owns core's AnnotationTool, autosaves (through
// the tool's save, atomic) shortly after each change, tells the widgets what changed, and says
// what an edit or a refusal was in the user's language. State and rules are the tool's.

#include <filesystem>
#include <functional>
#include <string>

#include <QObject>
#include <QPointF>
#include <QString>
#include <QTimer>

#include "annotation/annotation_tool.hpp"

namespace mvreid {

class AnnotationSession : public QObject {
  Q_OBJECT
public:
  explicit AnnotationSession(QObject* parent = nullptr);

  // Starts editing `annotations` of `dataset` (whose persons the tool edits), saved to `file`.
  void open(Dataset* dataset, Annotations annotations, std::filesystem::path file);
  void close();
  bool isOpen() const { return tool_.isOpen(); }

  const AnnotationTool& tool() const { return tool_; }
  const Annotations& annotations() const { return tool_.annotations(); }
  const std::filesystem::path& file() const { return file_; }

  // Runs one step of the tool (an edit or a change of state) and tells the widgets what
  // changed: changed() after an edit, personsChanged() when the people did, located() when
  // the frame-set, view, person or joint moved, stateChanged() always.
  ToolResult run(const std::function<ToolResult(AnnotationTool&)>& step);
  // A change of state only (arm a joint, choose a person, a view, an option).
  void update(const std::function<void(AnnotationTool&)>& step);
  // Each returns the edit it crossed (nullptr when there was none); the tool is then where
  // that edit was made.
  const AnnotationEdit* undo();
  const AnnotationEdit* redo();
  const AnnotationEdit* jumpTo(std::size_t position);

  // Scripted edits at a given place (tests, the studio's self-test); the tool's state is kept.
  void setJoint(int frameset, const std::string& camera, const std::string& person, int joint, QPointF pixel);
  void clearJoint(int frameset, const std::string& camera, const std::string& person, int joint);

  // What an edit was, for the History: "frame-set 3, 00_12, person B: move left wrist".
  QString describe(const AnnotationEdit& edit) const;
  // What happened, for the status bar ("Placed ...", "Click outside the image of 00_12: ...").
  QString explain(const ToolResult& result) const;

  // Writes now (also called by the autosave timer), merging in another process's edits of the
  // dataset (see AnnotationTool::save; the widgets are told as after an edit). Returns false and
  // emits saveFailed on error, e.g. a conflict with that edit (the edits here stay unsaved).
  bool saveNow();
  bool hasUnsavedChanges() const { return tool_.modified(); }
  // The autosave runs this long after the first unsaved change (not the last: a stream of
  // edits must not postpone it), so at most about this much work is lost to a crash.
  static constexpr int kAutosaveDelayMs = 1000;
  void setAutosaveDelay(int ms) { autosave_.setInterval(ms); }

signals:
  void changed(int frameset);
  void personsChanged();
  void located();
  void stateChanged();
  void saved(const QString& path);
  void saveFailed(const QString& message);

private:
  struct Snapshot {
    std::uint64_t revision;
    int frameset, camera, joint;
    std::string person;
    Persons persons;
  };
  Snapshot snapshot() const;
  void notify(const Snapshot& before, int editedFrameSet);

  AnnotationTool tool_;
  std::filesystem::path file_;
  QTimer autosave_;
};

}  // namespace mvreid
