// The node commands over DDS (docs/ros2.md "Nodes", "Launch"): `huygens launch track` (robot node + track node) on the
// default scenario gives the trajectory of in-process `huygens track` within kSameTrajectory_m; a track node without
// a robot fails within its --wait-for-robot with a one-line error naming the topic; wrong types on cmd_vel never crash
// the robot node; a second launch on the same domain and namespace is refused; an interrupted launcher stops its nodes.
// After each, the processes it started are gone (by pid).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "cli/run_huygens.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/nodes/subscription.hpp"
#include "nodes/child_process.hpp"
#include "nodes/dds_test_support.hpp"

namespace {

using namespace huygens;
using huygens::testing::ChildProcess;
using huygens::testing::example;
using huygens::testing::kDdsTimeout_s;
using huygens::testing::run_huygens;
using huygens::testing::TempDir;

/// Largest distance allowed between the DDS run's odometry and the in-process run's at each sample [m]. Over DDS a
/// cmd_vel that reaches the robot after the wall time of its sample is applied one sample late, and the controller
/// corrects what that did. Measured on the shared 2-core machine: 2.0 mm at --time-scale 5 (a sample is 4 ms of wall
/// time), but 30.005 mm once with an ASan build and a second ctest job beside it; at --time-scale 10, 4 mm and 8 mm,
/// and 20 mm with a full build beside it; at --time-scale 2 (10 ms a sample, the test's), 0 mm at load 3 (no command
/// late), in 62 s.
constexpr double kSameTrajectory_m = 0.03;
/// Largest distance allowed between the robot's true end pose and the in-process run's [m]: both controllers
/// converge on the end pose (final distance 0.007 mm in process, 0.02 mm over DDS), so late commands do not show.
constexpr double kSameEnd_m = 0.005;
// The robot starts 5 cm and 5 deg off the reference: a track node made open loop misses both bounds (50 mm at
// t = 0.5 s, 449 mm at the end).
constexpr const char* kTimeScale = "2";

std::string domain_flag() { return "--domain-id " + std::to_string(huygens::testing::test_domain_id()); }

CsvTable read_table(const std::string& path) {
  CsvTable t;
  const Status s = read_csv(path, &t);
  EXPECT_TRUE(s.ok()) << s.message;
  return t;
}

/// The pids a launch printed ("launch track: robot pid N, track pid M ...").
std::vector<pid_t> launched_pids(const std::string& out) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("robot pid ([0-9]+), track pid ([0-9]+)"))) return {};
  return {static_cast<pid_t>(std::stol(m[1])), static_cast<pid_t>(std::stol(m[2]))};
}

void expect_gone(const std::vector<pid_t>& pids) {
  ASSERT_EQ(pids.size(), 2u);
  for (pid_t pid : pids) EXPECT_TRUE(ChildProcess::gone(pid)) << "pid " << pid << " is still there";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class NodeCommands : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0); }
};

TEST_F(NodeCommands, LaunchTrackGivesTheTrajectoryOfInProcessTrack) {
  TempDir dir("node_launch_closed_loop");
  const auto local = run_huygens(dir, "track " + example("default.yaml") + " -o " + dir.file("local") + " --no-plot");
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const auto dds = run_huygens(dir, "launch track " + example("default.yaml") + " -o " + dir.file("dds") + " " +
                                        domain_flag() + " --time-scale " + kTimeScale);
  ASSERT_EQ(dds.exit_code, 0) << dds.err << read_text(dir.file("dds/logs/track.log"))
                              << read_text(dir.file("dds/logs/robot.log"));
  expect_gone(launched_pids(dds.out));

  const CsvTable a = read_table(dir.file("local/tracking.csv"));
  const CsvTable b = read_table(dir.file("dds/tracking.csv"));
  ASSERT_EQ(a.rows(), b.rows());  // the same samples t_k = k T_s
  double worst = 0.0, at = 0.0;
  for (std::size_t i = 0; i < a.rows(); ++i) {
    ASSERT_DOUBLE_EQ((*a.column("t"))[i], (*b.column("t"))[i]);
    // In process the controller saw x_est, y_est; over DDS it saw the robot's odometry, tracking.csv's x, y.
    const double d =
        std::hypot((*a.column("x_est"))[i] - (*b.column("x"))[i], (*a.column("y_est"))[i] - (*b.column("y"))[i]);
    if (d > worst) worst = d, at = (*a.column("t"))[i];
  }
  EXPECT_LE(worst, kSameTrajectory_m) << "at t = " << at << " s";
  // The robot's true end pose (robot.csv) against the in-process run's.
  const CsvTable robot = read_table(dir.file("dds/robot.csv"));
  const std::size_t last_a = a.rows() - 1, last_r = robot.rows() - 1;
  const double end = std::hypot((*a.column("x"))[last_a] - (*robot.column("x"))[last_r],
                                (*a.column("y"))[last_a] - (*robot.column("y"))[last_r]);
  EXPECT_LE(end, kSameEnd_m);
  const CsvTable& t = b;
  double latency_max = 0.0;
  for (double x : *t.column("odom_latency")) latency_max = std::max(latency_max, x);
  std::cout << "[ measured ] DDS vs in-process: max distance " << worst * 1000.0 << " mm at t = " << at
            << " s, end pose " << end * 1000.0 << " mm; odom transport latency max " << latency_max * 1000.0 << " ms\n";
  RecordProperty("max_distance_mm", std::to_string(worst * 1000.0));
  RecordProperty("odom_latency_max_ms", std::to_string(latency_max * 1000.0));
}

TEST_F(NodeCommands, ATrackNodeWithoutRobotFailsWithinItsWait) {
  TempDir dir("node_track_no_robot");
  const auto r = run_huygens(dir, "node track " + example("default.yaml") + " -o " + dir.file("out") + " " +
                                      domain_flag() + " --namespace /nobody --wait-for-robot 1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.err, "node track: no message on /nobody/odom within 1 s on domain " +
                       std::to_string(huygens::testing::test_domain_id()) + " (is the robot running?)\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));  // no file written
}

TEST_F(NodeCommands, WrongTypesOnCmdVelNeverCrashTheRobotNode) {
  const std::string domain = std::to_string(huygens::testing::test_domain_id());
  nodes::Participant participant;
  ASSERT_TRUE(participant.Open(huygens::testing::test_participant_options()).ok());
  nodes::Subscription<nodes::msg::Odometry> odom;
  ASSERT_TRUE(odom.Open(participant, "/robot1/odom", nodes::Qos::SensorData()).ok());
  ChildProcess robot, writer;
  ASSERT_TRUE(robot.Start({HUYGENS_EXE, "node", "robot", example("default.yaml"), "--domain-id", domain}));
  ASSERT_TRUE(odom.WaitForPublications(1, Deadline::after(kDdsTimeout_s)));
  ASSERT_TRUE(writer.Start({HUYGENS_NODES_WRONG_WRITER, domain, "2"}));  // wrong types on /robot1/cmd_vel for 2 s
  int writer_status = 0;
  ASSERT_TRUE(writer.WaitExit(kDdsTimeout_s + 2.0, &writer_status));
  EXPECT_TRUE(WIFEXITED(writer_status) && WEXITSTATUS(writer_status) == 0);
  // Still alive and publishing after the wrong writer has gone: a fresh odometry arrives.
  for (nodes::msg::Odometry m; odom.Take(&m);) {}
  EXPECT_TRUE(odom.Wait(Deadline::after(kDdsTimeout_s)));
  const pid_t pid = robot.pid();
  const int status = robot.Stop(SIGTERM, kDdsTimeout_s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "robot wait status " << status;
  EXPECT_TRUE(ChildProcess::gone(pid));
}

TEST_F(NodeCommands, ASecondLaunchIsRefusedAndAnInterruptedLaunchStopsItsNodes) {
  TempDir dir("node_launch_twice");
  nodes::Participant participant;
  ASSERT_TRUE(participant.Open(huygens::testing::test_participant_options()).ok());
  nodes::Subscription<nodes::msg::Twist> cmd;  // the first launch's track node commanding its robot
  ASSERT_TRUE(cmd.Open(participant, "/robot1/cmd_vel").ok());
  ChildProcess first;
  const std::string first_out = dir.file("first.txt");
  ASSERT_TRUE(first.Start({"/bin/sh", "-c",
                           std::string("exec ") + HUYGENS_EXE + " launch track " + example("default.yaml") + " -o " +
                               dir.file("first") + " " + domain_flag() + " > " + first_out + " 2>&1"}));
  ASSERT_TRUE(cmd.Wait(Deadline::after(kDdsTimeout_s + 5.0))) << read_text(first_out);

  const auto second =
      run_huygens(dir, "launch track " + example("default.yaml") + " -o " + dir.file("second") + " " + domain_flag());
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("already has a publisher on domain"), std::string::npos) << second.err;
  expect_gone(launched_pids(second.out));

  const int status = first.Stop(SIGINT, kDdsTimeout_s);  // Ctrl-C to the first launcher
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << read_text(first_out);
  expect_gone(launched_pids(read_text(first_out)));
  EXPECT_TRUE(std::filesystem::exists(dir.file("first/logs/robot.log")));  // what it had, collected
}

}  // namespace
