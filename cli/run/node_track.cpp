// `huygens node track` (node_track.hpp).
#include "huygens/config.hpp"
#if HUYGENS_HAS_DDS
#include "run/node_track.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>

#include "figures/plot_tracking.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/estimation/odometry.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "huygens/nodes/wait_set.hpp"
#include "huygens/scenario/controller_names.hpp"
#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/controller_registry.hpp"
#include "huygens/tracking/controllers.hpp"
#include "report/summary_json.hpp"
#include "run/node_commands.hpp"
#include "run/process_group.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

constexpr const char* kCommand = "node track";
constexpr double kPathSpacing_s = 0.1;  // NS/plan: one pose per this much of the reference's time
/// builtin_interfaces/Time counts nanoseconds: a stamp t_k comes back within this of t_k [s].
constexpr double kStampResolution_s = 1e-9;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string str(double x) { return format_csv_number(x); }

/// Mean and largest |x| of a series (NaN when empty).
struct Spread {
  double sum = 0.0, max_abs = 0.0;
  long long n = 0;
  void add(double x) {
    if (!std::isfinite(x)) return;
    sum += x;
    max_abs = std::max(max_abs, std::abs(x));
    ++n;
  }
  summary::Json json() const {
    return {{"mean", summary::number(n > 0 ? sum / static_cast<double>(n) : kNaN)},
            {"max_abs", summary::number(n > 0 ? max_abs : kNaN)},
            {"count", n}};
  }
};

/// What the node measured about the transport and the time (summary.json "dds").
struct NodeMeasures {
  Spread odom_age_s;      ///< at use, in the node's time base: now - stamp of the odometry used
  Spread odom_latency_s;  ///< wall: the take of the odometry used - its writer's source timestamp
  Spread cmd_jitter_s;    ///< wall: period between two cmd_vel - its nominal T_s / K
  long long odom_received = 0, stale_steps = 0;  ///< stale: the odometry used is older than t_k
};

/// The node's endpoints and the latest of each input.
class TrackIo {
 public:
  Status open(const TrackNodeOptions& o) {
    const NodeFlags& f = o.node;
    if (Status s = open_node_participant(kCommand, f, &participant_); !s.ok()) return s;
    // Another controller of this namespace (a second launch) commands the robot already: refuse.
    if (Status s = refuse_second_writer(kCommand, participant_, node_topic(f, kCmdVelTopic)); !s.ok()) return s;
    nodes::Qos latched = nodes::Qos::Default();
    latched.depth = 1;
    latched.durability = nodes::Durability::kTransientLocal;
    Status s = cmd_vel_.Open(participant_, node_topic(f, kCmdVelTopic), nodes::Qos::Default());
    if (s.ok()) s = path_.Open(participant_, node_topic(f, kPlannedPathTopic), latched);
    if (s.ok()) s = odom_.Open(participant_, node_topic(f, kOdomTopic), nodes::Qos::SensorData());
    if (s.ok()) s = joints_.Open(participant_, node_topic(f, kJointStatesTopic), nodes::Qos::SensorData());
    if (s.ok() && f.time_scale) s = clock_.Open(participant_, kClockTopic, nodes::Qos::Clock());
    if (s.ok()) s = wait_set_.Attach(odom_);
    if (s.ok()) s = wait_set_.Attach(joints_);
    if (s.ok() && f.time_scale) s = wait_set_.Attach(clock_);
    sim_time_ = f.time_scale.has_value();
    return s.ok() ? s : Status{s.code, std::string(kCommand) + ": " + s.message};
  }

  /// Waits for input until `deadline`, then takes everything that came.
  void wait(const Deadline& deadline, NodeMeasures* m) {
    wait_set_.Wait(deadline);
    take(m);
  }
  void take(NodeMeasures* m) {
    nodes::SampleInfo info;
    for (nodes::msg::Odometry msg; odom_.Take(&msg, &info);) {
      odom_msg_ = msg;
      odom_latency_s_ = epoch_now_s() - info.source_stamp_s;
      last_input_ = ScaledClock::Clock::now();
      ++m->odom_received;
    }
    for (nodes::msg::JointState msg; joints_.Take(&msg);) {
      nodes::WheelJoints j;
      if (nodes::to_wheel_joints(msg, {}, &j).ok()) {
        joints_latest_ = j;
        last_input_ = ScaledClock::Clock::now();
      }
    }
    for (nodes::msg::Clock msg; clock_.is_open() && clock_.Take(&msg);) clock_s_ = nodes::to_seconds(msg.clock);
  }

  nodes::Participant participant_;
  nodes::Publisher<nodes::msg::Twist> cmd_vel_;
  nodes::Publisher<nodes::msg::Path> path_;
  nodes::Subscription<nodes::msg::Odometry> odom_;
  nodes::Subscription<nodes::msg::JointState> joints_;
  nodes::Subscription<nodes::msg::Clock> clock_;
  nodes::WaitSet wait_set_;
  bool sim_time_ = false;
  std::optional<nodes::msg::Odometry> odom_msg_;
  double odom_latency_s_ = kNaN;
  std::optional<nodes::WheelJoints> joints_latest_;
  std::optional<double> clock_s_;
  ScaledClock::Clock::time_point last_input_ = ScaledClock::Clock::now();
};

Status check_options(const TrackNodeOptions& o) {
  if (Status s = check_node_flags(kCommand, o.node); !s.ok()) return s;
  if (!(std::isfinite(o.wait_for_robot_s) && o.wait_for_robot_s > 0.0))
    return Status::BadInput(std::string(kCommand) + ": --wait-for-robot " + str(o.wait_for_robot_s) +
                            " s must be positive");
  return Status::Ok();
}

/// nav_msgs/Path of the reference, a pose every kPathSpacing_s and the end.
nodes::msg::Path path_message(const MotionReference& ref, double stamp_s) {
  std::vector<Pose2> poses;
  for (long long i = 0, n = sample_count(ref.duration(), kPathSpacing_s); i <= n; ++i)
    poses.push_back(ref.at(std::min(static_cast<double>(i) * kPathSpacing_s, ref.duration())).pose);
  return nodes::to_path_msg(stamp_s, "odom", poses);
}

double seconds_since(ScaledClock::Clock::time_point t) {
  return std::chrono::duration<double>(ScaledClock::Clock::now() - t).count();
}

/// The run over DDS: the loop of node_track.hpp.
class TrackNode {
 public:
  TrackNode(const TrackNodeOptions& o, const TrackSetup& setup, KinematicController& law, TrackIo& io)
      : o_(o), setup_(setup), law_(law), io_(io), sim_(setup.scenario.tracking.simulation) {
    const DiffDriveGeometry& g = setup.scenario.robot;
    // The encoders' bands, as track's loop derives them (simulator.hpp).
    const double count = sim_.encoder.resolution_rad();
    heading_band_ = g.wheel_radius_m / g.track_width_m * (2.0 * count + 6.0 * sim_.encoder.noise_std_rad);
    position_band_ = g.wheel_radius_m * (count + 3.0 * sim_.encoder.noise_std_rad);
    start_ = compose_pose(setup.reference->path().start_pose(), sim_.start_offset);
    estimate_ = start_;
  }

  /// The robot's first message (and /clock), within wait_for_robot_s. kNoSolution naming the topic.
  Status wait_for_robot() {
    const Deadline deadline = Deadline::after(o_.wait_for_robot_s, ScopedInterruptHandlers::flag());
    for (;;) {
      io_.wait(deadline.within(SubscriptionWaitSlice()), &m_);
      if (has_pose_input() && (!io_.sim_time_ || io_.clock_s_)) return Status::Ok();
      if (ScopedInterruptHandlers::signal_number() != 0)
        return Status::NoSolution(std::string(kCommand) + ": interrupted while waiting for the robot");
      if (deadline.expired()) {
        const std::string topic =
            has_pose_input()
                ? std::string(kClockTopic)
                : node_topic(o_.node, o_.odom_source == OdomSource::kOdom ? kOdomTopic : kJointStatesTopic);
        return Status::NoSolution(std::string(kCommand) + ": no message on " + topic + " within " +
                                  str(o_.wait_for_robot_s) + " s on domain " +
                                  std::to_string(io_.participant_.domain_id()) + " (is the robot running?)");
      }
    }
  }

  /// Samples t_k = k T_s from the first message on; the result's status says how the run ended.
  SimulationResult run() {
    SimulationResult r;
    const double T = sim_.sample_time_s;
    const long long steps = sample_count(setup_.reference_duration() + sim_.settle_time_s, T);
    const ScaledClock wall(o_.node.scale());
    const double t0 = io_.sim_time_ ? *io_.clock_s_ : 0.0;
    std::optional<ScaledClock::Clock::time_point> last_cmd;
    Twist previous;
    BandedPose banded;
    law_.reset();
    for (long long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * T;
      if (Status s = wait_until(wall, t0 + t); !s.ok()) {
        r.status = s;
        break;
      }
      TrackingSample s;
      s.t_s = t;
      s.estimate = measured_pose();
      s.truth = s.estimate;
      if (io_.odom_msg_) {
        const Twist tw = nodes::to_twist(io_.odom_msg_->twist.twist);
        s.v_mps = tw.v_mps;
        s.omega_radps = tw.omega_radps;
      }
      if (io_.joints_latest_) {
        s.phi_left_rad = io_.joints_latest_->left_rad;
        s.phi_right_rad = io_.joints_latest_->right_rad;
      }
      const double age = now_s(wall) - input_stamp_s();
      m_.odom_age_s.add(age);
      m_.odom_latency_s.add(io_.odom_latency_s_);
      if (input_stamp_s() < t0 + t - kStampResolution_s) ++m_.stale_steps;
      ages_.push_back(age);
      latencies_.push_back(io_.odom_latency_s_);

      const Pose2 seen = sim_.estimator == Estimator::kBanded
                             ? banded.update(s.estimate, previous, T, heading_band_, position_band_)
                             : s.estimate;
      const TrackingContext ctx{
          t, T, seen, previous, setup_.reference.get(), setup_.scenario.limits, heading_band_, position_band_};
      s.command = law_.step(ctx);
      s.target = setup_.reference->at(t);
      s.errors = tracking_errors(s.target.pose, s.estimate);
      const Limits& l = setup_.scenario.limits;
      previous = {std::clamp(s.command.v_mps, -l.v_max_mps, l.v_max_mps),
                  std::clamp(s.command.omega_radps, -l.omega_max_radps, l.omega_max_radps)};
      io_.cmd_vel_.Publish(nodes::to_twist_msg(s.command));
      const auto sent = ScaledClock::Clock::now();
      if (last_cmd) m_.cmd_jitter_s.add(std::chrono::duration<double>(sent - *last_cmd).count() - T / o_.node.scale());
      last_cmd = sent;
      if (!r.samples.empty()) {
        TrackingSample& p = r.samples.back();  // a, alpha over [t_k-1, t_k] from the odometry's twist
        p.a_mps2 = (s.v_mps - p.v_mps) / T;
        p.alpha_radps2 = (s.omega_radps - p.omega_radps) / T;
      }
      r.samples.push_back(s);
      const double error = std::hypot(s.target.pose.x_m - s.estimate.x_m, s.target.pose.y_m - s.estimate.y_m);
      if (!std::isfinite(s.command.v_mps) || !std::isfinite(s.command.omega_radps) ||
          error > sim_.divergence_distance_m) {
        r.status = Status::NotConverged(law_.name() + " diverged at t = " + str(t) + " s: position error " +
                                        str(error) + " m");
        break;
      }
    }
    io_.cmd_vel_.Publish(nodes::to_twist_msg({}));  // the robot stops
    r.metrics = tracking_metrics(r.samples, setup_.reference_end_pose(), setup_.reference_duration(), sim_);
    return r;
  }

  const NodeMeasures& measures() const { return m_; }
  const std::vector<double>& ages() const { return ages_; }
  const std::vector<double>& latencies() const { return latencies_; }

 private:
  static double SubscriptionWaitSlice() { return nodes::detail::SubscriptionBase::kWaitSlice_s; }
  bool has_pose_input() const {
    return o_.odom_source == OdomSource::kOdom ? io_.odom_msg_.has_value() : io_.joints_latest_.has_value();
  }
  /// The stamp of the pose source used [s, the node's time base].
  double input_stamp_s() const {
    if (o_.odom_source == OdomSource::kOdom)
      return io_.odom_msg_ ? nodes::to_seconds(io_.odom_msg_->header.stamp) : kNaN;
    return io_.joints_latest_ ? io_.joints_latest_->t_s : kNaN;
  }
  double now_s(const ScaledClock&) const { return io_.sim_time_ ? io_.clock_s_.value_or(kNaN) : epoch_now_s(); }

  /// The pose of the latest input: the odometry's, or this node's wheel odometry from the joints.
  Pose2 measured_pose() {
    if (o_.odom_source == OdomSource::kOdom) {
      estimate_ = nodes::to_planar_odometry(*io_.odom_msg_, estimate_.theta_rad).pose;
      return estimate_;
    }
    const nodes::WheelJoints& j = *io_.joints_latest_;
    if (!odometry_) odometry_.emplace(setup_.scenario.robot, start_, j.left_rad, j.right_rad);
    estimate_ = odometry_->update(j.left_rad, j.right_rad);
    return estimate_;
  }

  /// Waits until the node's time reaches `t_s` (and, on /clock, for the input stamped then, half a sample at most).
  /// kNoSolution when the robot is silent for wait_for_robot_s.
  Status wait_until(const ScaledClock& wall, double t_s) {
    const auto silent = [&] { return seconds_since(io_.last_input_) > o_.wait_for_robot_s; };
    const Deadline never = Deadline::after(std::numeric_limits<double>::infinity(), ScopedInterruptHandlers::flag());
    if (io_.sim_time_) {
      while (*io_.clock_s_ < t_s - kStampResolution_s) {
        io_.wait(never.within(SubscriptionWaitSlice()), &m_);
        if (ScopedInterruptHandlers::signal_number() != 0) return interrupted();
        if (silent()) return gone(t_s);
      }
      const Deadline grace = Deadline::after(0.5 * sim_.sample_time_s / o_.node.scale());
      while (!(input_stamp_s() >= t_s - kStampResolution_s) && !grace.expired()) io_.wait(grace, &m_);
    } else {
      const auto at = wall.wall_at(t_s);
      while (ScaledClock::Clock::now() < at) {
        io_.wait(Deadline::after(std::chrono::duration<double>(at - ScaledClock::Clock::now()).count(),
                                 ScopedInterruptHandlers::flag()),
                 &m_);
        if (ScopedInterruptHandlers::signal_number() != 0) return interrupted();
      }
      io_.take(&m_);
      if (silent()) return gone(t_s);
    }
    return Status::Ok();
  }
  Status interrupted() const {
    return Status::NoSolution(std::string(kCommand) + ": interrupted by signal " +
                              std::to_string(ScopedInterruptHandlers::signal_number()));
  }
  Status gone(double t_s) const {
    return Status::NoSolution(std::string(kCommand) + ": the robot went silent (no message for " +
                              str(o_.wait_for_robot_s) + " s) at t = " + str(t_s) + " s");
  }

  const TrackNodeOptions& o_;
  const TrackSetup& setup_;
  KinematicController& law_;
  TrackIo& io_;
  const SimulationOptions& sim_;
  double heading_band_ = 0.0, position_band_ = 0.0;
  Pose2 start_, estimate_;
  std::optional<Odometry> odometry_;
  NodeMeasures m_;
  std::vector<double> ages_, latencies_;
};

std::string summary_with_dds(const TrackSetup& setup, const ControllerRun& run, const TrackNodeOptions& o,
                             const TrackNode& node, int domain_id) {
  summary::Json json = summary::Json::parse(track_summary_json(setup, run));
  const NodeMeasures& m = node.measures();
  json["dds"] = {{"namespace", o.node.ns},
                 {"domain_id", domain_id},
                 {"odom_source", o.odom_source == OdomSource::kOdom ? "odom" : "joint_states"},
                 {"time", o.node.time_scale ? "/clock (simulated)" : "wall clock"},
                 {"time_scale", summary::number(o.node.scale())},
                 {"odom_age_at_use_s", m.odom_age_s.json()},
                 {"odom_transport_latency_s", m.odom_latency_s.json()},
                 {"cmd_period_jitter_wall_s", m.cmd_jitter_s.json()},
                 {"odom_received", m.odom_received},
                 {"stale_steps", m.stale_steps}};
  return summary::dump(json);
}

}  // namespace

int run_track_node(const TrackNodeOptions& o, std::ostream& out, std::ostream& err) {
  if (const Status s = check_options(o); !s.ok()) return report_failure(err, s);
  TrackSetup setup;
  if (const Status s = prepare_tracking(kCommand, o.scenario, o.flags, o.controller, &setup); !s.ok())
    return report_failure(err, s);
  const std::string& controller = setup.scenario.tracking.controller;
  if (controller == kSynchronizationController)
    return report_failure(err, Status::BadInput(std::string(kCommand) + ": controller " + controller +
                                                " commands wheel torques, not cmd_vel; use a kinematic controller"));
  const std::unique_ptr<KinematicController> law = make_controller(controller, setup.scenario.tracking.gains);
  if (!law)
    return report_failure(err,
                          Status::BadInput(std::string(kCommand) + ": controller '" + controller + "' has no factory"));

  const ScopedInterruptHandlers interrupts;
  TrackIo io;
  if (const Status s = io.open(o); !s.ok()) return report_failure(err, s);
  io.path_.Publish(path_message(*setup.reference, o.node.time_scale ? 0.0 : epoch_now_s()));
  TrackNode node(o, setup, *law, io);
  if (const Status s = node.wait_for_robot(); !s.ok()) {
    const int code = report_failure(err, s);
    return ScopedInterruptHandlers::signal_number() != 0 ? 128 + ScopedInterruptHandlers::signal_number() : code;
  }

  ControllerRun run;
  run.controller = controller;
  run.result = node.run();
  CsvTable table = tracking_table(run.result);
  table.add_column("odom_age", node.ages());
  table.add_column("odom_latency", node.latencies());
  OutputDir dir(o.out_dir);
  Status status = dir.stage("tracking.csv", write_csv_string(table));
  if (status.ok())
    status = dir.stage("summary.json", summary_with_dds(setup, run, o, node, io.participant_.domain_id()));
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return report_failure(err, status);
  const TrackingMetrics& m = run.result.metrics;
  out << kCommand << ": " << o.scenario << ", " << controller << " over DDS: " << run.status_name()
      << "; lateral error RMS " << kMm * m.rms_lateral_m << " mm, max " << kMm * m.max_lateral_m
      << " mm (against the odometry); final distance " << kMm * m.final_position_error_m << " mm; wrote " << o.out_dir
      << "/{tracking.csv, summary.json}\n";
  if (!run.result.status.ok()) {
    err << run.result.status.message << " (files written)\n";
    const int signal_number = ScopedInterruptHandlers::signal_number();
    return signal_number != 0 ? 128 + signal_number : exit_code(run.result.status);  // as a shell shows a signal
  }
  return exit_code(ExitCode::kOk);
}

Command add_node_track_command(CLI::App& node) {
  auto o = std::make_shared<TrackNodeOptions>();
  CLI::App* sub = node.add_subcommand(
      "track",
      "The tracking controller over DDS: plans as track does, follows NS/odom (or NS/joint_states), publishes "
      "NS/cmd_vel at the sample time and NS/plan once; writes tracking.csv and summary.json to OUTDIR");
  sub->add_option("scenario", o->scenario, "scenario YAML (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  add_node_flags(sub, &o->node);
  add_tracking_flags(sub, &o->flags);
  sub->add_option("--controller", o->controller, controller_names_text(false) + " (overrides tracking.controller)");
  sub->add_option_function<std::string>(
         "--odom-source",
         [o](const std::string& v) {
           o->odom_source = v == "joint_states" ? OdomSource::kJointStates : OdomSource::kOdom;
         },
         "odom: the robot's odometry; joint_states: this node's own wheel odometry from the wheel angles")
      ->check(CLI::IsMember({"odom", "joint_states"}));
  sub->add_option("--wait-for-robot", o->wait_for_robot_s,
                  "wall seconds to wait for the robot's first message, and the longest silence during the run")
      ->capture_default_str();
  return {sub, [o] { return run_track_node(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
#endif  // HUYGENS_HAS_DDS
