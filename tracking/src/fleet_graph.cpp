#include "huygens/tracking/fleet_graph.hpp"

#include <algorithm>
#include <random>
#include <set>

namespace huygens {

Status CommGraph::Make(int n, const std::vector<std::pair<int, int>>& edges, CommGraph* out) {
  if (n < 1) return Status::BadInput("graph: a fleet needs at least one robot, got " + std::to_string(n));
  std::set<std::pair<int, int>> seen;
  CommGraph g;
  g.n_ = n;
  std::vector<int> degree(n, 0);
  for (const auto& [a, b] : edges) {
    const std::string name = "graph: edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1);
    if (a < 0 || b < 0 || a >= n || b >= n)
      return Status::BadInput(name + " names a robot outside 1.." + std::to_string(n));
    if (a == b) return Status::BadInput(name + " is a self loop");
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    if (!seen.insert(key).second) return Status::BadInput(name + " is repeated");
    g.edges_.push_back(key);
    ++degree[a];
    ++degree[b];
  }
  g.offsets_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) g.offsets_[i + 1] = g.offsets_[i] + degree[i];
  g.neighbours_.assign(g.offsets_[n], 0);
  std::vector<int> fill(g.offsets_.begin(), g.offsets_.end() - 1);
  for (const auto& [a, b] : g.edges_) {
    g.neighbours_[fill[a]++] = b;
    g.neighbours_[fill[b]++] = a;
  }
  for (int i = 0; i < n; ++i)
    std::sort(g.neighbours_.begin() + g.offsets_[i], g.neighbours_.begin() + g.offsets_[i + 1]);
  *out = std::move(g);
  return Status::Ok();
}

std::vector<int> CommGraph::unreachable() const {
  std::vector<char> seen(n_, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int k = offsets_[i]; k < offsets_[i + 1]; ++k) {
      if (!seen[neighbours_[k]]) {
        seen[neighbours_[k]] = 1;
        stack.push_back(neighbours_[k]);
      }
    }
  }
  std::vector<int> out;
  for (int i = 0; i < n_; ++i) {
    if (!seen[i]) out.push_back(i);
  }
  return out;
}

bool CommGraph::connected() const { return n_ >= 1 && unreachable().empty(); }

std::vector<std::pair<int, int>> line_edges(int n) {
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i + 1 < n; ++i) e.emplace_back(i, i + 1);
  return e;
}

std::vector<std::pair<int, int>> ring_edges(int n) {
  std::vector<std::pair<int, int>> e = line_edges(n);
  if (n >= 3) e.emplace_back(0, n - 1);
  return e;
}

std::vector<std::pair<int, int>> complete_edges(int n) {
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) e.emplace_back(i, j);
  }
  return e;
}

std::vector<std::pair<int, int>> random_connected_edges(int n, int extra_edges, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::set<std::pair<int, int>> set;
  for (int k = 1; k < n; ++k) {
    const int j = std::uniform_int_distribution<int>(0, k - 1)(rng);
    set.insert({j, k});
  }
  const long long room = static_cast<long long>(n) * (n - 1) / 2 - static_cast<long long>(set.size());
  const long long want = std::min<long long>(extra_edges, room);
  std::uniform_int_distribution<int> pick(0, std::max(0, n - 1));
  for (long long added = 0; added < want;) {
    const int a = pick(rng), b = pick(rng);
    if (a == b) continue;
    if (set.insert({std::min(a, b), std::max(a, b)}).second) ++added;
  }
  return {set.begin(), set.end()};
}

}  // namespace huygens
