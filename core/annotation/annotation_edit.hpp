#pragma once
// One undoable edit of the annotation document (the annotations and the dataset's persons):
// what the user did, where (frame-set, camera, person, joint) and the views it changed, each
// with its state before and after. Applying and reverting an edit are exact inverses.

#include <optional>
#include <string>
#include <vector>

#include "dataset/annotations.hpp"
#include "dataset/persons.hpp"

namespace mvreid {

// What the tool edits: the annotations and the persons they refer to.
struct AnnotationDocument {
  Annotations annotations;
  Persons persons;
};

enum class EditAction {
  Place,                  // a click placed a joint
  Move,                   // a drag moved a joint
  Clear,                  // Delete
  ToggleVisibility,       // V
  SwapLeftRight,          // M
  AcceptProposal,         // A: one proposed joint in one view
  AcceptViewProposals,    // every proposal of the person in one view
  AcceptAllProposals,     // Shift+A: every proposal of the person in every view
  CopyPrevious,           // the previous frame-set's joints where this one has none
  AssignIdentity,         // another identity for a skeleton
  AnnotateFromDetection,  // a picked detection (or fused skeleton) becomes an annotation
  AddPerson,
  NamePerson,
  DescribePerson,
  ChangePersonId,
  MergePersons,
  RemovePerson,
};

// The state of one (frame-set, camera, person) annotation before and after; nullopt = none.
struct ViewChange {
  int frameset = 0;
  std::string camera, person;
  std::optional<PersonAnnotation> before, after;
};

struct AnnotationEdit {
  EditAction action = EditAction::Place;
  // Where: -1 or empty when the edit spans several.
  int frameset = -1;
  std::string camera;
  std::string person;
  int joint = -1;
  int count = 0;          // joints (accept, copy) or views (merge, remove) touched
  std::string argument;   // the other identity (assign, merge, new id) or the new name/description
  std::vector<ViewChange> changes;
  std::optional<Persons> personsBefore, personsAfter;

  bool empty() const { return changes.empty() && personsBefore == personsAfter; }
  void apply(AnnotationDocument& document) const;
  void revert(AnnotationDocument& document) const;
};

// The change that makes (frameset, camera, person) `after` (nullopt or no labelled joint:
// removed) in `document`; nullopt when that is already so.
std::optional<ViewChange> viewChange(const Annotations& annotations, int frameset, const std::string& camera,
                                     const std::string& person, std::optional<PersonAnnotation> after);
// Every view that differs between two annotation sets, in a stable order.
std::vector<ViewChange> viewChanges(const Annotations& before, const Annotations& after);

}  // namespace mvreid
