#pragma once
// Computed-torque synchronization controller of Nijmeijer & Rodriguez-Angeles, eqs. (15)-(18) of the
// synchronization paper (../shared/papers/README.md §2; docs/synchronization.md), with the model-based
// velocity observers (19)-(21) (estimation/wheel_observer.hpp). Only the measured wheel angles phi_i and the
// observers' velocity estimates phi^'_i are used, never the plant's true velocities (Assumption 4).
//   e_i = phi_i - phi_di (7),  eps = c1 e1 + c2 e2 (10),  I = int_0^t eps,
//   tau_i = H_i phi_ri'' + C_i phi_ri' - K_d,i s_i' - K_p,i s_i   (15),
//   s_i = phi_i - phi_ri,  s_i' = phi^'_i - phi_ri'              (16),
// nominal references (17)-(18), in the form we ship (BetaForm::kCouplingWeighted):
//   phi_ri = phi_di - beta_i c_i I,   phi_ri' = phi_di' - beta_i (c_i' I + c_i eps),
//   phi_ri'' = phi_di'' - beta_i (c_i'' I + 2 c_i' eps + c_i eps'),  eps' = sum_j (c_j' e_j + c_j e^'_j),
// with e^'_j = phi^'_j - phi_dj' from the observer.
//
// Why this form. With an exact model (15) makes every s_i obey H s'' + K_d s' + K_p s = 0 whatever phi_ri is, so
// e_i = s_i - beta_i c_i I and I' = eps = sum c_i s_i - (beta_1 c1^2 + beta_2 c2^2) I: the integral decays at the rate
// beta (c1^2 + c2^2) ~ 2 beta on every reference, and once it has, e is s minus its component along c, i.e. the
// residual error is a displacement along the path at the path's own curvature. The extraction's
// phi_ri = phi_di + beta_i int eps (BetaForm::kExtraction) gives instead e_i = s_i + beta_i I and
// I' = sum c_i s_i + (beta_1 c1 + beta_2 c2) I, with c1 + c2 = 2 kappa R / (1 - kappa^2 R^2): stable only on
// clockwise turns (kappa < 0, rate 73 /s on the paper's circle), exponentially unstable on counter-clockwise ones and
// marginal on straight lines, where a constant common offset e1 = e2 = beta I (eps = 0) is never corrected. The
// simulations of tests/tracking/test_synchronization.cpp confirm all three; kExtraction is kept for that comparison.
//
// Sampling: the integral is advanced by forward Euler, I += T eps, after the torque of the sample is computed; the
// discrete integral loop alone has the multiplier 1 - T (beta_1 c1^2 + beta_2 c2^2), so T (beta_1 + beta_2) < 2 is
// necessary (the straight-line value). It is not sufficient: the whole sampled loop (torque held over T, the
// observers' zero-order-hold update, the Euler integral of eps) of the coupling-weighted form loses stability
// earlier, at the paper's gains from T = 1.672 ms on a straight line (1.651 ms on its circle).
// sampled_loop_spectral_radius computes the spectral radius of that loop linearised with an exact model (the plant
// H phi'' + C phi' = tau discretised exactly at T, the controller's own step() for the rest), and IsValid rejects
// rho >= 1 of the coupling-weighted loop at c = (1, -1) for either form (the printed form's loop has rho = 1 on a line
// at every T, its uncorrected common offset; on the paper's clockwise circle it stays below 1 up to the integral's
// bound, so for it the check is conservative) (docs/synchronization.md, "Sampling").
#include <string>

#include "huygens/estimation/wheel_observer.hpp"
#include "huygens/tracking/wheel_reference.hpp"

namespace huygens {

enum class BetaForm {
  kCouplingWeighted,  ///< phi_ri = phi_di - beta_i c_i int eps (shipped: stable for every turn direction)
  kExtraction,        ///< phi_ri = phi_di + beta_i int eps (the text extraction; stable on clockwise turns only)
};

/// Gains and model values of one wheel (defaults: the paper's, left wheel).
struct SyncWheelGains {
  double kp_Nm_per_rad = 1000.0;  ///< K_p,i > 0
  double kd_Nms_per_rad = 100.0;  ///< K_d,i > 0
  double beta_per_s = 500.0;      ///< beta_i >= 0 (0: no synchronization, plain computed torque)
  double mu1_per_s = 20.0;        ///< observer mu_i,1 > 0
  double mu2_per_s2 = 500.0;      ///< observer mu_i,2 > 0
  double inertia_kgm2 = 0.50;     ///< model H_i > 0
  double viscous_Nms = 0.0;       ///< model C_i >= 0 (the paper: 0)
};

struct SynchronizationOptions {
  SyncWheelGains left;                                                 ///< wheel 1
  SyncWheelGains right{1000.0, 100.0, 500.0, 20.0, 500.0, 0.52, 0.0};  ///< wheel 2
  BetaForm beta_form = BetaForm::kCouplingWeighted;
  CouplingForm coupling = CouplingForm::kAuto;  ///< scaling of c_i (wheel_reference.hpp)
  double sample_time_s = 1e-3;                  ///< T > 0, T (beta_1 + beta_2) < 2, sampled loop stable (above)
  /// false: IsValid does not reject a sampled loop that sampled_loop_spectral_radius predicts unstable (studies of
  /// the threshold only; T (beta_1 + beta_2) < 2 is still required).
  bool check_sampled_stability = true;

  bool IsValid(std::string* error) const;
};

/// What one control step computed (index 0 = left, 1 = right).
struct SyncCommand {
  double tau_Nm[2] = {0.0, 0.0};
  double e_rad[2] = {0.0, 0.0};        ///< measured phi - phi_d
  double eps_rad = 0.0;                ///< eq. (10)
  double phi_r_rad[2] = {0.0, 0.0};    ///< nominal reference (17)
  double phi_hat_rad[2] = {0.0, 0.0};  ///< observer estimates used by this step
  double omega_hat_radps[2] = {0.0, 0.0};
};

class SynchronizationController {
 public:
  /// Options must be valid (IsValid).
  explicit SynchronizationController(const SynchronizationOptions& options);

  /// Observers at the measured angles and at rest, integral zero.
  void reset(double phi_left_rad, double phi_right_rad);
  /// One sample: the torques from the measured angles and the observers' estimates, then the observers and the
  /// integral advance over the sample with these torques held.
  SyncCommand step(const WheelReference& ref, double phi_left_rad, double phi_right_rad);

  /// Sets the observers' estimates and the integral (linearisation, restarts).
  void set_state(const double phi_hat_rad[2], const double omega_hat_radps[2], double integral_rad_s);

  const WheelObserver& observer(int wheel) const { return observer_[wheel]; }
  double integral() const { return integral_; }
  const SynchronizationOptions& options() const { return options_; }

 private:
  SynchronizationOptions options_;
  WheelObserver observer_[2];
  double integral_ = 0.0;  ///< int_0^t eps [rad s]
};

/// Spectral radius of the sampled closed loop linearised about any reference of constant coupling c = (c1, c2) (a
/// line: (1, -1); a circle: eq. (11) at its kappa), with the plant equal to the controller's model (H_i, C_i)
/// discretised exactly under the torque held over T. State: per wheel the plant's phi, phi' and the observer's
/// phi^, phi^' (errors from the reference), and the integral of eps (dropped when beta_1 = beta_2 = 0: it is then not
/// fed back): 9 x 9 (8 x 8), built column by column from step().
/// < 1: the sampled loop is asymptotically stable; >= 1: errors grow (or, = 1, do not decay). `options` must pass
/// IsValid's per-wheel checks.
double sampled_loop_spectral_radius(const SynchronizationOptions& options, double c1, double c2);

}  // namespace huygens
