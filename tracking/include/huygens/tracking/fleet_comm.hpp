#pragma once
// What the robots of a fleet tell each other, and the channel that carries it. A robot sees only its own state
// and the messages its neighbours sent it (coordination paper, Section 3.2: robots exchange their path parameter
// s_j, and here optionally its rate s_j'). The message is plain data that a real middleware could carry; the
// simulated channel delivers each message to each neighbour after a fixed delay tau and may drop it (seeded packet
// loss). Cost per step: O(directed edges); memory: O(directed edges x tau / sample time).
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "huygens/tracking/fleet_graph.hpp"

namespace huygens {

struct FleetMessage {
  int robot_id = 0;      ///< sender (1-based)
  double stamp_s = 0.0;  ///< sender's clock when sent (clocks are synchronised, as (15)-(17) of the paper require)
  double s = 0.0;        ///< path parameter s_j
  bool has_s_dot = false;
  double s_dot = 0.0;  ///< s_j' (when has_s_dot)
};

struct ChannelOptions {
  double delay_s = 0.0;      ///< tau >= 0: a message sent at t is delivered at t + tau
  double packet_loss = 0.0;  ///< probability in [0, 1) that one message to one neighbour is lost
  std::uint64_t seed = 1;    ///< of the losses
};

/// The simulated network over a CommGraph: one FIFO queue per directed edge.
class MessageChannel {
 public:
  /// `initial[i]` is what robot i's neighbours know of it before the first delivery (the hand-shake at start).
  MessageChannel(const CommGraph& graph, const ChannelOptions& options, const std::vector<FleetMessage>& initial);

  /// Robot `from` (0-based) sends `message` to each of its neighbours.
  void send(int from, const FleetMessage& message);
  /// Delivers every message due by time t (stamp + tau <= t).
  void deliver(double t_s);
  /// The latest message robot i holds from its k-th neighbour (graph.neighbours()[offset(i) + k]).
  const FleetMessage& latest(int i, int k) const { return latest_[graph_.offset(i) + k]; }
  /// Messages lost so far.
  long long lost() const { return lost_; }

 private:
  const CommGraph& graph_;
  ChannelOptions options_;
  std::vector<int> reverse_;                     ///< slot of edge (i -> j) in j's list, per slot of i's list
  std::vector<std::deque<FleetMessage>> queue_;  ///< per receiving slot
  std::vector<FleetMessage> latest_;             ///< per receiving slot
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  long long lost_ = 0;
};

}  // namespace huygens
