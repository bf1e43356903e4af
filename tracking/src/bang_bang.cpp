#include "huygens/tracking/bang_bang.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace huygens {

namespace {
// Smallest share of a_max / alpha_max the sampled laws plan with when the target's own acceleration uses the rest.
constexpr double kMinAccelerationLeft = 0.25;
// Parking off the target's heading line: bounds of the approach angle psi, and the difference of two turns
// below which they count as equal.
constexpr double kMinParkApproachRad = 0.05;
constexpr double kMaxParkApproachRad = 0.5 * M_PI - 0.1;
constexpr double kParkTieRad = 0.05;

// Rest-to-rest time of a bang-bang move of length x under acceleration A and rate V.
double move_time(double x, double A, double V) {
  x = std::abs(x);
  return x < V * V / A ? 2.0 * std::sqrt(x / A) : x / V + V / A;
}
}  // namespace

Facing facing(double dx, double dy, double heading_rad) {
  Facing f{wrap_angle(std::atan2(dy, dx) - heading_rad), 1.0};
  if (std::abs(f.bearing_rad) > 0.5 * M_PI) {
    f.bearing_rad = wrap_angle(f.bearing_rad + M_PI);
    f.direction = -1.0;
  }
  return f;
}

void BangBangTracker::choose_park(const TrackingErrors& e, double heading_rad, double target_heading_rad,
                                  const Limits& l) {
  // Turning toward the target's point costs two turns of up to pi/2 (to face it, then to take the target's
  // heading); at omega_max = 0.31 rad/s (case 207 of the 1000-case campaign) they take 11 s, and the robot had
  // not started to drive when the run ended 5 s after the target stopped, 2.9 cm off. The shallow manoeuvre
  // drives, forward or backing, straight to the point Q where an approach at angle psi meets the target's
  // heading line, D = |e_y| / tan(psi) from the robot's foot (ahead or behind, the side that needs the least
  // turn), turns onto the line and drives along it to the point. Rest to rest it costs about two turns of psi
  // and two drives of D: 4 sqrt(psi / alpha_max) + 4 sqrt(|e_y| / (psi a_max)), least at
  // psi = sqrt(|e_y| alpha_max / a_max); steeper where D would exceed park_reach. Both manoeuvres' times are
  // estimated with rest-to-rest bang-bang moves under the limits; the faster is kept until the robot is on the line.
  const double lateral = std::abs(e.e_y_m);
  const double psi = std::clamp(
      std::max(std::sqrt(lateral * l.alpha_max_radps2 / l.a_max_mps2), std::atan(lateral / gains_.park_reach_m)),
      kMinParkApproachRad, kMaxParkApproachRad);
  const double d = lateral / std::tan(psi);
  const double c = std::cos(target_heading_rad), sn = std::sin(target_heading_rad);
  auto turn_to = [&](double qx) {  // robot -> (qx, e_y) in the target's frame: the least turn to face it
    return std::abs(facing(c * qx - sn * e.e_y_m, sn * qx + c * e.e_y_m, heading_rad).bearing_rad);
  };
  // Q = foot + side D; in the target's frame the foot is at -e_x, so robot -> Q is (side D, e_y).
  const double turn_ahead = turn_to(d), turn_behind = turn_to(-d);
  // Ties (the robot along the line): the side of the target's point, which leaves the shorter drive back.
  const double side = std::abs(turn_ahead - turn_behind) > kParkTieRad ? (turn_ahead < turn_behind ? 1.0 : -1.0)
                                                                       : (e.e_x_m >= 0.0 ? 1.0 : -1.0);
  auto turn = [&](double a) { return move_time(a, l.alpha_max_radps2, l.omega_max_radps); };
  auto drive = [&](double x) { return move_time(x, l.a_max_mps2, l.v_max_mps); };
  const double shallow =
      turn(std::min(turn_ahead, turn_behind)) + drive(std::hypot(d, lateral)) + turn(psi) + drive(side * d - e.e_x_m);
  const Facing to_point = facing(c * e.e_x_m - sn * e.e_y_m, sn * e.e_x_m + c * e.e_y_m, heading_rad);
  const double direct = turn(to_point.bearing_rad) + drive(std::hypot(e.e_x_m, e.e_y_m)) +
                        turn(wrap_angle(target_heading_rad - heading_rad - to_point.bearing_rad));
  if (direct <= shallow) {
    park_mode_ = ParkMode::kDirect;
  } else {
    park_mode_ = ParkMode::kShallow;
    park_psi_rad_ = psi;
    park_heading_rad_ =
        heading_rad + facing(c * side * d - sn * e.e_y_m, sn * side * d + c * e.e_y_m, heading_rad).bearing_rad;
  }
}

bool BangBangGains::IsValid(std::string* error) const {
  std::ostringstream os;
  if (!(cx_fraction > 0.0 && cx_fraction <= 1.0))
    os << "bang_bang cx_fraction " << cx_fraction << " must be in (0, 1]";
  else if (!(cx_min_fraction > 0.0 && cx_min_fraction <= cx_fraction))
    os << "bang_bang cx_min_fraction " << cx_min_fraction << " must be in (0, cx_fraction]";
  else if (!(v_floor_mps > 0.0) || !std::isfinite(v_floor_mps))
    os << "bang_bang v_floor " << v_floor_mps << " m/s must be positive";
  else if (!(v_rest_mps >= 0.0) || !std::isfinite(v_rest_mps))
    os << "bang_bang v_rest " << v_rest_mps << " m/s must be >= 0";
  else if (!(landing_layer_m >= 0.0) || !std::isfinite(landing_layer_m))
    os << "bang_bang landing_layer " << landing_layer_m << " m must be >= 0";
  else if (!(settle_samples >= 0.0) || !std::isfinite(settle_samples))
    os << "bang_bang settle_samples " << settle_samples << " must be >= 0";
  else if (!(park_leave_m > 0.0 && park_enter_m >= park_leave_m && std::isfinite(park_enter_m)))
    os << "bang_bang park_enter " << park_enter_m << " m must be >= park_leave " << park_leave_m << " m > 0";
  else if (!(park_drive_bearing_rad > 0.0 && park_drive_bearing_rad < M_PI / 2))
    os << "bang_bang park_drive_bearing " << park_drive_bearing_rad << " rad must be in (0, pi/2)";
  else if (!(park_reach_m > 0.0) || !std::isfinite(park_reach_m))
    os << "bang_bang park_reach " << park_reach_m << " m must be positive";
  else
    return true;
  if (error) *error = os.str();
  return false;
}

double sampled_bang_bang(double e, double r, double A, double T, double tau) {
  if (e < 0.0) return -sampled_bang_bang(-e, -r, A, T, tau);
  // e >= 0: the largest r' with r'^2/(2A) + r' T <= e - T r / 2 =: E (braking distance after the sample).
  // E < 0: the braking distance is already exceeded; aim back by the mirror law (continuous at E = 0, so
  // round-off around a landed state does not kick the command), which the clamp turns into full braking.
  const double E = e - 0.5 * T * r;
  // Near zero the rate is also capped by |E| / tau (a first-order approach over a few samples): the bare
  // law is deadbeat there, and deadbeat corrections alternate the sign of the acceleration every sample.
  const double mirror =
      std::min(A * (std::sqrt(T * T + 2.0 * std::abs(E) / A) - T), tau > 0.0 ? std::abs(E) / tau : INFINITY);
  const double wanted = E >= 0.0 ? mirror : -mirror;
  return std::clamp(wanted, r - A * T, r + A * T);
}

double landing_curve_bound(double v, const Limits& l) {
  const double beta = 18.0 * std::pow(5.0, -2.5);
  const double w = l.omega_max_radps / v;
  return std::min(beta * w * w, l.alpha_max_radps2 / (6.0 * v * v));
}

LandingCurve landing_curve(double e_y, double cx, double layer_m) {
  const double y = std::abs(e_y);
  if (y < layer_m) {  // inside the layer: the chord of the offset, linear in |e_y|
    const LandingCurve edge = landing_curve(layer_m, cx, 0.0);
    const double k = edge.heading_offset_rad / layer_m;
    return {k * y, edge.curvature_per_m * y / layer_m, k};
  }
  const double x = std::cbrt(y / cx);     // |x_L| of the robot on y = C x^3
  const double slope = 3.0 * cx * x * x;  // dy/dx there
  const double q = 1.0 + slope * slope;
  // d atan(3 C x^2) / d|e_y| with x = (|e_y|/C)^(1/3): 6 C x dx/dy / q, dx/dy = 1 / (3 C x^2).
  const double dheading = x > 0.0 ? 2.0 / (x * q) : 0.0;
  return {std::atan(slope), 6.0 * cx * x / (q * std::sqrt(q)), dheading};
}

const Pose2& BandedPose::update(const Pose2& measured, const Twist& now, double dt_s, double heading_band_rad,
                                double position_band_m) {
  if (!started_) {
    pose_ = measured;
  } else {
    // theta(tau) = theta + omega0 tau + (omega1 - omega0) tau^2 / (2T), v(tau) linear, over tau in [0, T].
    static const double x[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    static const double w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    const double dv = now.v_mps - twist_.v_mps, dw = now.omega_radps - twist_.omega_radps;
    Pose2 p = pose_;
    for (int i = 0; i < 3; ++i) {
      const double tau = 0.5 * dt_s * (1.0 + x[i]);
      const double v = twist_.v_mps + dv * tau / dt_s;
      const double th = pose_.theta_rad + twist_.omega_radps * tau + 0.5 * dw * tau * tau / dt_s;
      p.x_m += 0.5 * dt_s * w[i] * v * std::cos(th);
      p.y_m += 0.5 * dt_s * w[i] * v * std::sin(th);
    }
    p.theta_rad += 0.5 * dt_s * (twist_.omega_radps + now.omega_radps);
    pose_.theta_rad = heading_band_rad > 0.0 ? std::clamp(p.theta_rad, measured.theta_rad - heading_band_rad,
                                                          measured.theta_rad + heading_band_rad)
                                             : measured.theta_rad;
    const double ex = p.x_m - measured.x_m, ey = p.y_m - measured.y_m, d = std::hypot(ex, ey);
    double keep = 0.0;  // no band: the measurement
    if (position_band_m > 0.0) keep = d > position_band_m ? position_band_m / d : 1.0;
    pose_.x_m = measured.x_m + keep * ex;
    pose_.y_m = measured.y_m + keep * ey;
  }
  started_ = true;
  twist_ = now;
  return pose_;
}

Twist BangBangTracker::step(const TrackingContext& ctx) {
  const MotionState target = ctx.reference->at(ctx.t_s);
  const Limits& l = ctx.limits;
  const double T = ctx.dt_s;
  const Twist& prev = ctx.previous_command;
  // The pose the laws see: the loop's estimator (simulator.hpp; the banded pose reproduces the design below).
  const Pose2& estimate = ctx.estimate;
  const TrackingErrors e = tracking_errors(target.pose, estimate);

  double theta_p = target.pose.theta_rad, omega_p = target.omega_radps;
  // Feedforward: the target's speed along the robot's heading (none while the robot faces away).
  double v_ref = target.v_mps * std::max(0.0, std::cos(e.e_theta_rad)), e_long = e.e_x_m;
  // The command is reached at the end of the sample: feed the target's change over the sample forward
  // (the sampled law works on the rates relative to the target's, which ramp with it).
  const MotionState ahead = ctx.reference->at(ctx.t_s + T);
  const double dv_ref = (ahead.v_mps - target.v_mps) * std::max(0.0, std::cos(e.e_theta_rad));
  double domega_p = ahead.omega_radps - target.omega_radps;
  if (std::abs(target.v_mps) < gains_.v_rest_mps) {
    // Target at rest or turning in place: no landing curve. At rest, park on the target point (turn toward
    // it, or away from it to back up when it is behind; drive with the sampled law on the distance;
    // hysteresis between park_enter and park_leave), then take its heading.
    const double dx = target.pose.x_m - estimate.x_m, dy = target.pose.y_m - estimate.y_m;
    const double dist = std::hypot(dx, dy);
    const bool turning = std::abs(target.omega_radps) > 0.0;
    parking_ = !turning && dist > (parking_ ? gains_.park_leave_m : gains_.park_enter_m);
    // Not parking: drive only along the robot's own heading toward the point's foot on it (the distance then
    // never grows). e_x, along the target's heading, would push a robot that faces across it sideways, out of
    // the parking band and back in: a limit cycle at full omega (seen at the end of 5 of the 200 campaign paths).
    e_long = dx * std::cos(estimate.theta_rad) + dy * std::sin(estimate.theta_rad);
    if (!parking_) park_mode_ = ParkMode::kNone;
    if (parking_) {
      // Toward the target's point, or, while the robot is off the target's heading line by more than
      // park_enter (hysteresis down to park_leave), straight onto that line at the approach angle psi
      // (ParkMode::kShallow, heading fixed on entry), when that is the faster manoeuvre (choose_park).
      const double lateral = std::abs(e.e_y_m);
      const bool off_line = lateral > (park_mode_ != ParkMode::kNone ? gains_.park_leave_m : gains_.park_enter_m);
      if (!off_line)
        park_mode_ = ParkMode::kNone;
      else if (park_mode_ == ParkMode::kNone)
        choose_park(e, estimate.theta_rad, target.pose.theta_rad, l);
      omega_p = domega_p = 0.0;
      if (park_mode_ == ParkMode::kShallow) {
        // Hold the approach heading; once within half the approach angle of it, drive the distance along the
        // robot's heading to the target's line, e_y / sin(theta - theta_t) (wherever it meets the line is as good).
        const double to_heading = wrap_angle(park_heading_rad_ - estimate.theta_rad);
        const double across = std::sin(estimate.theta_rad - target.pose.theta_rad);
        theta_p = estimate.theta_rad + to_heading;
        e_long = std::abs(to_heading) < 0.5 * park_psi_rad_ && std::abs(across) > 0.5 * std::sin(park_psi_rad_)
                     ? e.e_y_m / across
                     : 0.0;
      } else {
        // Robot -> the target's point: (e_x, e_y) in the target's frame, rotated into the world frame.
        const double c = std::cos(target.pose.theta_rad), sn = std::sin(target.pose.theta_rad);
        const double ax = c * e.e_x_m - sn * e.e_y_m, ay = sn * e.e_x_m + c * e.e_y_m;
        const Facing f = facing(ax, ay, estimate.theta_rad);
        theta_p = estimate.theta_rad + f.bearing_rad;
        e_long = std::abs(f.bearing_rad) < gains_.park_drive_bearing_rad
                     ? f.direction * std::hypot(ax, ay) * std::cos(f.bearing_rad)
                     : 0.0;
      }
    }
  } else {
    parking_ = false;
    park_mode_ = ParkMode::kNone;
    // The bounds (10) at the faster of the target and the robot (which may be catching up).
    const double v = std::max({std::abs(target.v_mps), std::abs(prev.v_mps), gains_.v_floor_mps});
    const double bound = landing_curve_bound(v, l);
    const double sg = e.e_y_m >= 0.0 ? 1.0 : -1.0;
    // The cubic the robot is already on (through its position with its heading), kept within the band.
    const double toward = -sg * e.e_theta_rad;  // robot heading toward the target line, > 0
    double cx = gains_.cx_fraction * bound;
    if (toward > 0.0 && toward < 0.5 * M_PI && e.e_y_m != 0.0) {
      const double t = std::tan(toward);
      cx = std::clamp(t * t * t / (27.0 * e.e_y_m * e.e_y_m), gains_.cx_min_fraction * bound, cx);
    }
    const LandingCurve c = landing_curve(e.e_y_m, cx, gains_.landing_layer_m);
    theta_p += sg * c.heading_offset_rad;
    // omega_p: d theta_p / dt = (d offset / d|e_y|) d e_y/dt, d e_y/dt = v sin(e_theta) - omega_t e_x; for a
    // robot riding the curve this is -sgn(e_y) v kappa_L (zero at landing); bounded by omega_max.
    const double ey_rate = prev.v_mps * std::sin(e.e_theta_rad) - target.omega_radps * e.e_x_m;
    omega_p += std::clamp(c.dheading_per_m * ey_rate, -l.omega_max_radps, l.omega_max_radps);
  }
  // Heading error to the landing heading, in the estimate's unwrapped frame.
  const double dtheta = wrap_angle(theta_p - estimate.theta_rad);
  const double tau = gains_.settle_samples * T;
  // The sampled laws plan their braking on the rates relative to the target's, whose own change over the
  // sample (fed forward above) uses part of the acceleration bound: plan with what is left, or the sum is
  // clipped to the bound and the robot brakes too late (case 592 of the 1000-case campaign: the target's
  // alpha_t = alpha_max / 2 through a lane change; 415 of 848 commands clipped by the alpha bound, an
  // oscillation that grew until it diverged). The reference is planned under a fraction of the limits, so
  // the margin is normally at least half; the floor only keeps the law defined for a reference at the limits.
  const double alpha_left =
      std::max(l.alpha_max_radps2 - std::abs(domega_p) / T, kMinAccelerationLeft * l.alpha_max_radps2);
  const double a_left = std::max(l.a_max_mps2 - std::abs(dv_ref) / T, kMinAccelerationLeft * l.a_max_mps2);
  const double omega = omega_p + domega_p + sampled_bang_bang(dtheta, prev.omega_radps - omega_p, alpha_left, T, tau);
  const double v = v_ref + dv_ref + sampled_bang_bang(e_long, prev.v_mps - v_ref, a_left, T, tau);
  return shape_command({v, omega}, prev, l, T);
}

}  // namespace huygens
