#pragma once
// Method A of the planned-trajectories paper: time-optimal bang-bang tracking with a cubic landing curve
// (after Koh & Cho 1994; the structure of the laws is restated in ../shared/papers/README.md section 1).
//
// Linear channel: v_s = v_t + sgn(e_x) sqrt(2 a_max |e_x|), the time-optimal law on the tangential error.
// Rotational channel: the robot steers onto the cubic y_L = C_x x_L^3 (target frame) that passes through it
// and touches the target's tangent line with matching position, heading and curvature. Its heading at the
// robot is theta_p = phi_t + sgn(e_y) atan(3 C_x (|e_y|/C_x)^(2/3)); the time-optimal law under alpha_max
// drives theta_p - phi to zero: omega_s = omega_p + sgn(theta_p - phi) sqrt(2 alpha_max |theta_p - phi|).
// The stability bounds (10) cap C_x:
//   |C_x| <= beta (omega_max / v)^2, beta = 18 * 5^(-5/2),   |C_x| <= alpha_max / (6 v^2).
//
// Design decisions (the paper only outlines the method; each is tested in tests/tracking/test_bang_bang.cpp):
//  * Sampled laws. In discrete time the square-root law has infinite gain at zero error and chatters. Both
//    channels use `sampled_bang_bang` instead: the drives ramp the rate linearly over a sample, so the
//    largest rate command r' after which full braking still stops at or before zero error satisfies
//    r'^2/(2A) + r' T/2 <= e - T (r + r')/2; it equals the continuous law away from zero and becomes a
//    deadbeat-like geometric approach near it: no overshoot, and the commanded acceleration keeps its sign.
//  * Which cubic. The landing point is not fixed: each sample the curve is the one through the robot's
//    position *and heading* (C = tan^3(psi) / (27 e_y^2), psi the robot's heading toward the line),
//    clamped to [cx_min_fraction, cx_fraction] times the largest C the bounds (10) allow. Inside the band
//    theta_p equals the robot's heading and the robot rides its own cubic to a tangential landing; outside
//    it, the time-optimal heading law turns it onto the nearest admissible curve. A fixed C (the first
//    reading of the outline) makes the robot chase a landing heading that moves faster than alpha_max lets
//    it turn, and it overshoots into a limit cycle (seen in simulation, 2-5 cm on a 5 cm offset).
//  * omega_p = d theta_p / dt = omega_t + (d offset / d|e_y|) d e_y/dt with d e_y/dt = v sin(e_theta) -
//    omega_t e_x. For a robot riding the curve it equals omega_t - sgn(e_y) v kappa_L (kappa_L the cubic's
//    curvature there, zero at landing); off the curve it is the true rate of the landing heading.
//  * Landing without chattering. Two infinite gains at zero error remain in discrete time: the square
//    root of the bang-bang laws, and the cubic's offset (proportional to |e_y|^(2/3)). The sampled law caps
//    the rate near zero by |e|/(settle_samples T) (otherwise it is deadbeat, and deadbeat corrections flip
//    the acceleration's sign every sample), and within landing_layer_m of the line the offset is replaced
//    by its chord (linear in e_y). Both change the law only within a few samples / millimetres of landing.
//  * How far below the bounds. The bounds (10) keep a robot that already rides the curve within omega_max
//    and alpha_max; a robot that must first turn onto it also needs alpha margin to catch the landing
//    heading, which moves. On a 5 cm lateral offset at the paper's numbers (tests and docs/tracking.md):
//    C_x up to 20 % of the bound lands in about 4 s without overshoot and stays within 10 um; 30 % lands,
//    then drifts by millimetres; 50 % and more overshoot into a limit cycle of 1-3 cm. The default band is
//    [5 %, 20 %] of the bound.
//  * Sensor resolution. The near-zero gain 1/(settle_samples T) turns every jump of the odometry pose into a
//    kick of the command: with 4096-count encoders the heading estimate jitters by a count of wheel
//    difference (R 2 pi / (4096 l_A), 0.19 mrad on the paper's robot) every sample, and the command's
//    acceleration alternated sign at the sample rate (78,168 alternations on the 200 campaign paths). The
//    laws are therefore meant to see a BandedPose (since issue 18 the loop's estimator, `tracking.estimator:
//    banded`, open to every controller; with `odometry` the laws see the odometry): the robot's own motion (which the
//    drives follow exactly), kept within the bands the encoders guarantee around the odometry (TrackingContext; derived
//    in simulator.hpp) and projected onto them when it leaves them. With the motion exact it never leaves them, so the
//    law sees what ideal encoders would show; with slip it stays within the sensor's resolution of the odometry.
//  * Feedforward over the sample. The command is reached at the end of the sample, so the target's change
//    over the sample (its v and omega at t + T minus at t) is fed forward; the sampled law works on the
//    rates relative to the target's. Without it the robot reacts one sample late at each corner of the
//    target's omega profile (a +,-,+ of the acceleration there). The sampled laws then plan their braking
//    with the acceleration the target's change leaves (a_max - |dv_t|/T, alpha_max - |domega_t|/T): planned
//    with the whole bound, the sum was clipped by it wherever the target accelerates (clothoids, lane
//    changes), the robot braked late, and on case 592 of the 1000-case campaign the overshoots grew until
//    the run diverged.
//  * The bounds (10) divide by the target speed. With v = max(|v_t|, v_floor) the curve is defined whenever
//    the target moves; while the target is at rest or turns in place (|v_t| < v_rest) the landing curve is
//    undefined. A differential drive can still reach the target's point: it parks (turns toward the point,
//    drives to it with the sampled law on the distance, within park_enter / park_leave), then takes the
//    target's heading (theta_p = phi_t, omega_p = omega_t) with the same sampled laws. While the target rests
//    the linear law drives along the robot's own heading toward the foot of the target's point on it (the
//    distance never grows); e_x, along the target's heading, pushed a robot that faced across it out of the
//    parking band and back in, a limit cycle seen on 5 of the 200 campaign paths. Parking a robot that is
//    off the target's heading line by more than park_enter chooses, by rest-to-rest time estimates under the
//    limits, between turning toward the point (two turns of up to pi/2) and a shallow approach: drive straight
//    onto the line at angle psi = sqrt(|e_y| alpha_max / a_max) (the least time for two turns of psi and two
//    drives of |e_y| / psi; steeper where the drive would exceed park_reach), then park along it. Where
//    turning is slow and driving fast (case 207: omega_max 0.31 rad/s) the direct way took 11 s of turning.
#include <string>

#include "huygens/tracking/controller.hpp"

namespace huygens {

struct BangBangGains {
  double cx_fraction = 0.2;        ///< largest C_x, as a fraction of the largest value the bounds (10) allow, in (0, 1]
  double cx_min_fraction = 0.05;   ///< smallest C_x (the slowest landing accepted), same units, <= cx_fraction
  double v_floor_mps = 0.02;       ///< speed used in the bounds (10) when the target is slower
  double v_rest_mps = 1e-6;        ///< target slower than this: at rest or turning in place
  double landing_layer_m = 0.005;  ///< within this lateral error the cubic's offset is linearised
  double settle_samples = 3.0;     ///< near zero error the sampled laws approach with time constant settle_samples T
  double park_enter_m = 0.004;     ///< target at rest: park on its point when farther than this ...
  double park_leave_m = 0.002;     ///< ... until nearer than this (hysteresis)
  double park_drive_bearing_rad = 0.1;  ///< while parking, drive only when the point is within this bearing
  double park_reach_m =
      0.3;  ///< parking off the target's heading line: the approach meets it at most this far from the robot's foot

  bool IsValid(std::string* error) const;
};

/// The rate command r' (at the end of the next sample) that drives a double integrator's error e to zero in
/// minimum time without overshoot: de/dt = -r, |dr/dt| <= A, r ramps linearly from r to r' over T.
/// `tau` > 0 caps the rate by |e - T r/2| / tau near zero (a first-order approach instead of deadbeat).
double sampled_bang_bang(double e, double r, double A, double T, double tau = 0.0);

/// Largest C_x the stability bounds (10) allow at speed v: min(beta (omega_max/v)^2, alpha_max / (6 v^2)).
double landing_curve_bound(double v, const Limits& limits);

/// The landing curve's heading offset atan(3 C (|e_y|/C)^(2/3)) and its curvature at the robot.
struct LandingCurve {
  double heading_offset_rad = 0.0;  ///< unsigned
  double curvature_per_m = 0.0;     ///< unsigned
  double dheading_per_m = 0.0;      ///< d heading_offset / d|e_y|
};
/// Within `layer_m` of the line the offset is replaced by its chord k |e_y| (k = offset(layer)/layer).
LandingCurve landing_curve(double e_y, double cx, double layer_m = 0.0);

/// The pose the laws use: the robot's own motion, kept within the band the sensor guarantees around the
/// measurement. Each sample the prediction advances along the drives' motion (v and omega ramp linearly
/// between consecutive commands, which the drives follow exactly, controller.hpp; 3-point Gauss-Legendre
/// along the ramp); while it lies within the bands around the measured pose it is kept, otherwise it is
/// projected onto them (heading: an interval; position: a disc). While the true pose lies in the bands, a
/// projection never moves the estimate away from it: the error never grows and the sum of all corrections is
/// at most the first error; and the estimate never leaves the bands around the measurement, whatever the
/// motion does (slip, an unmodelled disturbance, odometry drift). Bands of 0 (exact or unknown sensor): the
/// measurement itself.
class BandedPose {
 public:
  void reset() { started_ = false; }
  /// measured: the odometry pose (heading unwrapped); now: the robot's twist now; returns the estimate.
  const Pose2& update(const Pose2& measured, const Twist& now, double dt_s, double heading_band_rad,
                      double position_band_m);

 private:
  bool started_ = false;
  Pose2 pose_;
  Twist twist_;
};

/// Which way a robot at heading `heading_rad` faces the vector (dx, dy) with the least turn: bearing in
/// [-pi/2, pi/2] and direction +1 (drive forward) or -1 (back up).
struct Facing {
  double bearing_rad = 0.0;
  double direction = 1.0;
};
Facing facing(double dx, double dy, double heading_rad);

class BangBangTracker final : public KinematicController {
 public:
  explicit BangBangTracker(const BangBangGains& gains = {}) : gains_(gains) {}
  std::string name() const override { return "bang_bang"; }
  void reset() override {
    parking_ = false;
    park_mode_ = ParkMode::kNone;
  }
  Twist step(const TrackingContext& ctx) override;

 private:
  BangBangGains gains_;
  bool parking_ = false;
  /// Parking off the target's heading line: toward the point itself, or the shallow approach to Q.
  enum class ParkMode { kNone, kDirect, kShallow };
  ParkMode park_mode_ = ParkMode::kNone;
  double park_heading_rad_ = 0.0, park_psi_rad_ = 0.0;  ///< kShallow: the approach heading, and its angle to the line
  void choose_park(const TrackingErrors& e, double heading_rad, double target_heading_rad, const Limits& limits);
};

}  // namespace huygens
