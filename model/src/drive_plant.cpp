#include "huygens/model/drive_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "huygens/model/unicycle_interval.hpp"

namespace huygens {
namespace {

constexpr double kGravity_mps2 = 9.81;
/// omega_c = 2 pi rate / kBandwidthDivisor: a tenth of the Nyquist rate pi rate (header).
constexpr double kBandwidthDivisor = 20.0;
/// A command is due at a tick when its due time is within this fraction of a tick after the tick's start.
constexpr double kDueSlackTicks = 1e-6;

bool finite_above(double x, double floor) { return std::isfinite(x) && x > floor; }

/// The contact speed c after h when it follows target r w within the traction limit (|c'| <= mu g).
double contact_after(double c, double target, double mu, double h) {
  if (!std::isfinite(mu)) return target;
  const double step = mu * kGravity_mps2 * h;
  return c + std::clamp(target - c, -step, step);
}

}  // namespace

const char* to_string(PlantModel model) { return model == PlantModel::kDynamics ? "dynamics" : "kinematic"; }

bool parse_plant_model(const std::string& text, PlantModel* out) {
  if (text == "kinematic") return *out = PlantModel::kKinematic, true;
  if (text == "dynamics") return *out = PlantModel::kDynamics, true;
  return false;
}

bool PlantImperfections::none() const {
  return radius_error_left == 0.0 && radius_error_right == 0.0 && track_width_error == 0.0 && latency_s == 0.0 &&
         !std::isfinite(traction_mu) && input_noise_std == 0.0;
}

bool PlantOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  const PlantImperfections& e = imperfections;
  std::string why;
  if (!encoder.IsValid(&why))
    os << "encoder: " << why;
  else if (!finite_above(servo.rate_hz, 0.0))
    os << "servo.rate " << servo.rate_hz << " Hz must be positive";
  else if (!std::isnan(servo.kp) && !(std::isfinite(servo.kp) && servo.kp >= 0.0))
    os << "servo.kp " << servo.kp << " must be finite and >= 0";
  else if (!std::isnan(servo.ki) && !(std::isfinite(servo.ki) && servo.ki >= 0.0))
    os << "servo.ki " << servo.ki << " must be finite and >= 0";
  else if (!finite_above(servo.command_period_s, 0.0))
    os << "servo.command_period " << servo.command_period_s << " s must be positive";
  else if (!finite_above(e.radius_error_left, -1.0))
    os << "radius_error.left " << e.radius_error_left << " must be finite and > -1";
  else if (!finite_above(e.radius_error_right, -1.0))
    os << "radius_error.right " << e.radius_error_right << " must be finite and > -1";
  else if (!finite_above(e.track_width_error, -1.0))
    os << "track_width_error " << e.track_width_error << " must be finite and > -1";
  else if (!(std::isfinite(e.latency_s) && e.latency_s >= 0.0))
    os << "latency " << e.latency_s << " s must be finite and >= 0";
  else if (!(e.traction_mu > 0.0))
    os << "traction_mu " << e.traction_mu << " must be positive";
  else if (!(std::isfinite(e.input_noise_std) && e.input_noise_std >= 0.0))
    os << "input_noise_std " << e.input_noise_std << " must be finite and >= 0";
  else if (model == PlantModel::kKinematic && !e.none())
    os << "imperfections need plant model dynamics (the kinematic plant is the ideal reference)";
  else if (model == PlantModel::kDynamics && !is_valid(dynamics, &why))
    os << "dynamics: " << why;
  else
    return true;
  if (error) *error = os.str();
  return false;
}

DrivePlant::DrivePlant(const PlantOptions& options, const DiffDriveGeometry& nominal, const Limits& limits)
    : o_(options), nominal_(nominal), true_(nominal), limits_(limits), encoder_(options.encoder) {
  const PlantImperfections& e = o_.imperfections;
  true_.track_width_m = nominal.track_width_m * (1.0 + e.track_width_error);
  // The model's geometry (unicycle, voltage) is the true one; the radius is the mean of the two true radii.
  DiffDriveGeometry model_geometry = true_;
  model_geometry.wheel_radius_m = nominal.wheel_radius_m * (1.0 + 0.5 * (e.radius_error_left + e.radius_error_right));
  use_geometry(model_geometry, &o_.dynamics);
  panels_ = choose_panels(o_.servo.command_period_s, limits, tol::kPoseQuadrature_m);
  if (o_.model == PlantModel::kDynamics) {
    limit_ = huygens::input_limit(o_.dynamics);
    const double omega_c = 2.0 * M_PI * o_.servo.rate_hz / kBandwidthDivisor;
    const double zero[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i) {  // H = 1 / B_ii, b = -H dA_i/dw_i between w_i = 1 and 2 rad/s (header)
      double w1[2] = {1.0, 1.0}, w2[2] = {1.0, 1.0}, unit[2] = {0.0, 0.0}, a1[2], a2[2], au[2];
      w2[i] = 2.0;
      unit[i] = 1.0;
      plant_accelerations(o_.dynamics, w1, zero, 0.0, a1);
      plant_accelerations(o_.dynamics, w2, zero, 0.0, a2);
      plant_accelerations(o_.dynamics, w1, unit, 0.0, au);
      const double H = 1.0 / (au[i] - a1[i]), b = -H * (a2[i] - a1[i]);
      kp_[i] = std::isnan(o_.servo.kp) ? std::max(0.0, 2.0 * H * omega_c - b) : o_.servo.kp;
      ki_[i] = std::isnan(o_.servo.ki) ? H * omega_c * omega_c : o_.servo.ki;
    }
  }
  reset({});
}

void DrivePlant::reset(const Pose2& start) {
  x_ = DriveState{};
  x_.pose = start;
  target_ = issued_ = setpoint_ = Twist{};
  sp_a_ = sp_alpha_ = 0.0;
  queue_.clear();
  encoder_ = Encoder(o_.encoder);
  rng_.seed(o_.imperfections.seed);
  noise_.reset();
  stats_ = ServoStats{};
}

void DrivePlant::command(const Twist& twist, double t_s) {
  issued_ = twist;
  if (o_.model == PlantModel::kKinematic) {
    target_ = twist;
    return;
  }
  queue_.push_back({t_s + o_.imperfections.latency_s, twist});
}

Twist DrivePlant::commanded() const {
  return o_.model == PlantModel::kKinematic ? Twist{x_.v_mps, x_.omega_radps} : issued_;
}

WheelAngles DrivePlant::read_encoders() {
  WheelAngles r;
  r.left_rad = encoder_.read(x_.phi_rad[0]);
  r.right_rad = encoder_.read(x_.phi_rad[1]);
  return r;
}

void DrivePlant::advance(double dt_s) {
  if (o_.model == PlantModel::kKinematic) return advance_kinematic(dt_s);
  const double v0 = x_.v_mps, w0 = x_.omega_radps;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s * o_.servo.rate_hz - tol::kSampleCountEps)));
  const double h = dt_s / n;
  for (int k = 0; k < n; ++k) servo_tick(h);
  x_.a_mps2 = (x_.v_mps - v0) / dt_s;
  x_.alpha_radps2 = (x_.omega_radps - w0) / dt_s;
}

void DrivePlant::advance_kinematic(double dt) {
  // Linear ramps (constant a, alpha) within the limits; the pose by the unicycle interval integration.
  const Limits& l = limits_;
  const double a = std::clamp((target_.v_mps - x_.v_mps) / dt, -l.a_max_mps2, l.a_max_mps2);
  const double alpha = std::clamp((target_.omega_radps - x_.omega_radps) / dt, -l.alpha_max_radps2, l.alpha_max_radps2);
  double dx = 0.0, dy = 0.0;
  Pose2& p = x_.pose;
  unicycle_displacement({x_.v_mps, a, p.theta_rad, x_.omega_radps, alpha}, dt, panels_, &dx, &dy);
  const double ds = x_.v_mps * dt + 0.5 * a * dt * dt, dth = x_.omega_radps * dt + 0.5 * alpha * dt * dt;
  p = {p.x_m + dx, p.y_m + dy, p.theta_rad + dth};
  x_.phi_rad[0] += (ds - 0.5 * true_.track_width_m * dth) / true_.wheel_radius_m;
  x_.phi_rad[1] += (ds + 0.5 * true_.track_width_m * dth) / true_.wheel_radius_m;
  x_.v_mps += a * dt;
  x_.omega_radps += alpha * dt;
  x_.a_mps2 = a;
  x_.alpha_radps2 = alpha;
  x_.t_s += dt;
  const WheelSpeeds w = to_wheel_speeds(true_, {x_.v_mps, x_.omega_radps});
  x_.w_radps[0] = w.left_radps;
  x_.w_radps[1] = w.right_radps;
  x_.contact_mps[0] = true_.wheel_radius_m * w.left_radps;
  x_.contact_mps[1] = true_.wheel_radius_m * w.right_radps;
}

void DrivePlant::feedforward(const double* w_ref, const double* dw_ref, double* u) const {
  // The model is affine in u: w' = A(w) + B u; u_ff = B^-1 (w*' - A(w*)).
  const double zero[2] = {0.0, 0.0}, e0[2] = {1.0, 0.0}, e1[2] = {0.0, 1.0};
  double a[2], b0[2], b1[2];
  plant_accelerations(o_.dynamics, w_ref, zero, 0.0, a);
  plant_accelerations(o_.dynamics, w_ref, e0, 0.0, b0);
  plant_accelerations(o_.dynamics, w_ref, e1, 0.0, b1);
  const double B00 = b0[0] - a[0], B10 = b0[1] - a[1], B01 = b1[0] - a[0], B11 = b1[1] - a[1];
  const double r0 = dw_ref[0] - a[0], r1 = dw_ref[1] - a[1], det = B00 * B11 - B01 * B10;
  u[0] = (B11 * r0 - B01 * r1) / det;
  u[1] = (B00 * r1 - B10 * r0) / det;
}

void DrivePlant::servo_tick(double h) {
  const double slack = kDueSlackTicks * h;
  while (!queue_.empty() && queue_.front().t_s <= x_.t_s + slack) {  // a command falls due: a new ramp
    target_ = queue_.front().twist;
    queue_.pop_front();
    const double T = o_.servo.command_period_s;
    sp_a_ = std::clamp((target_.v_mps - setpoint_.v_mps) / T, -limits_.a_max_mps2, limits_.a_max_mps2);
    sp_alpha_ = std::clamp((target_.omega_radps - setpoint_.omega_radps) / T, -limits_.alpha_max_radps2,
                           limits_.alpha_max_radps2);
  }
  // The set-point twist over the tick: the ramp, stopping at the command.
  const auto ramp = [h](double x, double rate, double to) {
    const double next = x + rate * h;
    return rate > 0.0 ? std::min(next, to) : rate < 0.0 ? std::max(next, to) : x;
  };
  const Twist sp0 = setpoint_;
  setpoint_ = {ramp(sp0.v_mps, sp_a_, target_.v_mps), ramp(sp0.omega_radps, sp_alpha_, target_.omega_radps)};
  const WheelSpeeds s0 = to_wheel_speeds(nominal_, sp0), s1 = to_wheel_speeds(nominal_, setpoint_);
  const double w_start[2] = {s0.left_radps, s0.right_radps}, w_end[2] = {s1.left_radps, s1.right_radps};
  const double w_mid[2] = {0.5 * (w_start[0] + w_end[0]), 0.5 * (w_start[1] + w_end[1])};
  const double dw[2] = {(w_end[0] - w_start[0]) / h, (w_end[1] - w_start[1]) / h};
  double u[2];
  feedforward(w_mid, dw, u);
  bool saturated = false;
  for (int i = 0; i < 2; ++i) {
    const double e = w_start[i] - x_.w_radps[i];
    stats_.max_speed_error_radps = std::max(stats_.max_speed_error_radps, std::abs(e));
    const double integrated = x_.integrator[i] + ki_[i] * e * h;
    const double raw = u[i] + kp_[i] * e + integrated;
    if (std::abs(raw) >= limit_) {
      saturated = true;  // conditional anti-windup: the integrator is held
    } else {
      x_.integrator[i] = integrated;
    }
    double applied = std::clamp(raw, -limit_, limit_);
    if (o_.imperfections.input_noise_std > 0.0)
      applied = std::clamp(applied + o_.imperfections.input_noise_std * noise_(rng_), -limit_, limit_);
    x_.input[i] = applied;
    stats_.peak_input = std::max(stats_.peak_input, std::abs(applied));
  }
  ++stats_.ticks;
  if (saturated) ++stats_.saturated_ticks;

  PlantState wheels = {x_.phi_rad[0], x_.phi_rad[1], x_.w_radps[0], x_.w_radps[1]};
  PlantSimOptions sim;
  sim.max_step_s = h;
  step_plant(o_.dynamics, &wheels, {x_.input[0], x_.input[1]}, h, sim);
  const double r[2] = {nominal_.wheel_radius_m * (1.0 + o_.imperfections.radius_error_left),
                       nominal_.wheel_radius_m * (1.0 + o_.imperfections.radius_error_right)};
  const double c0[2] = {x_.contact_mps[0], x_.contact_mps[1]};
  for (int i = 0; i < 2; ++i) {
    x_.phi_rad[i] = wheels[i];
    x_.w_radps[i] = wheels[2 + i];
    x_.contact_mps[i] = contact_after(c0[i], r[i] * x_.w_radps[i], o_.imperfections.traction_mu, h);
  }
  const double b = true_.track_width_m;
  const double v0 = 0.5 * (c0[0] + c0[1]), om0 = (c0[1] - c0[0]) / b;
  const double v1 = 0.5 * (x_.contact_mps[0] + x_.contact_mps[1]), om1 = (x_.contact_mps[1] - x_.contact_mps[0]) / b;
  double dx = 0.0, dy = 0.0;
  Pose2& p = x_.pose;
  unicycle_displacement({v0, (v1 - v0) / h, p.theta_rad, om0, (om1 - om0) / h}, h, 1, &dx, &dy);
  p = {p.x_m + dx, p.y_m + dy, p.theta_rad + 0.5 * (om0 + om1) * h};
  x_.v_mps = v1;
  x_.omega_radps = om1;
  x_.t_s += h;
}

}  // namespace huygens
