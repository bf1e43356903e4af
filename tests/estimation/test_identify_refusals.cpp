// Refusals of identify() (issue 20; identify_checks.hpp): each check has a log that triggers it and a near-miss log
// that must still pass it. Logs: simulate_log (held torques) or built from closed-form wheel motions with the
// torque of the wheels model, tau = H a + b w + c sgn(w), so the excitation measures are known.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "support/identify_cases.hpp"

namespace huygens {
namespace {

using testing::identify_options;
using testing::log_options;
using testing::wheel_robot;

/// A 60 s, 100 Hz log of both wheels following phi(t) (speed w(t), acceleration a(t)), 4096 counts, torques of
/// the synchronization robot's left wheel.
WheelLog motion_log(const std::function<double(double)>& phi, const std::function<double(double)>& w,
                    const std::function<double(double)>& a) {
  const WheelParams p = std::get<WheelDynamics>(wheel_robot()).left;
  const double q = 2.0 * M_PI / 4096.0;
  WheelLog log;
  log.angle_resolution_rad = q;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k / 100.0;
    const double sgn = w(t) > 0.0 ? 1.0 : w(t) < 0.0 ? -1.0 : 0.0;
    const double tau = p.inertia_kgm2 * a(t) + p.viscous_Nms * w(t) + p.coulomb_Nm * sgn;
    log.t_s.push_back(t);
    log.phi_left_rad.push_back(std::floor(phi(t) / q) * q);
    log.phi_right_rad.push_back(std::floor(phi(t) / q) * q);
    log.tau_left_Nm.push_back(tau);
    log.tau_right_Nm.push_back(tau);
  }
  return log;
}

/// phi = A sin(2 pi t / T).
WheelLog sine_log(double amplitude_rad, double period_s) {
  const double om = 2.0 * M_PI / period_s;
  return motion_log([=](double t) { return amplitude_rad * std::sin(om * t); },
                    [=](double t) { return amplitude_rad * om * std::cos(om * t); },
                    [=](double t) { return -amplitude_rad * om * om * std::sin(om * t); });
}

IdentifyReport identify_wheels(const WheelLog& log) { return identify(log, identify_options(wheel_robot())); }

bool excitation_refusal(IdentifyRefusal r) {
  return r == IdentifyRefusal::kNoMotion || r == IdentifyRefusal::kOneDirection ||
         r == IdentifyRefusal::kNarrowSpeedRange || r == IdentifyRefusal::kNoAcceleration;
}

TEST(IdentifyRefusals, ARobotThatNeverMovesIsRefusedBeforeFitting) {
  SimulateLogOptions lo = log_options(1);
  lo.excitation.amplitude_Nm = 0.0;
  lo.excitation.ramp_amplitude_Nm = 0.0;
  WheelLog log;
  ASSERT_TRUE(simulate_log(wheel_robot(), lo, &log).ok());
  const IdentifyReport r = identify_wheels(log);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kNoMotion);
  EXPECT_NE(r.status.message.find("does not excite the left wheel"), std::string::npos) << r.status.message;
  EXPECT_TRUE(r.parameters.empty());  // nothing estimated, no std of 0 for anything
}

TEST(IdentifyRefusals, AWheelTurningOneWayIsRefusedAndABriefReversalPasses) {
  // w = 2 + sin(om t) > 0: forward only. Near miss: from t0 = 40 s on (inside the fitted 48 s) w = 2 cos(om (t -
  // t0)) + sin(om t), which dips below zero for part of each period.
  const double om = 2.0 * M_PI / 5.0, t0 = 40.0;
  auto w1 = [=](double t) { return 2.0 + std::sin(om * t); };
  auto phi1 = [=](double t) { return 2.0 * t + (1.0 - std::cos(om * t)) / om; };
  auto a1 = [=](double t) { return om * std::cos(om * t); };
  const IdentifyReport r = identify_wheels(motion_log(phi1, w1, a1));
  EXPECT_EQ(r.status.code, StatusCode::kBadInput) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kOneDirection);
  EXPECT_EQ(r.checks.left.backward_rows, 0.0);
  auto w = [=](double t) { return t < t0 ? w1(t) : 2.0 * std::cos(om * (t - t0)) + std::sin(om * t); };
  auto phi = [=](double t) {
    return t < t0 ? phi1(t)
                  : phi1(t0) + 2.0 * std::sin(om * (t - t0)) / om + (std::cos(om * t0) - std::cos(om * t)) / om;
  };
  auto a = [=](double t) { return t < t0 ? a1(t) : -2.0 * om * std::sin(om * (t - t0)) + om * std::cos(om * t); };
  const IdentifyReport near = identify_wheels(motion_log(phi, w, a));
  EXPECT_FALSE(excitation_refusal(near.refusal)) << near.status.message;
}

TEST(IdentifyRefusals, OneSpeedBothWaysIsRefusedAndTwoSpeedsPass) {
  // phi a triangle wave: |w| = 1 rad/s everywhere but at the reversals (spread 1).
  auto tri = [](double t, double lo, double hi) {  // |w| alternating between lo and hi, reversing every 5 s
    const double u = std::fmod(t, 10.0);
    const double speed = std::fmod(std::floor(t / 10.0), 2.0) == 0.0 ? lo : hi;
    return u < 5.0 ? speed : -speed;
  };
  for (const auto& [lo, hi, refused] : {std::tuple{1.0, 1.0, true}, std::tuple{1.0, 2.5, false}}) {
    SCOPED_TRACE(hi);
    // Smooth the reversals over 0.5 s (a = +-4 or 10 rad/s^2) so the acceleration check passes either way.
    auto w = [&, lo = lo, hi = hi](double t) {
      double s = 0.0;
      for (int j = -25; j <= 25; ++j) s += tri(t + j * 0.01, lo, hi);
      return s / 51.0;
    };
    std::vector<double> phi_of_row(6001, 0.0);
    for (int k = 1; k <= 6000; ++k) phi_of_row[k] = phi_of_row[k - 1] + 0.005 * (w((k - 1) / 100.0) + w(k / 100.0));
    auto phi = [&](double t) { return phi_of_row[static_cast<std::size_t>(std::lround(t * 100.0))]; };
    auto a = [&](double t) { return (w(t + 0.005) - w(t - 0.005)) / 0.01; };
    const IdentifyReport r = identify_wheels(motion_log(phi, w, a));
    if (refused) {
      EXPECT_EQ(r.status.code, StatusCode::kBadInput) << r.status.message;
      EXPECT_EQ(r.refusal, IdentifyRefusal::kNarrowSpeedRange) << r.status.message;
    } else {
      EXPECT_FALSE(excitation_refusal(r.refusal)) << r.status.message;
      EXPECT_GE(r.checks.left.speed_spread, kMinSpeedSpread);
    }
  }
}

TEST(IdentifyRefusals, AccelerationAtTheNoiseLevelIsRefusedAndANearMissPasses) {
  // phi = A sin(2 pi t / 20 s), 4096 counts: RMS(a) = A (2 pi / 20)^2 / sqrt(2) against sigma_a = 0.227 rad/s^2.
  // Quantisation noise is not white (docs/identification.md, "Refusals"): measured z is 3.8 at A = 0.5 rad (true
  // RMS(a) / sigma_a 0.15) and 10.0 at A = 1 rad (0.31).
  const IdentifyReport refused = identify_wheels(sine_log(0.5, 20.0));
  EXPECT_EQ(refused.status.code, StatusCode::kBadInput) << refused.status.message;
  EXPECT_EQ(refused.refusal, IdentifyRefusal::kNoAcceleration) << refused.status.message;
  EXPECT_NE(refused.status.message.find("inertia"), std::string::npos) << refused.status.message;
  const IdentifyReport near = identify_wheels(sine_log(1.0, 20.0));
  EXPECT_FALSE(excitation_refusal(near.refusal)) << near.status.message;
  EXPECT_GE(near.checks.left.acceleration_z, kMinAccelerationZ);
  EXPECT_LT(near.checks.left.acceleration_z, 3.0 * kMinAccelerationZ);  // a near miss, not a clear pass
}

TEST(IdentifyRefusals, AnEncoderWiredBackwardsIsRefusedAfterTheEquationErrorFit) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(wheel_robot(), log_options(3), &log).ok());
  const IdentifyReport good = identify_wheels(log);  // near miss: the same log wired right
  ASSERT_TRUE(good.status.ok()) << good.status.message;
  EXPECT_EQ(good.refusal, IdentifyRefusal::kNone);
  for (double& phi : log.phi_right_rad) phi = -phi;
  const IdentifyReport r = identify_wheels(log);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kSignInverted);
  EXPECT_LT(r.checks.right.inertia_unclamped, 0.0);
  EXPECT_GT(r.checks.left.inertia_unclamped, 0.0);
  EXPECT_NE(r.status.message.find("right wheel"), std::string::npos) << r.status.message;
  EXPECT_FALSE(r.solver.covariance_computed);
}

TEST(IdentifyRefusals, AModelThatCannotBeEvaluatedIsRefusedWithoutCovariance) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(wheel_robot(), log_options(3), &log).ok());
  IdentifyOptions o = identify_options(wheel_robot());
  WheelDynamics stiff = std::get<WheelDynamics>(wheel_robot());
  stiff.left.inertia_kgm2 = stiff.right.inertia_kgm2 = 1e-6;  // RK4 blows up at 5 ms steps
  stiff.left.coulomb_Nm = stiff.right.coulomb_Nm = 50.0;
  o.initial_guess = stiff;
  const IdentifyReport r = identify(log, o);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kFailedEvaluation);
  EXPECT_FALSE(r.solver.covariance_computed);
  for (const ParameterEstimate& p : r.parameters) EXPECT_TRUE(std::isinf(p.std)) << p.name;
  o.initial_guess = std::get<WheelDynamics>(wheel_robot());  // near miss: a sound guess converges
  EXPECT_TRUE(identify(log, o).status.ok());
}

TEST(IdentifyRefusals, AHeldOutPartFromAnotherRobotIsRefused) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(wheel_robot(), log_options(3), &log).ok());
  const std::size_t n_fit = static_cast<std::size_t>(0.8 * static_cast<double>(log.size()));
  WheelLog other = log;
  for (std::size_t k = n_fit; k < log.size(); ++k) other.tau_left_Nm[k] *= 4.0, other.tau_right_Nm[k] *= 4.0;
  const IdentifyReport r = identify_wheels(other);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kHeldOutMisfit) << r.status.message;
  EXPECT_GT(std::max(r.held_out.nrmse_speed_left, r.held_out.nrmse_speed_right), kMaxHeldOutSpeedNrmse);
  const IdentifyReport near = identify_wheels(log);  // near miss: the held-out part of the same robot
  EXPECT_TRUE(near.status.ok()) << near.status.message;
}

TEST(IdentifyRefusals, AVoltageFitWithoutViscousTermIsRefusedAsNonPhysical) {
  // A robot whose damping is negative (a motor that pushes with speed): the wheels fit clamps b at 0, which is kV
  // = 0 for the voltage model, a model huygens would refuse to load.
  WheelDynamics truth = std::get<WheelDynamics>(wheel_robot());
  truth.left.viscous_Nms = truth.right.viscous_Nms = 0.0;
  SimulateLogOptions lo = log_options(3);
  WheelLog log;
  ASSERT_TRUE(simulate_log(truth, lo, &log).ok());
  for (std::size_t k = 1; k < log.size(); ++k) {  // add -0.03 w to the logged input: negative damping
    const double wl = (log.phi_left_rad[k] - log.phi_left_rad[k - 1]) / (log.t_s[k] - log.t_s[k - 1]);
    const double wr = (log.phi_right_rad[k] - log.phi_right_rad[k - 1]) / (log.t_s[k] - log.t_s[k - 1]);
    log.tau_left_Nm[k] -= 0.03 * wl, log.tau_right_Nm[k] -= 0.03 * wr;
  }
  IdentifyOptions o;
  o.model = DynamicsModel::kVoltage;
  o.geometry = {0.04, 0.29};
  const IdentifyReport r = identify(log, o);
  EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << r.status.message;
  EXPECT_EQ(r.refusal, IdentifyRefusal::kNonPhysical) << r.status.message;
  WheelLog plain;  // near miss: the same robot with its damping identifies
  ASSERT_TRUE(simulate_log(wheel_robot(), lo, &plain).ok());
  const IdentifyReport ok = identify(plain, o);
  EXPECT_TRUE(ok.status.ok()) << ok.status.message;
}

}  // namespace
}  // namespace huygens
