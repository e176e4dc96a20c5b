#include "widgets/annotation_controller.hpp"

#include <algorithm>
#include <optional>

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QWidget>

#include "widgets/annotation_panel.hpp"
#include "widgets/annotation_session.hpp"
#include "widgets/camera_view.hpp"

namespace mvreid {

AnnotationController::AnnotationController(AnnotationSession* session, std::function<FrameSetOverlayInput()> overlays,
                                           QObject* parent)
    : QObject(parent), session_(session), overlays_(std::move(overlays)) {
  connect(session_, &AnnotationSession::stateChanged, this, [this] {
    for (auto* v : views_) {
      v->setArmedJoint(session_->tool().isOpen() ? session_->tool().armedJoint() : -1);
      if (!session_->tool().picked()) v->clearPickedOverlay();
    }
    updateUndo();
  });
}

void AnnotationController::setViews(const std::vector<CameraView*>& views) {
  views_ = views;
  for (CameraView* v : views_) {
    v->setArmedJoint(session_->tool().isOpen() ? session_->tool().armedJoint() : -1);
    connect(v, &CameraView::jointPlaced, this, &AnnotationController::onJointPlaced);
    connect(v, &CameraView::jointMoved, this, &AnnotationController::onJointMoved);
    connect(v, &CameraView::detectionPicked, this, &AnnotationController::onDetectionPicked);
  }
}

bool AnnotationController::active() const { return session_->tool().isOpen() && session_->tool().frameset() >= 0; }

void AnnotationController::updateUndo() {
  if (!undo_) return;
  undo_->setEnabled(session_->tool().history().canUndo());
  redo_->setEnabled(session_->tool().history().canRedo());
}

void AnnotationController::addEditActions(QMenu* edit, QWidget* window) {
  undo_ = edit->addAction(tr("&Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setToolTip(tr("Undo the last edit and go to where it was made"));
  connect(undo_, &QAction::triggered, this, [this] {
    flushClicks();
    if (const AnnotationEdit* e = session_->undo()) emit message(tr("Undone: %1").arg(session_->describe(*e)), 5000);
  });
  redo_ = edit->addAction(tr("&Redo"));
  redo_->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
  connect(redo_, &QAction::triggered, this, [this] {
    flushClicks();
    if (const AnnotationEdit* e = session_->redo()) emit message(tr("Redone: %1").arg(session_->describe(*e)), 5000);
  });
  updateUndo();
  edit->addSeparator();
  auto addEdit = [this, edit, window](const QString& text, const QKeySequence& key, const std::function<void()>& f) {
    QAction* a = edit->addAction(text);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, [this, f] {
      flushClicks();
      f();
    });
    window->addAction(a);
    return a;
  };
  addEdit(tr("&Delete joint"), QKeySequence(Qt::Key_Delete), [this] { editCurrentJoint(ClearJoint); });
  addEdit(tr("Toggle &visible/occluded"), QKeySequence(Qt::Key_V), [this] { editCurrentJoint(ToggleVisibility); });
  addEdit(tr("Swap &left and right"), QKeySequence(Qt::Key_M), [this] { editCurrentJoint(SwapLeftRight); });
  addEdit(tr("&Accept proposed joint"), QKeySequence(Qt::Key_A), [this] { editCurrentJoint(AcceptProposal); });
  addEdit(tr("Accept proposals in this &view"), QKeySequence(Qt::CTRL | Qt::Key_A), [this] { editCurrentJoint(AcceptViewProposals); });
  addEdit(tr("Accept proposals in &every view"), QKeySequence(Qt::SHIFT | Qt::Key_A), [this] {
    const ToolResult r = session_->run([](AnnotationTool& t) { return t.acceptAllProposals(); });
    showResult(r, tr("Accepted %n proposed joint(s) in every view", nullptr, r.count));
  });
  edit->addSeparator();
  addEdit(tr("Add &person"), QKeySequence(Qt::Key_P), [this] {
    if (panel_) panel_->addPerson();
  });
  addEdit(tr("Assign &identity"), QKeySequence(Qt::Key_I), [this] {
    if (panel_) panel_->assignChosenIdentity();
  });
  addEdit(tr("&Copy from previous frame-set"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), [this] {
    const ToolResult r = session_->run([](AnnotationTool& t) { return t.copyPrevious(); });
    showResult(r, tr("Copied %n joint(s) from the previous frame-set", nullptr, r.count));
  });
}

void AnnotationController::flushClicks() {
  for (auto* v : views_) v->flushPendingClick();
}

void AnnotationController::showResult(const ToolResult& r, const QString& done) {
  if (!r) {
    emit message(session_->explain(r), 5000);
  } else if (!done.isEmpty()) {
    emit message(r.skipped > 0 ? tr("%1; %n left out for their warning", nullptr, r.skipped).arg(done) : done, 5000);
  }
}

bool AnnotationController::assignIdentity(const std::string& person, bool everyView, QString* error) {
  flushClicks();
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.assignIdentity(person, everyView); });
  if (!r) {
    if (error) *error = session_->explain(r);
    return false;
  }
  emit message(tr("Assigned identity %1 in %n view(s)", nullptr, std::max(1, r.count)).arg(QString::fromStdString(person)), 3000);
  return true;
}

void AnnotationController::onDetectionPicked(int camera, const Skeleton2D& skeleton) {
  if (!active() || camera < 0 || camera >= static_cast<int>(views_.size())) return;
  for (auto* v : views_)
    if (v->cameraIndex() != camera) v->clearPickedOverlay();
  // The overlay the view picked (a fused person brings its reprojection in every view).
  const CameraView* view = views_[static_cast<std::size_t>(camera)];
  const int overlay = view->pickedOverlay();
  OverlaySkeleton picked;
  picked.kind = OverlayKind::Detection;
  picked.skeleton = skeleton;
  if (overlay >= 0 && overlay < static_cast<int>(view->overlays().size())) picked = view->overlays()[static_cast<std::size_t>(overlay)];
  PickedSkeleton chosen = pickedDetection(overlays_(), static_cast<std::size_t>(camera), picked);
  session_->update([&](AnnotationTool& t) {
    t.setCamera(camera);
    t.pick(std::move(chosen));
  });
  emit message(tr("Detection picked: choose its identity and press I, or add a person from it (P)"), 5000);
}

void AnnotationController::onJointPlaced(int camera, int joint, QPointF pixel) {
  if (!active()) return;
  const ToolResult r = session_->run([&](AnnotationTool& t) {
    t.armJoint(joint);
    return t.place(static_cast<std::size_t>(camera), {pixel.x(), pixel.y()});
  });
  showResult(r, {});
}

void AnnotationController::onJointMoved(int camera, int joint, QPointF, QPointF to) {
  if (!active()) return;
  const ToolResult r = session_->run([&](AnnotationTool& t) { return t.move(static_cast<std::size_t>(camera), joint, {to.x(), to.y()}); });
  showResult(r, {});
  if (!r) emit refreshRequested();  // the view shows the annotation as it is
}

void AnnotationController::editCurrentJoint(ViewKey key) {
  if (!active()) return;
  const int camera = session_->tool().camera();
  if (camera < 0 || camera >= static_cast<int>(views_.size())) return;
  const std::size_t c = static_cast<std::size_t>(camera);
  // The joint under the mouse, if any, else the armed one.
  std::optional<int> hovered;
  if (views_[c]->hoveredJoint() >= 0) hovered = views_[c]->hoveredJoint();
  std::optional<int> proposal;
  if (views_[c]->hoveredProposal() >= 0) proposal = views_[c]->hoveredProposal();
  ToolResult r;
  switch (key) {
    case ClearJoint: r = session_->run([&](AnnotationTool& t) { return t.clear(c, hovered); }); break;
    case ToggleVisibility: r = session_->run([&](AnnotationTool& t) { return t.toggleVisibility(c, hovered); }); break;
    case SwapLeftRight: r = session_->run([&](AnnotationTool& t) { return t.swapLeftRight(c); }); break;
    case AcceptProposal:
      r = session_->run([&](AnnotationTool& t) { return t.acceptProposal(c, proposal); });
      showResult(r, tr("Accepted the proposal"));
      return;
    case AcceptViewProposals:
      r = session_->run([&](AnnotationTool& t) { return t.acceptViewProposals(c); });
      showResult(r, tr("Accepted %n proposed joint(s)", nullptr, r.count));
      return;
  }
  showResult(r, {});
}

}  // namespace mvreid
