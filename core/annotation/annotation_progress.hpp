#pragma once
// How far the annotation of a frame-set has come: views with an annotation, people annotated,
// and their labelled joints out of 14 per person in every view. A frame-set is complete when
// someone is annotated and every annotated person has all joints in all views.

#include <map>

#include "dataset/annotations.hpp"
#include "dataset/dataset.hpp"

namespace mvreid {

struct FrameSetProgress {
  int views = 0;           // cameras of the dataset
  int annotatedViews = 0;  // views holding at least one annotation
  int persons = 0;         // people annotated in at least one view
  int joints = 0;          // their labelled joints (visible or occluded)
  int expectedJoints = 0;  // persons x views x 14
  bool complete() const { return persons > 0 && joints == expectedJoints; }
};

FrameSetProgress frameSetProgress(const Dataset& dataset, const Annotations& annotations, int frameset);
// Every frame-set of the dataset in one pass over the annotations.
std::map<int, FrameSetProgress> annotationProgress(const Dataset& dataset, const Annotations& annotations);

}  // namespace mvreid
