#pragma once
// Encoder resolution from the data (issue 20): when a log gives angles in radians without counts per revolution,
// are they quantised, and how finely? The angles of an encoder are phi = offset + n q (n whole); their steps
// phi_{k+1} - phi_k are then whole multiples of q. detect_angle_lattice takes the smallest nonzero step of both
// angle columns as a candidate q0, and q = q0 / m for the smallest m in 1..kMaxLatticeDivisor for which every step
// is within kLatticeTolerance (in counts of q) of a whole multiple of q; with kMinLatticeSteps nonzero steps at
// least. Found: counts_per_rev = 2 pi / q, rounded to a whole number when within kLatticeTolerance relative.
// Otherwise the angles "look continuous" (filtered, interpolated or floating-point angles). Steps are compared in
// counts, so an offset of the lattice does not matter.
#include <cstddef>

#include "huygens/estimation/wheel_log.hpp"

namespace huygens {

inline constexpr double kLatticeTolerance = 1e-6;  ///< counts (the angles of a CSV are written to 17 digits)
inline constexpr int kMaxLatticeDivisor = 8;       ///< the smallest step may be up to 8 counts (fast wheels)
inline constexpr std::size_t kMinLatticeSteps = 20;

struct AngleLattice {
  bool found = false;
  double resolution_rad = 0.0;         ///< q; 0 when not found
  double counts_per_rev = 0.0;         ///< 2 pi / q (whole when close to one); 0 when not found
  std::size_t steps = 0;               ///< nonzero steps examined
  double worst_residual_counts = 0.0;  ///< largest distance of a step from a whole multiple of q (found) or q0
};

AngleLattice detect_angle_lattice(const WheelLog& log);

}  // namespace huygens
