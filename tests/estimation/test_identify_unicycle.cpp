// Identification of the coordination paper's Table 1 unicycle (issue 9): m11, m12 (relative to m11) within 1 %,
// Coulomb a1, a2 within 5 %, b1 held and flagged, convergence from a crude initial guess.
#include <gtest/gtest.h>

#include <cmath>

#include "support/identify_cases.hpp"

namespace huygens {
namespace {

using testing::identify_options;
using testing::log_options;
using testing::unicycle_robot;

/// `b1` the value the fit holds b1 at (the guess's; 0 without one).
void expect_recovered(const IdentifyReport& r, double b1 = 0.0) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const UnicycleDynamics t = table1_unicycle(), &e = std::get<UnicycleDynamics>(r.estimate);
  EXPECT_LT(std::abs(e.m11_kgm2 - t.m11_kgm2), 0.01 * t.m11_kgm2);
  EXPECT_LT(std::abs(e.m12_kgm2 - t.m12_kgm2), 0.01 * t.m11_kgm2);
  EXPECT_LT(std::abs(e.coriolis_kgm2 - t.coriolis_kgm2), 0.05 * t.coriolis_kgm2);
  EXPECT_LT(std::abs(e.friction.a1_N - t.friction.a1_N), 0.05 * t.friction.a1_N);
  EXPECT_LT(std::abs(e.friction.a2_Nm - t.friction.a2_Nm), 0.05 * t.friction.a2_Nm);
  // b1 is held at 0: d11, d22 absorb 2 k1 = r^2 b1 / 2 and b2 becomes b2 - b1 b^2 (wheel_dynamics.hpp).
  const double k1 = t.wheel_radius_m * t.wheel_radius_m * t.friction.b1_Nspm / 4.0;
  EXPECT_LT(std::abs(e.d11_Nms - (t.d11_Nms + 2 * k1)), 0.01 * t.d11_Nms);
  EXPECT_LT(std::abs(e.d22_Nms - (t.d22_Nms + 2 * k1)), 0.01 * t.d22_Nms);
  const double b2 = t.friction.b2_Nms - t.friction.b1_Nspm * t.half_track_m * t.half_track_m;
  EXPECT_LT(std::abs(e.friction.b2_Nms - b2), 0.1 * b2);
  EXPECT_EQ(e.friction.b1_Nspm, b1);                // held: not a parameter of the fit
  EXPECT_FALSE(r.solver.covariance_rank_deficient);  // which the redundant direction would make singular
  for (const ParameterEstimate& p : r.parameters) {
    EXPECT_EQ(p.held, p.key == "b1") << p.key;  // b1 held (param_table), every other one identifiable
    EXPECT_EQ(p.identifiable, !p.held) << p.key;
    if (p.held) {
      EXPECT_TRUE(std::isinf(p.std)) << p.key;
    }
  }
  EXPECT_LT(r.held_out.nrmse_speed_left, 0.05);
  EXPECT_LT(r.held_out.nrmse_speed_right, 0.05);
}

TEST(IdentifyUnicycle, RecoversTable1Robot) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(unicycle_robot(), log_options(1), &log).ok());
  expect_recovered(identify(log, identify_options(unicycle_robot())));
}

TEST(IdentifyUnicycle, ConvergesFromACrudeInitialGuess) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(unicycle_robot(), log_options(2), &log).ok());
  IdentifyOptions o = identify_options(unicycle_robot());
  UnicycleDynamics g = table1_unicycle();
  g.m11_kgm2 *= 2.5, g.m12_kgm2 *= 3.0, g.coriolis_kgm2 /= 2.0, g.d11_Nms /= 3.0, g.d22_Nms *= 2.0;
  g.friction = {0.05 * 3.0, 0.01, 0.25 / 2.0, 0.3 * 2.5};  // b1 at the truth: held there
  o.initial_guess = g;
  expect_recovered(identify(log, o), 0.01);
}

TEST(IdentifyUnicycle, EquationErrorAloneIsTheInitialGuess) {
  WheelLog log;
  ASSERT_TRUE(simulate_log(unicycle_robot(), log_options(3), &log).ok());
  IdentifyOptions o = identify_options(unicycle_robot());
  o.output_error = false;
  const IdentifyReport r = identify(log, o);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.solver.termination, IdentifyTermination::kEquationErrorOnly);
  EXPECT_EQ(r.solver.detail, "EQUATION_ERROR_ONLY");
  EXPECT_NEAR(std::get<UnicycleDynamics>(r.estimate).m11_kgm2, table1_unicycle().m11_kgm2,
              0.05 * table1_unicycle().m11_kgm2);
  for (const ParameterEstimate& p : r.parameters) EXPECT_FALSE(p.identifiable);  // no uncertainty without the fit
}

TEST(IdentifyUnicycle, RejectsBadOptionsAndShortLogs) {
  IdentifyOptions o = identify_options(unicycle_robot());
  o.segment_length_s = -1.0;
  WheelLog log;
  ASSERT_TRUE(simulate_log(unicycle_robot(), log_options(1, 4096, 0.05), &log).ok());
  EXPECT_EQ(identify(log, o).status.code, StatusCode::kBadInput);
  o = identify_options(unicycle_robot());
  const IdentifyReport r = identify(log, o);  // 6 rows
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_NE(r.status.message.find("fewer than"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace huygens
