#pragma once
// Coordination of the virtual targets of a fleet (coordination paper, Sections 3.2 and 4; README §3):
//   s_i' = xi_i + v^_L,i(t),   xi_i' = -k_xi xi_i + v_cc,i                                   (8), (18)
//   v_cc,i = d_i'' + k_xi d_i' - k_cc sum_{j in N_i} ((s_i - d_i) - (s_j - d_j))           (13), our reading
//   v^_L,i = w(t) theta^_i (leader: theta^_1 = theta, known),  theta^_i' = -gamma w(t) sum_j (s~_i - s~_j)  (17), (19)
// with s~ = s - d. Reading of (13): the extraction prints "d_i' + k_xi d_i"; with xi~ = xi - d' the error
// dynamics xi~' = -k_xi xi~ - k_cc L s~ (14) need v_cc = d'' + k_xi d' - k_cc L s~ (one derivative higher than
// printed). The printed form (FormationLaw::kPrinted, kept for the comparison) does not drift: for constant d, with
// every theta known, its equilibrium has all s_i' equal to v, xi = (v - v_L) 1, and xi' = 0 gives k_xi (v - v_L) 1 =
// k_xi d - k_cc L s~. Summed over the robots (1^T L = 0 on an undirected graph):
//   s_i' -> v_L + mean(d),     L s~ -> (k_xi / k_cc) (d - mean(d) 1),
// so s~ -> (k_xi / k_cc) L^+ (d - mean(d) 1) + c 1 and the formation settles with a bias; on the complete graph of n
// robots L^+ = I / n on zero-mean vectors and s_i - s_j -> (d_i - d_j)(1 + k_xi / (n k_cc)): with d = (5, 0, 0),
// k_xi = 1, k_cc = 0.5, n = 3, s_1 - s_2 -> 8.33 instead of 5 and s' -> v_L + 5/3 (2.67 at v_L = 1). The deviations
// from that equilibrium obey (14), so it is reached like the corrected law's (tests/tracking/test_fleet.cpp,
// PrintedFormationLawSettlesWithABias). With followers estimating theta, (19) integrates L s~, so an equilibrium (w
// constant) needs L s~ = 0: the offsets are then reached and the bias moves into theta^_i = theta + (d_1 - d_i) / w
// (derived, not tested).
// Formation offsets d(t): a schedule of offset sets; at each switch time the offsets move from the old set to
// the new one along the quintic smoothstep h(u) = 10u^3 - 15u^4 + 6u^5 over `switch_duration_s`, so d, d' and
// d'' are continuous and the commands (which depend on s'' through d'') do not jump.
#include <string>
#include <vector>

namespace huygens {

/// The feed-forward of the offsets in (13) (see above).
enum class FormationLaw {
  kDerivative,  ///< v_cc = d'' + k_xi d' - k_cc L s~ (ours: the offsets are reached exactly)
  kPrinted,     ///< v_cc = d' + k_xi d - k_cc L s~ (the extraction: biased offsets, faster formation)
};

struct CoordinationGains {
  double k_xi_per_s = 1.0;   ///< k_xi > 0
  double k_cc_per_s2 = 0.5;  ///< k_cc > 0
  double gamma = 0.5;        ///< adaptive gain Gamma > 0 of (19) [1/(m s) per unit of w^2]
  FormationLaw formation_law = FormationLaw::kDerivative;

  bool IsValid(std::string* error) const;
};

/// v_L(t) = w(t) theta (15), with w(t) = w0 + a sin(Omega t + phase) known to every robot and theta to the leader.
struct LeaderSpeed {
  double theta = 1.0;              ///< theta (the leader's) [m/s per unit of w]
  double w0 = 1.0;                 ///< constant part of w
  double w_amplitude = 0.0;        ///< a
  double w_frequency_radps = 0.0;  ///< Omega
  double w_phase_rad = 0.0;
  bool followers_know_theta = true;  ///< false: followers estimate theta^ by (19) from theta_hat0
  double theta_hat0 = 0.0;           ///< followers' initial estimate

  double w(double t_s) const;
  double w_dot(double t_s) const;
  double v_L(double t_s) const { return w(t_s) * theta; }
  bool IsValid(std::string* error) const;
};

/// One entry of the formation schedule: from `t_s` on, the offsets d_i (one per robot) [units of s].
struct FormationStep {
  double t_s = 0.0;
  std::vector<double> offsets;
};

struct FormationSchedule {
  std::vector<FormationStep> steps;  ///< by increasing t; empty: all offsets 0
  double switch_duration_s = 5.0;    ///< > 0: length of each smooth switch

  /// d_i, d_i', d_i'' at t.
  void offset(int i, double t_s, double* d, double* d_dot, double* d_ddot) const;
  /// Checks sizes (`robots` offsets each), order of times, finiteness.
  bool IsValid(int robots, std::string* error) const;
};

/// Robot i's coordination state: its target's path parameter, the speed correction xi and its estimate theta^.
struct CoordinationState {
  double s = 0.0;
  double xi = 0.0;
  double theta_hat = 0.0;
};

/// What robot i computes from its own state and what its neighbours sent.
struct CoordinationRates {
  double s_dot = 0.0, s_ddot = 0.0, xi_dot = 0.0, theta_hat_dot = 0.0;
  double v_L_hat = 0.0;       ///< w(t) theta^_i
  double disagreement = 0.0;  ///< sum_j (s~_i - s~_j) [units of s]
};

/// The laws above for one robot: `neighbour_s_tilde_sum` = sum_j s~_j over its neighbours (as received),
/// `degree` = |N_i|, `d` its offset and derivatives, `leader` true for robot 1 (knows theta).
CoordinationRates coordination_law(const CoordinationState& x, double t_s, double neighbour_s_tilde_sum, int degree,
                                   const double d[3], bool leader, const CoordinationGains& gains,
                                   const LeaderSpeed& speed);

}  // namespace huygens
