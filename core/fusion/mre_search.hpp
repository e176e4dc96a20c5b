#pragma once
// The search of the minimum-reprojection-error method (§2.3): over all n-tuples with one 2D
// skeleton per view, triangulate every joint, reproject it into the views and sum the pixel
// distances at the original resolution; the tuple with the smallest sum wins.
//
// Brute force visits all prod(k_v) tuples and is kept as the oracle. The pruned search is an
// exact branch and bound whose bound is valid for any 3D point, hence for the algebraic
// triangulation too:
//   * for two views a, b and any point X, d_a(X) + d_b(X) >= m_ab, where m_ab is computed in
//     closed form from the two viewing rays: X, C_a and C_b span a plane through the baseline,
//     so each pixel error is at least g_v times the angle between the observed ray and that
//     plane (g_v: pixels per radian lower bound of camera v; the gnomonic projection never
//     shrinks angles). Minimising the sum of the two angles over the pencil of planes (a sum
//     of concave functions between breakpoints) gives min(g_b asin(|det|/s_a), g_a asin(|det|/s_b))
//     with det = det(r_a, r_b, baseline) and s_v = |r_v x baseline|;
//   * for weights lambda_ab >= 0 with sum_b lambda_ab <= 1 for every view a (a fractional
//     matching; 1/(n-1) for all pairs is one), sum_v d_v(X) >= sum_v sum_b lambda_vb d_v(X)
//     = sum_{a<b} lambda_ab (d_a + d_b) >= sum_{a<b} lambda_ab m_ab. The weights are chosen per
//     joint from the pairs' mean bounds, fixed before the search;
//   * for a partial tuple, the pairs with an unassigned view are bounded by their minimum over
//     that view's candidates.
// The bound is exact for distortion-free cameras; with lens distortion g_v also carries the
// smallest stretch of the distortion over the image (with a margin), sampled on a grid.
// Pairs see only the error across epipolar lines, so on rigs with level baselines (cameras
// around a room at one height) the bound stays near half the true error. Not a valid bound: the
// error of the triangulation of the assigned views alone. The algebraic triangulation does not
// minimise their pixel sum, and the point of a completed tuple can lower it. What is valid,
// min over X of the assigned views' pixel sum, has no cheap certified value.
//
// The fast search is polynomial in n and k, for large rigs (8 views and more, where the exact
// search takes seconds to minutes): seeds are the best candidate pairs of the view pairs (one
// per view pair, the best few pairs kept as a beam); each seed grows by the view and candidate
// that add the least error, then a local search changes one view's candidate at a time until no
// change lowers the error; around the best of the beam, the exact search over a neighbourhood
// (each view's candidate and the cheapest single changes of all views, a few ten thousand
// tuples) makes the moves of several views at once that single changes cannot. It then gives
// the exact search a small budget, starting from its answer as the incumbent: when the budget
// suffices the answer is certified optimal (or replaced by the better tuple found), otherwise
// the smallest bound of the subtrees left open is a proven lower bound and its distance to the
// answer the gap.

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/camera.hpp"
#include "skeleton/skeleton.hpp"

namespace mvreid {

// BruteForce is the oracle; Pruned the exact branch and bound ("exact"); Fast the polynomial
// search; Auto the exact search while the space is small (kAutoExactTuples), the fast one beyond.
enum class MreSearchMode { BruteForce, Pruned, Fast, Auto };

// "brute_force", "exact", "fast", "auto".
std::string_view mreSearchModeName(MreSearchMode mode);
// Parses a name of mreSearchModeName (and "pruned" for the exact search); throws Error naming
// `field` for anything else.
MreSearchMode mreSearchModeFromName(std::string_view name, const std::string& field = "search");

// Auto runs the exact search up to this many tuples (about 50 ms on two threads at 5 views).
inline constexpr std::size_t kAutoExactTuples = 250000;

// Added per view observing a joint whose triangulation fails (no finite null vector), so such
// tuples lose against every tuple that triangulates.
inline constexpr double kFailedJointPenaltyPx = 1e7;

struct MreSearchResult {
  std::vector<int> choice;    // per view: index of the chosen skeleton, -1 for a view without any
  double objectivePx = 0.0;   // summed reprojection error of the chosen tuple (+ penalties)
  std::size_t evaluated = 0;  // tuples (full or, in the fast search, partial) whose error was computed
  std::size_t total = 0;      // prod(k_v) over views with candidates
  MreSearchMode strategy = MreSearchMode::Pruned;  // the search that ran (never Auto)
  bool certified = true;      // the objective is proven minimal
  double lowerBoundPx = 0.0;  // proven lower bound of the minimum (the objective when certified)
  double gapPx() const { return certified ? 0.0 : objectivePx - lowerBoundPx; }
};

// `perView[v]` are the skeletons of view v (rig camera v); views without skeletons are left out
// of the tuples. Throws Error when perView does not have one entry per camera. The pruned search
// shares large spaces among `threads` threads (the first view's candidates dealt out in turn,
// one incumbent for all), the fast search its seeds; the result does not depend on it: ties go
// to the lexicographically smallest tuple, as in brute force. A set `cancel` stops the search
// within a few thousand tuples with Cancelled (large spaces take seconds).
MreSearchResult searchMinimumReprojectionError(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView,
                                               MreSearchMode mode = MreSearchMode::Pruned, int threads = 1,
                                               const std::atomic<bool>* cancel = nullptr);

// The objective for one tuple (`choice[v]` = -1 leaves view v out), computed like the search does.
double reprojectionObjective(const Rig& rig, const std::vector<std::vector<Skeleton2D>>& perView,
                             const std::vector<int>& choice);

// The pixels-per-radian lower bound g_v of a camera used by the bound.
double pixelsPerRadianLowerBound(const Camera& camera);

}  // namespace mvreid
