#pragma once
// The undo history of the annotation document: a list of edits and the position between the
// applied ones and the undone ones. Pushing an edit drops the undone ones (no branches).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "annotation/annotation_edit.hpp"

namespace mvreid {

class AnnotationHistory {
public:
  // Applies `edit` to `document` and records it. Empty edits are not recorded.
  void push(AnnotationEdit edit, AnnotationDocument& document);
  // Reverts the last applied edit; returns it, or nullptr when there is none.
  const AnnotationEdit* undo(AnnotationDocument& document);
  // Applies the first undone edit again; returns it, or nullptr.
  const AnnotationEdit* redo(AnnotationDocument& document);
  void clear();

  bool canUndo() const { return position_ > 0; }
  bool canRedo() const { return position_ < edits_.size(); }
  // Edits [0, position) are applied, [position, size) undone.
  std::size_t position() const { return position_; }
  std::size_t size() const { return edits_.size(); }
  const std::vector<AnnotationEdit>& edits() const { return edits_; }
  // Changes on every push, undo, redo and clear (autosave compares it with the saved one).
  std::uint64_t revision() const { return revision_; }

private:
  std::vector<AnnotationEdit> edits_;
  std::size_t position_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace mvreid
