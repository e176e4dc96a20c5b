#pragma once
// Proposals while annotating: a joint of a person marked in two or more views of a frame-set is
// triangulated and projected into the views where it is not marked yet; optionally the
// previous frame-set's marks are carried forward the same way for the joints this frame-set
// cannot triangulate itself. Only positions on the image are proposed.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/annotations.hpp"
#include "geometry/camera.hpp"

namespace mvreid {

struct JointProposal {
  std::size_t camera = 0;  // rig index of the view it is proposed in
  int joint = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  // Mean reprojection error of the triangulated point in the views it was marked in: how well
  // those marks agree (a left/right mix-up or a wrong person shows as tens of pixels).
  double errorPx = 0.0;
  int views = 0;          // marked views it was triangulated from
  int fromFrameSet = 0;   // the frame-set of those marks (the previous one when carried forward)
  bool warning = false;   // errorPx above ProposalOptions::warningPx
};

struct ProposalOptions {
  double warningPx = 10.0;
  // Carry the marks of this frame-set forward for joints with fewer than two marked views.
  std::optional<int> carryFrom;
  // Views to leave out (an image that cannot be shown): proposal here would be blind.
  std::function<bool(std::size_t camera)> skipView;
};

// Proposals for `person` in `frameset`, ordered by joint then camera.
std::vector<JointProposal> proposeJoints(const Rig& rig, const Annotations& annotations, int frameset,
                                         const std::string& person, const ProposalOptions& options = {});

}  // namespace mvreid
