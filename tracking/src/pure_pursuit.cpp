#include "huygens/tracking/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace huygens {
namespace {

constexpr double kStopPassed_m = 0.02;  // a stop this close behind the nearest point counts as reached

// Arc length of the path point nearest to p, from the previous one: Newton steps along the tangent
// (s += (p - q) . t), which converge while the robot is closer to the path than its radius of curvature.
// False when they do not settle inside [s_prev - 5 cm, s_prev + window] (corners, turns in place).
bool nearest(const ReferencePath& path, const Pose2& p, double s_prev, double window, double* s_out) {
  const double lo = std::max(0.0, s_prev - 0.05), hi = std::min(path.length_m(), s_prev + window);
  double s = std::clamp(s_prev, lo, hi);
  for (int it = 0; it < 6; ++it) {
    const Pose2 q = path.at_arc_length(s).pose;
    const double step = (p.x_m - q.x_m) * std::cos(q.theta_rad) + (p.y_m - q.y_m) * std::sin(q.theta_rad);
    if (s + step < lo || s + step > hi) return false;
    s += step;
    if (std::abs(step) < 1e-9) {
      *s_out = s;
      return true;
    }
  }
  return false;
}

}  // namespace

bool PurePursuitGains::IsValid(std::string* error) const {
  const std::pair<const char*, double> all[] = {
      {"lookahead_time", lookahead_time_s},   {"lookahead_min", lookahead_min_m},
      {"lookahead_max", lookahead_max_m},     {"regulation_radius", regulation_radius_m},
      {"k_progress", k_progress_per_s},       {"rotate_threshold", rotate_threshold_rad},
      {"rotate_release", rotate_release_rad}, {"k_rotate", k_rotate_per_s}};
  for (const auto& [name, v] : all) {
    if (!std::isfinite(v) || v < 0.0 || (v == 0.0 && std::string(name) == "lookahead_min")) {
      if (error) {
        std::ostringstream os;
        os << "pure_pursuit gain " << name << " " << v << (v == 0.0 ? " must be positive" : " must be finite and >= 0");
        *error = os.str();
      }
      return false;
    }
  }
  if (lookahead_max_m < lookahead_min_m) {
    if (error) *error = "pure_pursuit gain lookahead_max must be >= lookahead_min";
    return false;
  }
  return true;
}

PurePursuitOutput pure_pursuit_law(const PurePursuitInput& in, const Limits& limits, const PurePursuitGains& g) {
  const double c = std::cos(in.estimate.theta_rad), s = std::sin(in.estimate.theta_rad);
  const double dx = in.lookahead_point.x_m - in.estimate.x_m, dy = in.lookahead_point.y_m - in.estimate.y_m;
  const double xl = c * dx + s * dy, yl = -s * dx + c * dy;
  const double d2 = xl * xl + yl * yl;
  if (d2 < 1e-12) return {{0.0, 0.0}, false};
  double bearing = std::atan2(yl, xl);
  if (std::isfinite(in.heading_change_rad)) {
    bearing = in.heading_change_rad + std::remainder(bearing - in.heading_change_rad, 2.0 * M_PI);
  }
  if (std::abs(bearing) > (in.rotating ? g.rotate_release_rad : g.rotate_threshold_rad)) {
    return {{0.0, g.k_rotate_per_s * bearing}, true};
  }
  const double kappa = 2.0 * yl / d2;
  double v = std::max(0.0, in.v_planned_mps + g.k_progress_per_s * in.lag_m);
  const double r = std::abs(kappa) > 0.0 ? 1.0 / std::abs(kappa) : INFINITY;
  if (r < g.regulation_radius_m) v *= r / g.regulation_radius_m;
  if (std::abs(kappa) > 0.0) v = std::min(v, limits.omega_max_radps / std::abs(kappa));
  v = std::min({v, limits.v_max_mps, std::sqrt(2.0 * limits.a_max_mps2 * std::max(0.0, in.remaining_m))});
  return {{v, kappa * v}, false};
}

Twist PurePursuit::step(const TrackingContext& ctx) {
  const MotionReference& ref = *ctx.reference;
  const ReferencePath& path = ref.path();
  const double length = path.length_m();
  // The estimate's heading unwrapped (an odometry message's heading is in (-pi, pi]), from the path's start.
  if (!heading_known_) {
    const double start = path.at_arc_length(0.0).pose.theta_rad;
    heading_rad_ = start + wrap_angle(ctx.estimate.theta_rad - start);
    heading_known_ = true;
  } else {
    heading_rad_ += wrap_angle(ctx.estimate.theta_rad - heading_rad_);
  }
  double s_new = 0.0;
  if (!nearest(path, ctx.estimate, s_near_, gains_.lookahead_max_m, &s_new)) {  // e.g. at a corner: search
    s_new = path.project(ctx.estimate, s_near_ - 0.05, s_near_ + gains_.lookahead_max_m + 0.2);
  }
  s_near_ = std::max(s_near_, s_new);
  // Lookahead scaled with speed, but never shorter than the way back to the path: off the path a short
  // lookahead points sideways and the robot turns on the spot instead of converging.
  const Pose2 near = path.at_arc_length(s_near_).pose;
  const double off_path = std::hypot(near.x_m - ctx.estimate.x_m, near.y_m - ctx.estimate.y_m);
  const double L = std::max(std::clamp(gains_.lookahead_time_s * std::abs(ctx.previous_command.v_mps),
                                       gains_.lookahead_min_m, gains_.lookahead_max_m),
                            2.0 * off_path + gains_.lookahead_min_m);
  PurePursuitInput in;
  in.estimate = ctx.estimate;
  in.lookahead_m = L;
  // The lookahead never passes a stop (a turn in place or a curvature jump): the robot reaches the stop,
  // then the next stretch's lookahead point makes it rotate in place toward it.
  const double stop = ref.next_rest_m(s_near_ + kStopPassed_m);
  const double s_la = stop < length ? std::min(s_near_ + L, stop) : s_near_ + L;
  if (s_la <= length) {
    in.lookahead_point = path.at_arc_length(s_la).pose;
    // Held at a stop, the point's pose is the one after the turns there, while the robot still drives up to it:
    // the bearing then takes its principal value (the turn's branch would spin the robot before the stop).
    if (s_la != stop) in.heading_change_rad = in.lookahead_point.theta_rad - heading_rad_;
  } else {  // beyond the end: extend along the last curve's heading so the robot settles on the end point
    const Pose2 end = path.travel_end_pose();
    in.lookahead_point = {end.x_m + (s_la - length) * std::cos(end.theta_rad),
                          end.y_m + (s_la - length) * std::sin(end.theta_rad), end.theta_rad};
  }
  const MotionState target = ref.at(ctx.t_s);
  in.v_planned_mps = target.v_mps;
  in.lag_m = target.s_m - s_near_;
  const Pose2 end = ref.end_pose();
  in.remaining_m = stop < length ? stop - s_near_ : std::hypot(end.x_m - ctx.estimate.x_m, end.y_m - ctx.estimate.y_m);
  // At the end point: rotate in place to the goal heading (a path may end with a turn in place).
  if (stop >= length && in.remaining_m < kStopPassed_m) {
    const double err = end.theta_rad - heading_rad_;  // the way the path turns, also beyond 180 deg
    return shape_command({0.0, gains_.k_rotate_per_s * err}, ctx.previous_command, ctx.limits, ctx.dt_s);
  }
  in.rotating = rotating_;
  const PurePursuitOutput out = pure_pursuit_law(in, ctx.limits, gains_);
  rotating_ = out.rotating;
  return shape_command(out.desired, ctx.previous_command, ctx.limits, ctx.dt_s);
}

}  // namespace huygens
