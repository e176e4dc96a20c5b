#include "annotation/annotation_tool.hpp"

#include <algorithm>
#include <map>

#include "dataset/dataset_merge.hpp"
#include "dataset/dataset_store.hpp"
#include "util/error.hpp"

namespace mvreid {

namespace {

ToolResult status(ToolStatus s) { return ToolResult(s); }

ToolResult refused(const std::string& message) {
  ToolResult r = status(ToolStatus::Refused);
  r.message = message;
  return r;
}

int labelledJoints(const AnnotationEdit& edit) {
  int n = 0;
  for (const ViewChange& c : edit.changes) {
    for (int j = 0; j < kJointCount; ++j) {
      const bool before = c.before && c.before->joints[static_cast<std::size_t>(j)].labelled();
      const bool after = c.after && c.after->joints[static_cast<std::size_t>(j)].labelled();
      n += after && !before;
    }
  }
  return n;
}

}  // namespace

void AnnotationTool::open(Dataset* dataset, Annotations annotations) {
  dataset_ = dataset;
  document_ = AnnotationDocument{std::move(annotations), dataset ? dataset->persons : Persons{}};
  history_.clear();
  savedRevision_ = history_.revision();
  savedPersons_ = document_.persons;
  savedAnnotations_ = document_.annotations;
  // A base for merging others' edits only when what was opened is what the dataset's annotations
  // file holds (not annotations made in memory, or a dataset whose files are elsewhere).
  savedFile_.clear();
  if (dataset && !dataset->folder.empty()) {
    std::error_code ec;
    const std::filesystem::path file = dataset->folder / kAnnotationsFileName;
    try {
      const Annotations onDisk = std::filesystem::exists(file, ec) ? loadAnnotations(file) : Annotations{};
      if (onDisk.items == document_.annotations.items) savedFile_ = file;
    } catch (const Error&) {
      // Unreadable: no base; the first save writes what is open.
    }
  }
  frameset_ = dataset && !dataset->framesets.empty() ? dataset->framesets.front().index : -1;
  camera_ = 0;
  person_ = document_.persons.empty() ? std::string() : document_.persons.front().id;
  armed_ = 0;
  unavailable_.clear();
  picked_.reset();
}

void AnnotationTool::close() {
  dataset_ = nullptr;
  document_ = {};
  history_.clear();
  savedRevision_ = history_.revision();
  savedPersons_.clear();
  frameset_ = -1;
  person_.clear();
  unavailable_.clear();
  picked_.reset();
}

void AnnotationTool::setFrameSet(int frameset) {
  if (frameset == frameset_) return;
  frameset_ = frameset;
  picked_.reset();
}

void AnnotationTool::setCamera(int camera) { camera_ = camera; }

const std::string& AnnotationTool::cameraId() const {
  static const std::string none;
  if (!dataset_ || camera_ < 0 || camera_ >= static_cast<int>(dataset_->rig.cameras.size())) return none;
  return dataset_->rig.cameras[static_cast<std::size_t>(camera_)].id;
}

void AnnotationTool::setPerson(const std::string& person) { person_ = person; }

bool AnnotationTool::personListed() const { return !person_.empty() && findPerson(document_.persons, person_); }

void AnnotationTool::armJoint(int joint) { armed_ = ((joint % kJointCount) + kJointCount) % kJointCount; }

void AnnotationTool::setImageUnavailable(int frameset, std::size_t camera, bool unavailable) {
  if (unavailable) {
    unavailable_.insert({frameset, camera});
  } else {
    unavailable_.erase({frameset, camera});
  }
}

bool AnnotationTool::imageAvailable(int frameset, std::size_t camera) const {
  return !unavailable_.count({frameset, camera});
}

bool AnnotationTool::viewReady(std::size_t camera, ToolResult& result) const {
  if (!dataset_ || !dataset_->findFrameSet(frameset_)) {
    result = status(ToolStatus::NoDataset);
  } else if (camera >= dataset_->rig.cameras.size()) {
    result = status(ToolStatus::NoView);
  } else if (!personListed()) {
    result = status(ToolStatus::NoPerson);
  } else if (!imageAvailable(frameset_, camera)) {
    result = status(ToolStatus::NoImage);
    result.camera = dataset_->rig.cameras[camera].id;
  } else {
    return true;
  }
  return false;
}

PersonAnnotation AnnotationTool::current(std::size_t camera) const {
  const std::string& cam = dataset_->rig.cameras[camera].id;
  if (const PersonAnnotation* a = findAnnotation(document_.annotations, frameset_, cam, person_)) return *a;
  PersonAnnotation fresh;
  fresh.frameset = frameset_;
  fresh.camera = cam;
  fresh.person = person_;
  return fresh;
}

ToolResult AnnotationTool::commit(AnnotationEdit edit) {
  if (edit.empty()) return status(ToolStatus::Unchanged);
  ToolResult r;
  r.count = edit.count;
  r.person = edit.person;
  r.camera = edit.camera;
  history_.push(std::move(edit), document_);
  dataset_->persons = document_.persons;
  return r;
}

ToolResult AnnotationTool::setJointEdit(EditAction action, std::size_t camera, int joint, const JointAnnotation& value) {
  PersonAnnotation a = current(camera);
  a.joints[static_cast<std::size_t>(joint)] = value;
  auto change = viewChange(document_.annotations, frameset_, a.camera, person_, a);
  if (!change) return status(ToolStatus::Unchanged);
  AnnotationEdit edit;
  edit.action = action;
  edit.frameset = frameset_;
  edit.camera = a.camera;
  edit.person = person_;
  edit.joint = joint;
  edit.count = 1;
  edit.changes.push_back(std::move(*change));
  return commit(std::move(edit));
}

int AnnotationTool::nextMissing(std::size_t camera, int after) const {
  const PersonAnnotation a = current(camera);
  for (int k = 1; k <= kJointCount; ++k) {
    const int j = (after + k) % kJointCount;
    if (!a.joints[static_cast<std::size_t>(j)].labelled()) return j;
  }
  return 0;  // the view is complete: start the next one from the head
}

ToolResult AnnotationTool::place(std::size_t camera, const Eigen::Vector2d& pixel) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  if (!insideImage(dataset_->rig.cameras[camera], pixel.x(), pixel.y())) {
    r = status(ToolStatus::OutsideImage);
    r.camera = dataset_->rig.cameras[camera].id;
    return r;
  }
  const JointAnnotation was = current(camera).joints[static_cast<std::size_t>(armed_)];
  const Visibility visibility = was.labelled() ? was.visibility : Visibility::Visible;
  r = setJointEdit(EditAction::Place, camera, armed_, JointAnnotation{pixel.x(), pixel.y(), visibility});
  if (!r) return r;
  camera_ = static_cast<int>(camera);
  if (sequence_) armed_ = nextMissing(camera, armed_);
  return r;
}

ToolResult AnnotationTool::move(std::size_t camera, int joint, const Eigen::Vector2d& pixel) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  if (joint < 0 || joint >= kJointCount) return status(ToolStatus::NotLabelled);
  const JointAnnotation was = current(camera).joints[static_cast<std::size_t>(joint)];
  if (!was.labelled()) return status(ToolStatus::NotLabelled);
  const JointAnnotation to = clampToImage(dataset_->rig.cameras[camera], {pixel.x(), pixel.y(), was.visibility});
  return setJointEdit(EditAction::Move, camera, joint, to);
}

ToolResult AnnotationTool::clear(std::size_t camera, std::optional<int> joint) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  const int j = joint.value_or(armed_);
  if (!current(camera).joints[static_cast<std::size_t>(j)].labelled()) return status(ToolStatus::NotLabelled);
  return setJointEdit(EditAction::Clear, camera, j, JointAnnotation{});
}

ToolResult AnnotationTool::toggleVisibility(std::size_t camera, std::optional<int> joint) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  const int j = joint.value_or(armed_);
  JointAnnotation value = current(camera).joints[static_cast<std::size_t>(j)];
  if (!value.labelled()) return status(ToolStatus::NotLabelled);
  value.visibility = value.visibility == Visibility::Visible ? Visibility::Occluded : Visibility::Visible;
  return setJointEdit(EditAction::ToggleVisibility, camera, j, value);
}

ToolResult AnnotationTool::swapLeftRight(std::size_t camera) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  const PersonAnnotation a = current(camera);
  PersonAnnotation swapped = a;
  for (int j = 0; j < kJointCount; ++j)
    swapped.joints[static_cast<std::size_t>(mirroredJoint(j))] = a.joints[static_cast<std::size_t>(j)];
  if (!findAnnotation(document_.annotations, frameset_, a.camera, person_)) return status(ToolStatus::NotLabelled);
  auto change = viewChange(document_.annotations, frameset_, a.camera, person_, swapped);
  if (!change) return status(ToolStatus::Unchanged);
  AnnotationEdit edit;
  edit.action = EditAction::SwapLeftRight;
  edit.frameset = frameset_;
  edit.camera = a.camera;
  edit.person = person_;
  edit.changes.push_back(std::move(*change));
  return commit(std::move(edit));
}

std::optional<int> AnnotationTool::previousFrameSet() const {
  if (!dataset_) return std::nullopt;
  const auto pos = dataset_->frameSetPosition(frameset_);
  if (!pos || *pos == 0) return std::nullopt;
  return dataset_->framesets[*pos - 1].index;
}

std::vector<JointProposal> AnnotationTool::proposals() const {
  if (!dataset_ || !personListed() || !dataset_->findFrameSet(frameset_)) return {};
  ProposalOptions options;
  options.warningPx = warningPx_;
  if (carryForward_) options.carryFrom = previousFrameSet();
  options.skipView = [this](std::size_t c) { return !imageAvailable(frameset_, c); };
  return proposeJoints(dataset_->rig, document_.annotations, frameset_, person_, options);
}

ToolResult AnnotationTool::acceptEdit(EditAction action, std::optional<std::size_t> camera, std::optional<int> joint,
                                      bool keepWarnings) {
  std::map<std::size_t, PersonAnnotation> views;
  int skipped = 0;
  for (const JointProposal& p : proposals()) {
    if ((camera && p.camera != *camera) || (joint && p.joint != *joint)) continue;
    if (p.warning && !keepWarnings) {
      ++skipped;
      continue;
    }
    auto it = views.find(p.camera);
    if (it == views.end()) it = views.emplace(p.camera, current(p.camera)).first;
    it->second.joints[static_cast<std::size_t>(p.joint)] = JointAnnotation{p.pixel.x(), p.pixel.y(), Visibility::Visible};
  }
  AnnotationEdit edit;
  edit.action = action;
  edit.frameset = frameset_;
  edit.person = person_;
  if (camera) edit.camera = dataset_->rig.cameras[*camera].id;
  if (joint) edit.joint = *joint;
  for (const auto& [c, a] : views)
    if (auto change = viewChange(document_.annotations, frameset_, a.camera, person_, a)) edit.changes.push_back(*change);
  edit.count = labelledJoints(edit);
  if (edit.changes.empty()) {
    ToolResult r = status(ToolStatus::NoProposal);
    r.skipped = skipped;
    return r;
  }
  ToolResult r = commit(std::move(edit));
  r.skipped = skipped;
  return r;
}

ToolResult AnnotationTool::acceptProposal(std::size_t camera, std::optional<int> joint) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  return acceptEdit(EditAction::AcceptProposal, camera, joint.value_or(armed_), true);
}

ToolResult AnnotationTool::acceptViewProposals(std::size_t camera) {
  ToolResult r;
  if (!viewReady(camera, r)) return r;
  return acceptEdit(EditAction::AcceptViewProposals, camera, std::nullopt, false);
}

ToolResult AnnotationTool::acceptAllProposals() {
  if (!dataset_ || !dataset_->findFrameSet(frameset_)) return status(ToolStatus::NoDataset);
  if (!personListed()) return status(ToolStatus::NoPerson);
  return acceptEdit(EditAction::AcceptAllProposals, std::nullopt, std::nullopt, false);
}

ToolResult AnnotationTool::copyPrevious() {
  if (!dataset_ || !dataset_->findFrameSet(frameset_)) return status(ToolStatus::NoDataset);
  const auto previous = previousFrameSet();
  if (!previous) return status(ToolStatus::NothingToCopy);
  AnnotationEdit edit;
  edit.action = EditAction::CopyPrevious;
  edit.frameset = frameset_;
  edit.argument = std::to_string(*previous);
  for (const PersonAnnotation* from : [&] {
         std::vector<const PersonAnnotation*> items;
         for (const PersonAnnotation& item : document_.annotations.items)
           if (item.frameset == *previous) items.push_back(&item);
         return items;
       }()) {
    const auto c = dataset_->rig.indexOf(from->camera);
    if (!c || !imageAvailable(frameset_, *c)) continue;
    PersonAnnotation to;
    if (const PersonAnnotation* a = findAnnotation(document_.annotations, frameset_, from->camera, from->person)) to = *a;
    for (int j = 0; j < kJointCount; ++j) {
      auto& target = to.joints[static_cast<std::size_t>(j)];
      const auto& source = from->joints[static_cast<std::size_t>(j)];
      if (!target.labelled() && source.labelled()) target = source;
    }
    if (auto change = viewChange(document_.annotations, frameset_, from->camera, from->person, to))
      edit.changes.push_back(*change);
  }
  edit.count = labelledJoints(edit);
  if (edit.changes.empty()) return status(ToolStatus::NothingToCopy);
  return commit(std::move(edit));
}

ToolResult AnnotationTool::addPickedViews(const std::string& identity, bool everyView, AnnotationEdit& edit) const {
  const PickedSkeleton& p = *picked_;
  std::vector<std::pair<std::size_t, const Skeleton2D*>> views;
  if (everyView && !p.everyView.empty()) {
    for (std::size_t c = 0; c < p.everyView.size() && c < dataset_->rig.cameras.size(); ++c)
      if (p.everyView[c] && imageAvailable(frameset_, c)) views.emplace_back(c, &*p.everyView[c]);
  } else if (p.camera < dataset_->rig.cameras.size()) {
    if (!imageAvailable(frameset_, p.camera)) {
      ToolResult r = status(ToolStatus::NoImage);
      r.camera = dataset_->rig.cameras[p.camera].id;
      return r;
    }
    views.emplace_back(p.camera, &p.skeleton);
  }
  for (const auto& [c, skeleton] : views) {
    const Camera& cam = dataset_->rig.cameras[c];
    if (identityTaken(document_.annotations, frameset_, cam.id, identity)) {
      ToolResult r = status(ToolStatus::IdentityTaken);
      r.camera = cam.id;
      r.person = identity;
      return r;
    }
    PersonAnnotation a;
    for (int j = 0; j < kJointCount; ++j) {
      const auto& q = skeleton->joints[static_cast<std::size_t>(j)];
      // Joints of a detection off the image are left out, never clamped onto its border.
      if (skeleton->valid[static_cast<std::size_t>(j)] && insideImage(cam, q.x(), q.y()))
        a.joints[static_cast<std::size_t>(j)] = JointAnnotation{q.x(), q.y(), Visibility::Visible};
    }
    if (auto change = viewChange(document_.annotations, frameset_, cam.id, identity, a)) edit.changes.push_back(*change);
  }
  if (views.size() == 1) edit.camera = dataset_->rig.cameras[views.front().first].id;
  edit.count = labelledJoints(edit);
  return {};
}

ToolResult AnnotationTool::assignIdentity(const std::string& identity, bool everyView) {
  if (!dataset_ || !dataset_->findFrameSet(frameset_)) return status(ToolStatus::NoDataset);
  if (!findPerson(document_.persons, identity)) return refused("person \"" + identity + "\": not a person of the dataset");
  AnnotationEdit edit;
  edit.frameset = frameset_;
  if (picked_ && picked_->frameset == frameset_) {
    edit.action = EditAction::AnnotateFromDetection;
    edit.person = identity;
    if (ToolResult r = addPickedViews(identity, everyView, edit); !r) return r;
    if (edit.changes.empty()) return status(ToolStatus::Unchanged);
    ToolResult r = commit(std::move(edit));
    picked_.reset();
    person_ = identity;
    return r;
  }
  if (identity == person_) return status(ToolStatus::Unchanged);
  edit.action = EditAction::AssignIdentity;
  edit.person = person_;
  edit.argument = identity;
  for (std::size_t c = 0; c < dataset_->rig.cameras.size(); ++c) {
    if (!everyView && static_cast<int>(c) != camera_) continue;
    const std::string& cam = dataset_->rig.cameras[c].id;
    const PersonAnnotation* a = findAnnotation(document_.annotations, frameset_, cam, person_);
    if (!a) continue;
    if (identityTaken(document_.annotations, frameset_, cam, identity)) {
      ToolResult r = status(ToolStatus::IdentityTaken);
      r.camera = cam;
      r.person = identity;
      return r;
    }
    edit.changes.push_back(ViewChange{frameset_, cam, person_, *a, std::nullopt});
    PersonAnnotation renamed = *a;
    renamed.person = identity;
    edit.changes.push_back(ViewChange{frameset_, cam, identity, std::nullopt, renamed});
    if (!everyView) edit.camera = cam;
  }
  if (edit.changes.empty()) {
    ToolResult r = status(ToolStatus::NotLabelled);
    r.person = person_;
    return r;
  }
  edit.count = static_cast<int>(edit.changes.size() / 2);
  ToolResult r = commit(std::move(edit));
  person_ = identity;
  return r;
}

ToolResult AnnotationTool::addPerson(DatasetPerson person, bool fromPicked, bool everyView) {
  if (!dataset_) return status(ToolStatus::NoDataset);
  if (fromPicked && !(picked_ && picked_->frameset == frameset_)) return status(ToolStatus::NothingPicked);
  AnnotationEdit edit;
  edit.action = EditAction::AddPerson;
  edit.personsBefore = document_.persons;
  Persons after = document_.persons;
  try {
    edit.person = mvreid::addPerson(after, std::move(person));
  } catch (const Error& e) {
    return refused(e.what());
  }
  edit.personsAfter = std::move(after);
  if (fromPicked) {
    edit.frameset = frameset_;
    if (ToolResult r = addPickedViews(edit.person, everyView, edit); !r) return r;
    picked_.reset();
  }
  const std::string id = edit.person;
  ToolResult r = commit(std::move(edit));
  person_ = id;
  armed_ = 0;
  return r;
}

template <typename Change>
ToolResult AnnotationTool::personsEdit(EditAction action, const std::string& id, const std::string& argument, Change change) {
  if (!dataset_) return status(ToolStatus::NoDataset);
  AnnotationDocument after = document_;
  int count = 0;
  try {
    count = change(after);
  } catch (const Error& e) {
    return refused(e.what());
  }
  AnnotationEdit edit;
  edit.action = action;
  edit.person = id;
  edit.argument = argument;
  edit.count = count;
  edit.personsBefore = document_.persons;
  edit.personsAfter = after.persons;
  edit.changes = viewChanges(document_.annotations, after.annotations);
  return commit(std::move(edit));
}

ToolResult AnnotationTool::namePerson(const std::string& id, const std::string& name) {
  return personsEdit(EditAction::NamePerson, id, name, [&](AnnotationDocument& d) {
    setPersonName(d.persons, id, name);
    return 0;
  });
}

ToolResult AnnotationTool::describePerson(const std::string& id, const std::string& description) {
  return personsEdit(EditAction::DescribePerson, id, description, [&](AnnotationDocument& d) {
    setPersonDescription(d.persons, id, description);
    return 0;
  });
}

ToolResult AnnotationTool::changePersonId(const std::string& id, const std::string& newId) {
  ToolResult r = personsEdit(EditAction::ChangePersonId, id, newId, [&](AnnotationDocument& d) {
    return mvreid::changePersonId(d.persons, d.annotations, id, newId);
  });
  if (r && person_ == id) person_ = newId;
  return r;
}

ToolResult AnnotationTool::mergePersons(const std::string& from, const std::string& into) {
  ToolResult r = personsEdit(EditAction::MergePersons, from, into, [&](AnnotationDocument& d) {
    return mvreid::mergePersons(d.persons, d.annotations, from, into);
  });
  if (r && person_ == from) person_ = into;
  return r;
}

ToolResult AnnotationTool::removePerson(const std::string& id) {
  ToolResult r = personsEdit(EditAction::RemovePerson, id, std::string(), [&](AnnotationDocument& d) {
    return mvreid::removePerson(d.persons, d.annotations, id);
  });
  if (r && person_ == id) person_ = document_.persons.empty() ? std::string() : document_.persons.front().id;
  return r;
}

std::vector<PerJoint<JointState>> AnnotationTool::jointStates() const {
  std::vector<PerJoint<JointState>> out;
  if (!dataset_) return out;
  out.resize(dataset_->rig.cameras.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    out[c].fill(imageAvailable(frameset_, c) ? JointState::Missing : JointState::NoImage);
    const PersonAnnotation* a = findAnnotation(document_.annotations, frameset_, dataset_->rig.cameras[c].id, person_);
    if (!a) continue;
    for (int j = 0; j < kJointCount; ++j) {
      const Visibility v = a->joints[static_cast<std::size_t>(j)].visibility;
      if (v != Visibility::Unlabelled) out[c][static_cast<std::size_t>(j)] = v == Visibility::Visible ? JointState::Visible : JointState::Occluded;
    }
  }
  for (const JointProposal& p : proposals()) {
    out[p.camera][static_cast<std::size_t>(p.joint)] = p.warning ? JointState::ProposedWarning : JointState::Proposed;
  }
  return out;
}

FrameSetProgress AnnotationTool::progress(int frameset) const {
  return dataset_ ? frameSetProgress(*dataset_, document_.annotations, frameset) : FrameSetProgress{};
}

std::map<int, FrameSetProgress> AnnotationTool::progress() const {
  return dataset_ ? annotationProgress(*dataset_, document_.annotations) : std::map<int, FrameSetProgress>{};
}

std::optional<int> AnnotationTool::nextIncomplete(int frameset) const {
  if (!dataset_ || dataset_->framesets.empty()) return std::nullopt;
  const auto all = progress();
  const long n = static_cast<long>(dataset_->framesets.size());
  const auto here = dataset_->frameSetPosition(frameset);
  const long start = here ? static_cast<long>(*here) : -1;
  for (long k = 1; k <= n; ++k) {
    const long position = (start + k) % n;
    if (here && position == start) break;
    const int index = dataset_->framesets[static_cast<std::size_t>(position)].index;
    if (!all.at(index).complete()) return index;
  }
  return std::nullopt;
}

void AnnotationTool::goTo(const AnnotationEdit& edit) {
  if (edit.frameset >= 0 && dataset_->findFrameSet(edit.frameset)) setFrameSet(edit.frameset);
  if (const auto c = dataset_->rig.indexOf(edit.camera); c && !edit.camera.empty()) camera_ = static_cast<int>(*c);
  if (findPerson(document_.persons, edit.person)) person_ = edit.person;
  if (!personListed()) person_ = document_.persons.empty() ? std::string() : document_.persons.front().id;
  if (edit.joint >= 0) armed_ = edit.joint;
}

const AnnotationEdit* AnnotationTool::travel(const AnnotationEdit* (AnnotationHistory::*step)(AnnotationDocument&)) {
  if (!dataset_) return nullptr;
  const AnnotationEdit* edit = (history_.*step)(document_);
  if (!edit) return nullptr;
  dataset_->persons = document_.persons;
  goTo(*edit);
  return edit;
}

const AnnotationEdit* AnnotationTool::undo() { return travel(&AnnotationHistory::undo); }

const AnnotationEdit* AnnotationTool::redo() { return travel(&AnnotationHistory::redo); }

const AnnotationEdit* AnnotationTool::jumpTo(std::size_t position) {
  const AnnotationEdit* last = nullptr;
  while (history_.position() > position && history_.canUndo()) last = undo();
  while (history_.position() < position && history_.canRedo()) last = redo();
  return last;
}

int AnnotationTool::save(const std::filesystem::path& annotationsFile) {
  namespace fs = std::filesystem;
  if (!dataset_) return 0;
  DatasetStore store(dataset_->folder);
  AnnotatedDataset mine{document_.persons, document_.annotations};
  Dataset written = *dataset_;  // dataset.json as it will be written
  Persons onDisk = savedPersons_;
  int taken = 0;
  if (!savedFile_.empty() && savedFile_ == annotationsFile) {
    // What the folder holds now, under the lock; another process's edit since it was read here
    // is merged in (theirs == base merges to mine).
    const AnnotatedDataset base{savedPersons_, savedAnnotations_};
    AnnotatedDataset theirs = base;
    std::error_code ec;
    const fs::path datasetFile = dataset_->folder / kDatasetFileName;
    if (fs::exists(datasetFile, ec)) {
      written = datasetFromJson(readJsonFile(datasetFile), datasetFile.string());  // its other fields kept
      written.folder = dataset_->folder;
      theirs.persons = onDisk = written.persons;
    }
    theirs.annotations = fs::exists(annotationsFile, ec) ? loadAnnotations(annotationsFile) : Annotations{};
    DatasetMerge merge = mergeAnnotatedDatasets(base, mine, theirs);
    if (!merge.ok()) {
      const MergeConflict& first = merge.conflicts.front();
      const std::size_t more = merge.conflicts.size() - 1;
      throw Error(dataset_->folder.string(), first.item, first.field,
                  first.reason + (more ? " (and " + std::to_string(more) + " more)" : std::string()) +
                      ": nothing written over the other edit; the edits here are kept, unsaved");
    }
    mine = std::move(merge.merged);
    taken = merge.takenFromTheirs;
  }
  written.persons = mine.persons;
  stageAnnotatedDataset(store, written, onDisk, mine.annotations, annotationsFile);
  store.commit();
  document_.persons = mine.persons;
  document_.annotations = std::move(mine.annotations);
  dataset_->persons = document_.persons;
  if (!person_.empty() && !findPerson(document_.persons, person_))
    person_ = document_.persons.empty() ? std::string() : document_.persons.front().id;
  savedPersons_ = document_.persons;
  savedAnnotations_ = document_.annotations;
  savedFile_ = annotationsFile;
  savedRevision_ = history_.revision();
  return taken;
}

}  // namespace mvreid
