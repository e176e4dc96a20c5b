#pragma once
// The studio's annotation handling in one place: the camera views' clicks, drags and Shift+clicks
// and the Edit menu's keys become operations of the annotation tool (core/annotation/
// annotation_tool.hpp) on the session, as MITK's tools take the views' events themselves; undo and
// redo, identity assignment and what the tool answers (said through message()). The main window
// only hands it the views and the panel; which detection a Shift+click picked is core's rule
// (overlay/view_overlays.hpp, pickedDetection).

#include <functional>
#include <string>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>

#include "overlay/view_overlays.hpp"

class QAction;
class QMenu;
class QWidget;

namespace mvreid {

class AnnotationPanel;
class AnnotationSession;
class CameraView;
struct ToolResult;

class AnnotationController : public QObject {
  Q_OBJECT
 public:
  // `overlays` gives what the views show now (the frame-set, the current run).
  AnnotationController(AnnotationSession* session, std::function<FrameSetOverlayInput()> overlays,
                       QObject* parent = nullptr);

  // The views whose events are the tool's; `panel` adds persons and assigns the chosen identity.
  void setViews(const std::vector<CameraView*>& views);
  void setPanel(AnnotationPanel* panel) { panel_ = panel; }
  // Undo, redo and every editing key, into `edit`; shortcuts act while `window` is active.
  void addEditActions(QMenu* edit, QWidget* window);

  // As MainWindow::assignIdentity says.
  bool assignIdentity(const std::string& person, bool everyView, QString* error = nullptr);
  // A click waiting to tell whether it is a double click, reported now (before anything else).
  void flushClicks();

 signals:
  void message(const QString& text, int timeoutMs);
  // The views should show the annotations again (a drag the tool refused).
  void refreshRequested();

 private:
  // The keys that act on the view under the mouse.
  enum ViewKey { ClearJoint, ToggleVisibility, SwapLeftRight, AcceptProposal, AcceptViewProposals };
  bool active() const;
  void onJointPlaced(int camera, int joint, QPointF pixel);
  void onJointMoved(int camera, int joint, QPointF from, QPointF to);
  void onDetectionPicked(int camera, const Skeleton2D& skeleton);
  void editCurrentJoint(ViewKey key);
  void showResult(const ToolResult& result, const QString& done);
  void updateUndo();

  AnnotationSession* session_;
  std::function<FrameSetOverlayInput()> overlays_;
  AnnotationPanel* panel_ = nullptr;
  std::vector<CameraView*> views_;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
};

}  // namespace mvreid
