// `huygens node robot` (node_robot.hpp).
#include "huygens/config.hpp"
#if HUYGENS_HAS_DDS
#include "run/node_robot.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <ostream>

#include "huygens/cli/exit_codes.hpp"
#include "huygens/estimation/odometry.hpp"
#include "huygens/model/drive_plant.hpp"
#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "huygens/nodes/wait_set.hpp"
#include "run/node_commands.hpp"
#include "run/process_group.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr const char* kCommand = "node robot";
constexpr double kMaxRows = 1e6;  // robot.csv keeps at most this many rows (about 5.5 h at 50 Hz)

/// The rows of robot.csv, column-major.
struct RobotLog {
  static constexpr const char* kColumns[] = {"t",         "x",       "y",        "theta",      "v",
                                             "omega",     "x_odom",  "y_odom",   "theta_odom", "v_cmd",
                                             "omega_cmd", "cmd_age", "phi_left", "phi_right"};
  std::vector<std::vector<double>> columns{std::size(kColumns)};
  void add(std::initializer_list<double> row) {
    std::size_t i = 0;
    for (double x : row) columns[i++].push_back(x);
  }
  std::size_t rows() const { return columns[0].size(); }
  CsvTable table() const {
    CsvTable t;
    for (std::size_t i = 0; i < columns.size(); ++i) t.add_column(kColumns[i], columns[i]);
    return t;
  }
};

Status check_options(const RobotNodeOptions& o) {
  if (const Status s = check_node_flags(kCommand, o.node); !s.ok()) return s;
  if (!(std::isfinite(o.duration_s) && o.duration_s >= 0.0))
    return Status::BadInput(std::string(kCommand) + ": --duration " + format_csv_number(o.duration_s) +
                            " s must be >= 0");
  if (!(std::isfinite(o.cmd_timeout_s) && o.cmd_timeout_s > 0.0))
    return Status::BadInput(std::string(kCommand) + ": --cmd-timeout " + format_csv_number(o.cmd_timeout_s) +
                            " s must be positive");
  return Status::Ok();
}

/// The robot's endpoints on the domain.
struct RobotEndpoints {
  nodes::Participant participant;
  nodes::Publisher<nodes::msg::Odometry> odom;
  nodes::Publisher<nodes::msg::JointState> joints;
  nodes::Publisher<nodes::msg::Clock> clock;
  nodes::Subscription<nodes::msg::Twist> cmd_vel;
  nodes::WaitSet wait_set;

  Status open(const NodeFlags& flags) {
    if (Status s = open_node_participant(kCommand, flags, &participant); !s.ok()) return s;
    // Another robot of this namespace (a second launch) publishes odom already: refuse before publishing our own.
    if (Status s = refuse_second_writer(kCommand, participant, node_topic(flags, kOdomTopic)); !s.ok()) return s;
    Status s = odom.Open(participant, node_topic(flags, kOdomTopic), nodes::Qos::SensorData());
    if (s.ok()) s = joints.Open(participant, node_topic(flags, kJointStatesTopic), nodes::Qos::SensorData());
    if (s.ok() && flags.time_scale) s = clock.Open(participant, kClockTopic, nodes::Qos::Clock());
    if (s.ok()) s = cmd_vel.Open(participant, node_topic(flags, kCmdVelTopic), nodes::Qos::Default());
    if (s.ok()) s = wait_set.Attach(cmd_vel);
    return s.ok() ? s : Status{s.code, std::string(kCommand) + ": " + s.message};
  }
};

}  // namespace

int run_robot_node(const RobotNodeOptions& o, std::ostream& out, std::ostream& err) {
  const ScopedInterruptHandlers interrupts;  // SIGINT / SIGTERM: stop after this step, write robot.csv, exit 0
  if (const Status s = check_options(o); !s.ok()) return report_failure(err, s);
  TrackSetup setup;
  if (const Status s = prepare_tracking(kCommand, o.scenario, {}, "", &setup); !s.ok()) return report_failure(err, s);
  const Scenario& sc = setup.scenario;
  const SimulationOptions& sim = sc.tracking.simulation;
  const double dt = sim.sample_time_s;

  DrivePlant plant(loop_plant_options(sim), sc.robot, sc.limits);
  plant.reset(compose_pose(setup.reference->path().start_pose(), sim.start_offset));
  const WheelAngles first = plant.read_encoders();
  Odometry odometry(sc.robot, plant.state().pose, first.left_rad, first.right_rad);

  RobotEndpoints io;
  if (const Status s = io.open(o.node); !s.ok()) return report_failure(err, s);

  const bool sim_time = o.node.time_scale.has_value();
  const double epoch0 = epoch_now_s();  // wall-clock stamps: t_k after the start (ROS 2 without use_sim_time)
  const ScaledClock clock(o.node.scale());
  const nodes::OdometryFrames frames;
  RobotLog log;
  Twist held;  // the latest cmd_vel
  double held_since = std::numeric_limits<double>::quiet_NaN();
  long long received = 0, braked = 0;  // cmd_vel samples; steps braked by the command timeout
  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    WheelAngles m = first;  // the encoders, as track's loop reads them: once at the start, then once per step
    Pose2 seen = odometry.pose();
    if (k > 0) {
      m = plant.read_encoders();
      seen = odometry.update(m.left_rad, m.right_rad);
    }
    const DriveState& x = plant.state();
    const double stamp = sim_time ? t : epoch0 + t;
    io.odom.Publish(nodes::to_odometry_msg({stamp, seen, {x.v_mps, x.omega_radps}}, frames));
    nodes::msg::JointState joints =
        nodes::to_joint_state_msg({stamp, m.left_rad, m.right_rad, {x.w_radps[0], x.w_radps[1]}});
    joints.effort = {x.input[0], x.input[1]};
    io.joints.Publish(joints);
    if (sim_time) io.clock.Publish({nodes::to_time_msg(t)});
    const bool stop = ScopedInterruptHandlers::signal_number() != 0 || (o.duration_s > 0.0 && t >= o.duration_s);

    // Hold the latest command until the wall time of t + dt.
    const auto slot_end = clock.wall_at(t + dt);
    while (!stop && ScaledClock::Clock::now() < slot_end) {
      io.wait_set.Wait(Deadline::after(std::chrono::duration<double>(slot_end - ScaledClock::Clock::now()).count(),
                                       ScopedInterruptHandlers::flag()));
      for (nodes::msg::Twist msg; io.cmd_vel.Take(&msg);) {
        held = nodes::to_twist(msg);
        held_since = clock.now_s();
        ++received;
      }
      if (ScopedInterruptHandlers::signal_number() != 0) break;
    }
    const double age = t + dt - held_since;
    Twist applied = held;
    if (!(age <= o.cmd_timeout_s)) {  // none yet, or too old: brake to zero
      if (received > 0) ++braked;
      applied = {};
    }
    applied = {std::clamp(applied.v_mps, -sc.limits.v_max_mps, sc.limits.v_max_mps),
               std::clamp(applied.omega_radps, -sc.limits.omega_max_radps, sc.limits.omega_max_radps)};
    if (!o.out_dir.empty() && static_cast<double>(log.rows()) < kMaxRows)
      log.add({t, x.pose.x_m, x.pose.y_m, x.pose.theta_rad, x.v_mps, x.omega_radps, seen.x_m, seen.y_m, seen.theta_rad,
               stop ? 0.0 : applied.v_mps, stop ? 0.0 : applied.omega_radps, age, x.phi_rad[0], x.phi_rad[1]});
    if (stop) break;
    plant.command(applied, t);
    plant.advance(dt);
  }
  if (!o.out_dir.empty()) {
    OutputDir dir(o.out_dir);
    Status s = dir.stage("robot.csv", write_csv_string(log.table()));
    if (s.ok()) s = dir.commit();
    if (!s.ok()) return report_failure(err, s);
  }
  out << kCommand << ": " << o.node.ns << " on domain " << io.participant.domain_id() << ": "
      << (log.rows() > 0 ? log.columns[0].back() : 0.0) << " s simulated, " << received << " cmd_vel received, "
      << braked << " steps braked after the command timeout\n";
  return exit_code(ExitCode::kOk);
}

Command add_node_robot_command(CLI::App& node) {
  auto o = std::make_shared<RobotNodeOptions>();
  CLI::App* sub = node.add_subcommand(
      "robot",
      "The scenario's plant (tracking.plant) as a simulated robot base: cmd_vel in; odom, joint_states (and /clock "
      "with --time-scale) out at the scenario's sample time; stops on SIGINT/SIGTERM or after --duration");
  sub->add_option("scenario", o->scenario, "scenario YAML: robot, limits, tracking.plant, start pose and offset")
      ->required();
  add_node_flags(sub, &o->node);
  sub->add_option("--duration", o->duration_s, "simulated seconds after which it stops, 0: until SIGINT/SIGTERM")
      ->capture_default_str();
  sub->add_option("--cmd-timeout", o->cmd_timeout_s,
                  "a cmd_vel older than this many simulated seconds is replaced by zero (the robot brakes)")
      ->capture_default_str();
  sub->add_option("-o,--out", o->out_dir, "write robot.csv (true state, odometry, applied command) here at the end");
  return {sub, [o] { return run_robot_node(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
#endif  // HUYGENS_HAS_DDS
