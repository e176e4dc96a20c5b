#include "fusion/person_facing.hpp"

#include "util/error.hpp"

namespace mvreid {

std::string_view facingCueName(FacingCue cue) {
  switch (cue) {
    case FacingCue::Face: return "face";
    case FacingCue::Keypoints: return "keypoints";
    case FacingCue::Nose: return "nose";
    case FacingCue::Motion: return "motion";
  }
  return "";
}

FacingCue facingCueFromName(std::string_view name, const std::string& field) {
  for (FacingCue cue : {FacingCue::Face, FacingCue::Keypoints, FacingCue::Nose, FacingCue::Motion})
    if (facingCueName(cue) == name) return cue;
  throw Error("", "", field, "expected face, keypoints, nose or motion but got \"" + std::string(name) + "\"");
}

}  // namespace mvreid
