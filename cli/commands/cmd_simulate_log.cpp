// `huygens simulate-log`: a synthetic identification log from known dynamics (a robot file with `robot.dynamics`)
// driven by a generated excitation, with timestamp jitter, encoder quantisation and torque noise
// (estimation/synthetic_log.hpp); written atomically, columns t,phi_left,phi_right,tau_left,tau_right (or ticks).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "commands/excitation_flags.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

Status resolve(const SimulateLogCommandOptions& o, RobotDynamics* dynamics, SimulateLogOptions* sim) {
  const auto bad = [](const std::string& flag, double x, const std::string& what) {
    return Status::BadInput("simulate-log: " + flag + " " + format_csv_number(x) + " " + what);
  };
  if (Status s = excitation_options(o.excitation, "simulate-log", &sim->excitation); !s.ok()) return s;
  const double half_period_s = 0.5 / o.excitation.rate_hz;
  if (!(o.jitter_s >= 0.0 && o.jitter_s < half_period_s)) {
    return bad("--jitter", o.jitter_s, "s must be >= 0 and below half the sample period");
  }
  if (!(o.counts_per_rev >= 0.0 && o.counts_per_rev == std::floor(o.counts_per_rev) && o.counts_per_rev < 1e9)) {
    return bad("--counts-per-rev", o.counts_per_rev, "must be a whole number >= 0 (0: exact angles)");
  }
  if (o.ticks && o.counts_per_rev == 0.0) return Status::BadInput("simulate-log: --ticks needs --counts-per-rev > 0");
  if (!(o.torque_noise_Nm >= 0.0 && std::isfinite(o.torque_noise_Nm))) {
    return bad("--torque-noise", o.torque_noise_Nm, "N m must be >= 0");
  }
  sim->jitter_s = o.jitter_s;
  sim->counts_per_rev = o.counts_per_rev;
  sim->torque_noise_Nm = o.torque_noise_Nm;
  sim->seed = o.excitation.seed;
  const RobotFileResult robot = load_robot_file(o.robot);
  if (!robot.status.ok()) return robot.status;
  if (!robot.robot.dynamics) {
    return Status::BadInput(o.robot + ": simulate-log needs robot.dynamics (docs/scenario.md)");
  }
  *dynamics = *robot.robot.dynamics;
  return Status::Ok();
}

}  // namespace

int run_simulate_log(const SimulateLogCommandOptions& options, std::ostream& out, std::ostream& err) {
  RobotDynamics dynamics;
  SimulateLogOptions sim;
  WheelLog log;
  Status status = resolve(options, &dynamics, &sim);
  if (status.ok()) status = simulate_log(dynamics, sim, &log);
  if (status.ok()) status = write_file_atomic(options.out_csv, write_csv_string(wheel_log_to_csv(log, options.ticks)));
  if (!status.ok()) {
    err << status.message << "\n";
    return exit_code(status);
  }
  out << "simulate-log: " << options.robot << " (" << to_string(model_of(dynamics)) << "), "
      << to_string(sim.excitation.kind) << ", " << log.size() << " rows over " << log.t_s.back() << " s, "
      << sim.counts_per_rev << " counts/rev, seed " << sim.seed << "; wrote " << options.out_csv << "\n";
  return 0;
}

Command add_simulate_log_command(CLI::App& app) {
  auto o = std::make_shared<SimulateLogCommandOptions>();
  CLI::App* sub = app.add_subcommand("simulate-log",
                                     "Simulate a wheel log (t, angles, torques) of a robot with known "
                                     "dynamics, for testing identification");
  sub->add_option("robot", o->robot, "robot file with robot.dynamics (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_csv, "output log CSV")->required();
  add_excitation_flags(sub, &o->excitation);
  sub->add_option("--counts-per-rev", o->counts_per_rev, "encoder counts per wheel revolution; 0: exact angles")
      ->capture_default_str();
  sub->add_option("--jitter", o->jitter_s, "timestamp jitter bound [s]")->capture_default_str();
  sub->add_option("--torque-noise", o->torque_noise_Nm, "sigma of the logged torque's noise [N m]")
      ->capture_default_str();
  sub->add_flag("--ticks", o->ticks, "write ticks_left,ticks_right [counts] instead of phi_left,phi_right [rad]");
  return {sub, [o] { return run_simulate_log(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
