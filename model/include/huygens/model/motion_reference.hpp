#pragma once
// The reference a controller or simulator follows, whatever produced it: the virtual target vehicle of the
// planned-trajectories paper, moving exactly along a path (not an interpolated sample). planner/planned_motion.hpp
// provides the adapters (the time-optimal profile along a composite path, a polynomial time law s(t)); tracking/
// takes every reference as `const MotionReference&` and so needs no planner header.
//
// The interface is what the controllers use, and no more:
//   every controller and simulator:  at(t), duration(), path().start_pose(), end_pose();
//   pure pursuit:                    path().length_m(), path().at_arc_length(s) (its Newton projection),
//                                    path().project() (its fallback search), path().travel_end_pose() (the look-ahead
//                                    beyond the end), next_rest_m() (the look-ahead never passes a stop);
//   synchronization (coupling form): path().max_abs_kappa_per_m() and path().turns_in_place() (CouplingForm::kAuto),
//                                    and at(t)'s dkappa_ds, heading_change and turn fields;
//   fleet (composite path):          path().at_arc_length(s), path().length_m();
//   Method A (bang-bang) and linear: at(t) only.
#include "huygens/model/motion.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {

/// The geometry of the path a reference moves along, parameterised by arc length s in [0, length_m()].
class ReferencePath {
 public:
  virtual ~ReferencePath() = default;
  /// Arc length [m] (turns in place add none).
  virtual double length_m() const = 0;
  /// The geometry at arc length s (clamped to [0, length]): s_m, pose, kappa, dkappa/ds and heading_change filled,
  /// t and the rates 0. At an s shared by a turn in place, the pose after every turn there.
  virtual MotionState at_arc_length(double s_m) const = 0;
  virtual Pose2 start_pose() const = 0;
  virtual Pose2 end_pose() const = 0;
  /// Where the travel along the path ends: the end of the last piece of positive length, before any final turn in
  /// place (end_pose() when the path does not end with one).
  virtual Pose2 travel_end_pose() const = 0;
  /// The largest |kappa| over the path [1/m] (turns in place excluded).
  virtual double max_abs_kappa_per_m() const = 0;
  /// True when the path has a turn in place.
  virtual bool turns_in_place() const = 0;

  /// Arc length of the path point nearest to `p` (position only), searched in [s_lo, s_hi] ∩ [0, length]: 12 samples,
  /// then golden section around the best one.
  double project(const Pose2& p, double s_lo_m, double s_hi_m) const;
};

/// A motion along a ReferencePath in time.
class MotionReference {
 public:
  virtual ~MotionReference() = default;
  /// State at time t [s]: before 0 the start at rest, after duration() the end at rest (v, a, omega, alpha = 0).
  virtual MotionState at(double t_s) const = 0;
  /// When the motion ends [s].
  virtual double duration() const = 0;
  virtual const ReferencePath& path() const = 0;
  /// Where the motion ends, at(duration()).pose (the path's end pose unless the motion stops short of it).
  virtual Pose2 end_pose() const = 0;
  /// The arc length of the first point beyond `s_m` (strictly) where the motion comes to rest: a stop inside the
  /// path (a curvature jump, a turn in place) or the end; path().length_m() when there is none.
  virtual double next_rest_m(double s_m) const = 0;
};

}  // namespace huygens
