// The plant of model/drive_plant.hpp on its own: the servo's limit and saturation count, the latency queue, the
// calibration errors' closed-form drift, the traction limit and reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "huygens/model/drive_plant.hpp"

namespace huygens {
namespace {

const DiffDriveGeometry kNominal{0.0788, 0.6608};
const Limits kLimits{2.0, 4.0, 4.0, 8.0};

/// FRC 7028's published voltage model (examples/frc7028_robot.yaml cites it), a 12 V battery.
VoltageDynamics frc7028(double limit_V = 12.0) {
  VoltageDynamics d;
  d.left = d.right = {0.70888, 2.4834, 0.29679};
  d.voltage_limit_V = limit_V;
  return d;
}

PlantOptions dynamics_options(const VoltageDynamics& d) {
  PlantOptions o;
  o.model = PlantModel::kDynamics;
  o.dynamics = d;
  o.encoder.counts_per_rev = 0.0;  // exact angles
  return o;
}

/// Issues `twist` every period for `duration_s`.
void drive(DrivePlant& p, const Twist& twist, double duration_s, double period_s = 0.02) {
  const int n = static_cast<int>(std::lround(duration_s / period_s));
  for (int k = 0; k < n; ++k) {
    p.command(twist, p.state().t_s);
    p.advance(period_s);
  }
}

/// The end of an arc of length s and curvature kappa from the origin, heading 0.
Pose2 arc_end(double s, double kappa) {
  if (std::abs(kappa) < 1e-12) return {s, 0.0, 0.0};
  const double th = kappa * s;
  return {std::sin(th) / kappa, (1.0 - std::cos(th)) / kappa, th};
}

TEST(DrivePlant, OptionsNameTheBadValue) {
  PlantOptions o = dynamics_options(frc7028());
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.servo.rate_hz = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("servo.rate 0 Hz"), std::string::npos) << why;
  o = dynamics_options(frc7028());
  o.imperfections.latency_s = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("latency -0.1 s"), std::string::npos) << why;
  PlantOptions k;
  k.imperfections.radius_error_left = 0.01;
  EXPECT_FALSE(k.IsValid(&why));
  EXPECT_NE(why.find("need plant model dynamics"), std::string::npos) << why;
}

TEST(DrivePlant, DerivedServoGainsPlaceBothPolesAtTheStatedBandwidth) {
  const PlantOptions o = dynamics_options(frc7028());
  const DrivePlant p(o, kNominal, kLimits);
  const double omega_c = 2.0 * M_PI * 1000.0 / 20.0, H = 0.29679 * 0.0788, b = 2.4834 * 0.0788;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(p.kp(i), 2.0 * H * omega_c - b, 1e-9);
    EXPECT_NEAR(p.ki(i), H * omega_c * omega_c, 1e-6);
  }
}

TEST(DrivePlant, ServoFollowsTheRampedSetPointsAndNeverExceedsTheVoltageLimit) {
  // Unsaturated: a 0.5 m/s command on a 12 V battery needs kS + kV v = 1.95 V plus kA a = 0.74 V while ramping.
  DrivePlant easy(dynamics_options(frc7028()), kNominal, kLimits);
  drive(easy, {0.5, 0.0}, 1.0);
  EXPECT_EQ(easy.servo_stats().saturated_ticks, 0);
  EXPECT_NEAR(easy.state().v_mps, 0.5, 1e-6);
  EXPECT_LT(easy.servo_stats().max_speed_error_radps, 0.01);  // at the ramp's corners; 6.3 rad/s at 0.5 m/s
  // A 3 V battery cannot reach 2 m/s (kS + kV v = 5.7 V): every tick after the start saturates, none beyond 3 V.
  DrivePlant weak(dynamics_options(frc7028(3.0)), kNominal, kLimits);
  drive(weak, {2.0, 0.0}, 2.0);
  EXPECT_LE(weak.servo_stats().peak_input, 3.0);
  EXPECT_EQ(weak.servo_stats().peak_input, 3.0);
  EXPECT_GT(weak.servo_stats().saturated_fraction(), 0.9);
  EXPECT_NEAR(weak.state().v_mps, (3.0 - 0.70888) / 2.4834, 1e-3);  // the speed the battery holds
}

TEST(DrivePlant, ACommandTakesEffectAfterTheLatency) {
  PlantOptions o = dynamics_options(frc7028());
  o.imperfections.latency_s = 0.05;
  DrivePlant p(o, kNominal, kLimits);
  p.command({0.5, 0.0}, 0.0);
  p.advance(0.049);
  EXPECT_EQ(p.state().v_mps, 0.0);
  EXPECT_EQ(p.state().input[0], 0.0);
  p.advance(0.011);
  EXPECT_GT(p.state().v_mps, 0.0);
}

// Odometry (nominal radius and track) reports length L and heading change Theta. The wheels turned by
// phi_L,R = (L -+ b Theta / 2) / r; the truth moved the contacts r_i (1 + e_i) phi_i: an arc of length
// s = (c_L + c_R) / 2 and curvature kappa = (c_R - c_L) / (b_true s) (the ratio of the wheel speeds is constant
// when v and omega ramp together), for a straight line (Theta = 0) and for a circle.
TEST(DrivePlant, RadiusAndTrackErrorsGiveTheClosedFormOdometryDrift) {
  struct Case {
    Twist twist;
    double e_left, e_right, e_track;
  };
  for (const Case& c : {Case{{0.5, 0.0}, 0.0, 0.02, 0.0}, Case{{0.5, 1.0}, -0.01, 0.015, 0.03}}) {
    PlantOptions o = dynamics_options(frc7028());
    o.imperfections.radius_error_left = c.e_left;
    o.imperfections.radius_error_right = c.e_right;
    o.imperfections.track_width_error = c.e_track;
    DrivePlant p(o, kNominal, kLimits);
    drive(p, c.twist, 4.0);
    const WheelAngles m = p.read_encoders();
    const double r = kNominal.wheel_radius_m, b = kNominal.track_width_m;
    const double L = 0.5 * r * (m.left_rad + m.right_rad), Theta = r * (m.right_rad - m.left_rad) / b;
    const Pose2 odometry = arc_end(L, Theta / L);
    const double cl = r * (1.0 + c.e_left) * (L - 0.5 * b * Theta) / r;
    const double cr = r * (1.0 + c.e_right) * (L + 0.5 * b * Theta) / r;
    const double s = 0.5 * (cl + cr);
    const Pose2 predicted = arc_end(s, (cr - cl) / (b * (1.0 + c.e_track) * s));
    const Pose2& truth = p.state().pose;
    EXPECT_NEAR(truth.x_m, predicted.x_m, 1e-6);
    EXPECT_NEAR(truth.y_m, predicted.y_m, 1e-6);
    EXPECT_NEAR(truth.theta_rad, predicted.theta_rad, 1e-6);
    // The drift is real: centimetres on this 2 m run.
    EXPECT_GT(std::hypot(truth.x_m - odometry.x_m, truth.y_m - odometry.y_m), 0.01);
  }
}

TEST(DrivePlant, TractionLimitCapsTheContactAccelerationAndTheWheelSlips) {
  PlantOptions o = dynamics_options(frc7028());
  o.imperfections.traction_mu = 0.1;  // 0.98 m/s^2 at the contact, the command ramps at 4 m/s^2
  DrivePlant p(o, kNominal, kLimits);
  double c_prev = 0.0;
  for (int k = 0; k < 25; ++k) {
    p.command({1.0, 0.0}, p.state().t_s);
    p.advance(0.02);
    EXPECT_LE(p.state().contact_mps[0] - c_prev, 0.1 * 9.81 * 0.02 + 1e-12);
    c_prev = p.state().contact_mps[0];
  }
  // The wheel turned farther than the contact moved.
  EXPECT_GT(p.state().phi_rad[0] * kNominal.wheel_radius_m, p.state().pose.x_m + 0.05);
}

TEST(DrivePlant, SeededRunsRepeatBitForBitAndOtherSeedsDiffer) {
  const auto run = [](std::uint64_t seed) {
    PlantOptions o = dynamics_options(frc7028());
    o.imperfections.input_noise_std = 0.2;
    o.imperfections.seed = seed;
    o.encoder.counts_per_rev = 2048;
    o.encoder.noise_std_rad = 1e-3;
    DrivePlant p(o, kNominal, kLimits);
    std::vector<double> out;
    for (int k = 0; k < 50; ++k) {
      p.command({0.4, 0.3}, p.state().t_s);
      p.advance(0.02);
      out.push_back(p.state().pose.x_m);
      out.push_back(p.read_encoders().left_rad);
    }
    return out;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

}  // namespace
}  // namespace huygens
