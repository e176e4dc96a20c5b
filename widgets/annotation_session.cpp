#include "annotation_session.hpp"

#include <QCoreApplication>
#include <QUndoCommand>

#include "geometry/projection.hpp"
#include "geometry/triangulation.hpp"
#include "util/error.hpp"

namespace mvreid {

// Replaces the annotation of one (frame-set, camera, person) and puts the previous one back on undo.
class AnnotationEditCommand : public QUndoCommand {
public:
  AnnotationEditCommand(AnnotationSession* session, int frameset, std::string camera, std::string person,
                        std::optional<PersonAnnotation> before, std::optional<PersonAnnotation> after,
                        const QString& text, QUndoCommand* parent = nullptr)
      : QUndoCommand(text, parent), session_(session), frameset_(frameset), camera_(std::move(camera)),
        person_(std::move(person)), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { session_->replace(frameset_, camera_, person_, after_); }
  void undo() override { session_->replace(frameset_, camera_, person_, before_); }

private:
  AnnotationSession* session_;
  int frameset_;
  std::string camera_, person_;
  std::optional<PersonAnnotation> before_, after_;
};

AnnotationSession::AnnotationSession(QObject* parent) : QObject(parent) {
  autosave_.setSingleShot(true);
  autosave_.setInterval(kAutosaveDelayMs);
  connect(&autosave_, &QTimer::timeout, this, [this] { saveNow(); });
}

void AnnotationSession::open(const Dataset* dataset, Annotations annotations, std::filesystem::path file) {
  dataset_ = dataset;
  annotations_ = std::move(annotations);
  file_ = std::move(file);
  undo_.clear();
  dirty_ = false;
}

void AnnotationSession::close() {
  if (dirty_) saveNow();
  dataset_ = nullptr;
  annotations_ = {};
  undo_.clear();
}

void AnnotationSession::touched(int frameset) {
  dirty_ = true;
  if (!autosave_.isActive()) autosave_.start();
  emit changed(frameset);
}

void AnnotationSession::replace(int frameset, const std::string& camera, const std::string& person,
                                const std::optional<PersonAnnotation>& value) {
  if (value) {
    putAnnotation(annotations_, *value);
  } else {
    removeAnnotation(annotations_, frameset, camera, person);
  }
  touched(frameset);
}

PersonAnnotation AnnotationSession::current(int frameset, const std::string& camera, const std::string& person) const {
  if (const PersonAnnotation* a = findAnnotation(annotations_, frameset, camera, person)) return *a;
  PersonAnnotation fresh;
  fresh.frameset = frameset;
  fresh.camera = camera;
  fresh.person = person;
  return fresh;
}

void AnnotationSession::edit(int frameset, const std::string& camera, const std::string& person,
                             const PersonAnnotation& after, const QString& text) {
  std::optional<PersonAnnotation> before;
  if (const PersonAnnotation* a = findAnnotation(annotations_, frameset, camera, person)) before = *a;
  std::optional<PersonAnnotation> next = after;
  const bool empty = std::none_of(after.joints.begin(), after.joints.end(), [](const auto& j) { return j.labelled(); });
  if (empty) next.reset();
  if (before == next) return;
  undo_.push(new AnnotationEditCommand(this, frameset, camera, person, before, next, text));
}

void AnnotationSession::setJoint(int frameset, const std::string& camera, const std::string& person, int joint,
                                 QPointF pixel) {
  PersonAnnotation a = current(frameset, camera, person);
  auto& j = a.joints.at(static_cast<std::size_t>(joint));
  const Visibility vis = j.labelled() ? j.visibility : Visibility::Visible;
  j = JointAnnotation{pixel.x(), pixel.y(), vis};
  edit(frameset, camera, person, a, tr("Place %1").arg(QCoreApplication::translate("joints", jointLabel(joint).data())));
}

void AnnotationSession::clearJoint(int frameset, const std::string& camera, const std::string& person, int joint) {
  PersonAnnotation a = current(frameset, camera, person);
  a.joints.at(static_cast<std::size_t>(joint)) = JointAnnotation{};
  edit(frameset, camera, person, a, tr("Clear %1").arg(QCoreApplication::translate("joints", jointLabel(joint).data())));
}

void AnnotationSession::toggleVisibility(int frameset, const std::string& camera, const std::string& person, int joint) {
  PersonAnnotation a = current(frameset, camera, person);
  auto& j = a.joints.at(static_cast<std::size_t>(joint));
  if (!j.labelled()) return;
  j.visibility = j.visibility == Visibility::Visible ? Visibility::Occluded : Visibility::Visible;
  edit(frameset, camera, person, a, tr("Toggle visibility of %1").arg(QCoreApplication::translate("joints", jointLabel(joint).data())));
}

void AnnotationSession::swapLeftRight(int frameset, const std::string& camera, const std::string& person) {
  PersonAnnotation a = current(frameset, camera, person);
  PersonAnnotation swapped = a;
  for (int j = 0; j < kJointCount; ++j) {
    swapped.joints[static_cast<std::size_t>(mirroredJoint(j))] = a.joints[static_cast<std::size_t>(j)];
  }
  edit(frameset, camera, person, swapped, tr("Swap left and right"));
}

int AnnotationSession::copyFromFrameSet(int from, int to) {
  std::vector<PersonAnnotation> copies;
  for (const auto& item : annotations_.items) {
    if (item.frameset == from && !findAnnotation(annotations_, to, item.camera, item.person)) {
      PersonAnnotation c = item;
      c.frameset = to;
      copies.push_back(c);
    }
  }
  if (copies.empty()) return 0;
  undo_.beginMacro(tr("Copy %n annotation(s) from the previous frame-set", nullptr, static_cast<int>(copies.size())));
  for (const auto& c : copies) {
    undo_.push(new AnnotationEditCommand(this, to, c.camera, c.person, std::nullopt, c, QString()));
  }
  undo_.endMacro();
  return static_cast<int>(copies.size());
}

void AnnotationSession::assignIdentity(int frameset, const std::string& camera, const std::string& person,
                                       const std::string& newPerson) {
  const PersonAnnotation* a = findAnnotation(annotations_, frameset, camera, person);
  if (!a || person == newPerson) return;
  if (findAnnotation(annotations_, frameset, camera, newPerson)) {
    throw Error("annotations", "frame-set " + std::to_string(frameset) + " camera \"" + camera + "\"", "person",
                "\"" + newPerson + "\" is already annotated in this view");
  }
  PersonAnnotation renamed = *a;
  renamed.person = newPerson;
  const PersonAnnotation old = *a;
  undo_.beginMacro(tr("Assign identity %1").arg(QString::fromStdString(newPerson)));
  undo_.push(new AnnotationEditCommand(this, frameset, camera, person, old, std::nullopt, QString()));
  undo_.push(new AnnotationEditCommand(this, frameset, camera, newPerson, std::nullopt, renamed, QString()));
  undo_.endMacro();
}

void AnnotationSession::annotateFromSkeleton(int frameset, const std::string& camera, const std::string& person,
                                             const Skeleton2D& skeleton) {
  PersonAnnotation a;
  a.frameset = frameset;
  a.camera = camera;
  a.person = person;
  for (int j = 0; j < kJointCount; ++j) {
    if (!skeleton.valid[static_cast<std::size_t>(j)]) continue;
    const auto& q = skeleton.joints[static_cast<std::size_t>(j)];
    a.joints[static_cast<std::size_t>(j)] = JointAnnotation{q.x(), q.y(), Visibility::Visible};
  }
  edit(frameset, camera, person, a, tr("Annotate %1 from a detection").arg(QString::fromStdString(person)));
}

std::vector<ViewProposal> AnnotationSession::proposals(int frameset, const std::string& person, int joint) const {
  std::vector<ViewProposal> out;
  if (!dataset_ || joint < 0 || joint >= kJointCount) return out;
  const Rig& rig = dataset_->rig;
  std::vector<Observation> obs;
  std::vector<bool> marked(rig.cameras.size(), false);
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const PersonAnnotation* a = findAnnotation(annotations_, frameset, rig.cameras[c].id, person);
    if (!a) continue;
    const auto& j = a->joints[static_cast<std::size_t>(joint)];
    if (!j.labelled()) continue;
    obs.push_back(Observation{c, Eigen::Vector2d(j.x, j.y), 1.0});
    marked[c] = true;
  }
  if (obs.size() < 2) return out;
  const TriangulatedPoint tp = triangulate(rig, obs);
  if (!tp) return out;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    if (marked[c]) continue;
    const auto px = projectPoint(rig.cameras[c], *tp.point);
    if (!px) continue;
    out.push_back(ViewProposal{c, JointProposal{joint, QPointF(px->x(), px->y()), tp.meanReprojectionErrorPx()}});
  }
  return out;
}

int AnnotationSession::acceptProposals(int frameset, const std::string& person, int joint) {
  const auto props = proposals(frameset, person, joint);
  if (props.empty()) return 0;
  undo_.beginMacro(tr("Accept proposed %1").arg(QCoreApplication::translate("joints", jointLabel(joint).data())));
  for (const auto& p : props) {
    setJoint(frameset, dataset_->rig.cameras[p.camera].id, person, joint, p.proposal.pixel);
  }
  undo_.endMacro();
  return static_cast<int>(props.size());
}

bool AnnotationSession::saveNow() {
  autosave_.stop();
  if (file_.empty() || !dataset_) return false;
  try {
    saveAnnotations(annotations_, file_);
    dirty_ = false;
    emit saved(QString::fromStdString(file_.string()));
    return true;
  } catch (const std::exception& e) {
    emit saveFailed(QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace mvreid
