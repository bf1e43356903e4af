// `huygens track --controller synchronization`: the torque-level closed loop of the synchronization controller
// (tracking/wheel_simulator.hpp, docs/synchronization.md) on the scenario's path, driven by reference.time_law or
// the planned time-optimal profile; its body motion in the form of the kinematic controllers' runs (track_run.hpp).
#include <cmath>
#include <utility>

#include "huygens/estimation/odometry.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr std::size_t kCsvLineOfFirstRow = 2;  // after the header

/// The body twist of wheel speeds w[0] (left), w[1] (right) [rad/s].
Twist body_twist(const double* w, const DiffDriveGeometry& g) {
  return {0.5 * g.wheel_radius_m * (w[0] + w[1]), g.wheel_radius_m * (w[1] - w[0]) / g.track_width_m};
}

/// The samples of a torque-level run as TrackingSamples: v, omega from the true wheel speeds (a, alpha their
/// forward differences over the sample, 0 at the last), the estimate by odometry on the measured angles, the
/// "command" the observers' estimated twist (the controller commands torques, not a twist).
std::vector<TrackingSample> body_samples(const WheelSimResult& wheels, const MotionReference& reference,
                                         const DiffDriveGeometry& g) {
  std::vector<TrackingSample> out;
  out.reserve(wheels.samples.size());
  for (const WheelSimSample& w : wheels.samples) {
    TrackingSample s;
    s.t_s = w.t_s;
    s.truth = w.pose;
    const Twist truth = body_twist(w.omega_true_radps, g);
    s.v_mps = truth.v_mps;
    s.omega_radps = truth.omega_radps;
    s.phi_left_rad = w.phi_true_rad[0];
    s.phi_right_rad = w.phi_true_rad[1];
    if (out.empty()) {
      s.estimate = w.pose;
    } else {
      const WheelSimSample& prev = wheels.samples[out.size() - 1];
      s.estimate = odometry_update(out.back().estimate, g, w.phi_meas_rad[0] - prev.phi_meas_rad[0],
                                   w.phi_meas_rad[1] - prev.phi_meas_rad[1]);
      const double dt = w.t_s - prev.t_s;
      out.back().a_mps2 = (s.v_mps - out.back().v_mps) / dt;
      out.back().alpha_radps2 = (s.omega_radps - out.back().omega_radps) / dt;
    }
    s.command = body_twist(w.omega_hat_radps, g);
    s.target = reference.at(w.t_s);
    s.target.pose = w.ref_pose;
    s.errors = w.errors;
    out.push_back(s);
  }
  return out;
}

}  // namespace

Status prepare_synchronization(const std::string& command, TrackSetup* setup) {
  Scenario& sc = setup->scenario;
  TrackingSettings& t = sc.tracking;
  const std::string what = command + ": ";
  if (!sc.robot.dynamics || sc.robot.dynamics->model != DynamicsModel::kWheels) {
    return Status::BadInput(what +
                            "the synchronization controller needs robot.dynamics with model: wheels (the plant and "
                            "the controller's model)");
  }
  const Pose2& offset = t.simulation.start_offset;
  if (offset.x_m != 0.0 || offset.y_m != 0.0 || offset.theta_rad != 0.0) {
    return Status::BadInput(what +
                            "synchronization: tracking.start_offset is not supported (the body starts at the "
                            "reference's start; use tracking.initial_wheel_error)");
  }
  const WheelDynamics& plant = sc.robot.dynamics->wheels;
  SynchronizationOptions& o = t.synchronization;
  o.left.inertia_kgm2 = plant.left.inertia_kgm2;
  o.left.viscous_Nms = plant.left.viscous_Nms;
  o.right.inertia_kgm2 = plant.right.inertia_kgm2;
  o.right.viscous_Nms = plant.right.viscous_Nms;
  o.sample_time_s = t.simulation.sample_time_s;
  if (std::string why; !o.IsValid(&why)) return Status::BadInput(what + why);

  return Status::Ok();
}

ControllerRun run_synchronization(const TrackSetup& setup) {
  const Scenario& sc = setup.scenario;
  const TrackingSettings& t = sc.tracking;
  WheelSimOptions options;
  options.plant = sc.robot.dynamics->wheels;
  options.encoder = t.simulation.encoder;
  options.initial_error_rad[0] = t.initial_wheel_error_rad[0];
  options.initial_error_rad[1] = t.initial_wheel_error_rad[1];
  options.settle_time_s = t.simulation.settle_time_s;
  ControllerRun run;
  run.controller = kSynchronizationController;
  if (std::string why; !options.IsValid(&why)) {
    run.result.status = Status::BadInput("synchronization: " + why);
    return run;
  }
  run.wheels = simulate_synchronization(*setup.reference, sc.robot, t.synchronization, options);
  run.result.status = run.wheels->status;
  run.result.samples = body_samples(*run.wheels, *setup.reference, sc.robot);
  run.result.metrics =
      tracking_metrics(run.result.samples, setup.reference_end_pose(), setup.reference->duration(), t.simulation);
  run.result.metrics.clipped_commands = run.wheels->metrics.clamped_torques;
  CheckOptions check;  // the limits only: the torque-level motion is not piecewise-constant in a and alpha
  check.check_consistency = false;
  check.check_arc_length = false;
  check.check_curvature = false;
  check.row_base = kCsvLineOfFirstRow;
  run.report = check_trajectory(run.result.truth(), sc.limits, check);
  return run;
}

void add_synchronization_columns(const WheelSimResult& wheels, CsvTable* table) {
  using Field = double (*)(const WheelSimSample&);
  static const std::pair<const char*, Field> kColumns[] = {
      {"phi_left_ref", [](const WheelSimSample& s) { return s.phi_ref_rad[0]; }},
      {"phi_right_ref", [](const WheelSimSample& s) { return s.phi_ref_rad[1]; }},
      {"e_left", [](const WheelSimSample& s) { return s.e_rad[0]; }},
      {"e_right", [](const WheelSimSample& s) { return s.e_rad[1]; }},
      {"epsilon", [](const WheelSimSample& s) { return s.eps_rad; }},
      {"tau_left", [](const WheelSimSample& s) { return s.tau_Nm[0]; }},
      {"tau_right", [](const WheelSimSample& s) { return s.tau_Nm[1]; }},
      {"omega_err_left", [](const WheelSimSample& s) { return s.omega_hat_radps[0] - s.omega_true_radps[0]; }},
      {"omega_err_right", [](const WheelSimSample& s) { return s.omega_hat_radps[1] - s.omega_true_radps[1]; }},
  };
  for (const auto& [name, field] : kColumns) {
    std::vector<double> values;
    values.reserve(wheels.samples.size());
    for (const WheelSimSample& s : wheels.samples) values.push_back(field(s));
    table->add_column(name, std::move(values));
  }
}

}  // namespace huygens
