// Round-trip latency of cmd_vel -> odom (docs/ros2.md): a Twist goes out, the echo (tests/nodes/echo_loop.hpp) sends
// back an Odometry carrying it, and the time until it is back is one round trip; 10,000 of them, one after the other.
//   BM_RoundTripQueue         the same work through a plain function call and two queues: no middleware
//   BM_RoundTripDdsThread     DDS, the echo in a thread of this process (a second participant: Cyclone's local path)
//   BM_RoundTripDdsProcess    DDS, the echo in another process on loopback (this program, started with --echo)
// Reported: the mean (Google Benchmark's time, manual), and the counters median_us and p99_us of the round trips, and
// lost (round trips whose odometry, best effort, never came back within kLostAfter_s; not in the statistics).
// The domain id is the tests' (tests/nodes/dds_test_support.hpp: 100 + pid mod 133), the configuration the shipped one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <string>
#include <thread>
#include <vector>

#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "nodes/child_process.hpp"
#include "nodes/dds_test_support.hpp"
#include "nodes/echo_loop.hpp"

namespace {

using namespace huygens;
namespace n = huygens::nodes;
using Clock = std::chrono::steady_clock;

constexpr int kRoundTrips = 10000;
/// A round trip whose answer has not come after this long is lost [s].
constexpr double kLostAfter_s = 1.0;
/// Bound on discovery and on the echo process's life [s].
constexpr double kSetup_s = 10.0;
constexpr double kEchoLifetime_s = 600.0;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

/// Median and 99th percentile of `us` into the counters of `state`.
void report(benchmark::State& state, std::vector<double> us, int lost) {
  if (us.empty()) {
    state.SkipWithError("no round trip came back");
    return;
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  state.counters["lost"] = lost;
}

double microseconds_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// What the echo does to one command, without middleware.
n::msg::Odometry echo_of(const n::msg::Twist& twist) {
  n::msg::Odometry out;
  out.header.frame_id = "odom";
  out.child_frame_id = "base_link";
  out.header.stamp =
      n::to_time_msg(std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
  out.twist.twist = twist;
  return out;
}

void BM_RoundTripQueue(benchmark::State& state) {
  std::deque<n::msg::Twist> commands;
  std::deque<n::msg::Odometry> odometry;
  std::vector<double> us;
  us.reserve(kRoundTrips);
  n::msg::Twist twist;
  int i = 0;
  for (auto _ : state) {
    twist.linear.x = ++i;
    const Clock::time_point t0 = Clock::now();
    commands.push_back(twist);
    odometry.push_back(echo_of(commands.front()));  // the echo's side
    commands.pop_front();
    const n::msg::Odometry back = odometry.front();
    odometry.pop_front();
    benchmark::DoNotOptimize(back);
    const double dt = microseconds_since(t0);
    us.push_back(dt);
    state.SetIterationTime(dt * 1e-6);
  }
  report(state, us, 0);
}
BENCHMARK(BM_RoundTripQueue)->Iterations(kRoundTrips)->UseManualTime()->Unit(benchmark::kMicrosecond);

/// Round trips through a running echo: `participant` publishes the commands and reads the odometry.
void round_trips(benchmark::State& state, const n::Participant& participant) {
  n::Publisher<n::msg::Twist> cmd;
  n::Subscription<n::msg::Odometry> odom;
  if (!cmd.Open(participant, testing::kEchoCommandTopic, n::Qos::Default()).ok() ||
      !odom.Open(participant, testing::kEchoOdometryTopic, n::Qos::SensorData()).ok()) {
    state.SkipWithError("cannot open the endpoints");
    return;
  }
  if (!cmd.WaitForSubscriptions(1, Deadline::after(kSetup_s)) ||
      !odom.WaitForPublications(1, Deadline::after(kSetup_s))) {
    state.SkipWithError("the echo was not discovered");
    return;
  }
  // Until the echo's writer has matched this reader, its answers reach nobody: resend a first command until one comes.
  n::msg::Twist twist;
  n::msg::Odometry back;
  bool answered = false;
  const Deadline setup = Deadline::after(kSetup_s);
  while (!answered && !setup.expired()) {
    cmd.Publish(twist);
    const Deadline resend = setup.within(0.05);
    while (!answered && odom.Wait(resend)) {
      while (odom.Take(&back)) answered = true;
    }
  }
  if (!answered) {
    state.SkipWithError("the echo did not answer");
    return;
  }
  std::vector<double> us;
  us.reserve(kRoundTrips);
  int lost = 0, i = 0;
  for (auto _ : state) {
    twist.linear.x = ++i;
    const Clock::time_point t0 = Clock::now();
    cmd.Publish(twist);
    const Deadline deadline = Deadline::after(kLostAfter_s);
    bool done = false;
    while (!done && odom.Wait(deadline)) {
      while (odom.Take(&back)) done = done || back.twist.twist.linear.x == twist.linear.x;
    }
    const double dt = microseconds_since(t0);
    state.SetIterationTime(dt * 1e-6);
    if (done) {
      us.push_back(dt);
    } else {
      ++lost;
    }
  }
  report(state, us, lost);
}

n::ParticipantOptions bench_options() {
  n::ParticipantOptions o;
  o.domain_id = testing::test_domain_id();
  return o;
}

void BM_RoundTripDdsThread(benchmark::State& state) {
  n::Participant here, there;
  if (!here.Open(bench_options()).ok() || !there.Open(bench_options()).ok()) {
    state.SkipWithError("no participant");
    return;
  }
  std::atomic<bool> stop{false};
  std::thread echo([&] { testing::run_echo(there, Deadline::after(kEchoLifetime_s, &stop)); });
  round_trips(state, here);
  stop.store(true);
  echo.join();
}
BENCHMARK(BM_RoundTripDdsThread)->Iterations(kRoundTrips)->UseManualTime()->Unit(benchmark::kMicrosecond);

std::string g_self;  // this program, for the echo process

void BM_RoundTripDdsProcess(benchmark::State& state) {
  n::Participant here;
  if (!here.Open(bench_options()).ok()) {
    state.SkipWithError("no participant");
    return;
  }
  testing::ChildProcess echo;
  if (!echo.Start({g_self, "--echo", std::to_string(testing::test_domain_id()), std::to_string(kEchoLifetime_s)})) {
    state.SkipWithError("cannot start the echo process");
    return;
  }
  round_trips(state, here);
  echo.Stop();
}
BENCHMARK(BM_RoundTripDdsProcess)->Iterations(kRoundTrips)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--echo") == 0) {  // the echo process: --echo DOMAIN_ID LIFETIME_S
    std::signal(SIGTERM, on_signal);
    n::ParticipantOptions o;
    o.domain_id = std::atoi(argv[2]);
    n::Participant p;
    if (!p.Open(o).ok()) return 3;
    return testing::run_echo(p, Deadline::after(std::atof(argv[3]), &g_stop)) < 0 ? 3 : 0;
  }
  g_self = "/proc/self/exe";
  char path[4096];
  const ssize_t len = ::readlink("/proc/self/exe", path, sizeof(path) - 1);
  if (len > 0) g_self.assign(path, static_cast<std::size_t>(len));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
