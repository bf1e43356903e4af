#include "huygens/tracking/wheel_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "huygens/estimation/odometry.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/tracking/closed_loop.hpp"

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
  if (std::string why; !encoder.IsValid(&why)) {
    if (error) *error = "encoder: " + why;
    return false;
  }
  for (double e : initial_error_rad)
    if (!std::isfinite(e)) return fail("initial error [rad]", e, "must be finite");
  if (!(settle_time_s >= 0.0)) return fail("settle_time [s]", settle_time_s, "must be >= 0");
  if (!(threshold_rad > 0.0)) return fail("threshold [rad]", threshold_rad, "must be > 0");
  if (!(divergence_rad > 0.0)) return fail("divergence [rad]", divergence_rad, "must be > 0");
  return true;
}

namespace {

// The synchronization controller's loop for run_closed_loop (closed_loop.hpp). The plant (integrate) is the two
// wheels H_i phi_i'' + b_i phi_i' + c_i sgn(phi_i') = tau_i by plant_substeps RK4 steps, the body pose following the
// true wheel increments.
class WheelLoop {
 public:
  WheelLoop(const MotionReference& reference, const DiffDriveGeometry& g, const SynchronizationOptions& controller,
            const WheelSimOptions& o, CouplingForm form, WheelSimResult* result)
      : reference_(reference),
        g_(g),
        o_(o),
        form_(form),
        result_(result),
        controller_(controller),
        encoder_(o.encoder),
        p_{o.plant.left.inertia_kgm2,  o.plant.left.viscous_Nms,  o.plant.left.coulomb_Nm,
           o.plant.right.inertia_kgm2, o.plant.right.viscous_Nms, o.plant.right.coulomb_Nm} {
    ref_ = wheel_reference(reference.at(0.0), g, form);
    x_[0] = ref_.phi[0] + o.initial_error_rad[0];
    x_[1] = ref_.phi[1] + o.initial_error_rad[1];
    controller_.reset(encoder_.read(x_[0]), encoder_.read(x_[1]));
    pose_ = reference.path().start_pose();
    result->samples.reserve(
        static_cast<std::size_t>(sample_count(reference.duration() + o.settle_time_s, controller.sample_time_s)) + 1);
  }

  void sense(long long, double t) {  // the encoders; the wheel reference at t
    ref_ = wheel_reference(reference_.at(t), g_, form_);
    s_ = WheelSimSample{};
    s_.t_s = t;
    for (int i = 0; i < 2; ++i) {
      s_.phi_true_rad[i] = x_[i];
      s_.omega_true_radps[i] = x_[2 + i];
      s_.phi_meas_rad[i] = encoder_.read(x_[i]);
      s_.phi_ref_rad[i] = ref_.phi[i];
    }
  }
  void control(double) { cmd_ = controller_.step(ref_, s_.phi_meas_rad[0], s_.phi_meas_rad[1]); }
  void actuate() {  // the torque limit; clamps are counted
    bool clamped = false;
    for (int i = 0; i < 2; ++i) {
      tau_[i] = std::clamp(cmd_.tau_Nm[i], -o_.plant.torque_limit_Nm, o_.plant.torque_limit_Nm);
      clamped = clamped || tau_[i] != cmd_.tau_Nm[i];
    }
    if (clamped) ++result_->metrics.clamped_torques;
  }
  void record(long long, double) {
    for (int i = 0; i < 2; ++i) {
      s_.phi_hat_rad[i] = cmd_.phi_hat_rad[i];
      s_.omega_hat_radps[i] = cmd_.omega_hat_radps[i];
      s_.phi_nominal_rad[i] = cmd_.phi_r_rad[i];
      s_.tau_Nm[i] = cmd_.tau_Nm[i];
      s_.e_rad[i] = cmd_.e_rad[i];
    }
    s_.eps_rad = cmd_.eps_rad;
    s_.kappa_ref_per_m = ref_.kappa_per_m;
    s_.pose = pose_;
    s_.ref_pose = ref_.pose;
    s_.errors = tracking_errors(ref_.pose, pose_);
    result_->samples.push_back(s_);
  }
  bool diverged(long long, double t) {
    if (std::abs(s_.e_rad[0]) < o_.divergence_rad && std::abs(s_.e_rad[1]) < o_.divergence_rad) return false;
    std::ostringstream m;
    m << "synchronization: diverged at t = " << t << " s, e = (" << s_.e_rad[0] << ", " << s_.e_rad[1] << ") rad";
    result_->status = Status::NotConverged(m.str());
    return true;
  }
  void integrate(double T) {
    const double h = T / o_.plant_substeps;
    auto accel = [&](const double* w, double* dw) { wheel_accelerations(p_, w, tau_, o_.coulomb_width_radps, dw); };
    for (int j = 0; j < o_.plant_substeps; ++j) {
      const double before[2] = {x_[0], x_[1]};
      rk4_step(accel, x_, h);
      pose_ = odometry_update(pose_, g_, x_[0] - before[0], x_[1] - before[1]);
    }
  }

 private:
  const MotionReference& reference_;
  const DiffDriveGeometry& g_;
  const WheelSimOptions& o_;
  CouplingForm form_;
  WheelSimResult* result_;
  SynchronizationController controller_;
  Encoder encoder_;
  double p_[6];
  WheelReference ref_;
  double x_[4] = {0.0, 0.0, 0.0, 0.0};
  double tau_[2] = {0.0, 0.0};
  Pose2 pose_;
  SyncCommand cmd_;
  WheelSimSample s_;
};

}  // namespace

WheelSimResult simulate_synchronization(const MotionReference& reference, const DiffDriveGeometry& geometry,
                                        const SynchronizationOptions& controller_options, const WheelSimOptions& o) {
  WheelSimResult result;
  std::string error;
  if (!geometry.IsValid(&error) || !controller_options.IsValid(&error) || !o.IsValid(&error)) {
    result.status = Status::BadInput(error);
    return result;
  }
  const double T = controller_options.sample_time_s;
  const long long n = sample_count(reference.duration() + o.settle_time_s, T);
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
  WheelLoop loop(reference, geometry, controller_options, o, form, &result);
  run_closed_loop(loop, n, T);
  const int clamped = result.metrics.clamped_torques;
  result.metrics = synchronization_metrics(result.samples, o.threshold_rad);
  result.metrics.clamped_torques = clamped;
  return result;
}

SimulationResult body_motion(const WheelSimResult& run, const MotionReference& reference, const DiffDriveGeometry& g,
                             const SimulationOptions& thresholds) {
  SimulationResult out;
  out.status = run.status;
  std::vector<TrackingSample>& samples = out.samples;
  samples.reserve(run.samples.size());
  for (const WheelSimSample& w : run.samples) {
    TrackingSample s;
    s.t_s = w.t_s;
    s.truth = w.pose;
    const Twist truth = to_twist(g, {w.omega_true_radps[0], w.omega_true_radps[1]});
    s.v_mps = truth.v_mps;
    s.omega_radps = truth.omega_radps;
    s.phi_left_rad = w.phi_true_rad[0];
    s.phi_right_rad = w.phi_true_rad[1];
    if (samples.empty()) {
      s.estimate = w.pose;
    } else {
      const WheelSimSample& prev = run.samples[samples.size() - 1];
      s.estimate = odometry_update(samples.back().estimate, g, w.phi_meas_rad[0] - prev.phi_meas_rad[0],
                                   w.phi_meas_rad[1] - prev.phi_meas_rad[1]);
      const double dt = w.t_s - prev.t_s;
      samples.back().a_mps2 = (s.v_mps - samples.back().v_mps) / dt;
      samples.back().alpha_radps2 = (s.omega_radps - samples.back().omega_radps) / dt;
    }
    s.command = to_twist(g, {w.omega_hat_radps[0], w.omega_hat_radps[1]});
    s.target = reference.at(w.t_s);
    s.target.pose = w.ref_pose;
    s.errors = w.errors;
    samples.push_back(s);
  }
  out.metrics = tracking_metrics(samples, reference.end_pose(), reference.duration(), thresholds);
  out.metrics.clipped_commands = run.metrics.clamped_torques;
  return out;
}

WheelSimMetrics synchronization_metrics(const std::vector<WheelSimSample>& samples, double thr) {
  WheelSimMetrics m;
  if (samples.empty()) return m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.eps0_rad = samples.front().eps_rad;
  double last_e_bad = -1.0, last_eps_bad = -1.0;
  WindowStats torque, e_after_2s, eps_all, eps_after_1s, dw_all, dw_after_1s, cross_track, heading;
  for (const WheelSimSample& s : samples) {
    const double e = std::max(std::abs(s.e_rad[0]), std::abs(s.e_rad[1]));
    const double dw = std::max(std::abs(s.omega_hat_radps[0] - s.omega_true_radps[0]),
                               std::abs(s.omega_hat_radps[1] - s.omega_true_radps[1]));
    torque.add(std::max(std::abs(s.tau_Nm[0]), std::abs(s.tau_Nm[1])));
    if (e >= thr) last_e_bad = s.t_s;
    if (std::abs(s.eps_rad) >= thr) last_eps_bad = s.t_s;
    if (s.t_s >= 2.0) e_after_2s.add(e);
    eps_all.add(s.eps_rad);
    if (s.t_s >= 1.0) eps_after_1s.add(s.eps_rad);
    dw_all.add(dw);
    if (s.t_s >= 1.0) dw_after_1s.add(dw);
    cross_track.add(s.errors.e_y_m);
    heading.add(s.errors.e_theta_rad);
  }
  m.peak_torque_Nm = torque.max_abs();
  m.max_abs_e_after_2s_rad = e_after_2s.max_abs();
  m.max_abs_eps_rad = eps_all.max_abs();
  m.max_abs_eps_after_1s_rad = eps_after_1s.max_abs();
  m.max_velocity_error_radps = dw_all.max_abs();
  m.max_velocity_error_after_1s_radps = dw_after_1s.max_abs();
  m.max_cross_track_m = cross_track.max_abs();
  m.rms_cross_track_m = cross_track.rms();
  m.max_heading_rad = heading.max_abs();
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
