// The path-following law of one fleet robot alone (tracking/fleet_controller.hpp, docs/fleet.md): on a line, a
// composite path with an arc and a sinusoid, from a start off the path, the errors go to zero and no command
// leaves its limits; the Lyapunov function of the law does not grow while no clamp acts.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/fleet.hpp"

namespace huygens {
namespace {

constexpr double kFinalPositionTol_m = 1e-3;
constexpr double kFinalHeadingTol_rad = 1e-3;

FleetOptions single_robot(const FleetPath& path, const Pose2& start, double speed_mps) {
  FleetOptions o;
  o.robots = {{path, start, 0.0}};
  o.leader.theta = speed_mps;
  o.duration_s = 40.0;
  return o;
}

FleetPath composite_path() {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 10.0}, {SegmentType::kArc, 0.0, 8.0, M_PI}, {SegmentType::kLine, 40.0}};
  const BuildPathResult built = build_path(spec, Limits{2.0, 1.0, 1.0, 1.0});
  EXPECT_TRUE(built.status.ok()) << built.status.message;
  FleetPath p;
  p.type = FleetPathType::kComposite;
  p.composite = std::make_shared<CompositeReferencePath>(built.path);
  return p;
}

void expect_converges_within_limits(const FleetOptions& o, const std::string& name) {
  const FleetResult r = simulate_fleet(o);
  ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message;
  const FleetRobotMetrics& m = r.robots[0];
  EXPECT_LT(m.final_position_error_m, kFinalPositionTol_m) << name;
  EXPECT_LT(std::abs(m.final_heading_error_rad), kFinalHeadingTol_rad) << name;
  EXPECT_LE(m.max_abs_tau_Nm, o.plant.torque_limit_Nm) << name;
  EXPECT_LE(m.max_abs_v_cmd_mps, o.limits.v_max_mps) << name;
  EXPECT_LE(m.max_abs_omega_cmd_radps, o.limits.omega_max_radps) << name;
  // The robot really moved along its path: it ends near the target that travelled speed * duration.
  EXPECT_NEAR(r.samples[0].back().s, o.leader.theta * o.duration_s, 1e-6) << name;
}

TEST(FleetController, LineFromOffsetStart) {
  FleetPath line;
  line.type = FleetPathType::kLine;
  expect_converges_within_limits(single_robot(line, {-1.0, -2.0, 0.6}, 1.0), "line");
}

TEST(FleetController, CompositePathWithArc) {
  expect_converges_within_limits(single_robot(composite_path(), {0.5, 1.0, -0.4}, 1.0), "composite");
}

TEST(FleetController, SinusoidAtPaperSpeed) {
  FleetPath sine;
  sine.type = FleetPathType::kSinusoid;
  sine.amplitude_m = 10.0;
  sine.wavenumber = 0.1;
  expect_converges_within_limits(single_robot(sine, {0.0, -3.0, 0.0}, 2.0), "sinusoid");
}

TEST(FleetController, CircleNotArcLength) {
  FleetPath circle;
  circle.type = FleetPathType::kCircle;
  circle.radius_m = 30.0;
  circle.rate = 1.0 / 25.0;  // s is not arc length: sigma = 1.2
  FleetOptions o = single_robot(circle, {28.0, -2.0, 1.2}, 1.0);
  expect_converges_within_limits(o, "circle");
}

/// V = (x_e^2 + y_e^2)/2 + (1 - cos psi_e)/k2 + z^T M z / 2 of docs/fleet.md never grows by more than the sampling
/// allows on an unclamped run with the exact model.
TEST(FleetController, LyapunovFunctionDoesNotGrow) {
  FleetPath line;
  line.type = FleetPathType::kLine;
  FleetOptions o = single_robot(line, {0.0, -0.5, 0.2}, 1.0);
  o.duration_s = 40.0;
  o.sample_time_s = 0.002;
  o.plant.torque_limit_Nm = 1000.0;  // the start from rest asks for ~25 N m: the argument is about the unclamped law
  const FleetResult r = simulate_fleet(o);
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.robots[0].clamped_samples, 0) << "the case must stay inside every clamp";
  const UnicycleDynamics& u = o.plant;
  const double rr = u.wheel_radius_m, b = u.half_track_m;
  double previous = INFINITY;
  for (const FleetSample& s : r.samples[0]) {
    // Kanayama errors are the negatives of the paper's (4); heading error psi_d - psi.
    const double xe = -s.e_x_m, ye = -s.e_y_m, pe = -s.e_theta_rad;
    const double zr = s.w_right_radps - (s.v_cmd_mps + b * s.omega_cmd_radps) / rr;
    const double zl = s.w_left_radps - (s.v_cmd_mps - b * s.omega_cmd_radps) / rr;
    const double V = 0.5 * (xe * xe + ye * ye) + (1.0 - std::cos(pe)) / o.path_following.k2_per_m2 +
                     0.5 * (u.m11_kgm2 * (zr * zr + zl * zl) + 2.0 * u.m12_kgm2 * zr * zl);
    EXPECT_LE(V, previous * (1.0 + 1e-3) + 1e-9) << "t = " << s.t_s;
    previous = V;
  }
  EXPECT_LT(previous, 1e-9);  // exponential: V(40 s) ~ 1e-11 from V(0) ~ 19
}

}  // namespace
}  // namespace huygens
