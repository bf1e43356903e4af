// `huygens track --controller synchronization`: the torque-level closed loop of the synchronization controller
// (tracking/wheel_simulator.hpp, docs/synchronization.md) on the scenario's path, driven by reference.time_law or
// the planned time-optimal profile; its body motion in the form of the kinematic controllers' runs (track_run.hpp).
#include <cmath>
#include <utility>
#include <variant>

#include "run/track_run.hpp"

namespace huygens {
Status prepare_synchronization(const std::string& command, TrackSetup* setup) {
  Scenario& sc = setup->scenario;
  TrackingSettings& t = sc.tracking;
  const std::string what = command + ": ";
  const WheelDynamics* wheels = sc.robot.dynamics ? std::get_if<WheelDynamics>(&*sc.robot.dynamics) : nullptr;
  if (!wheels) {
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
  const WheelDynamics& plant = *wheels;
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
  options.plant = std::get<WheelDynamics>(*sc.robot.dynamics);  // prepare_synchronization checked the model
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
  run.result = body_motion(*run.wheels, *setup.reference, sc.robot, t.simulation);
  // The limits only: the torque-level motion is not piecewise-constant in a and alpha.
  CheckOptions check = truth_check_options(kCsvLineOfFirstRow);
  check.check_consistency = false;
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
