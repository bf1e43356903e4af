// The peer process of the two-process tests (tests/nodes/test_two_processes.cpp, test_malformed.cpp):
//   nodes_test_peer MODE DOMAIN_ID LIFETIME_S
// runs MODE on DOMAIN_ID with the shipped configuration until SIGTERM or LIFETIME_S, then exits 0 (2 on bad
// arguments, 3 when DDS does not start). Modes:
//   echo        tests/nodes/echo_loop.hpp: Twist on /robot1/cmd_vel -> Odometry on /robot1/odom
//   mirror      every message type: what arrives on /mirror/in/NAME goes back on /mirror/out/NAME
//   alive       PathParameter on /fleet/robot2/path_parameter at 20 Hz, liveliness lease kPeerLease_s
// (The writers of wrong types are another program, wrong_writer_main.cpp: their C types carry the names of ours.)
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "huygens/nodes/wait_set.hpp"
#include "nodes/echo_loop.hpp"
#include "nodes/peer/peer_modes.hpp"
#include "nodes/sample_messages.hpp"

namespace {

using namespace huygens;
namespace n = huygens::nodes;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// One mirrored message type.
struct MirrorBase {
  virtual ~MirrorBase() = default;
  virtual void pump() = 0;
};
template <class M>
struct Mirror : MirrorBase {
  n::Subscription<M> in;
  n::Publisher<M> out;
  void pump() override {
    M m;
    while (in.Take(&m)) out.Publish(m);
  }
};

int run_mirror(const n::Participant& p, const Deadline& until) {
  std::vector<std::unique_ptr<MirrorBase>> mirrors;
  n::WaitSet ws;
  bool ok = true;
  testing::for_each_message_type([&](auto tag) {
    using M = typename decltype(tag)::type;
    auto m = std::make_unique<Mirror<M>>();
    const std::string name = testing::short_type_name(M::kRosType);
    ok = ok && m->in.Open(p, std::string(testing::kMirrorIn) + name).ok() &&
         m->out.Open(p, std::string(testing::kMirrorOut) + name).ok() && ws.Attach(m->in).ok();
    mirrors.push_back(std::move(m));
  });
  if (!ok) return 3;
  while (!until.expired()) {
    ws.Wait(until);
    for (auto& m : mirrors) m->pump();
  }
  return 0;
}

int run_alive(const n::Participant& p, const Deadline& until) {
  n::Publisher<n::msg::PathParameter> pub;
  if (!pub.Open(p, testing::kAliveTopic, testing::alive_qos()).ok()) return 3;
  n::msg::PathParameter m;
  m.robot_id = 2;
  while (!until.expired()) {
    m.s += 0.01;
    pub.Publish(m);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s echo|mirror|alive DOMAIN_ID LIFETIME_S\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  if (mode != "echo" && mode != "mirror" && mode != "alive") {
    std::fprintf(stderr, "peer: unknown mode '%s'\n", mode.c_str());
    return 2;
  }
  const int domain = std::atoi(argv[2]);
  const double lifetime_s = std::atof(argv[3]);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  const Deadline until = Deadline::after(lifetime_s, &g_stop);
  n::ParticipantOptions options;
  options.domain_id = domain;
  n::Participant p;
  if (const Status s = p.Open(options); !s.ok()) {
    std::fprintf(stderr, "peer: %s\n", s.message.c_str());
    return 3;
  }
  if (mode == "echo") return testing::run_echo(p, until) < 0 ? 3 : 0;
  if (mode == "mirror") return run_mirror(p, until);
  return run_alive(p, until);
}
