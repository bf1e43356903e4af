#include "huygens/tracking/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "huygens/estimation/odometry.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/model/tolerances.hpp"
#include "huygens/model/unicycle_interval.hpp"
#include "huygens/tracking/closed_loop.hpp"

namespace huygens {
namespace {

constexpr double kClipRel = 1e-9;  // a command beyond a limit by more than this (relative) is clipped

struct Drive {  // the drives' true state
  Pose2 pose;
  double v = 0.0, omega = 0.0, phi_l = 0.0, phi_r = 0.0;
};

// Follows (v_cmd, w_cmd) over dt within the limits: linear ramps (constant a, alpha), the pose by the unicycle
// interval integration (model/unicycle_interval.hpp) with `panels` panels (its proven bound <= kPoseQuadrature_m).
void advance(Drive& d, const Twist& cmd, const Limits& l, const DiffDriveGeometry& g, double dt, int panels, double* a,
             double* alpha) {
  *a = std::clamp((cmd.v_mps - d.v) / dt, -l.a_max_mps2, l.a_max_mps2);
  *alpha = std::clamp((cmd.omega_radps - d.omega) / dt, -l.alpha_max_radps2, l.alpha_max_radps2);
  double dx = 0.0, dy = 0.0;
  unicycle_displacement({d.v, *a, d.pose.theta_rad, d.omega, *alpha}, dt, panels, &dx, &dy);
  const double ds = d.v * dt + 0.5 * *a * dt * dt, dth = d.omega * dt + 0.5 * *alpha * dt * dt;
  d.pose = {d.pose.x_m + dx, d.pose.y_m + dy, d.pose.theta_rad + dth};
  d.phi_l += (ds - 0.5 * g.track_width_m * dth) / g.wheel_radius_m;
  d.phi_r += (ds + 0.5 * g.track_width_m * dth) / g.wheel_radius_m;
  d.v += *a * dt;
  d.omega += *alpha * dt;
}

bool beyond(double value, double limit) { return std::abs(value) > limit * (1.0 + kClipRel); }

// The kinematic loop for run_closed_loop (closed_loop.hpp). The plant (integrate) is the drives following the
// applied twist exactly within the limits (advance).
class KinematicLoop {
 public:
  KinematicLoop(const MotionReference& ref, const DiffDriveGeometry& g, const Limits& limits,
                KinematicController& controller, const SimulationOptions& o, SimulationResult* r)
      : ref_(ref),
        g_(g),
        limits_(limits),
        controller_(controller),
        o_(o),
        r_(r),
        encoder_(o.encoder),
        panels_(choose_panels(o.sample_time_s, limits, tol::kPoseQuadrature_m)) {
    const Pose2 s0 = ref.path().start_pose();
    const double c = std::cos(s0.theta_rad), sn = std::sin(s0.theta_rad);
    d_.pose = {s0.x_m + c * o.start_offset.x_m - sn * o.start_offset.y_m,
               s0.y_m + sn * o.start_offset.x_m + c * o.start_offset.y_m, s0.theta_rad + o.start_offset.theta_rad};
    odo_.emplace(g, d_.pose, encoder_.read(d_.phi_l), encoder_.read(d_.phi_r));
    const double count = encoder_.resolution_rad();
    heading_band_ = g.wheel_radius_m / g.track_width_m * (2.0 * count + 6.0 * o.encoder.noise_std_rad);
    position_band_ = g.wheel_radius_m * (count + 3.0 * o.encoder.noise_std_rad);
    controller.reset();
    r->samples.reserve(static_cast<std::size_t>(sample_count(ref.duration() + o.settle_time_s, o.sample_time_s)) + 1);
  }

  void sense(long long k, double t) {  // encoders -> odometry; the reference at t
    s_ = TrackingSample{};
    s_.t_s = t;
    s_.truth = d_.pose;
    s_.v_mps = d_.v;
    s_.omega_radps = d_.omega;
    s_.phi_left_rad = d_.phi_l;
    s_.phi_right_rad = d_.phi_r;
    s_.estimate = k == 0 ? odo_->pose() : odo_->update(encoder_.read(d_.phi_l), encoder_.read(d_.phi_r));
    s_.target = ref_.at(t);
    s_.errors = tracking_errors(s_.target.pose, s_.truth);
  }
  void control(double t) {
    TrackingContext ctx{t, o_.sample_time_s, s_.estimate, previous_, &ref_, limits_, heading_band_, position_band_};
    s_.command = controller_.step(ctx);
    error_m_ = std::hypot(s_.target.pose.x_m - s_.truth.x_m, s_.target.pose.y_m - s_.truth.y_m);
    diverging_ = !std::isfinite(s_.command.v_mps) || !std::isfinite(s_.command.omega_radps) ||
                 error_m_ > o_.divergence_distance_m;
  }
  void actuate() {  // a command the drives cannot follow exactly is clipped, and counted
    if (diverging_) return;
    const double T = o_.sample_time_s;
    if (beyond(s_.command.v_mps, limits_.v_max_mps) || beyond(s_.command.omega_radps, limits_.omega_max_radps) ||
        beyond((s_.command.v_mps - d_.v) / T, limits_.a_max_mps2) ||
        beyond((s_.command.omega_radps - d_.omega) / T, limits_.alpha_max_radps2)) {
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
    advance(d_, applied_, limits_, g_, T, panels_, &s.a_mps2, &s.alpha_radps2);
    previous_ = {d_.v, d_.omega};
  }

 private:
  const MotionReference& ref_;
  const DiffDriveGeometry& g_;
  const Limits& limits_;
  KinematicController& controller_;
  const SimulationOptions& o_;
  SimulationResult* r_;
  Encoder encoder_;
  int panels_;
  Drive d_;
  std::optional<Odometry> odo_;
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
  return r;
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
