#include "annotation/annotation_edit.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace mvreid {

namespace {

bool hasJoints(const PersonAnnotation& a) {
  return std::any_of(a.joints.begin(), a.joints.end(), [](const JointAnnotation& j) { return j.labelled(); });
}

void put(Annotations& a, const ViewChange& c, const std::optional<PersonAnnotation>& value) {
  if (value) {
    putAnnotation(a, *value);
  } else {
    removeAnnotation(a, c.frameset, c.camera, c.person);
  }
}

}  // namespace

void AnnotationEdit::apply(AnnotationDocument& document) const {
  // Persons first: an added person is listed before the views that refer to it.
  if (personsAfter) document.persons = *personsAfter;
  for (const ViewChange& c : changes) put(document.annotations, c, c.after);
}

void AnnotationEdit::revert(AnnotationDocument& document) const {
  for (auto it = changes.rbegin(); it != changes.rend(); ++it) put(document.annotations, *it, it->before);
  if (personsBefore) document.persons = *personsBefore;
}

std::optional<ViewChange> viewChange(const Annotations& annotations, int frameset, const std::string& camera,
                                     const std::string& person, std::optional<PersonAnnotation> after) {
  if (after) {
    after->frameset = frameset;
    after->camera = camera;
    after->person = person;
    if (!hasJoints(*after)) after.reset();
  }
  std::optional<PersonAnnotation> before;
  if (const PersonAnnotation* a = findAnnotation(annotations, frameset, camera, person)) before = *a;
  if (before == after) return std::nullopt;
  return ViewChange{frameset, camera, person, std::move(before), std::move(after)};
}

std::vector<ViewChange> viewChanges(const Annotations& before, const Annotations& after) {
  using Key = std::tuple<int, std::string, std::string>;
  std::map<Key, std::pair<const PersonAnnotation*, const PersonAnnotation*>> views;
  for (const PersonAnnotation& p : before.items) views[{p.frameset, p.camera, p.person}].first = &p;
  for (const PersonAnnotation& p : after.items) views[{p.frameset, p.camera, p.person}].second = &p;
  std::vector<ViewChange> out;
  for (const auto& [key, pair] : views) {
    const auto& [b, a] = pair;
    if (b && a && *b == *a) continue;
    ViewChange c{std::get<0>(key), std::get<1>(key), std::get<2>(key), std::nullopt, std::nullopt};
    if (b) c.before = *b;
    if (a) c.after = *a;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace mvreid
