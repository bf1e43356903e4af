#include "huygens/tracking/synchronization.hpp"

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

}  // namespace huygens
