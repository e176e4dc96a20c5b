#include "annotation_session.hpp"

#include <QCoreApplication>

namespace mvreid {

namespace {

QString jointText(int joint) {
  return joint >= 0 && joint < kJointCount ? QCoreApplication::translate("joints", jointLabel(joint).data()).toLower()
                                           : QString();
}

QString id(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

AnnotationSession::AnnotationSession(QObject* parent) : QObject(parent) {
  autosave_.setSingleShot(true);
  autosave_.setInterval(kAutosaveDelayMs);
  connect(&autosave_, &QTimer::timeout, this, [this] { saveNow(); });
}

void AnnotationSession::open(Dataset* dataset, Annotations annotations, std::filesystem::path file) {
  autosave_.stop();
  tool_.open(dataset, std::move(annotations));
  file_ = std::move(file);
  emit personsChanged();
  emit located();
  emit stateChanged();
}

void AnnotationSession::close() {
  if (hasUnsavedChanges()) saveNow();
  autosave_.stop();
  tool_.close();
  file_.clear();
}

AnnotationSession::Snapshot AnnotationSession::snapshot() const {
  return {tool_.history().revision(), tool_.frameset(), tool_.camera(), tool_.armedJoint(), tool_.person(), tool_.persons()};
}

void AnnotationSession::notify(const Snapshot& before, int editedFrameSet) {
  if (tool_.history().revision() != before.revision) {
    if (!autosave_.isActive()) autosave_.start();
    emit changed(editedFrameSet);
  }
  if (tool_.persons() != before.persons) emit personsChanged();
  if (tool_.frameset() != before.frameset || tool_.camera() != before.camera || tool_.person() != before.person ||
      tool_.armedJoint() != before.joint)
    emit located();
  emit stateChanged();
}

ToolResult AnnotationSession::run(const std::function<ToolResult(AnnotationTool&)>& step) {
  const Snapshot before = snapshot();
  const ToolResult r = step(tool_);
  const auto& edits = tool_.history().edits();
  const bool edited = tool_.history().revision() != before.revision && tool_.history().position() > 0;
  notify(before, edited ? edits[tool_.history().position() - 1].frameset : tool_.frameset());
  return r;
}

void AnnotationSession::update(const std::function<void(AnnotationTool&)>& step) {
  const Snapshot before = snapshot();
  step(tool_);
  notify(before, tool_.frameset());
}

const AnnotationEdit* AnnotationSession::undo() {
  const Snapshot before = snapshot();
  const AnnotationEdit* e = tool_.undo();
  notify(before, e ? e->frameset : tool_.frameset());
  return e;
}

const AnnotationEdit* AnnotationSession::redo() {
  const Snapshot before = snapshot();
  const AnnotationEdit* e = tool_.redo();
  notify(before, e ? e->frameset : tool_.frameset());
  return e;
}

const AnnotationEdit* AnnotationSession::jumpTo(std::size_t position) {
  const Snapshot before = snapshot();
  const AnnotationEdit* e = tool_.jumpTo(position);
  notify(before, e ? e->frameset : tool_.frameset());
  return e;
}

void AnnotationSession::setJoint(int frameset, const std::string& camera, const std::string& person, int joint,
                                 QPointF pixel) {
  run([&](AnnotationTool& t) {
    const Snapshot keep = snapshot();
    const auto c = t.dataset() ? t.dataset()->rig.indexOf(camera) : std::nullopt;
    t.setFrameSet(frameset);
    t.setPerson(person);
    t.armJoint(joint);
    const bool sequence = t.sequenceMode();
    t.setSequenceMode(false);
    const ToolResult r = c ? t.place(*c, {pixel.x(), pixel.y()}) : ToolResult{ToolStatus::NoView};
    t.setSequenceMode(sequence);
    t.setFrameSet(keep.frameset);
    t.setCamera(keep.camera);
    t.setPerson(keep.person);
    t.armJoint(keep.joint);
    return r;
  });
}

void AnnotationSession::clearJoint(int frameset, const std::string& camera, const std::string& person, int joint) {
  run([&](AnnotationTool& t) {
    const Snapshot keep = snapshot();
    const auto c = t.dataset() ? t.dataset()->rig.indexOf(camera) : std::nullopt;
    t.setFrameSet(frameset);
    t.setPerson(person);
    const ToolResult r = c ? t.clear(*c, joint) : ToolResult{ToolStatus::NoView};
    t.setFrameSet(keep.frameset);
    t.setPerson(keep.person);
    return r;
  });
}

QString AnnotationSession::describe(const AnnotationEdit& e) const {
  QStringList where;
  if (e.frameset >= 0) where << tr("frame-set %1").arg(e.frameset);
  if (!e.camera.empty()) where << id(e.camera);
  if (!e.person.empty()) where << tr("person %1").arg(id(e.person));
  const QString joint = jointText(e.joint);
  QString what;
  switch (e.action) {
    case EditAction::Place: what = tr("place %1").arg(joint); break;
    case EditAction::Move: what = tr("move %1").arg(joint); break;
    case EditAction::Clear: what = tr("clear %1").arg(joint); break;
    case EditAction::ToggleVisibility: {
      const bool occluded = !e.changes.empty() && e.changes.front().after &&
                            e.changes.front().after->joints[static_cast<std::size_t>(e.joint)].visibility == Visibility::Occluded;
      what = occluded ? tr("mark %1 occluded").arg(joint) : tr("mark %1 visible").arg(joint);
      break;
    }
    case EditAction::SwapLeftRight: what = tr("swap left and right"); break;
    case EditAction::AcceptProposal: what = tr("accept proposed %1").arg(joint); break;
    case EditAction::AcceptViewProposals: what = tr("accept %n proposed joint(s)", nullptr, e.count); break;
    case EditAction::AcceptAllProposals: what = tr("accept %n proposed joint(s) in every view", nullptr, e.count); break;
    case EditAction::CopyPrevious: what = tr("copy %n joint(s) from frame-set %1", nullptr, e.count).arg(id(e.argument)); break;
    case EditAction::AssignIdentity: what = tr("give identity %1").arg(id(e.argument)); break;
    case EditAction::AnnotateFromDetection: what = tr("annotate %n joint(s) from a detection", nullptr, e.count); break;
    case EditAction::AddPerson: what = tr("add person"); break;
    case EditAction::NamePerson: what = e.argument.empty() ? tr("clear the name") : tr("name \"%1\"").arg(id(e.argument)); break;
    case EditAction::DescribePerson: what = tr("describe as \"%1\"").arg(id(e.argument)); break;
    case EditAction::ChangePersonId: what = tr("new id %1").arg(id(e.argument)); break;
    case EditAction::MergePersons: what = tr("merge into %1 (%n view(s))", nullptr, e.count).arg(id(e.argument)); break;
    case EditAction::RemovePerson: what = tr("remove with %n annotated view(s)", nullptr, e.count); break;
  }
  return where.isEmpty() ? what : tr("%1: %2").arg(where.join(QStringLiteral(", ")), what);
}

QString AnnotationSession::explain(const ToolResult& r) const {
  switch (r.status) {
    case ToolStatus::Done: return {};
    case ToolStatus::NoDataset: return tr("Open a dataset first");
    case ToolStatus::NoPerson: return tr("Add a person first (People: Add, or P)");
    case ToolStatus::NoView: return tr("No such view");
    case ToolStatus::NoImage: return tr("The image of %1 cannot be shown: nothing is placed there").arg(id(r.camera));
    case ToolStatus::OutsideImage: return tr("Click outside the image of %1: nothing placed").arg(id(r.camera));
    case ToolStatus::NotLabelled: return tr("Not marked in this view");
    case ToolStatus::NoProposal:
      return r.skipped > 0 ? tr("%n proposal(s) left out: their error is above the warning threshold (A accepts one)", nullptr, r.skipped)
                           : tr("No proposal here");
    case ToolStatus::NothingToCopy: return tr("Nothing to copy from the previous frame-set");
    case ToolStatus::NothingPicked: return tr("Pick a detection first (Shift+click)");
    case ToolStatus::IdentityTaken: return tr("%1 is already annotated in camera %2").arg(id(r.person), id(r.camera));
    case ToolStatus::Unchanged: return tr("Nothing changed");
    case ToolStatus::Refused: return id(r.message);
  }
  return {};
}

bool AnnotationSession::saveNow() {
  autosave_.stop();
  if (file_.empty() || !tool_.isOpen()) return false;
  try {
    const Snapshot before = snapshot();
    // Another process's edits merged in by the save are shown like edits made here.
    if (tool_.save(file_) > 0) {
      emit changed(tool_.frameset());
      notify(before, tool_.frameset());
    }
    emit saved(QString::fromStdString(file_.string()));
    return true;
  } catch (const std::exception& e) {
    emit saveFailed(QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace mvreid
