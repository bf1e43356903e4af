// `huygens simulate-log`: a synthetic identification log from known dynamics (a robot file with `robot.dynamics`)
// driven by a generated excitation, with timestamp jitter, encoder quantisation and torque noise
// (estimation/synthetic_log.hpp); written atomically, columns t,phi_left,phi_right,tau_left,tau_right (or ticks).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands/excitation_flags.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/rosbag2/joint_state_log.hpp"
#include "huygens/scenario/scenario.hpp"

namespace huygens {
namespace {

Status resolve(const SimulateLogCommandOptions& o, RobotSpec* robot, SimulateLogOptions* sim) {
  const auto bad = [](const std::string& flag, double x, const std::string& what) {
    return Status::BadInput("simulate-log: " + flag + " " + format_csv_number(x) + " " + what);
  };
  if (Status s = excitation_options(o.excitation, "simulate-log", &sim->excitation); !s.ok()) return s;
  const double half_period_s = 0.5 / o.excitation.rate_hz;
  if (!(o.jitter_s >= 0.0 && o.jitter_s < half_period_s)) {
    return bad("--jitter", o.jitter_s, "s must be >= 0 and below half the sample period");
  }
  if (o.counts_per_rev) {
    EncoderSpec flag;
    flag.counts_per_rev = *o.counts_per_rev;
    if (std::string why; !flag.IsValid(&why)) return Status::BadInput("simulate-log: --counts-per-rev: " + why);
  }
  if (!(o.torque_noise_Nm >= 0.0 && std::isfinite(o.torque_noise_Nm))) {
    return bad("--torque-noise", o.torque_noise_Nm, "N m must be >= 0");
  }
  sim->jitter_s = o.jitter_s;
  sim->torque_noise_Nm = o.torque_noise_Nm;
  sim->seed = o.excitation.seed;
  const RobotFileResult loaded = load_robot_file(o.robot);
  if (!loaded.status.ok()) return loaded.status;
  *robot = loaded.robot;
  if (!robot->dynamics) return Status::BadInput(o.robot + ": simulate-log needs robot.dynamics (docs/scenario.md)");
  // The encoder the log is read through: robot.encoder, the flag over its resolution; recorded in --robot-out.
  sim->encoder = robot->encoder.value_or(EncoderSpec{});
  if (o.counts_per_rev) sim->encoder.counts_per_rev = *o.counts_per_rev;
  robot->encoder = sim->encoder;
  if (o.ticks && sim->encoder.exact()) return Status::BadInput("simulate-log: --ticks needs --counts-per-rev > 0");
  return Status::Ok();
}

}  // namespace

int run_simulate_log(const SimulateLogCommandOptions& options, std::ostream& out, std::ostream& err) {
  RobotSpec robot;
  SimulateLogOptions sim;
  WheelLog log;
  Status status = resolve(options, &robot, &sim);
  if (status.ok()) status = simulate_log(*robot.dynamics, sim, &log);
  if (status.ok()) status = write_file_atomic(options.out_csv, write_csv_string(wheel_log_to_csv(log, options.ticks)));
  if (status.ok() && !options.robot_out.empty()) {  // both files or neither
    status = write_file_atomic(options.robot_out, robot_yaml(robot, {"huygens simulate-log " + options.robot +
                                                                     ": the robot and the encoder that " +
                                                                     options.out_csv + " was read through"}));
    if (!status.ok()) std::remove(options.out_csv.c_str());
  }
  if (status.ok() && !options.bag_dir.empty()) {  // every file or none
    status = rosbag2::write_joint_state_bag(options.bag_dir, log, rosbag2::JointStateWriteOptions{});
    if (!status.ok()) {
      std::remove(options.out_csv.c_str());
      if (!options.robot_out.empty()) std::remove(options.robot_out.c_str());
    }
  }
  if (!status.ok()) {
    err << status.message << "\n";
    return exit_code(status);
  }
  out << "simulate-log: " << options.robot << " (" << to_string(model_of(*robot.dynamics)) << "), "
      << to_string(sim.excitation.kind) << ", " << log.size() << " rows over " << log.t_s.back() << " s, "
      << sim.encoder.counts_per_rev << " counts/rev, seed " << sim.seed << "; wrote " << options.out_csv
      << (options.robot_out.empty() ? "" : " and " + options.robot_out)
      << (options.bag_dir.empty() ? "" : " and the bag " + options.bag_dir) << "\n";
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
  sub->add_option_function<double>(
      "--counts-per-rev", [o](const double& x) { o->counts_per_rev = x; },
      "encoder counts per wheel revolution (overrides robot.encoder.counts_per_rev, default 4096); 0: exact angles");
  sub->add_option("--robot-out", o->robot_out,
                  "also write this robot file: the robot with robot.encoder as the log was read through (what "
                  "identify --robot should be given)");
  sub->add_option("--jitter", o->jitter_s, "timestamp jitter bound [s]")->capture_default_str();
  sub->add_option("--torque-noise", o->torque_noise_Nm, "sigma of the logged torque's noise [N m]")
      ->capture_default_str();
  sub->add_flag("--ticks", o->ticks, "write ticks_left,ticks_right [counts] instead of phi_left,phi_right [rad]");
  sub->add_option("--bag", o->bag_dir,
                  "also write the log as a rosbag2 folder (sqlite3) of sensor_msgs/JointState on /joint_states "
                  "(docs/rosbag2.md); it must not exist");
  return {sub, [o] { return run_simulate_log(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
