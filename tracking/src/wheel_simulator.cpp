#include "huygens/tracking/wheel_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "huygens/estimation/odometry.hpp"

namespace huygens {

bool WheelSimOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* name, double v, const char* rule) {
    if (error) {
      std::ostringstream s;
      s << "wheel simulation: " << name << " " << v << " " << rule;
      *error = s.str();
    }
    return false;
  };
  if (!plant.IsValid(error)) return false;
  if (plant_substeps < 1) return fail("plant_substeps", plant_substeps, "must be >= 1");
  if (!(coulomb_width_radps >= 0.0)) return fail("coulomb_width [rad/s]", coulomb_width_radps, "must be >= 0");
  if (counts_per_rev < 0) return fail("counts_per_rev", counts_per_rev, "must be >= 0");
  for (double e : initial_error_rad)
    if (!std::isfinite(e)) return fail("initial error [rad]", e, "must be finite");
  if (!(settle_time_s >= 0.0)) return fail("settle_time [s]", settle_time_s, "must be >= 0");
  if (!(threshold_rad > 0.0)) return fail("threshold [rad]", threshold_rad, "must be > 0");
  if (!(divergence_rad > 0.0)) return fail("divergence [rad]", divergence_rad, "must be > 0");
  return true;
}

WheelSimResult simulate_synchronization(const MotionReference& reference, const DiffDriveGeometry& geometry,
                                        const SynchronizationOptions& controller_options, const WheelSimOptions& o) {
  WheelSimResult result;
  std::string error;
  if (!geometry.IsValid(&error) || !controller_options.IsValid(&error) || !o.IsValid(&error)) {
    result.status = Status::BadInput(error);
    return result;
  }
  const double T = controller_options.sample_time_s, h = T / o.plant_substeps;
  const double end_s = reference.duration() + o.settle_time_s;
  const long n = static_cast<long>(std::ceil(end_s / T - 1e-9));
  const double count_rad = o.counts_per_rev > 0 ? 2.0 * M_PI / o.counts_per_rev : 0.0;
  auto read = [&](double phi) { return count_rad > 0.0 ? std::floor(phi / count_rad) * count_rad : phi; };
  const double p[6] = {o.plant.left.inertia_kgm2,  o.plant.left.viscous_Nms,  o.plant.left.coulomb_Nm,
                       o.plant.right.inertia_kgm2, o.plant.right.viscous_Nms, o.plant.right.coulomb_Nm};

  SynchronizationController controller(controller_options);
  const CouplingForm form = resolve_coupling_form(controller_options.coupling, reference.path(), geometry);
  result.coupling = form;
  if (form == CouplingForm::kCurvature &&
      resolve_coupling_form(CouplingForm::kAuto, reference.path(), geometry) != CouplingForm::kCurvature) {
    std::ostringstream m;
    m << "synchronization: coupling 'curvature' (eq. 11) needs |kappa| R <= " << kMaxCurvatureTrack
      << " and no turn in place on the whole path; this one has a turn in place or a tighter curve (use coupling: "
         "angle or auto)";
    result.status = Status::BadInput(m.str());
    return result;
  }
  WheelReference ref = wheel_reference(reference.at(0.0), geometry, form);
  double x[4] = {ref.phi[0] + o.initial_error_rad[0], ref.phi[1] + o.initial_error_rad[1], 0.0, 0.0};
  controller.reset(read(x[0]), read(x[1]));
  Pose2 pose = reference.path().start_pose();
  result.samples.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * T;
    const MotionState motion = reference.at(t);
    ref = wheel_reference(motion, geometry, form);
    WheelSimSample s;
    s.t_s = t;
    for (int i = 0; i < 2; ++i) {
      s.phi_true_rad[i] = x[i];
      s.omega_true_radps[i] = x[2 + i];
      s.phi_meas_rad[i] = read(x[i]);
      s.phi_ref_rad[i] = ref.phi[i];
    }
    const SyncCommand cmd = controller.step(ref, s.phi_meas_rad[0], s.phi_meas_rad[1]);
    double tau[2];
    bool clamped = false;
    for (int i = 0; i < 2; ++i) {
      s.phi_hat_rad[i] = cmd.phi_hat_rad[i];
      s.omega_hat_radps[i] = cmd.omega_hat_radps[i];
      s.phi_nominal_rad[i] = cmd.phi_r_rad[i];
      s.tau_Nm[i] = cmd.tau_Nm[i];
      s.e_rad[i] = cmd.e_rad[i];
      tau[i] = std::clamp(cmd.tau_Nm[i], -o.plant.torque_limit_Nm, o.plant.torque_limit_Nm);
      clamped = clamped || tau[i] != cmd.tau_Nm[i];
    }
    s.eps_rad = cmd.eps_rad;
    s.kappa_ref_per_m = ref.kappa_per_m;
    s.pose = pose;
    s.ref_pose = ref.pose;
    s.errors = tracking_errors(ref.pose, pose);
    result.samples.push_back(s);
    if (clamped) ++result.metrics.clamped_torques;
    if (!(std::abs(s.e_rad[0]) < o.divergence_rad && std::abs(s.e_rad[1]) < o.divergence_rad)) {
      std::ostringstream m;
      m << "synchronization: diverged at t = " << t << " s, e = (" << s.e_rad[0] << ", " << s.e_rad[1] << ") rad";
      result.status = Status::NotConverged(m.str());
      break;
    }
    if (k == n) break;
    auto accel = [&](const double* w, double* dw) { wheel_accelerations(p, w, tau, o.coulomb_width_radps, dw); };
    for (int j = 0; j < o.plant_substeps; ++j) {
      const double before[2] = {x[0], x[1]};
      rk4_step(accel, x, h);
      pose = odometry_update(pose, geometry, x[0] - before[0], x[1] - before[1]);
    }
  }
  const int clamped = result.metrics.clamped_torques;
  result.metrics = synchronization_metrics(result.samples, o.threshold_rad);
  result.metrics.clamped_torques = clamped;
  return result;
}

WheelSimMetrics synchronization_metrics(const std::vector<WheelSimSample>& samples, double thr) {
  WheelSimMetrics m;
  if (samples.empty()) return m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.eps0_rad = samples.front().eps_rad;
  double last_e_bad = -1.0, last_eps_bad = -1.0, sum_ct2 = 0.0;
  for (const WheelSimSample& s : samples) {
    const double e = std::max(std::abs(s.e_rad[0]), std::abs(s.e_rad[1]));
    const double dw = std::max(std::abs(s.omega_hat_radps[0] - s.omega_true_radps[0]),
                               std::abs(s.omega_hat_radps[1] - s.omega_true_radps[1]));
    m.peak_torque_Nm = std::max({m.peak_torque_Nm, std::abs(s.tau_Nm[0]), std::abs(s.tau_Nm[1])});
    if (e >= thr) last_e_bad = s.t_s;
    if (std::abs(s.eps_rad) >= thr) last_eps_bad = s.t_s;
    if (s.t_s >= 2.0) m.max_abs_e_after_2s_rad = std::max(m.max_abs_e_after_2s_rad, e);
    m.max_abs_eps_rad = std::max(m.max_abs_eps_rad, std::abs(s.eps_rad));
    if (s.t_s >= 1.0) m.max_abs_eps_after_1s_rad = std::max(m.max_abs_eps_after_1s_rad, std::abs(s.eps_rad));
    m.max_velocity_error_radps = std::max(m.max_velocity_error_radps, dw);
    if (s.t_s >= 1.0) m.max_velocity_error_after_1s_radps = std::max(m.max_velocity_error_after_1s_radps, dw);
    m.max_cross_track_m = std::max(m.max_cross_track_m, std::abs(s.errors.e_y_m));
    m.max_heading_rad = std::max(m.max_heading_rad, std::abs(s.errors.e_theta_rad));
    sum_ct2 += s.errors.e_y_m * s.errors.e_y_m;
  }
  m.rms_cross_track_m = std::sqrt(sum_ct2 / static_cast<double>(samples.size()));
  m.final_errors = samples.back().errors;
  // Settling: the sample after the last one at or beyond the threshold (NaN when the last sample is one).
  auto settle = [&](double last_bad) {
    if (last_bad < 0.0) return samples.front().t_s;
    if (last_bad >= samples.back().t_s) return nan;
    for (const WheelSimSample& s : samples)
      if (s.t_s > last_bad) return s.t_s;
    return nan;
  };
  m.e_settle_s = settle(last_e_bad);
  m.eps_settle_s = settle(last_eps_bad);
  return m;
}

}  // namespace huygens
