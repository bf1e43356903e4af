// Fleet members as separate processes over DDS (`huygens node fleet-member`, cli/run/node_fleet.hpp, docs/ros2.md
// "Fleet members"), on loopback in this test process's own domain (tests/nodes/dds_test_support.hpp). Each member is
// a `huygens` process started and ended by pid; every test checks that none is left.
//
// The fleet: the circles example (examples/fleet_circles_reconfigure.yaml: 3 robots, complete graph) with the
// targets started apart (s0 = 0, 4, -3: an initial disagreement of up to 7), so that only the consensus brings them
// together (the example itself starts them equal, where a fleet that ignores its messages stays coordinated too);
// 40 s of scenario time at --time-scale 10 (4 s of wall time), before the example's formation switch at 50 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/fleet.hpp"
#include "nodes/child_process.hpp"
#include "nodes/dds_test_support.hpp"
#include "support/temp_dir.hpp"

namespace {

using huygens::testing::ChildProcess;
using huygens::testing::TempDir;
using Json = nlohmann::json;

constexpr double kTimeScale = 10.0;
constexpr double kDuration_s = 40.0;  ///< scenario time
constexpr double kLease_s = 0.5;      ///< the members' liveliness lease [wall s] (their default)
/// Wall time a member may need beyond the lease to notice a dead neighbour: one sample (T / K = 1 ms) plus the
/// scheduling of a loaded 2-core machine.
constexpr double kDetectSlack_s = 0.5;
/// Bound on a member's wall time: 4 s of run, the start and the peer wait, with a loaded machine's margin.
constexpr double kMemberExit_s = 60.0;
constexpr int kRobots = 3;
/// The launcher's start margin (run/node_fleet.hpp: kLaunchStartMargin_s) [wall s].
constexpr double kLaunchStart_s = 2.0;

/// The circles example with the targets started apart.
std::string test_scenario(const TempDir& dir) {
  std::ifstream in(std::string(HUYGENS_SOURCE_DIR) + "/examples/fleet_circles_reconfigure.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  std::size_t at = 0;
  for (const char* s0 : {"0", "4", "-3"}) {
    at = text.find("- {start:", at);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, 3, std::string("- {s0: ") + s0 + ", ");
    at += 3;
  }
  return dir.write("circles.yaml", text);
}

double epoch_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

Json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Json();
  return Json::parse(in, nullptr, false);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// One `huygens node fleet-member` process, its stdout and stderr in files of `dir`.
struct Member {
  int id = 0;
  ChildProcess process;
  std::string out_dir, log;
  int wait_status = -1;

  void Start(const TempDir& dir, const std::string& scenario, const std::vector<std::string>& extra) {
    out_dir = dir.file("member_" + std::to_string(id));
    log = dir.file("member_" + std::to_string(id) + ".log");
    std::string cmd = std::string("exec '") + HUYGENS_EXE + "' node fleet-member '" + scenario + "' --id " +
                      std::to_string(id) + " -o '" + out_dir + "' --domain-id " +
                      std::to_string(huygens::testing::test_domain_id());
    for (const std::string& a : extra) cmd += " " + a;
    cmd += " > '" + log + "' 2>&1";
    ASSERT_TRUE(process.Start({"/bin/sh", "-c", cmd}));  // exec: the pid is the member's
  }
  /// Waits for the exit; false when it did not exit in time (then it is killed).
  bool Wait() {
    if (process.WaitExit(kMemberExit_s, &wait_status)) return true;
    wait_status = process.Stop(SIGKILL);
    return false;
  }
  int exit_code() const { return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1; }
  Json summary() const { return read_json(out_dir + "/summary.json"); }
};

class NodeFleet : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0); }
  void TearDown() override {
    for (pid_t pid : pids_) EXPECT_TRUE(ChildProcess::gone(pid)) << "member process " << pid << " left behind";
  }

  /// Starts members `ids` with a common start 1 s from now and the flags `extra`.
  void StartMembers(const std::vector<int>& ids, const std::vector<std::string>& extra) {
    start_at_ = epoch_now() + 1.0;
    std::vector<std::string> flags = {"--time-scale", std::to_string(kTimeScale),
                                      "--duration",   std::to_string(kDuration_s),
                                      "--start-at",   std::to_string(start_at_)};
    flags.insert(flags.end(), extra.begin(), extra.end());
    for (int id : ids) {
      members_[id - 1].id = id;
      members_[id - 1].Start(dir_, scenario_, flags);
      pids_.push_back(members_[id - 1].process.pid());
    }
  }
  /// Member 1 exited 0 with status "ok"; *summary is its summary.json.
  void ExpectFirstMemberRanToTheEnd(Json* summary) {
    Member& m = members_[0];
    ASSERT_TRUE(m.Wait());
    EXPECT_EQ(m.exit_code(), 0) << read_text(m.log);
    *summary = m.summary();
    ASSERT_TRUE(summary->is_object()) << read_text(m.log);
    EXPECT_EQ((*summary)["status"], "ok");
  }
  /// The true coordination error (s_a - d_a) - (s_b - d_b) at the end, from the members' summaries.
  double final_edge_error(int a, int b) const {
    const Json ja = members_[a - 1].summary(), jb = members_[b - 1].summary();
    return (ja["final_s"].get<double>() - ja["final_d"].get<double>()) -
           (jb["final_s"].get<double>() - jb["final_d"].get<double>());
  }
  /// The in-process fleet on the same scenario and duration (simulate_fleet), with `delay_s`.
  huygens::FleetResult in_process(double delay_s) const {
    huygens::ScenarioResult loaded = huygens::load_scenario_file(scenario_);
    EXPECT_TRUE(loaded.status.ok()) << loaded.status.message;
    huygens::FleetOptions o = *loaded.scenario.fleet;
    o.metrics_from_s *= kDuration_s / o.duration_s;
    o.duration_s = kDuration_s;
    o.channel.delay_s = delay_s;
    return huygens::simulate_fleet(o);
  }
  /// Both runs converge: every member ran to the end, its robot on its target, every edge's coordination error
  /// reduced from up to 7 to below kCoordinationBound, in process (the same FleetMember code) and over DDS.
  void ExpectConvergedLikeInProcess(double delay_s) {
    const huygens::FleetResult ref = in_process(delay_s);
    ASSERT_TRUE(ref.status.ok()) << ref.status.message;
    for (Member& m : members_) {
      ASSERT_TRUE(m.Wait()) << "member " << m.id << " did not exit";
      EXPECT_EQ(m.exit_code(), 0) << read_text(m.log);
      const Json j = m.summary();
      ASSERT_TRUE(j.is_object()) << read_text(m.log);
      EXPECT_EQ(j["status"], "ok");
      EXPECT_DOUBLE_EQ(j["end_time_s"].get<double>(), kDuration_s);
      // Path following: measured over DDS <= 4e-6 m at the end (in process <= 2e-8 m); bound 1e-4 m.
      EXPECT_LT(j["robot"]["final_position_error_m"].get<double>(), kPathFollowingBound_m);
      EXPECT_LT(ref.robots[m.id - 1].final_position_error_m, kPathFollowingBound_m);
      EXPECT_EQ(j["messages"]["malformed"], 0);
      EXPECT_EQ(j["neighbour_loss_events"].size(), 0u);
    }
    for (const huygens::FleetEdgeMetrics& e : ref.edges) {
      const double dds = final_edge_error(e.i + 1, e.j + 1);
      // Over DDS a member uses its neighbours' message of this sample or of an earlier one, as they happen to
      // arrive (1 ms of wall time per sample at K = 10), and a member that ran late catches up with the others'
      // messages of several samples ago. One sample of lag of s_j is v_L T of coordination error as seen; measured
      // |final error| <= 6e-4 on its own and up to 8e-3 under `ctest -j2` beside other builds (in process <= 4e-8).
      // Bound: two samples of lag asymmetry, 2 v_L T = 0.03 (the initial disagreement of 7 reduced 230-fold).
      EXPECT_LT(std::abs(dds), kCoordinationBound) << "edge " << e.i + 1 << "-" << e.j + 1;
      EXPECT_LT(std::abs(e.final_error), kCoordinationBound);
    }
  }

  static constexpr double kPathFollowingBound_m = 1e-4;
  /// 2 v_L T: the test fleet's formation speed v_L = w0 theta = 1.5 per s, T = 0.01 s (see above).
  static constexpr double kCoordinationBound = 2.0 * 1.5 * 0.01;

  TempDir dir_{"node_fleet"};
  std::string scenario_ = test_scenario(dir_);
  double start_at_ = 0.0;
  Member members_[kRobots];
  std::vector<pid_t> pids_;
};

TEST_F(NodeFleet, ThreeMembersConvergeLikeTheInProcessFleet) {
  StartMembers({1, 2, 3}, {});
  ExpectConvergedLikeInProcess(0.0);
  for (const Member& m : members_) {
    const Json j = m.summary();
    // Every sample of both neighbours arrived (reliable loopback) and the measured delay is stated.
    EXPECT_EQ(j["messages"]["sent"], static_cast<long long>(std::lround(kDuration_s / 0.01)) + 1);
    EXPECT_EQ(j["messages"]["lost"], 0);
    EXPECT_GT(j["delay"]["measured"].get<long long>(), 0);
    EXPECT_GE(j["delay"]["p99_wall_s"].get<double>(), j["delay"]["median_wall_s"].get<double>());
  }
}

TEST_F(NodeFleet, HundredMillisecondsDelayAndTenPercentLossStillConverge) {
  StartMembers({1, 2, 3}, {"--delay", "0.1", "--loss", "0.1", "--seed", "7"});
  ExpectConvergedLikeInProcess(0.1);
  for (const Member& m : members_) {
    const Json j = m.summary();
    const double received = j["messages"]["received"].get<double>(), lost = j["messages"]["lost"].get<double>();
    // Injected loss: 10 % of what arrived, within 4 standard deviations of the binomial (8000 messages).
    EXPECT_NEAR(lost / received, 0.1, 4.0 * std::sqrt(0.1 * 0.9 / received));
  }
}

TEST_F(NodeFleet, KilledMemberIsDetectedWithinTheLeaseAndTheOthersFollowOn) {
  StartMembers({1, 2, 3}, {});
  // Kill robot 2 halfway (scenario t = 20 s).
  std::this_thread::sleep_until(
      std::chrono::system_clock::time_point(std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::duration<double>(start_at_ + 0.5 * kDuration_s / kTimeScale))));
  const double killed_at_epoch = epoch_now();
  members_[1].wait_status = members_[1].process.Stop(SIGKILL);
  const double t_kill = kTimeScale * (killed_at_epoch - start_at_);
  for (int id : {1, 3}) {
    Member& m = members_[id - 1];
    ASSERT_TRUE(m.Wait()) << "member " << id << " hangs";
    EXPECT_EQ(m.exit_code(), 0) << read_text(m.log);
    const Json j = m.summary();
    ASSERT_TRUE(j.is_object()) << read_text(m.log);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_DOUBLE_EQ(j["end_time_s"].get<double>(), kDuration_s);
    ASSERT_EQ(j["neighbour_loss_events"].size(), 1u) << read_text(m.log);
    const Json& event = j["neighbour_loss_events"][0];
    EXPECT_EQ(event["id"], 2);
    // Noticed within the stated time: lease + one sample of wall time (plus the slack of a loaded machine).
    const double detected_after_wall_s = (event["t_s"].get<double>() - t_kill) / kTimeScale;
    EXPECT_GE(detected_after_wall_s, 0.0);
    EXPECT_LE(detected_after_wall_s, kLease_s + kDetectSlack_s);
    EXPECT_LE(event["silent_for_wall_s"].get<double>(), kLease_s + kDetectSlack_s);
    EXPECT_NE(read_text(m.log).find("neighbour 2 lost"), std::string::npos) << read_text(m.log);
    EXPECT_LT(j["robot"]["final_position_error_m"].get<double>(), kPathFollowingBound_m);
  }
  // The policy: robot 2 is dropped from the consensus, and 1 and 3 stay coordinated with each other.
  EXPECT_LT(std::abs(final_edge_error(1, 3)), kCoordinationBound);
}

TEST_F(NodeFleet, IdOutsideTheGraphIsBadInput) {
  for (int id : {0, 4}) {
    Member& m = members_[0];
    m.id = id;
    m.Start(dir_, scenario_, {});
    pids_.push_back(m.process.pid());
    ASSERT_TRUE(m.Wait());
    EXPECT_EQ(m.exit_code(), 2);
    const std::string log = read_text(m.log);
    EXPECT_NE(log.find("--id " + std::to_string(id) + " is not a robot of"), std::string::npos) << log;
    EXPECT_NE(log.find("(ids 1..3)"), std::string::npos) << log;
    EXPECT_FALSE(std::ifstream(m.out_dir + "/summary.json").good());
  }
}

TEST_F(NodeFleet, PeerThatNeverAppearsIsATimeoutNamingIt) {
  members_[0].id = 1;
  members_[0].Start(dir_, scenario_, {"--peer-timeout", "1"});
  pids_.push_back(members_[0].process.pid());
  ASSERT_TRUE(members_[0].Wait());
  EXPECT_EQ(members_[0].exit_code(), 3);
  const std::string log = read_text(members_[0].log);
  EXPECT_NE(log.find("fleet-member 1: neighbour(s) 2, 3 did not appear within 1 s"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_FALSE(std::ifstream(members_[0].out_dir + "/summary.json").good());
}

/// This test process playing robots 2 and 3 for a member 1: their writers, and a reader of robot 1 for each (member 1
/// waits until both neighbours read it).
struct FakeNeighbours {
  huygens::nodes::Participant participant;
  huygens::nodes::Publisher<huygens::nodes::msg::PathParameter> robot2, robot3;
  huygens::nodes::Subscription<huygens::nodes::msg::PathParameter> robot1_by_2, robot1_by_3;

  void Open() {
    using huygens::nodes::Qos;
    ASSERT_TRUE(participant.Open(huygens::testing::test_participant_options()).ok());
    const Qos qos = Qos::Default().with_liveliness_lease(kLease_s);
    ASSERT_TRUE(robot2.Open(participant, "/fleet/robot2/path_parameter", qos).ok());
    ASSERT_TRUE(robot3.Open(participant, "/fleet/robot3/path_parameter", qos).ok());
    ASSERT_TRUE(robot1_by_2.Open(participant, "/fleet/robot1/path_parameter", qos).ok());
    ASSERT_TRUE(robot1_by_3.Open(participant, "/fleet/robot1/path_parameter", qos).ok());
  }
  /// A consistent message of robot `id` at scenario time t: where the targets are (v_L = 1.5, s0 aside).
  static huygens::nodes::msg::PathParameter good(int id, double t) {
    huygens::nodes::msg::PathParameter m;
    m.header.stamp = huygens::nodes::to_time_msg(t);
    m.robot_id = static_cast<std::uint32_t>(id);
    m.s = 1.5 * t;
    m.has_s_dot = true;
    m.s_dot = 1.5;
    return m;
  }
};

TEST_F(NodeFleet, StaleMessagesAreDroppedByStamp) {
  // After each message, one stamped 1 s earlier that says s = -1000: used, it would drag robot 1's target back
  // beyond the divergence bound.
  FakeNeighbours fake;
  ASSERT_NO_FATAL_FAILURE(fake.Open());
  StartMembers({1}, {});
  const double end = start_at_ + kDuration_s / kTimeScale + 1.0;
  long long old_sent = 0;
  while (epoch_now() < end) {
    const double t = kTimeScale * (epoch_now() - start_at_);
    for (auto* p : {&fake.robot2, &fake.robot3}) {
      const int id = p == &fake.robot2 ? 2 : 3;
      EXPECT_TRUE(p->Publish(FakeNeighbours::good(id, t)).ok());
      if (t > 1.0) {
        huygens::nodes::msg::PathParameter old = FakeNeighbours::good(id, t - 1.0);
        old.s = -1000.0;
        EXPECT_TRUE(p->Publish(old).ok());
        ++old_sent;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (members_[0].process.WaitExit(0.0, &members_[0].wait_status)) break;
  }
  Json j;
  ASSERT_NO_FATAL_FAILURE(ExpectFirstMemberRanToTheEnd(&j));
  EXPECT_GT(j["messages"]["stale"].get<long long>(), 0);
  EXPECT_LE(j["messages"]["stale"].get<long long>(), old_sent);
  for (const Json& nb : j["neighbours"]) {
    EXPECT_LT(std::abs(nb["max_abs_coordination_error"].get<double>()), 10.0) << nb.dump();
  }
}

TEST_F(NodeFleet, MalformedMessagesAreCountedAndDropped) {
  // Wrong sender ids and non-finite values among good messages.
  using namespace huygens::nodes;
  FakeNeighbours fake;
  ASSERT_NO_FATAL_FAILURE(fake.Open());
  Publisher<msg::PathParameter>&robot2 = fake.robot2, &robot3 = fake.robot3;
  StartMembers({1}, {});
  const double end = start_at_ + kDuration_s / kTimeScale + 1.0;
  long long bad_sent = 0;
  msg::PathParameter good, wrong_id, nan_s, bad_stamp, nan_s_dot;
  for (int k = 0; epoch_now() < end; ++k) {
    const double t = kTimeScale * (epoch_now() - start_at_);
    good = FakeNeighbours::good(2, t);
    wrong_id = nan_s = bad_stamp = nan_s_dot = good;
    wrong_id.robot_id = 7;
    nan_s.s = std::nan("");
    bad_stamp.header.stamp.nanosec = 2'000'000'000u;  // not a builtin_interfaces/Time: nanosec >= 1e9
    nan_s_dot.s_dot = std::numeric_limits<double>::infinity();
    for (auto* p : {&robot2, &robot3}) {
      good.robot_id = nan_s.robot_id = nan_s_dot.robot_id = bad_stamp.robot_id = p == &robot2 ? 2u : 3u;
      EXPECT_TRUE(p->Publish(good).ok());
      if (k % 2 == 0 && t > 0.0) {
        EXPECT_TRUE(p->Publish(wrong_id).ok());
        EXPECT_TRUE(p->Publish(nan_s).ok());
        EXPECT_TRUE(p->Publish(nan_s_dot).ok());
        EXPECT_TRUE(p->Publish(bad_stamp).ok());
        bad_sent += 4;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (members_[0].process.WaitExit(0.0, &members_[0].wait_status)) break;
  }
  Json j;
  ASSERT_NO_FATAL_FAILURE(ExpectFirstMemberRanToTheEnd(&j));
  EXPECT_GT(j["messages"]["malformed"].get<long long>(), 0);
  EXPECT_LE(j["messages"]["malformed"].get<long long>(), bad_sent);
  EXPECT_GT(j["messages"]["received"].get<long long>(), 0);
  EXPECT_LT(j["robot"]["final_position_error_m"].get<double>(), 1.0);
}

/// `huygens launch fleet` on the test fleet for `duration_s` of scenario time at K = 10, in `dir`/launch.
struct Launch {
  ChildProcess process;
  std::string out_dir, log;
  int wait_status = -1;

  void Start(const TempDir& dir, const std::string& scenario, double duration_s) {
    out_dir = dir.file("launch");
    log = dir.file("launch.log");
    const std::string cmd = std::string("exec '") + HUYGENS_EXE + "' launch fleet '" + scenario + "' -o '" + out_dir +
                            "' --time-scale " + std::to_string(kTimeScale) + " --duration " +
                            std::to_string(duration_s) + " --domain-id " +
                            std::to_string(huygens::testing::test_domain_id()) + " > '" + log + "' 2>&1";
    ASSERT_TRUE(process.Start({"/bin/sh", "-c", cmd}));
  }
  bool Wait() { return process.WaitExit(kMemberExit_s, &wait_status); }
  int exit_code() const { return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1; }
  /// The launcher's children now (its members), from /proc.
  std::vector<pid_t> children() const {
    std::vector<pid_t> pids;
    std::ifstream in("/proc/" + std::to_string(process.pid()) + "/task/" + std::to_string(process.pid()) + "/children");
    for (long pid = 0; in >> pid;) pids.push_back(static_cast<pid_t>(pid));
    return pids;
  }
  /// Starts the launcher on the test fleet (kDuration_s) and waits until its kRobots members run; their pids.
  void StartWithMembers(const TempDir& dir, const std::string& scenario, std::vector<pid_t>* members) {
    ASSERT_NO_FATAL_FAILURE(Start(dir, scenario, kDuration_s));
    *members = WaitForMembers();
    ASSERT_EQ(members->size(), static_cast<std::size_t>(kRobots));
  }
  /// The members' pids, once their 3 processes run.
  std::vector<pid_t> WaitForMembers() const {
    for (int tries = 0; tries < 2000; ++tries) {
      const std::vector<pid_t> pids = children();
      if (pids.size() == static_cast<std::size_t>(kRobots)) return pids;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return children();
  }
};

/// Every member's exit code from the launcher's summary.json, by id.
std::vector<int> member_exit_codes(const Json& summary) {
  std::vector<int> codes;
  for (const Json& m : summary["members"]) codes.push_back(m.value("exit_code", -1));
  return codes;
}

TEST_F(NodeFleet, LaunchRunsEveryMemberAndJoinsTheirFiles) {
  Launch launch;
  std::vector<pid_t> members;
  ASSERT_NO_FATAL_FAILURE(launch.StartWithMembers(dir_, scenario_, &members));
  ASSERT_TRUE(launch.Wait()) << read_text(launch.log);
  EXPECT_EQ(launch.exit_code(), 0) << read_text(launch.log);
  for (pid_t pid : members) EXPECT_TRUE(ChildProcess::gone(pid)) << "member " << pid << " left behind";
  const Json j = read_json(launch.out_dir + "/summary.json");
  ASSERT_TRUE(j.is_object()) << read_text(launch.log);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(member_exit_codes(j), std::vector<int>({0, 0, 0}));
  ASSERT_EQ(j["coordination"].size(), 3u);
  for (const Json& e : j["coordination"]) {
    EXPECT_LT(std::abs(e["final_error"].get<double>()), kCoordinationBound) << e.dump();
  }
  for (int id = 1; id <= kRobots; ++id) {
    EXPECT_TRUE(std::ifstream(launch.out_dir + "/robot_" + std::to_string(id) + ".csv").good());
  }
  const std::string coordination = read_text(launch.out_dir + "/coordination.csv");
  EXPECT_EQ(coordination.rfind("t,s_1-s_2,d_1-d_2,s_1-s_3,d_1-d_3,s_2-s_3,d_2-d_3\n", 0), 0u) << coordination;
  EXPECT_EQ(std::count(coordination.begin(), coordination.end(), '\n'), 1 + 4001);
}

TEST_F(NodeFleet, LaunchExitsNonZeroWhenAMemberIsKilledAndTheOthersFinish) {
  Launch launch;
  std::vector<pid_t> members;
  ASSERT_NO_FATAL_FAILURE(launch.StartWithMembers(dir_, scenario_, &members));
  std::this_thread::sleep_for(std::chrono::duration<double>(kLaunchStart_s + 1.0));  // scenario t ~ 10 s
  ASSERT_EQ(::kill(members[1], SIGKILL), 0);
  ASSERT_TRUE(launch.Wait()) << read_text(launch.log);  // the others run to the end, then the launcher exits
  EXPECT_EQ(launch.exit_code(), 128 + SIGKILL) << read_text(launch.log);
  for (pid_t pid : members) EXPECT_TRUE(ChildProcess::gone(pid)) << "member " << pid << " left behind";
  const Json j = read_json(launch.out_dir + "/summary.json");
  ASSERT_TRUE(j.is_object()) << read_text(launch.log);
  EXPECT_EQ(j["status"], "failed");
  const std::vector<int> codes = member_exit_codes(j);
  EXPECT_EQ(std::count(codes.begin(), codes.end(), 0), 2) << j["message"];
  EXPECT_EQ(std::count(codes.begin(), codes.end(), 128 + SIGKILL), 1) << j["message"];
}

TEST_F(NodeFleet, LaunchStopsEveryMemberOnCtrlC) {
  Launch launch;
  std::vector<pid_t> members;
  ASSERT_NO_FATAL_FAILURE(launch.StartWithMembers(dir_, scenario_, &members));
  std::this_thread::sleep_for(std::chrono::duration<double>(kLaunchStart_s + 1.0));
  ASSERT_EQ(::kill(launch.process.pid(), SIGINT), 0);
  ASSERT_TRUE(launch.Wait()) << read_text(launch.log);
  EXPECT_EQ(launch.exit_code(), 130) << read_text(launch.log);
  for (pid_t pid : members) EXPECT_TRUE(ChildProcess::gone(pid)) << "member " << pid << " left behind";
  const Json j = read_json(launch.out_dir + "/summary.json");
  ASSERT_TRUE(j.is_object()) << read_text(launch.log);
  EXPECT_EQ(j["status"], "interrupted");
  for (const Json& m : j["members"]) {
    // Each member was stopped by the group's SIGTERM, wrote its files and said so.
    EXPECT_EQ(m.value("exit_code", -1), 128 + SIGTERM) << m.dump();
    ASSERT_TRUE(m["summary"].is_object()) << m.dump();
    EXPECT_EQ(m["summary"]["status"], "stopped");
    EXPECT_LT(m["summary"]["end_time_s"].get<double>(), kDuration_s);
  }
}

}  // namespace
