#pragma once
// The exact time-optimal speed profile of a composite path under hard limits on v, a, omega and alpha.
//
// In the phase plane u(s) = v(s)^2 the limits read, on a piece with curvature kappa(s) = kappa0 + sigma s,
// k = |kappa|, ks = dk/ds:
//   u <= v_max^2,   k^2 u <= omega_max^2,   |u'| <= 2 a_max,   |ks u + k u'/2| <= alpha_max,
// (alpha = d(kappa v)/dt = kappa' v^2 + kappa a), so u' lies in [L(s,u), U(s,u)] and u is bounded by the
// maximum-velocity curve MVC(s) = min(v_max^2, omega_max^2/k^2, (alpha_max + a_max k)/|ks|) (the last term
// is where the alpha band and the a band stop overlapping; at k = 0 it is v^2 <= alpha_max/|kappa'|).
// The time-optimal u is the largest feasible one: the pointwise minimum of a forward pass (steepest
// admissible ascent U, clamped to the MVC where the MVC is followable) and the same pass run on the
// reflected path (steepest descent L). Every curve that appears has a closed form:
//   a-limited or on v_max / the alpha-MVC:  u linear in s (constant acceleration);
//   alpha-limited or on the omega limit:    u k^2 = W + B (s - s_a)(k(s) + k(s_a)), B in {+-alpha_max, 0}
//                                            (the solution of (k^2 u)' = +-2 alpha_max k), i.e. u = A + C/k^2;
// and every switch, touch and intersection is a real root of a polynomial of degree <= 4 in s, found to
// machine precision. Time follows in closed form, t = 2 ds/(v0 + v1) or ds (k0 + k1)/(k0 v0 + k1 v1).
// Curvature jumps (transitions: stop) and turns in place force v = 0; a turn in place is the bang-bang
// rotation under omega_max and alpha_max (a triangle or a trapezoid in omega).
//
// Within limits by construction, to round-off (tests/planner/test_profile_limits.cpp, one case each):
//  * an arc's end speeds are clamped to the MVC: an intersection found in absolute arc length is off by
//    |u'| ulp(s), which on a 5e-11 m ramp puts u 1e-8 above v_max^2;
//  * an arc's stored end time is rounded up where t0 + dt rounded down, so that |dv| <= a_max (t1 - t0)
//    between its rows (a 2 us ramp at t = 58 s was otherwise 2e-9 too steep); a turn's phases store the
//    angular acceleration of their rounded durations;
//  * where a bound touches the MVC (a tangency, located only to sqrt(eps)), the envelope keeps the arc at an
//    a or alpha limit rather than the MVC, which is admissible only for the pass that follows it, and the
//    passes decide whether a curve rises above the one it leaves past the contact (polynomial.hpp);
//  * an inverse-square arc is evaluated from its end of smaller curvature (k^2 = k0^2 - |ks| xi cancels from
//    the other), and a backward arc ending near kappa = 0 keeps the pass's own kappa and u there (an alpha
//    arc turns an error in kappa into one in a amplified by alpha_max / (a_max kappa));
//  * the passes' tolerances are relative to each span and curvature continuity to |kappa|, so the same motion
//    at another scale (a 1e-6 m lane change) is the same profile.
// Allocation: compute_speed_profile(path, limits, options, &workspace, &result) reuses the vectors of the
// workspace and of the result, so that once they have grown to a path's size a call allocates nothing.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/composite_path.hpp"

namespace huygens {

struct ProfileOptions {
  double v_start_mps = 0.0;  ///< speed at s = 0 [m/s], >= 0 (must be 0 when the path starts with a turn)
  double v_end_mps = 0.0;    ///< speed at the end [m/s], >= 0

  bool IsValid(std::string* error) const;
};

/// The constraint that shapes one arc of the profile.
enum class ProfileConstraint {
  kAccel,       ///< a = +a_max
  kDecel,       ///< a = -a_max
  kVelocity,    ///< v = v_max
  kOmega,       ///< |omega| = omega_max
  kAlphaAccel,  ///< alpha = +alpha_max (in the sense of the motion: speeding up)
  kAlphaDecel,  ///< alpha at its limit while slowing down
  kAlphaBand,   ///< on the alpha-MVC (alpha and a bands touch): a = +-a_max/2
  kTurn,        ///< turn in place
};
const char* profile_constraint_name(ProfileConstraint c);

struct ProfileArc {
  enum class Kind { kLinear, kInverseSquare, kTurn };
  Kind kind = Kind::kLinear;
  ProfileConstraint constraint = ProfileConstraint::kAccel;
  std::size_t piece = 0;  ///< index into CompositePath::pieces()
  double s0_m = 0.0, s1_m = 0.0;
  double t0_s = 0.0, t1_s = 0.0;
  double v0_mps = 0.0, v1_mps = 0.0;  ///< speed at the ends (0 for a turn)
  // Geometry at s0: |kappa(s)| = k0 + ks (s - s0), kappa = kappa_sign |kappa|, sigma = d kappa / d s;
  // k1 = |kappa| at s1 (exact, not k0 + ks (s1 - s0) rounded in absolute s).
  double k0 = 0.0, ks = 0.0, kappa_sign = 1.0, sigma = 0.0, k1 = 0.0;
  // kLinear: u = v0^2 + m (s - s0), acceleration m/2. kInverseSquare: u k^2 = (k0 v0)^2 + B (s - s0)(k(s) + k0).
  double m = 0.0, B = 0.0;
  // kTurn: omega(tau) = omega0 + alpha tau, heading turned so far in this turn at t0: turned0.
  double omega0 = 0.0, alpha = 0.0, turned0 = 0.0;
};

/// The profile evaluated at one time.
struct ProfileState {
  double t_s = 0.0, s_m = 0.0, v_mps = 0.0, a_mps2 = 0.0, omega_radps = 0.0, alpha_radps2 = 0.0;
  double kappa_per_m = 0.0;
  double turned_rad = 0.0;  ///< heading turned in place so far within the current turn (kTurn arcs)
  std::size_t arc = 0, piece = 0;
};

struct ProfileResult {
  Status status;                 ///< kNoSolution when the start/end speeds cannot be met
  std::vector<ProfileArc> arcs;  ///< contiguous in time, from t = 0
  double duration_s = 0.0;
  double length_m = 0.0;

  /// Exact state at time t (clamped to [0, duration]).
  ProfileState at(double t) const;
  /// Exact state at time t0 + tau of arc i (tau clamped to the arc).
  ProfileState at_arc(std::size_t i, double tau) const;
};

/// Scratch storage of compute_speed_profile (spans, pass arcs), kept between calls: once it and the result
/// have grown to the largest path seen, a call allocates nothing. One workspace per thread.
class ProfileWorkspace {
 public:
  struct Impl;  ///< defined in planner/src/speed_profile.cpp

  ProfileWorkspace();
  ~ProfileWorkspace();
  ProfileWorkspace(ProfileWorkspace&&) noexcept;
  ProfileWorkspace& operator=(ProfileWorkspace&&) noexcept;

  Impl& impl();  ///< (re)created on first use, also after a move

 private:
  std::unique_ptr<Impl> impl_;
};

ProfileResult compute_speed_profile(const CompositePath& path, const Limits& limits,
                                    const ProfileOptions& options = {});

/// The same profile written into *result (its arcs' storage reused) with *workspace's scratch storage (a
/// temporary one when workspace is null); returns result->status. No heap allocation once both have grown to
/// the path's size, except for an error message.
Status compute_speed_profile(const CompositePath& path, const Limits& limits, const ProfileOptions& options,
                             ProfileWorkspace* workspace, ProfileResult* result);

}  // namespace huygens
