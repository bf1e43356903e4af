#include "huygens/tracking/fleet_comm.hpp"

#include <algorithm>

namespace huygens {
namespace {
constexpr double kStampEps_s = 1e-9;  // a message due at t (stamp + tau == t up to round-off) is delivered at t
}

MessageChannel::MessageChannel(const CommGraph& graph, const ChannelOptions& options,
                               const std::vector<FleetMessage>& initial)
    : graph_(graph), options_(options), rng_(options.seed) {
  const int slots = static_cast<int>(graph.neighbours().size());
  reverse_.assign(slots, 0);
  queue_.assign(slots, {});
  latest_.assign(slots, {});
  const std::vector<int>& nb = graph.neighbours();
  for (int i = 0; i < graph.size(); ++i) {
    for (int k = graph.offset(i); k < graph.offset(i + 1); ++k) {
      const int j = nb[k];
      const auto first = nb.begin() + graph.offset(j), last = nb.begin() + graph.offset(j + 1);
      reverse_[k] = static_cast<int>(std::lower_bound(first, last, i) - nb.begin());  // i in j's sorted list
      latest_[k] = initial[j];
    }
  }
}

void MessageChannel::send(int from, const FleetMessage& message) {
  for (int k = graph_.offset(from); k < graph_.offset(from + 1); ++k) {
    if (options_.packet_loss > 0.0 && uniform_(rng_) < options_.packet_loss) {
      ++lost_;
      continue;
    }
    queue_[reverse_[k]].push_back(message);
  }
}

void MessageChannel::deliver(double t_s) {
  for (std::size_t k = 0; k < queue_.size(); ++k) {
    std::deque<FleetMessage>& q = queue_[k];
    while (!q.empty() && q.front().stamp_s + options_.delay_s <= t_s + kStampEps_s) {
      latest_[k] = q.front();
      q.pop_front();
    }
  }
}

}  // namespace huygens
