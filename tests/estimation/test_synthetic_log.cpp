// simulate_log on stiff plants (issue 23): the step follows the plant's fastest time constant, so every accepted
// parameter gives a finite log, and a plant too stiff to simulate within the step bound is refused up front.
#include <gtest/gtest.h>

#include <cmath>

#include "support/identify_cases.hpp"

namespace huygens {
namespace {

using testing::log_options;

WheelDynamics with_left_inertia(double inertia_kgm2) {
  WheelDynamics d = std::get<WheelDynamics>(testing::wheel_robot());
  d.left.inertia_kgm2 = inertia_kgm2;
  return d;
}

TEST(SyntheticLog, TheStiffnessBoundIsTheFastestTimeConstant) {
  const WheelDynamics d = with_left_inertia(1e-5);
  // The left wheel's own rate b / H dominates (the wheels model has no coupling).
  EXPECT_NEAR(plant_stiffness_per_s(d, 0.0), d.left.viscous_Nms / 1e-5, 1e-6 * d.left.viscous_Nms / 1e-5);
}

TEST(SyntheticLog, AStiffWheelGivesAFiniteLogThatMatchesAFineStep) {
  // H = 1e-5 kg m^2 over b = 0.05: a 0.2 ms time constant, five times below the default 1 ms RK4 step, which
  // diverged (1e283 rad) before the step followed the plant.
  // Without Coulomb friction: with it, a wheel this light chatters about zero speed by c / H x step while it
  // sticks (the exact-sign model has no stiction state), so the log depends on the step there.
  WheelDynamics d = with_left_inertia(1e-5);
  d.left.coulomb_Nm = d.right.coulomb_Nm = 0.0;
  SimulateLogOptions o = log_options(3, 0.0, 2.0);  // exact angles
  o.torque_noise_Nm = 0.0;
  WheelLog log, fine;
  ASSERT_TRUE(simulate_log(d, o, &log).ok());
  o.max_step_s = 1e-6;
  ASSERT_TRUE(simulate_log(d, o, &fine).ok());
  ASSERT_EQ(log.size(), fine.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    ASSERT_TRUE(std::isfinite(log.phi_left_rad[k])) << "row " << k;
    EXPECT_NEAR(log.phi_left_rad[k], fine.phi_left_rad[k], 1e-6) << "row " << k;
  }
}

TEST(SyntheticLog, APlantTooStiffToSimulateIsRefusedNamingItsTimeConstant) {
  WheelLog log;
  const Status s = simulate_log(with_left_inertia(1e-12), log_options(3, 4096.0, 2.0), &log);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(s.message.rfind("robot.dynamics: the plant's fastest time constant is 2", 0), 0u) << s.message;
  EXPECT_NE(s.message.find("more than 1e+09"), std::string::npos) << s.message;
  EXPECT_EQ(log.size(), 0u);
}

}  // namespace
}  // namespace huygens
