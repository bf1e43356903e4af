#pragma once
// From requested segments (PathSpec) to a CompositePath, with clothoid transitions at curvature jumps.
//
// Transition sizing rule (TransitionMode::kClothoid): at a jump from curvature ka to kb the builder inserts
// a clothoid of sharpness |sigma| = alpha_max / v*^2, with v* = min(v_max, omega_max / max(|ka|, |kb|)) the
// fastest speed either side allows. On a clothoid at constant speed alpha = sigma v^2, so this is the
// gentlest transition that lets the robot pass at the cruise speed of the tighter side without braking
// for alpha: length = |kb - ka| v*^2 / alpha_max. The transition is centred on the junction in arc length:
// each side gives up half of it, which preserves the total length and the total heading change exactly
// (ka L/2 + kb L/2 = heading of the clothoid); the end position shifts slightly and is reported.
// A side that is a lane change (its own clothoids) gives up nothing; the arc on the other side then gives
// up the length that keeps the heading exact. When a segment is too short for the transitions at both its
// ends, those transitions are shortened proportionally (sharper, so the profile slows there), and reported.
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/path_spec.hpp"

namespace huygens {

struct TransitionInfo {
  int before_segment = 0;  ///< the transition sits at the junction between segment i-1 and i
  double kappa_from_per_m = 0.0;
  double kappa_to_per_m = 0.0;
  double length_m = 0.0;          ///< realised length
  double desired_length_m = 0.0;  ///< length the sizing rule asked for
  bool shortened = false;         ///< true when a neighbouring segment was too short
};

struct BuildPathResult {
  Status status;
  CompositePath path;
  std::vector<TransitionInfo> transitions;
  Pose2 requested_end;  ///< end pose of the exact requested geometry (no transitions)
  Pose2 realised_end;   ///< end pose of `path`
  double end_position_shift_m = 0.0;
  double end_heading_shift_rad = 0.0;
};

/// Checks every segment (positive finite lengths and radii, finite angles, feasible lane changes, arcs and
/// lane changes long enough not to vanish, curvature x path length at most 1e6: beyond it the heading at
/// absolute arc length s is rounded by more than 1e-10 rad) and names the first bad one: "segment 3 (arc):
/// radius -0.5 m must be positive".
Status validate_path_spec(const PathSpec& spec);

/// The sizing rule above: the length of the clothoid from curvature `kappa_from_per_m` to `kappa_to_per_m`,
/// |kb - ka| v*^2 / alpha_max with v* = min(v_max, omega_max / max(|ka|, |kb|)) [m]. The route's fillets
/// (route_planner.hpp, step 3) are sized by the same rule, from 0 to the arc's curvature. `limits` must be valid.
double transition_length_m(double kappa_from_per_m, double kappa_to_per_m, const Limits& limits);

/// Builds the path; `limits` size the transitions (ignored in kStop mode).
BuildPathResult build_path(const PathSpec& spec, const Limits& limits);

}  // namespace huygens
