#pragma once
// The robot a tracker drives (issue 18): one object with an explicit state, stepped by the closed loops of tracking/
// (simulator.hpp), and meant to be stepped in real time by a robot node (cmd_vel -> command(); a timer ->
// advance(dt); odometry from read_encoders(), joint states from state()) and by a Python binding.
//
// Two models behind one interface (PlantModel):
//  * kinematic: the ideal reference. Over each advance(dt) v and omega ramp linearly from their values to the
//    command (constant a = clamp((v_cmd - v)/dt, +-a_max), alpha likewise), the pose by the unicycle interval
//    integration (unicycle_interval.hpp) with the fewest panels whose proven bound is <= tol::kPoseQuadrature_m.
//    This is the drive that the controllers' design assumes; it takes no imperfections.
//  * dynamics: the robot's RobotDynamics (plant.hpp; the robot.yaml that `identify` writes) driven as a real drive
//    is. A command (v, omega) issued at t becomes due at t + latency_s (a transport delay: a queue). From then the
//    set-point twist ramps toward it as the kinematic plant would over command_period_s (the same clamped ramp), and
//    the nominal geometry maps it to wheel-speed set-points w* and their rates w*'. A wheel-speed servo at rate_hz
//    computes each wheel's input (N m, or V for the voltage model) every servo tick h = 1 / rate_hz:
//        u = u_ff + Kp e + I,  e = w* - w,  I += Ki e h   (I held while u saturates: conditional anti-windup),
//    where u_ff inverts the model: the model is affine in u, w' = A(w) + B u (every model of plant.hpp), so
//        u_ff = B^-1 (w*' - A(w*))      (voltage model: V = kS sgn v + kV v + kA a per side, volts.hpp's equation),
//    saturated at the model's input limit (input_limit(): battery voltage or torque limit), plus seeded Gaussian
//    process noise (input_noise_std, clamped to the limit again). The wheels integrate by step_plant (RK4) over the
//    tick with u held. The servo measures the wheel speed directly (a motor-side sensor), not by differencing the
//    odometry encoders.
//
// Servo defaults, derived from the model (the rule; docs/tracking.md): per wheel the linearised wheel-speed plant is
// H w' + b w = u with H = 1/B_ii and b = -H dA_i/dw_i (finite difference between w = 1 and 2 rad/s, so Coulomb
// friction cancels). The PI places both closed-loop poles at -omega_c (critically damped):
//        Kp = 2 H omega_c - b (at least 0),   Ki = H omega_c^2,   omega_c = 2 pi rate_hz / 20,
// a bandwidth a tenth of the servo's Nyquist rate (pi rate_hz), so the sampled PI behaves as the continuous one
// (omega_c h = 0.31), and far above the tracker's 50 Hz. rate_hz defaults to 1 kHz; kp / ki given override both wheels.
//
// Imperfections (PlantImperfections, all off by default; dynamics only):
//  * calibration: the true wheel radii are nominal (1 + radius_error_*) and the true track width nominal
//    (1 + track_width_error); the servo's set-point mapping, the odometry and the controllers use the nominal ones;
//  * latency_s: the transport delay of each command;
//  * traction_mu: each wheel's contact moves at r_i w_i while |d(contact speed)/dt| <= mu g (g = 9.81 m/s^2, the
//    traction limit mu N per wheel with N its share of the weight: the contact's acceleration mu N / (N / g));
//    beyond it the wheel slips and the contact accelerates at mu g toward r_i w_i. The wheel's own dynamics are kept
//    (the model's reflected body inertia included): a simplification; the encoders see the wheel, not the ground;
//  * input_noise_std: the process noise on each drive input above [the input unit], seeded by `seed`;
//  * encoder quantisation and noise: the EncoderSpec (model/encoder.hpp).
//
// The body moves by the contacts' speeds: v = (c_R + c_L)/2, omega = (c_R - c_L)/b_true, the pose over each tick by
// the unicycle interval integration with v and omega linear over the tick (one panel).
//
// Reproducible: the same options, start and command sequence give the same states bit for bit (the encoder's and the
// process noise's generators are seeded; reset() reseeds them).
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <string>

#include "huygens/model/diff_drive.hpp"
#include "huygens/model/encoder.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/plant.hpp"
#include "huygens/model/pose.hpp"

namespace huygens {

enum class PlantModel { kKinematic, kDynamics };
/// "kinematic", "dynamics" (tracking.plant.model).
const char* to_string(PlantModel model);
bool parse_plant_model(const std::string& text, PlantModel* out);

struct ServoOptions {
  double rate_hz = 1000.0;                               ///< servo rate, > 0 [Hz]
  double kp = std::numeric_limits<double>::quiet_NaN();  ///< [input unit s/rad]; NaN: derived (header)
  double ki = std::numeric_limits<double>::quiet_NaN();  ///< [input unit /rad]; NaN: derived (header)
  /// The set-point twist ramps to each command over this time [s], > 0 (the loop sets its sample time).
  double command_period_s = 0.02;
};

struct PlantImperfections {
  double radius_error_left = 0.0;   ///< true radius = nominal (1 + this), > -1 (relative)
  double radius_error_right = 0.0;  ///< same, right wheel
  double track_width_error = 0.0;   ///< true track width = nominal (1 + this), > -1 (relative)
  double latency_s = 0.0;           ///< transport delay of each command, >= 0 [s]
  double traction_mu = std::numeric_limits<double>::infinity();  ///< friction coefficient, > 0; infinity: no slip
  double input_noise_std = 0.0;  ///< process noise on each drive input, >= 0 [N m, or V for the voltage model]
  std::uint64_t seed = 1;        ///< seed of the process noise

  /// True when every imperfection is off.
  bool none() const;
};

struct PlantOptions {
  PlantModel model = PlantModel::kKinematic;
  RobotDynamics dynamics;  ///< model == kDynamics: the plant (geometry set from the true geometry by the plant)
  ServoOptions servo;
  PlantImperfections imperfections;
  EncoderSpec encoder;  ///< the odometry encoders

  /// Names the first bad value ("servo.rate_hz 0 Hz must be positive"); imperfections need model dynamics.
  bool IsValid(std::string* error) const;
};

/// Wheel angles, left and right [rad].
struct WheelAngles {
  double left_rad = 0.0;
  double right_rad = 0.0;
};

/// The plant's true state.
struct DriveState {
  Pose2 pose;
  double v_mps = 0.0, omega_radps = 0.0;    ///< body twist (of the contacts)
  double a_mps2 = 0.0, alpha_radps2 = 0.0;  ///< mean over the last advance()
  double phi_rad[2] = {0.0, 0.0};           ///< wheel angles, left, right
  double w_radps[2] = {0.0, 0.0};           ///< wheel speeds
  double contact_mps[2] = {0.0, 0.0};       ///< contact speeds (r_i w_i without slip)
  double input[2] = {0.0, 0.0};             ///< drive efforts of the last servo tick [N m or V]
  double integrator[2] = {0.0, 0.0};        ///< servo integrators I [input unit]
  double t_s = 0.0;                         ///< plant time
};

/// What the servo did since reset() (dynamics; all 0 for the kinematic plant).
struct ServoStats {
  long long ticks = 0;
  long long saturated_ticks = 0;       ///< ticks where a wheel's input |u| reached the limit (either wheel)
  double peak_input = 0.0;             ///< largest |u| applied [N m or V]
  double max_speed_error_radps = 0.0;  ///< largest |w* - w| at a tick
  double saturated_fraction() const {
    return ticks > 0 ? static_cast<double>(saturated_ticks) / static_cast<double>(ticks) : 0.0;
  }
};

class DrivePlant {
 public:
  /// `options` must be valid (IsValid); `nominal` is what odometry and controllers believe, `limits` the drives'.
  DrivePlant(const PlantOptions& options, const DiffDriveGeometry& nominal, const Limits& limits);

  /// At rest at `start`, wheel angles 0, the queue empty, integrators 0, t = 0; the generators reseeded.
  void reset(const Pose2& start);
  /// The twist commanded at plant time t_s (due at t_s + latency_s).
  void command(const Twist& twist, double t_s);
  /// Moves the plant over dt_s > 0.
  void advance(double dt_s);

  /// The encoder readings of the wheel angles now (left, then right, from one generator).
  WheelAngles read_encoders();
  const DriveState& state() const { return x_; }
  /// What the controller may take as the drives' twist: kinematic, the twist reached (they follow exactly);
  /// dynamics, the last command issued (the drive's true twist is not known to it).
  Twist commanded() const;
  const ServoStats& servo_stats() const { return stats_; }
  /// The servo gains in use, per wheel (derived or given).
  double kp(int wheel) const { return kp_[wheel]; }
  double ki(int wheel) const { return ki_[wheel]; }
  double input_limit() const { return limit_; }
  const DiffDriveGeometry& true_geometry() const { return true_; }
  const PlantOptions& options() const { return o_; }

 private:
  void advance_kinematic(double dt_s);
  void servo_tick(double h_s);
  void feedforward(const double* w_ref, const double* dw_ref, double* u) const;

  struct Due {
    double t_s;
    Twist twist;
  };
  PlantOptions o_;
  DiffDriveGeometry nominal_, true_;
  Limits limits_;
  int panels_ = 1;
  double limit_ = std::numeric_limits<double>::infinity();
  double kp_[2] = {0.0, 0.0}, ki_[2] = {0.0, 0.0};
  DriveState x_;
  Twist target_;    ///< the command in effect (kinematic: the last one)
  Twist issued_;    ///< the last command issued
  Twist setpoint_;  ///< the set-point twist now (dynamics)
  double sp_a_ = 0.0, sp_alpha_ = 0.0;
  std::deque<Due> queue_;
  Encoder encoder_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  ServoStats stats_;
};

}  // namespace huygens
