#include "annotation/annotation_history.hpp"

namespace mvreid {

void AnnotationHistory::push(AnnotationEdit edit, AnnotationDocument& document) {
  if (edit.empty()) return;
  edit.apply(document);
  edits_.resize(position_);
  edits_.push_back(std::move(edit));
  position_ = edits_.size();
  ++revision_;
}

const AnnotationEdit* AnnotationHistory::undo(AnnotationDocument& document) {
  if (!canUndo()) return nullptr;
  const AnnotationEdit& edit = edits_[--position_];
  edit.revert(document);
  ++revision_;
  return &edit;
}

const AnnotationEdit* AnnotationHistory::redo(AnnotationDocument& document) {
  if (!canRedo()) return nullptr;
  const AnnotationEdit& edit = edits_[position_++];
  edit.apply(document);
  ++revision_;
  return &edit;
}

void AnnotationHistory::clear() {
  edits_.clear();
  position_ = 0;
  ++revision_;
}

}  // namespace mvreid
