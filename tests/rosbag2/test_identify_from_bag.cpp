// Issue 20's acceptance test: a JointState bag written by our writer from a simulate-log run identifies to the same
// parameters as the CSV of the same run (data/sync_wheels.robot.yaml's dynamics, 60 s at 100 Hz, 4096 counts/rev).
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/estimation/identify.hpp"
#include "huygens/estimation/synthetic_log.hpp"
#include "huygens/rosbag2/joint_state_log.hpp"
#include "huygens/scenario/scenario.hpp"
#include "support/identify_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens::rosbag2 {
namespace {

struct SimulatedRun {
  RobotSpec robot;
  WheelLog log;
};

SimulatedRun simulate(std::uint64_t seed) {
  SimulatedRun run;
  const RobotFileResult r = load_robot_file(std::string(HUYGENS_SOURCE_DIR) + "/data/sync_wheels.robot.yaml");
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.robot.dynamics.has_value());
  run.robot = r.robot;
  const Status s = simulate_log(*r.robot.dynamics, testing::log_options(seed), &run.log);
  EXPECT_TRUE(s.ok()) << s.message;
  return run;
}

/// The run read back from its CSV (as `huygens simulate-log` writes it) and from its JointState bag.
void csv_and_bag(const SimulatedRun& run, const testing::TempDir& tmp, WheelLog* from_csv, WheelLog* from_bag) {
  const std::string csv = tmp.write("run.csv", write_csv_string(wheel_log_to_csv(run.log)));
  WheelLogReadOptions c;
  c.counts_per_rev = 4096.0;
  Status s = read_wheel_log(csv, c, from_csv);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_TRUE(write_joint_state_bag(tmp.file("run_bag"), run.log, {}).ok());
  JointStateReadOptions b;
  b.counts_per_rev = 4096.0;
  s = read_joint_state_log(tmp.file("run_bag"), b, from_bag);
  ASSERT_TRUE(s.ok()) << s.message;
}

IdentifyOptions options_for(const RobotSpec& robot) {
  IdentifyOptions o;
  o.model = DynamicsModel::kWheels;
  o.geometry = robot;
  return o;
}

TEST(IdentifyFromBag, AJointStateBagIdentifiesExactlyAsTheCsvOfTheSameRun) {
  testing::TempDir tmp("rosbag2_identify");
  SimulatedRun run = simulate(7);
  // A ROS 2 clock stamps in whole nanoseconds; on that grid the bag carries the times exactly.
  for (double& t : run.log.t_s) t = std::round(t * 1e9) / 1e9;
  WheelLog from_csv, from_bag;
  csv_and_bag(run, tmp, &from_csv, &from_bag);
  ASSERT_EQ(from_bag.size(), 6001u);
  EXPECT_EQ(from_bag.t_s, from_csv.t_s);  // bit-identical inputs ...
  EXPECT_EQ(from_bag.phi_left_rad, from_csv.phi_left_rad);
  EXPECT_EQ(from_bag.phi_right_rad, from_csv.phi_right_rad);
  EXPECT_EQ(from_bag.tau_left_Nm, from_csv.tau_left_Nm);
  EXPECT_EQ(from_bag.tau_right_Nm, from_csv.tau_right_Nm);
  EXPECT_EQ(from_bag.angle_resolution_rad, from_csv.angle_resolution_rad);
  const IdentifyReport csv = identify(from_csv, options_for(run.robot)),
                       bag = identify(from_bag, options_for(run.robot));
  ASSERT_TRUE(csv.status.ok()) << csv.status.message;
  ASSERT_TRUE(bag.status.ok()) << bag.status.message;
  ASSERT_EQ(bag.parameters.size(), 6u);
  const std::vector<double> truth = parameter_values(*run.robot.dynamics);
  for (std::size_t i = 0; i < bag.parameters.size(); ++i) {
    const ParameterEstimate &b = bag.parameters[i], &c = csv.parameters[i];
    EXPECT_EQ(b.value, c.value) << b.name;  // ... identical estimates
    EXPECT_EQ(b.std, c.std) << b.name;
    EXPECT_LT(std::abs(b.value - truth[i]), 4.0 * b.std) << b.name << " " << b.value << " vs " << truth[i];
  }
  EXPECT_EQ(bag.solver.iterations, csv.solver.iterations);
}

TEST(IdentifyFromBag, OffTheNanosecondGridTheEstimatesAgreeFarWithinTheirStd) {
  // simulate_log's jittered times are not whole nanoseconds: the bag moves them by <= 0.5 ns (1e-7 of a sample).
  testing::TempDir tmp("rosbag2_identify_raw");
  const SimulatedRun run = simulate(8);
  WheelLog from_csv, from_bag;
  csv_and_bag(run, tmp, &from_csv, &from_bag);
  EXPECT_EQ(from_csv.t_s, run.log.t_s);  // the CSV's shortest round-trip numbers are exact
  EXPECT_NE(from_bag.t_s, from_csv.t_s);
  for (std::size_t k = 0; k < from_bag.size(); ++k)
    ASSERT_LE(std::abs(from_bag.t_s[k] - from_csv.t_s[k]), 0.5e-9 + 1e-14);
  const IdentifyReport csv = identify(from_csv, options_for(run.robot)),
                       bag = identify(from_bag, options_for(run.robot));
  ASSERT_TRUE(csv.status.ok() && bag.status.ok());
  for (std::size_t i = 0; i < bag.parameters.size(); ++i) {
    const ParameterEstimate &b = bag.parameters[i], &c = csv.parameters[i];
    // Measured (seed 8): 1.4e-7 .. 6.9e-7 std; the bound leaves a factor 15.
    EXPECT_LT(std::abs(b.value - c.value), 1e-5 * c.std) << b.name << ": " << b.value << " vs " << c.value;
  }
}

}  // namespace
}  // namespace huygens::rosbag2
