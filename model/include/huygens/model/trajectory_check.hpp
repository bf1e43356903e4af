#pragma once
// The constraint-satisfaction checker behind `huygens check` and the test helpers of tests/support/:
// verifies that a sampled trajectory could come from a motion within the hard limits (docs/design.md,
// "Limits are hard") and that its positions and heading agree with its v and omega columns.
//
// Conditions, for limits L and r = CheckOptions::limit_rel:
//  1. Every value is finite (NaN or inf anywhere is a violation); time is strictly increasing.
//  2. Every row: |v| <= v_max (1+r), |a| <= a_max (1+r), |omega| <= omega_max (1+r), |alpha| <= alpha_max (1+r).
//  3. Every interval [t0, t1], h = t1 - t0: |dv| <= a_max h (1+r) + e and |domega| <= alpha_max h (1+r) + e,
//     e = roundoff_rel (|q0| + |q1|) the round-off of the stored values. By the mean value theorem
//     dv = h a(tau) for some tau in the interval, so any motion within the limits satisfies them, whatever
//     its a column says: a file cannot hide a jump between samples.
//  4. Kinematic consistency on every interval, by the trapezoid bound: for f with |f'| <= M on an interval
//     of length h, |int f - h (f0 + f1)/2| <= M h^2/4 (integrate by parts: the error is
//     -int (t - h/2) f'(t) dt, and int |t - h/2| dt = h^2/4). Applied to
//       theta' = omega,          |omega'| <= alpha_max                         -> |dtheta - h(omega0+omega1)/2|
//       x' = v cos theta,        |(v cos theta)'| = |a cos - v omega sin|
//                                 <= hypot(a_max, v_max omega_max)  (Cauchy-Schwarz; tighter than the sum
//                                    a_max + v_max omega_max)         -> |dx - h(v0 cos theta0 + v1 cos theta1)/2|
//       y' = v sin theta,        the same M                            -> |dy - h(v0 sin theta0 + v1 sin theta1)/2|
//       s' = v,                  |v'| <= a_max                         -> |ds - h(v0 + v1)/2|   (when checked)
//     each residual must be <= M h^2/4 (1+r)^2 + abs_tol, abs_tol = consistency_abs_{m,rad}
//     + roundoff_rel * (magnitude of the values entering the residual). The bound holds for ANY motion
//     within the limits, sampled exactly, so a correct file never fails; a file whose positions contradict
//     its v and omega by more than M h^2/4 (about 3.5e-5 m at h = 0.01 s, a_max = v_max = omega_max = 1)
//     fails. The (1+r)^2 covers motions that use the slack of condition 2.
//  5. Curvature consistency, every row (when checked): |omega - kappa v| <= curvature_abs_radps
//     + roundoff_rel (|omega| + |kappa v|), since omega = dtheta/dt = (dtheta/ds)(ds/dt) = kappa v. Rows with
//     kappa = 0 and |v| <= curvature_abs_radps (read as m/s) are turns in place and exempt (trajectory.hpp:
//     kappa is undefined there and written as 0).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/tolerances.hpp"
#include "huygens/model/trajectory.hpp"

namespace huygens {

struct CheckOptions {
  /// Relative slack on every limit (docs/design.md: 1e-9).
  double limit_rel = tol::kLimitRel;
  /// Absolute slack on the x, y and s residuals of condition 4 [m]: the error of a planner's exact
  /// evaluation of its path (Fresnel integrals, about 1e-14 relative) with a wide margin.
  double consistency_abs_m = 1e-9;
  /// Absolute slack on the theta residual of condition 4 [rad].
  double consistency_abs_rad = 1e-9;
  /// Absolute slack on |omega - kappa v| [rad/s]; also the |v| [m/s] below which a kappa = 0 row is a
  /// turn in place.
  double curvature_abs_radps = 1e-9;
  /// Relative round-off allowed on differences and residuals of stored values (many ulps of a double).
  double roundoff_rel = 1e-12;
  /// Conditions 4 and 5 (kinematic consistency); off for a file with only velocity columns.
  bool check_consistency = true;
  /// s residual of condition 4; turn off when the source has no s column (TrajectoryCsvColumns::has_s).
  bool check_arc_length = true;
  /// Condition 5; turn off when the source has no kappa column, or for a tracking log whose kappa is
  /// the reference path's rather than the robot's.
  bool check_curvature = true;
  /// Added to sample indices in QuantityWorst::row and in messages (2 makes them CSV line numbers).
  std::size_t row_base = 0;

  /// True when every tolerance is finite and >= 0; otherwise names the first bad one in *error.
  bool IsValid(std::string* error) const;
};

/// What kind of condition a quantity checks (the test helpers select by it).
enum class QuantityKind {
  kSampling,     ///< finite values, time strictly increasing (condition 1)
  kLimit,        ///< a row-wise limit (condition 2)
  kIncrement,    ///< dv/dt, domega/dt between samples (condition 3)
  kConsistency,  ///< positions, heading, arc length, curvature (conditions 4 and 5)
};

/// The worst row or interval of one quantity. For an interval, row and time_s are those of its start.
struct QuantityWorst {
  std::string name;  ///< "v", "a", "omega", "alpha", "dv/dt", "domega/dt", "finite values", "time increasing",
                     ///< "theta consistency", "x consistency", "y consistency", "s consistency", "kappa consistency"
  std::string unit;  ///< unit of worst_abs and limit ("" for ratios and counts)
  QuantityKind kind = QuantityKind::kLimit;
  double worst_abs = 0.0;  ///< |value| or residual; dv/dt and domega/dt as ratios |dv| / (a_max h); for
                           ///< "finite values" the count of non-finite values; for "time increasing" the smallest h
  double limit = 0.0;      ///< the nominal limit (1 for ratios) or, for consistency, the tolerance at that interval
  double ratio = 0.0;      ///< worst_abs over everything it is allowed incl. slack; > 1 (or NaN) is a violation
  double time_s = 0.0;
  std::size_t row = 0;  ///< sample index + CheckOptions::row_base
  bool violated = false;
};

struct CheckReport {
  bool ok = true;                       ///< no violation at all
  std::vector<QuantityWorst> worst;     ///< one entry per quantity checked, in the order of QuantityWorst::name
  std::vector<std::string> violations;  ///< one line each, the first kMaxViolationLines, by row
  std::size_t violation_count = 0;      ///< all of them

  static constexpr std::size_t kMaxViolationLines = 20;
  /// The entry called `name`, or nullptr when that quantity was not checked.
  const QuantityWorst* find(std::string_view name) const;
};

/// Checks conditions 1-5 above. Never throws. Invalid limits or options, or wheel-angle vectors whose
/// length differs from the samples', give a report with ok = false, no `worst` entries and one violation
/// line naming the problem; an empty trajectory passes (nothing to violate).
CheckReport check_trajectory(const Trajectory& trajectory, const Limits& limits, const CheckOptions& options = {});

/// Human-readable report: the limits, one line per quantity (name, worst value, limit or tolerance, time,
/// row, "ok" or "VIOLATED"), then the violation lines and a summary line.
std::string format_check_report(const CheckReport& report, const Limits& limits);

}  // namespace huygens
