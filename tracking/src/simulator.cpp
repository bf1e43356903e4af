#include "huygens/tracking/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "huygens/estimation/odometry.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/model/tolerances.hpp"
#include "huygens/model/unicycle_interval.hpp"
#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/closed_loop.hpp"

namespace huygens {
namespace {

constexpr double kClipRel = 1e-9;  // a command beyond a limit by more than this (relative) is clipped

bool beyond(double value, double limit) { return std::abs(value) > limit * (1.0 + kClipRel); }

// The closed loop for run_closed_loop (closed_loop.hpp). The plant (integrate) is the DrivePlant: the drives
// following the applied twist exactly within the limits (kinematic), or the robot's dynamics under its servo.
class KinematicLoop {
 public:
  KinematicLoop(const MotionReference& ref, const DiffDriveGeometry& g, const Limits& limits,
                KinematicController& controller, const SimulationOptions& o, SimulationResult* r)
      : ref_(ref), limits_(limits), controller_(controller), o_(o), r_(r), plant_(loop_plant_options(o), g, limits) {
    plant_.reset(compose_pose(ref.path().start_pose(), o.start_offset));
    const WheelAngles first = plant_.read_encoders();
    odo_.emplace(g, plant_.state().pose, first.left_rad, first.right_rad);
    const double count = plant_.options().encoder.resolution_rad();
    heading_band_ = g.wheel_radius_m / g.track_width_m * (2.0 * count + 6.0 * o.encoder.noise_std_rad);
    position_band_ = g.wheel_radius_m * (count + 3.0 * o.encoder.noise_std_rad);
    controller.reset();
    banded_.reset();
    r->samples.reserve(static_cast<std::size_t>(sample_count(ref.duration() + o.settle_time_s, o.sample_time_s)) + 1);
  }

  void sense(long long k, double t) {  // encoders -> odometry; the reference at t
    const DriveState& x = plant_.state();
    s_ = TrackingSample{};
    s_.t_s = t;
    s_.truth = x.pose;
    s_.v_mps = x.v_mps;
    s_.omega_radps = x.omega_radps;
    s_.phi_left_rad = x.phi_rad[0];
    s_.phi_right_rad = x.phi_rad[1];
    if (k == 0) {
      s_.estimate = odo_->pose();
    } else {
      const WheelAngles m = plant_.read_encoders();
      s_.estimate = odo_->update(m.left_rad, m.right_rad);
    }
    s_.target = ref_.at(t);
    s_.errors = tracking_errors(s_.target.pose, s_.truth);
  }
  void control(double t) {
    const Pose2 seen = o_.estimator == Estimator::kBanded
                           ? banded_.update(s_.estimate, previous_, o_.sample_time_s, heading_band_, position_band_)
                           : s_.estimate;
    TrackingContext ctx{t, o_.sample_time_s, seen, previous_, &ref_, limits_, heading_band_, position_band_};
    s_.command = controller_.step(ctx);
    error_m_ = std::hypot(s_.target.pose.x_m - s_.truth.x_m, s_.target.pose.y_m - s_.truth.y_m);
    diverging_ = !std::isfinite(s_.command.v_mps) || !std::isfinite(s_.command.omega_radps) ||
                 error_m_ > o_.divergence_distance_m;
  }
  void actuate() {  // a command the drives cannot follow exactly is clipped, and counted
    if (diverging_) return;
    const double T = o_.sample_time_s;
    if (beyond(s_.command.v_mps, limits_.v_max_mps) || beyond(s_.command.omega_radps, limits_.omega_max_radps) ||
        beyond((s_.command.v_mps - previous_.v_mps) / T, limits_.a_max_mps2) ||
        beyond((s_.command.omega_radps - previous_.omega_radps) / T, limits_.alpha_max_radps2)) {
      ++r_->metrics.clipped_commands;
    }
    applied_ = {std::clamp(s_.command.v_mps, -limits_.v_max_mps, limits_.v_max_mps),
                std::clamp(s_.command.omega_radps, -limits_.omega_max_radps, limits_.omega_max_radps)};
  }
  void record(long long, double) { r_->samples.push_back(s_); }
  bool diverged(long long, double t) {
    if (!diverging_) return false;
    std::ostringstream os;
    os << controller_.name() << " diverged at t = " << t << " s: position error " << error_m_ << " m";
    r_->status = Status::NotConverged(os.str());
    return true;
  }
  void integrate(double T) {  // the recorded sample gets the a, alpha applied over [t, t + T]
    TrackingSample& s = r_->samples.back();
    plant_.command(applied_, s.t_s);
    plant_.advance(T);
    s.a_mps2 = plant_.state().a_mps2;
    s.alpha_radps2 = plant_.state().alpha_radps2;
    previous_ = plant_.commanded();
  }
  const ServoStats& servo() const { return plant_.servo_stats(); }

 private:
  const MotionReference& ref_;
  const Limits& limits_;
  KinematicController& controller_;
  const SimulationOptions& o_;
  SimulationResult* r_;
  DrivePlant plant_;
  std::optional<Odometry> odo_;
  BandedPose banded_;
  double heading_band_ = 0.0, position_band_ = 0.0;
  Twist previous_, applied_;
  TrackingSample s_;
  double error_m_ = 0.0;
  bool diverging_ = false;
};

void finish_metrics(SimulationResult& r, const MotionReference& ref, const SimulationOptions& o) {
  const int clipped = r.metrics.clipped_commands;
  r.metrics = tracking_metrics(r.samples, ref.end_pose(), ref.duration(), o);
  r.metrics.clipped_commands = clipped;
}

}  // namespace

TrackingMetrics tracking_metrics(const std::vector<TrackingSample>& samples, const Pose2& goal,
                                 double reference_duration_s, const SimulationOptions& o) {
  TrackingMetrics m;
  double sum = 0.0;
  double settled_since = NAN;
  for (const TrackingSample& s : samples) {
    const double ey = std::abs(s.errors.e_y_m), eth = std::abs(s.errors.e_theta_rad);
    sum += ey * ey;
    m.max_lateral_m = std::max(m.max_lateral_m, ey);
    m.max_heading_rad = std::max(m.max_heading_rad, eth);
    const bool ok = ey < o.settle_lateral_m && eth < o.settle_heading_rad;
    if (!ok)
      settled_since = NAN;
    else if (std::isnan(settled_since))
      settled_since = s.t_s;
  }
  m.rms_lateral_m = samples.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(samples.size()));
  m.settling_time_s = settled_since;
  m.completion_time_s = NAN;
  for (const TrackingSample& s : samples) {
    if (s.t_s < reference_duration_s) continue;
    if (std::hypot(s.truth.x_m - goal.x_m, s.truth.y_m - goal.y_m) < o.goal_position_m &&
        std::abs(wrap_angle(s.truth.theta_rad - goal.theta_rad)) < o.goal_heading_rad) {
      m.completion_time_s = s.t_s;
      break;
    }
  }
  if (!samples.empty()) {
    m.final_errors = samples.back().errors;
    m.final_position_error_m = std::hypot(samples.back().truth.x_m - goal.x_m, samples.back().truth.y_m - goal.y_m);
  }
  return m;
}

bool SimulationOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    os << "sample_time " << sample_time_s << " s must be positive";
  else if (std::string why; !encoder.IsValid(&why))
    os << "encoder: " << why;
  else if (!std::isfinite(start_offset.x_m) || !std::isfinite(start_offset.y_m) ||
           !std::isfinite(start_offset.theta_rad))
    os << "start_offset (" << start_offset.x_m << ", " << start_offset.y_m << ", " << start_offset.theta_rad
       << ") must be finite";
  else if (!std::isfinite(settle_time_s) || settle_time_s < 0.0)
    os << "settle_time " << settle_time_s << " s must be >= 0";
  else if (!(saturated_fraction_max >= 0.0 && saturated_fraction_max <= 1.0))
    os << "saturated_fraction_max " << saturated_fraction_max << " must lie in [0, 1]";
  else if (!loop_plant_options(*this).IsValid(&why))
    os << "plant: " << why;
  else
    return true;
  if (error) *error = os.str();
  return false;
}

SimulationResult simulate_tracking(const MotionReference& ref, const DiffDriveGeometry& g, const Limits& limits,
                                   KinematicController& controller, const SimulationOptions& o) {
  SimulationResult r;
  std::string why;
  if (!o.IsValid(&why) || !limits.IsValid(&why) || !g.IsValid(&why)) {
    r.status = Status::BadInput(why);
    return r;
  }
  KinematicLoop loop(ref, g, limits, controller, o, &r);
  run_closed_loop(loop, sample_count(ref.duration() + o.settle_time_s, o.sample_time_s), o.sample_time_s);
  finish_metrics(r, ref, o);
  r.servo = loop.servo();
  if (r.servo.saturated_fraction() > o.saturated_fraction_max) {  // a divergence says so too
    std::ostringstream os;
    os << "the servo saturated in " << 100.0 * r.servo.saturated_fraction() << " % of its " << r.servo.ticks
       << " ticks (more than " << 100.0 * o.saturated_fraction_max << " %): the drives cannot follow";
    if (r.status.ok()) {
      r.status = Status::NotConverged(controller.name() + ": " + os.str());
      r.saturated = true;
    } else {
      r.status.message += "; " + os.str();
    }
  }
  return r;
}

PlantOptions loop_plant_options(const SimulationOptions& o) {
  PlantOptions p = o.plant;
  p.encoder = o.encoder;
  p.servo.command_period_s = o.sample_time_s;
  return p;
}

const char* to_string(Estimator estimator) { return estimator == Estimator::kBanded ? "banded" : "odometry"; }

bool parse_estimator(const std::string& text, Estimator* out) {
  if (text == "odometry") return *out = Estimator::kOdometry, true;
  if (text == "banded") return *out = Estimator::kBanded, true;
  return false;
}

CheckOptions truth_check_options(std::size_t row_base) {
  CheckOptions check;
  check.check_arc_length = false;
  check.check_curvature = false;
  check.row_base = row_base;
  return check;
}

Trajectory SimulationResult::truth() const {
  Trajectory t;
  for (const TrackingSample& s : samples) {
    MotionState m;  // no s or kappa of the robot's own: 0
    m.t_s = s.t_s;
    m.pose = s.truth;
    m.v_mps = s.v_mps;
    m.a_mps2 = s.a_mps2;
    m.omega_radps = s.omega_radps;
    m.alpha_radps2 = s.alpha_radps2;
    t.samples.push_back(to_sample(m));
    t.phi_left_rad.push_back(s.phi_left_rad);
    t.phi_right_rad.push_back(s.phi_right_rad);
  }
  return t;
}

}  // namespace huygens
