#pragma once
// The communication graph of a fleet: undirected, robots 0..n-1 (robot ids 1..n outside the library), stored as
// sorted adjacency lists (compressed rows), so that one coordination step costs O(n + edges), never O(n^2).
// Its Laplacian L (eq. (10) of the coordination paper) is applied through the lists: (L s)_i = sum_{j in N_i}(s_i -
// s_j).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/status.hpp"

namespace huygens {

class CommGraph {
 public:
  CommGraph() = default;

  /// Builds the graph of `n` robots from undirected edges (0-based). kBadInput for a robot out of range, a self
  /// loop or a repeated edge, each named with its 1-based ids.
  static Status Make(int n, const std::vector<std::pair<int, int>>& edges, CommGraph* out);

  int size() const { return n_; }
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }  ///< as given, i < j
  /// Neighbours of robot i: neighbours()[offset(i) .. offset(i + 1)).
  const std::vector<int>& neighbours() const { return neighbours_; }
  int offset(int i) const { return offsets_[i]; }
  int degree(int i) const { return offsets_[i + 1] - offsets_[i]; }

  bool connected() const;
  /// The robots not reachable from robot 0 (0-based), empty when connected.
  std::vector<int> unreachable() const;

 private:
  int n_ = 0;
  std::vector<std::pair<int, int>> edges_;
  std::vector<int> offsets_{0};
  std::vector<int> neighbours_;
};

/// Edge sets of common topologies (0-based): 1-2-...-n, a ring (n >= 3; a line for n = 2), every pair.
std::vector<std::pair<int, int>> line_edges(int n);
std::vector<std::pair<int, int>> ring_edges(int n);
std::vector<std::pair<int, int>> complete_edges(int n);
/// A connected random graph (seeded): a random spanning tree (each robot k >= 1 joins a random earlier one) plus
/// `extra_edges` distinct random edges where the graph has room for them.
std::vector<std::pair<int, int>> random_connected_edges(int n, int extra_edges, std::uint64_t seed);

}  // namespace huygens
