#include "huygens/tracking/synchronization.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace huygens {
namespace {

WheelObserverOptions observer_options(const SyncWheelGains& g, double T) {
  WheelObserverOptions o;
  o.inertia_kgm2 = g.inertia_kgm2;
  o.viscous_Nms = g.viscous_Nms;
  o.mu1_per_s = g.mu1_per_s;
  o.mu2_per_s2 = g.mu2_per_s2;
  o.sample_time_s = T;
  return o;
}

bool check_wheel(const char* wheel, const SyncWheelGains& g, double T, std::string* error) {
  auto fail = [&](const char* name, double v, const char* rule) {
    if (error) {
      std::ostringstream s;
      s << "synchronization controller, " << wheel << " wheel: " << name << " " << v << " " << rule;
      *error = s.str();
    }
    return false;
  };
  if (!(std::isfinite(g.kp_Nm_per_rad) && g.kp_Nm_per_rad > 0.0)) return fail("K_p", g.kp_Nm_per_rad, "must be > 0");
  if (!(std::isfinite(g.kd_Nms_per_rad) && g.kd_Nms_per_rad > 0.0)) return fail("K_d", g.kd_Nms_per_rad, "must be > 0");
  if (!(std::isfinite(g.beta_per_s) && g.beta_per_s >= 0.0)) return fail("beta", g.beta_per_s, "must be >= 0");
  std::string observer_error;
  if (!observer_options(g, T).IsValid(&observer_error)) {
    if (error) *error = std::string("synchronization controller, ") + wheel + " wheel: " + observer_error;
    return false;
  }
  return true;
}

}  // namespace

bool SynchronizationOptions::IsValid(std::string* error) const {
  if (!check_wheel("left", left, sample_time_s, error) || !check_wheel("right", right, sample_time_s, error))
    return false;
  const double loop = sample_time_s * (left.beta_per_s + right.beta_per_s);
  if (!(loop < 2.0)) {
    if (error) {
      std::ostringstream s;
      s << "synchronization controller: sample time " << sample_time_s << " s times beta_1 + beta_2 = " << loop
        << " must be < 2 (the sampled integral of eps is unstable beyond)";
      *error = s.str();
    }
    return false;
  }
  if (!check_sampled_stability) return true;
  // The coupling-weighted loop for either form: the printed form's common mode on a line has rho = 1 at every T
  // (the offset it never corrects), a property of the form, not of the sampling.
  SynchronizationOptions weighted = *this;
  weighted.beta_form = BetaForm::kCouplingWeighted;
  const double rho = sampled_loop_spectral_radius(weighted, 1.0, -1.0);
  if (!(rho < 1.0)) {
    if (error) {
      std::ostringstream s;
      s << "synchronization controller: sample time " << sample_time_s
        << " s makes the sampled loop unstable (spectral radius " << rho
        << " >= 1 on a straight line; lower the sample time or K_d, beta)";
      *error = s.str();
    }
    return false;
  }
  return true;
}

SynchronizationController::SynchronizationController(const SynchronizationOptions& o)
    : options_(o),
      observer_{WheelObserver(observer_options(o.left, o.sample_time_s)),
                WheelObserver(observer_options(o.right, o.sample_time_s))} {}

void SynchronizationController::reset(double phi_left_rad, double phi_right_rad) {
  observer_[0].reset(phi_left_rad, 0.0);
  observer_[1].reset(phi_right_rad, 0.0);
  integral_ = 0.0;
}

void SynchronizationController::set_state(const double phi_hat_rad[2], const double omega_hat_radps[2],
                                          double integral_rad_s) {
  observer_[0].reset(phi_hat_rad[0], omega_hat_radps[0]);
  observer_[1].reset(phi_hat_rad[1], omega_hat_radps[1]);
  integral_ = integral_rad_s;
}

SyncCommand SynchronizationController::step(const WheelReference& r, double phi_left_rad, double phi_right_rad) {
  SyncCommand out;
  const double phi[2] = {phi_left_rad, phi_right_rad};
  const SyncWheelGains* g[2] = {&options_.left, &options_.right};
  double de[2];
  for (int i = 0; i < 2; ++i) {
    out.phi_hat_rad[i] = observer_[i].angle();
    out.omega_hat_radps[i] = observer_[i].velocity();
    out.e_rad[i] = phi[i] - r.phi[i];            // (7), measured
    de[i] = out.omega_hat_radps[i] - r.dphi[i];  // from the observer (Assumption 4)
  }
  const double eps = r.c[0] * out.e_rad[0] + r.c[1] * out.e_rad[1];  // (10)
  const double deps = r.dc[0] * out.e_rad[0] + r.dc[1] * out.e_rad[1] + r.c[0] * de[0] + r.c[1] * de[1];
  const double I = integral_;
  out.eps_rad = eps;
  for (int i = 0; i < 2; ++i) {
    const double b = g[i]->beta_per_s;
    double pr, dpr, ddpr;  // nominal reference (17)-(18)
    if (options_.beta_form == BetaForm::kCouplingWeighted) {
      pr = r.phi[i] - b * r.c[i] * I;
      dpr = r.dphi[i] - b * (r.dc[i] * I + r.c[i] * eps);
      ddpr = r.ddphi[i] - b * (r.ddc[i] * I + 2.0 * r.dc[i] * eps + r.c[i] * deps);
    } else {
      pr = r.phi[i] + b * I;
      dpr = r.dphi[i] + b * eps;
      ddpr = r.ddphi[i] + b * deps;
    }
    const double s = phi[i] - pr, ds = out.omega_hat_radps[i] - dpr;  // (16)
    out.phi_r_rad[i] = pr;
    out.tau_Nm[i] = g[i]->inertia_kgm2 * ddpr + g[i]->viscous_Nms * dpr - g[i]->kd_Nms_per_rad * ds -
                    g[i]->kp_Nm_per_rad * s;     // (15)
    observer_[i].update(phi[i], out.tau_Nm[i]);  // (19)-(20), the torque held over the sample
  }
  integral_ += options_.sample_time_s * eps;
  return out;
}

double sampled_loop_spectral_radius(const SynchronizationOptions& options, double c1, double c2) {
  // (phi, phi', phi^, phi^') left, the same right, and the integral of eps unless beta = 0: then the integral is not
  // fed back and its eigenvalue 1 is not a mode of the loop.
  const bool integral = options.left.beta_per_s > 0.0 || options.right.beta_per_s > 0.0;
  const int kStates = integral ? 9 : 8;
  const double T = options.sample_time_s;
  WheelReference r;  // at rest at 0: the error dynamics with an exact model do not depend on the reference's motion
  r.c[0] = c1;
  r.c[1] = c2;
  Eigen::MatrixXd A(kStates, kStates);
  for (int col = 0; col < kStates; ++col) {
    double x[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    x[col] = 1.0;
    SynchronizationController controller(options);
    const double phi_hat[2] = {x[2], x[6]}, omega_hat[2] = {x[3], x[7]};
    controller.set_state(phi_hat, omega_hat, x[8]);
    const SyncCommand cmd = controller.step(r, x[0], x[4]);
    const SyncWheelGains* g[2] = {&options.left, &options.right};
    for (int i = 0; i < 2; ++i) {
      // The plant H phi'' + C phi' = tau over T with tau held, exactly.
      const double H = g[i]->inertia_kgm2, C = g[i]->viscous_Nms, tau = cmd.tau_Nm[i];
      const double phi = x[4 * i], w = x[4 * i + 1];
      double phi_next, w_next;
      if (C > 0.0) {
        const double a = C / H, decay = std::exp(-a * T), reach = (1.0 - decay) / a;
        w_next = decay * w + (1.0 - decay) * tau / C;
        phi_next = phi + reach * w + (T - reach) * tau / C;
      } else {
        w_next = w + T * tau / H;
        phi_next = phi + T * w + 0.5 * T * T * tau / H;
      }
      A(4 * i, col) = phi_next;
      A(4 * i + 1, col) = w_next;
      A(4 * i + 2, col) = controller.observer(i).angle();
      A(4 * i + 3, col) = controller.observer(i).velocity();
    }
    if (integral) A(8, col) = controller.integral();
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace huygens
