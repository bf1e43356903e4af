#include "huygens/tracking/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "huygens/estimation/odometry.hpp"

namespace huygens {
namespace {

constexpr double kClipRel = 1e-9;  // a command beyond a limit by more than this (relative) is clipped

struct Drive {  // the drives' true state
  Pose2 pose;
  double v = 0.0, omega = 0.0, phi_l = 0.0, phi_r = 0.0;
};

// Follows (v_cmd, w_cmd) over dt within the limits: linear ramps, 8-point Gauss-Legendre for the pose.
void advance(Drive& d, const Twist& cmd, const Limits& l, const DiffDriveGeometry& g, double dt, double* a,
             double* alpha) {
  *a = std::clamp((cmd.v_mps - d.v) / dt, -l.a_max_mps2, l.a_max_mps2);
  *alpha = std::clamp((cmd.omega_radps - d.omega) / dt, -l.alpha_max_radps2, l.alpha_max_radps2);
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double dx = 0.0, dy = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int sg : {-1, 1}) {
      const double tau = 0.5 * dt * (1.0 + sg * x[i]);
      const double v = d.v + *a * tau, th = d.pose.theta_rad + d.omega * tau + 0.5 * *alpha * tau * tau;
      dx += 0.5 * dt * w[i] * v * std::cos(th);
      dy += 0.5 * dt * w[i] * v * std::sin(th);
    }
  const double ds = d.v * dt + 0.5 * *a * dt * dt, dth = d.omega * dt + 0.5 * *alpha * dt * dt;
  d.pose = {d.pose.x_m + dx, d.pose.y_m + dy, d.pose.theta_rad + dth};
  d.phi_l += (ds - 0.5 * g.track_width_m * dth) / g.wheel_radius_m;
  d.phi_r += (ds + 0.5 * g.track_width_m * dth) / g.wheel_radius_m;
  d.v += *a * dt;
  d.omega += *alpha * dt;
}

bool beyond(double value, double limit) { return std::abs(value) > limit * (1.0 + kClipRel); }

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
  else if (encoder.counts_per_rev <= 0)
    os << "counts_per_rev " << encoder.counts_per_rev << " must be positive";
  else if (!std::isfinite(encoder.noise_std_rad) || encoder.noise_std_rad < 0.0)
    os << "encoder noise " << encoder.noise_std_rad << " rad must be >= 0";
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
  const double T = o.sample_time_s;
  const Pose2 s0 = ref.path().start_pose();
  const double c = std::cos(s0.theta_rad), sn = std::sin(s0.theta_rad);
  Drive d;
  d.pose = {s0.x_m + c * o.start_offset.x_m - sn * o.start_offset.y_m,
            s0.y_m + sn * o.start_offset.x_m + c * o.start_offset.y_m, s0.theta_rad + o.start_offset.theta_rad};
  std::mt19937_64 rng(o.encoder.seed);
  std::normal_distribution<double> noise(0.0, o.encoder.noise_std_rad > 0 ? o.encoder.noise_std_rad : 1.0);
  const double count = 2.0 * M_PI / o.encoder.counts_per_rev;
  auto read = [&](double phi) {
    double m = std::floor(phi / count) * count;
    if (o.encoder.noise_std_rad > 0) m += noise(rng);
    return m;
  };
  Odometry odo(g, d.pose, read(d.phi_l), read(d.phi_r));
  const double heading_band = g.wheel_radius_m / g.track_width_m * (2.0 * count + 6.0 * o.encoder.noise_std_rad);
  const double position_band = g.wheel_radius_m * (count + 3.0 * o.encoder.noise_std_rad);
  controller.reset();
  Twist previous;
  const int steps = static_cast<int>(std::ceil((ref.duration() + o.settle_time_s) / T));
  r.samples.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    TrackingSample s;
    s.t_s = k * T;
    s.truth = d.pose;
    s.v_mps = d.v;
    s.omega_radps = d.omega;
    s.phi_left_rad = d.phi_l;
    s.phi_right_rad = d.phi_r;
    s.estimate = k == 0 ? odo.pose() : odo.update(read(d.phi_l), read(d.phi_r));
    s.target = ref.at(s.t_s);
    s.errors = tracking_errors(s.target.pose, s.truth);
    TrackingContext ctx{s.t_s, T, s.estimate, previous, &ref, limits, heading_band, position_band};
    s.command = controller.step(ctx);
    if (!std::isfinite(s.command.v_mps) || !std::isfinite(s.command.omega_radps) ||
        std::hypot(s.target.pose.x_m - s.truth.x_m, s.target.pose.y_m - s.truth.y_m) > o.divergence_distance_m) {
      std::ostringstream os;
      os << controller.name() << " diverged at t = " << s.t_s << " s: position error "
         << std::hypot(s.target.pose.x_m - s.truth.x_m, s.target.pose.y_m - s.truth.y_m) << " m";
      r.status = Status::NotConverged(os.str());
      r.samples.push_back(s);
      break;
    }
    if (beyond(s.command.v_mps, limits.v_max_mps) || beyond(s.command.omega_radps, limits.omega_max_radps) ||
        beyond((s.command.v_mps - d.v) / T, limits.a_max_mps2) ||
        beyond((s.command.omega_radps - d.omega) / T, limits.alpha_max_radps2)) {
      ++r.metrics.clipped_commands;
    }
    Twist applied = {std::clamp(s.command.v_mps, -limits.v_max_mps, limits.v_max_mps),
                     std::clamp(s.command.omega_radps, -limits.omega_max_radps, limits.omega_max_radps)};
    if (k < steps) advance(d, applied, limits, g, T, &s.a_mps2, &s.alpha_radps2);
    previous = {d.v, d.omega};
    r.samples.push_back(s);
  }
  finish_metrics(r, ref, o);
  return r;
}

Trajectory SimulationResult::truth() const {
  Trajectory t;
  for (const TrackingSample& s : samples) {
    TrajectorySample row;
    row.t_s = s.t_s;
    row.x_m = s.truth.x_m;
    row.y_m = s.truth.y_m;
    row.theta_rad = s.truth.theta_rad;
    row.v_mps = s.v_mps;
    row.a_mps2 = s.a_mps2;
    row.omega_radps = s.omega_radps;
    row.alpha_radps2 = s.alpha_radps2;
    t.samples.push_back(row);
    t.phi_left_rad.push_back(s.phi_left_rad);
    t.phi_right_rad.push_back(s.phi_right_rad);
  }
  return t;
}

}  // namespace huygens
