// The plants of wheel_dynamics.hpp / plant.hpp: Table 1's numbers, validation, analytic responses, the RK4
// order on jittered timestamps, energy conservation of the coupled model and the virtual-work friction mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "huygens/model/plant.hpp"

namespace huygens {
namespace {

TEST(WheelDynamics, Table1FormulasGiveThePapersMassMatrix) {
  const UnicycleDynamics u = table1_unicycle();
  EXPECT_NEAR(u.m11_kgm2, 0.37955, 1e-12);  // 0.0225 (32 * 0.5625 + 19.455) / 2.25 + 0.005
  EXPECT_NEAR(u.m12_kgm2, -0.01455, 1e-12);
  EXPECT_NEAR(u.coriolis_kgm2, 0.135, 1e-12);
  std::string why;
  EXPECT_TRUE(u.IsValid(&why)) << why;
  EXPECT_TRUE(synchronization_wheels().IsValid(&why)) << why;
}

TEST(WheelDynamics, ValidationNamesTheItemAndValue) {
  std::string why;
  UnicycleDynamics u = table1_unicycle();
  u.m12_kgm2 = -0.5;
  EXPECT_FALSE(u.IsValid(&why));
  EXPECT_NE(why.find("m12"), std::string::npos);
  EXPECT_NE(why.find("-0.5"), std::string::npos);
  WheelDynamics w;
  w.right.coulomb_Nm = -0.1;
  EXPECT_FALSE(w.IsValid(&why));
  EXPECT_NE(why.find("coulomb_right -0.1 N m must be >= 0"), std::string::npos) << why;  // the table's key
  w = WheelDynamics{};
  w.left.inertia_kgm2 = 0.0;
  EXPECT_FALSE(w.IsValid(&why));
}

TEST(WheelDynamics, CoulombSignExactAndSmoothed) {
  EXPECT_EQ(coulomb_sign(0.3, 0.0), 1.0);
  EXPECT_EQ(coulomb_sign(-1e-300, 0.0), -1.0);
  EXPECT_EQ(coulomb_sign(0.0, 0.0), 0.0);
  EXPECT_NEAR(coulomb_sign(0.02, 0.02), std::tanh(1.0), 1e-15);
}

// H w' + b w + c = tau (w > 0): w(t) = w_inf + (w0 - w_inf) e^{-b t / H}, phi(t) = w_inf t + (w0 - w_inf) H/b (1 -
// e^{-bt/H}).
TEST(Plant, WheelsMatchTheAnalyticResponseOnJitteredTimestampsAtFourthOrder) {
  const RobotDynamics d = synchronization_wheels();
  const double tau = 0.5, w0 = 1.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  std::vector<double> t, tl, tr;
  for (int k = 0; k < 300; ++k) {
    t.push_back(0.01 * k + (k ? jitter(rng) : 0.0));
    tl.push_back(tau);
    tr.push_back(tau);
  }
  auto error_with = [&](double step) {
    std::vector<PlantState> x;
    EXPECT_TRUE(simulate_plant(d, t, tl, tr, {0.0, 0.0, w0, w0}, {step, 0.0}, &x).ok());
    const WheelParams& p = std::get<WheelDynamics>(d).left;
    const double w_inf = (tau - p.coulomb_Nm) / p.viscous_Nms, T = p.inertia_kgm2 / p.viscous_Nms;
    double worst = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double phi = w_inf * t[k] + (w0 - w_inf) * T * (1.0 - std::exp(-t[k] / T));
      worst = std::max(worst, std::abs(x[k][0] - phi));
    }
    return worst;
  };
  const double coarse = error_with(0.02), fine = error_with(0.006);  // one vs two RK4 steps per ~10 ms interval
  EXPECT_LT(fine, 1e-9);
  EXPECT_GT(coarse / fine, 12.0);  // 2^4 = 16 for a fourth-order method
}

TEST(Plant, UnicycleConservesKineticEnergyWithoutDampingOrTorque) {
  const RobotDynamics d = UnicycleInertia{}.to_dynamics(0.0, 0.0, {});
  std::vector<double> t, z;
  for (int k = 0; k <= 500; ++k) t.push_back(0.01 * k), z.push_back(0.0);
  std::vector<PlantState> x;
  ASSERT_TRUE(simulate_plant(d, t, z, z, {0.0, 0.0, 3.0, -1.0}, {1e-3, 0.0}, &x).ok());
  auto energy = [&](const PlantState& s) {  // 1/2 nu^T M nu, nu = (w_R, w_L)
    const UnicycleDynamics& u = std::get<UnicycleDynamics>(d);
    return 0.5 * (u.m11_kgm2 * (s[3] * s[3] + s[2] * s[2]) + 2.0 * u.m12_kgm2 * s[2] * s[3]);
  };
  EXPECT_NEAR(energy(x.back()), energy(x.front()), 1e-10 * energy(x.front()));
  EXPECT_GT(std::abs(x.back()[2] - 3.0), 1e-3);  // the Coriolis term did exchange speed between the wheels
}

TEST(Plant, UnicycleFrictionMappingDoesTheSameVirtualWork) {
  const RobotDynamics d = UnicycleInertia{}.to_dynamics(0.0, 0.0, {0.05, 0.01, 0.25, 0.3});
  const UnicycleDynamics& u = std::get<UnicycleDynamics>(d);
  const double w[2] = {1.3, 2.1}, tau[2] = {0.0, 0.0};
  double dw[2];
  plant_accelerations(d, w, tau, 0.0, dw);
  const double power =
      (u.m11_kgm2 * dw[1] + u.m12_kgm2 * dw[0]) * w[1] + (u.m12_kgm2 * dw[1] + u.m11_kgm2 * dw[0]) * w[0];
  const double v = 0.5 * u.wheel_radius_m * (w[0] + w[1]);
  const double om = u.wheel_radius_m * (w[1] - w[0]) / (2.0 * u.half_track_m);
  const double body = (0.05 + 0.01 * v) * v + (0.25 + 0.3 * om) * om;
  EXPECT_NEAR(power, -body, 1e-12);  // nu^T M nu' = -(F_v v + T_w w): C is skew, D = 0, tau = 0
}

TEST(Plant, RejectsNonIncreasingTime) {
  RobotDynamics d;
  std::vector<PlantState> x;
  EXPECT_EQ(simulate_plant(d, {0.0, 0.1, 0.1}, {0, 0, 0}, {0, 0, 0}, {}, {}, &x).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace huygens
