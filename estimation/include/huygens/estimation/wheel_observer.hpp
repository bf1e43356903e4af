#pragma once
// Model-based velocity observer of one wheel, [Nijmeijer 2004, eqs. (19)-(21)] (docs/references.md). Only the wheel
// angle phi is measured (Assumption 4):
//   d/dt phi^  = phi^' + mu1 phi~,
//   d/dt phi^' = -H^-1 [C phi^' - tau] + mu2 phi~,      phi~ = phi - phi^,
// with the controller's model H phi'' + C phi' = tau (C a constant viscous coefficient, 0 in the paper).
// The error dynamics with an exact model are phi~'' + (mu1 + C/H) phi~' + (mu2 + mu1 C/H) phi~ = 0: stable for any
// mu1, mu2 > 0 (the paper's mu1 = 20, mu2 = 500 give the poles -10 +- 20i).
//
// Sampling scheme: exact zero-order-hold discretisation. Over [t_k, t_k + T] the measurement phi_k and the torque
// tau_k are held (as a sampled controller holds them), and the linear system x' = A x + B u, x = (phi^, phi^'),
// u = (phi_k, tau_k), A = [[-mu1, 1], [-mu2, -C/H]], B = [[mu1, 0], [mu2, 1/H]] is integrated exactly:
// x_{k+1} = Phi x_k + Gamma u_k with [Phi Gamma; 0 I] = exp([A B; 0 0] T), computed once (scaling and squaring of
// the Taylor series). The discrete observer is stable for every T (its poles are exp(lambda T)); the only error is
// that phi is held over the sample, O(T) in the estimate's lag.
#include <string>

namespace huygens {

/// The observer's model of the wheel and its gains.
struct WheelObserverOptions {
  double inertia_kgm2 = 0.5;    ///< H_i (the controller's model value), > 0
  double viscous_Nms = 0.0;     ///< C_i >= 0 [N m s/rad] (the paper: 0)
  double mu1_per_s = 20.0;      ///< mu_i,1 > 0 [1/s]
  double mu2_per_s2 = 500.0;    ///< mu_i,2 > 0 [1/s^2]
  double sample_time_s = 1e-3;  ///< T > 0

  bool IsValid(std::string* error) const;
};

class WheelObserver {
 public:
  /// Options must be valid (IsValid); the state starts at (phi0, omega0).
  explicit WheelObserver(const WheelObserverOptions& options, double phi0_rad = 0.0, double omega0_radps = 0.0);

  void reset(double phi_rad, double omega_radps) {
    phi_ = phi_rad;
    omega_ = omega_radps;
  }
  /// Estimates at the current sample, from the measurements up to the previous one (use them in the control law).
  double angle() const { return phi_; }
  double velocity() const { return omega_; }
  /// Advances one sample with the measurement `phi_rad` and the torque `tau_Nm` held over it.
  void update(double phi_rad, double tau_Nm) {
    const double p = phi_, w = omega_;
    phi_ = phi_phi_ * p + phi_w_ * w + g_phi_meas_ * phi_rad + g_phi_tau_ * tau_Nm;
    omega_ = w_phi_ * p + w_w_ * w + g_w_meas_ * phi_rad + g_w_tau_ * tau_Nm;
  }

 private:
  double phi_ = 0.0, omega_ = 0.0;
  // Phi = [[phi_phi, phi_w], [w_phi, w_w]], Gamma = [[g_phi_meas, g_phi_tau], [g_w_meas, g_w_tau]].
  double phi_phi_ = 1.0, phi_w_ = 0.0, w_phi_ = 0.0, w_w_ = 1.0;
  double g_phi_meas_ = 0.0, g_phi_tau_ = 0.0, g_w_meas_ = 0.0, g_w_tau_ = 0.0;
};

}  // namespace huygens
