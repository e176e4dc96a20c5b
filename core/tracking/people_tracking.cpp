#include "tracking/people_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "fusion/floor_plane.hpp"
#include "tracking/bone_length_prior.hpp"
#include "tracking/bone_lengths.hpp"
#include "tracking/butterworth_filter.hpp"
#include "tracking/facing_continuity.hpp"
#include "tracking/gap_filling.hpp"
#include "tracking/one_euro_filter.hpp"
#include "tracking/person_tracker.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

namespace mvreid {
namespace {

// The frame-sets of the run in time order (by index where a timestamp is missing).
std::vector<std::size_t> timeline(const FusionResults& results) {
  std::vector<std::size_t> order(results.framesets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& fa = results.framesets[a];
    const auto& fb = results.framesets[b];
    if (fa.timestamp && fb.timestamp && *fa.timestamp != *fb.timestamp) return *fa.timestamp < *fb.timestamp;
    return fa.frameset < fb.frameset;
  });
  return order;
}

double timeOf(const FrameSetFusionRecord& f, int step) { return f.timestamp ? *f.timestamp : static_cast<double>(step); }

// One joint coordinate's trajectory filtered over each run of consecutive samples.
class TrajectoryFilter {
public:
  TrajectoryFilter(const TrackingOptions& o, double rateHz) : options_(o), rate_(rateHz) {
    checkTrackingRate(o, rateHz);
    if (o.filter == TemporalFilter::Butterworth) butterworth_.emplace(o.order, o.cutoffHz, rateHz);
  }

  std::vector<double> operator()(const std::vector<double>& run) const {
    switch (options_.filter) {
      case TemporalFilter::None: return run;
      case TemporalFilter::Butterworth: return butterworth_->filtfilt(run);
      case TemporalFilter::OneEuro: return oneEuroFilter(run, rate_, options_.oneEuro);
    }
    return run;
  }

private:
  TrackingOptions options_;
  double rate_;
  std::optional<ButterworthLowPass> butterworth_;
};

struct TrackSlot {
  int step = 0;
  std::size_t frameset = 0;  // position in results.framesets
  int person = 0;            // index in its people
};

std::vector<const FusedPose*> posesOf(const FusionResults& results, const std::vector<TrackSlot>& slots) {
  std::vector<const FusedPose*> out;
  for (const TrackSlot& s : slots) {
    const FusedPersonRecord& p = results.framesets[s.frameset].people[s.person];
    if (!p.filled) out.push_back(&p.pose);
  }
  return out;
}

std::vector<Skeleton3D> skeletonsOf(const std::vector<const FusedPose*>& poses) {
  std::vector<Skeleton3D> out;
  for (const FusedPose* p : poses) out.push_back(p->skeleton);
  return out;
}

// The pixel scale of a track's bone prior: the median error of the observations that
// triangulated it (at least a pixel, so exact synthetic input keeps a finite weight).
double observationScalePx(const std::vector<const FusedPose*>& poses) {
  std::vector<double> e;
  for (const FusedPose* p : poses)
    for (std::size_t v = 0; v < p->viewCount(); ++v)
      for (int j = 0; j < kJointCount; ++j)
        if (p->triangulates(v, j) && std::isfinite(p->errorPx[v][j])) e.push_back(p->errorPx[v][j]);
  return e.empty() ? 1.0 : std::max(1.0, median(e));
}

// Where a person is, whichever way it faces: the hip centre, else the neck.
std::optional<Eigen::Vector3d> bodyPosition(const Skeleton3D& s) {
  const int rh = static_cast<int>(Joint::RightHip), lh = static_cast<int>(Joint::LeftHip), neck = static_cast<int>(Joint::Neck);
  if (s.valid[rh] && s.valid[lh]) return 0.5 * (s.joints[rh] + s.joints[lh]);
  if (s.valid[neck]) return s.joints[neck];
  return std::nullopt;
}

// Per frame-set of one track: its velocity between the farthest frame-sets of the track within
// the window before and after it (or itself), as evidence of its facing, and the facing decided
// again with it.
void decideFacingFromMotion(FusionResults& results, const std::vector<TrackSlot>& slots, const Eigen::Vector3d& up,
                            const FacingOptions& facing) {
  std::vector<std::optional<Eigen::Vector3d>> position;
  std::vector<double> times;
  for (const TrackSlot& s : slots) {
    const FrameSetFusionRecord& f = results.framesets[s.frameset];
    position.push_back(bodyPosition(f.people[s.person].pose.skeleton));
    times.push_back(timeOf(f, s.step));
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!position[i]) continue;
    std::size_t a = i, b = i;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      if (!position[k]) continue;
      if (times[k] < times[a] && times[i] - times[k] <= facing.motionWindowSeconds) a = k;
      if (times[k] > times[b] && times[k] - times[i] <= facing.motionWindowSeconds) b = k;
    }
    if (a == b || !(times[b] > times[a])) continue;
    const std::optional<FacingEvidence> e = motionEvidence((*position[b] - *position[a]) / (times[b] - times[a]), up, facing.weights);
    if (!e) continue;
    FusedPersonRecord& person = results.framesets[slots[i].frameset].people[slots[i].person];
    std::vector<FacingEvidence> evidence = person.facing ? person.facing->evidence : std::vector<FacingEvidence>{};
    // The facing of the skeleton as fused: undo an earlier swap before deciding again.
    if (person.facing && person.facing->swapped) swapPersonSides(person);
    evidence.push_back(*e);
    std::optional<PersonFacing> decided = decideFacing(person.pose.skeleton, up, std::move(evidence));
    if (!decided) continue;
    person.facing.reset();
    if (decided->swapped) swapPersonSides(person);
    person.facing = std::move(decided);
  }
}

FusedPersonRecord filledPerson(int index, int track, FusionMethod method, std::size_t views) {
  FusedPersonRecord p;
  p.person = index;
  p.track = track;
  p.filled = true;
  p.pose.method = method;
  p.pose.observed.assign(views, Skeleton2D{});
  p.pose.chosen.assign(views, CandidateChoice{});
  p.pose.viewUsed.assign(views, false);
  p.bestDetection.assign(views, std::nullopt);
  p.sourcePerson.assign(views, "");
  return p;
}

}  // namespace

double medianReprojectionErrorPx(const std::vector<const FusedPose*>& poses) {
  std::vector<double> e;
  for (const FusedPose* p : poses)
    for (std::size_t v = 0; v < p->viewCount(); ++v)
      for (int j = 0; j < kJointCount; ++j)
        if (p->observed[v].valid[j] && std::isfinite(p->errorPx[v][j])) e.push_back(p->errorPx[v][j]);
  return e.empty() ? std::numeric_limits<double>::quiet_NaN() : median(e);
}

void trackPeople(FusionResults& results, const Rig& rig, const TrackingOptions& options) {
  trackPeople(results, rig, options, facingOptionsFromName("none"));
}

void trackPeople(FusionResults& results, const Rig& rig, const TrackingOptions& options, const FacingOptions& facingOptions) {
  checkTrackingOptions(options);
  if (!options.enabled) return;
  const std::vector<std::size_t> order = timeline(results);
  const TrajectoryFilter filter(options, 1.0 / results.framePeriod());  // throws for a cut-off the rate cannot carry

  // A run tracked before: its fillings go, its fused people are tracked afresh.
  for (auto& f : results.framesets) {
    std::erase_if(f.people, [](const FusedPersonRecord& p) { return p.filled; });
    for (auto& p : f.people) {
      p.track.reset();
      p.interpolated = {};
    }
  }

  // Association, online in time order.
  PersonTracker tracker(options);
  std::map<int, std::vector<TrackSlot>> tracks;
  for (std::size_t s = 0; s < order.size(); ++s) {
    FrameSetFusionRecord& f = results.framesets[order[s]];
    std::vector<Skeleton3D> people;
    for (const auto& p : f.people) people.push_back(p.pose.skeleton);
    const std::vector<int> ids = tracker.update(static_cast<int>(s), timeOf(f, static_cast<int>(s)), people);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      f.people[i].track = ids[i];
      tracks[ids[i]].push_back({static_cast<int>(s), order[s], static_cast<int>(i)});
    }
  }

  // Facing from the direction of travel, then kept per track, before any bone length or
  // trajectory is taken from the track.
  std::optional<Eigen::Vector3d> up = results.up;
  const bool motion = facingOptions.motion;
  if ((options.consistentFacing || motion) && !up) up = estimateUpDirection(results.skeletons());
  if (motion && up)
    for (auto& [id, slots] : tracks) decideFacingFromMotion(results, slots, *up, facingOptions);
  if (options.consistentFacing && up)
    for (auto& [id, slots] : tracks) {
      std::vector<std::optional<Eigen::Vector3d>> facing;
      std::vector<double> times, support;
      for (const TrackSlot& s : slots) {
        const FrameSetFusionRecord& f = results.framesets[s.frameset];
        const FusedPersonRecord& p = f.people[s.person];
        facing.push_back(facingDirection(p.pose.skeleton, *up));
        times.push_back(timeOf(f, s.step));
        support.push_back(facing.back() && p.facing ? facingSupport(*facing.back(), p.facing->evidence) : 0.0);
      }
      const std::vector<bool> flips = facingFlips(facing, times, options.facingWindowSeconds, support);
      for (std::size_t i = 0; i < slots.size(); ++i)
        if (flips[i]) swapPersonSides(results.framesets[slots[i].frameset].people[slots[i].person]);
    }

  results.tracks.clear();
  for (auto& [id, slots] : tracks) {
    TrackRecord record;
    record.track = id;
    const std::vector<const FusedPose*> fused = posesOf(results, slots);
    record.boneCvFused = boneLengthVariation(skeletonsOf(fused));
    record.reprojectionFusedPx = medianReprojectionErrorPx(fused);
    record.boneLengths = medianBoneLengths(skeletonsOf(fused));

    if (options.bonePrior) {
      BonePrior prior{record.boneLengths, options.boneToleranceMetres, observationScalePx(fused)};
      for (const TrackSlot& s : slots) {
        FusedPose& pose = results.framesets[s.frameset].people[s.person].pose;
        pose.skeleton = fuseWithBonePrior(rig, pose, prior);
      }
    }

    // Per joint its trajectory over the track's steps, gaps filled, then filtered.
    const int first = slots.front().step, length = slots.back().step - first + 1;
    std::vector<const TrackSlot*> atStep(length, nullptr);
    for (const TrackSlot& s : slots) atStep[s.step - first] = &s;
    std::vector<PerJoint<std::optional<Eigen::Vector3d>>> trajectory(length);
    std::vector<PerJoint<bool>> interpolated(length, PerJoint<bool>{});
    for (int j = 0; j < kJointCount; ++j) {
      std::vector<std::optional<Eigen::Vector3d>> x(length);
      for (int i = 0; i < length; ++i)
        if (atStep[i]) {
          const Skeleton3D& sk = results.framesets[atStep[i]->frameset].people[atStep[i]->person].pose.skeleton;
          if (sk.valid[j]) x[i] = sk.joints[j];
        }
      const std::vector<bool> filled = fillGaps(x, options.maxGap);
      for (int i = 0; i < length; ++i) interpolated[i][j] = filled[i];
      for (int start = 0; start < length;) {
        if (!x[start]) {
          ++start;
          continue;
        }
        int end = start;
        while (end < length && x[end]) ++end;
        for (int d = 0; d < 3; ++d) {
          std::vector<double> run;
          for (int i = start; i < end; ++i) run.push_back((*x[i])[d]);
          const std::vector<double> smooth = filter(run);
          for (int i = start; i < end; ++i) (*x[i])[d] = smooth[i - start];
        }
        start = end;
      }
      for (int i = 0; i < length; ++i) trajectory[i][j] = x[i];
    }

    // Back into the frame-sets: the track's people updated, the gaps' people added.
    const FusionMethod method = results.framesets[slots.front().frameset].people[slots.front().person].pose.method;
    for (int i = 0; i < length; ++i) {
      FusedPersonRecord* person = nullptr;
      if (atStep[i]) {
        person = &results.framesets[atStep[i]->frameset].people[atStep[i]->person];
      } else {
        bool any = false;
        for (const auto& joint : trajectory[i]) any = any || joint.has_value();
        if (!any) continue;
        FrameSetFusionRecord& f = results.framesets[order[first + i]];
        f.people.push_back(filledPerson(static_cast<int>(f.people.size()), id, method, results.cameras.size()));
        person = &f.people.back();
        ++record.filled;
      }
      for (int j = 0; j < kJointCount; ++j) {
        person->pose.skeleton.valid[j] = trajectory[i][j].has_value();
        if (trajectory[i][j]) person->pose.skeleton.joints[j] = *trajectory[i][j];
      }
      person->interpolated = interpolated[i];
      reprojectPose(rig, person->pose);
    }

    // The filled people were appended; the fused ones keep their slots.
    const std::vector<const FusedPose*> tracked = posesOf(results, slots);
    record.boneCvTracked = boneLengthVariation(skeletonsOf(tracked));
    record.reprojectionTrackedPx = medianReprojectionErrorPx(tracked);
    record.firstFrameset = results.framesets[order[first]].frameset;
    record.lastFrameset = results.framesets[order[slots.back().step]].frameset;
    record.framesets = static_cast<int>(slots.size()) + record.filled;
    results.tracks.push_back(std::move(record));
  }
  results.tracking = trackingOptionsToJson(options);
}

}  // namespace mvreid
