#pragma once
// Lane change: a lateral shift with the heading unchanged, built from four clothoids of equal arc length
// l with curvature 0 -> +k -> 0 -> -k -> 0 (mirrored for a negative offset). Curvature is continuous
// (piecewise linear), so the time-optimal profile over it is well defined. The shape depends only on
// the peak heading theta_m = k l; the forward distance and the offset both scale with l.
//
// Closed form. The curvature is odd about the midpoint and each half is even about its own middle, so the
// path is point-symmetric about its midpoint and each half mirror-symmetric: with D = I(0, theta_m / l^2, l)
// (clothoid.hpp) the first piece's displacement, the end point is
//   E = 2 (D + e^{i theta_m} conj(D)) = 4 e^{i theta_m / 2} Re(e^{-i theta_m / 2} D),
// a real multiple of e^{i theta_m / 2}: the chord points exactly along theta_m / 2. Hence
//   offset / length = tan(theta_m / 2),   theta_m = 2 atan(|offset| / length),
//   length = 4 cos(theta_m / 2) Re(e^{-i theta_m / 2} D(l)),   linear in l,
// one Fresnel evaluation and no iteration, no allocation.
#include <array>
#include <string>

#include "huygens/planner/composite_path.hpp"

namespace huygens {

/// The bound on |offset| / length: tan(theta_max / 2) = 0.8541 with the peak heading theta_m kept below
/// theta_max = 0.45 pi (beyond it the manoeuvre drives sideways rather than forward).
double lane_change_max_ratio();

/// True when a lane change of this offset over this forward length exists (0 < |offset| < ratio limit
/// times length); otherwise explains why in *why ("offset 3 m is too large for length 2 m ...").
bool lane_change_feasible(double offset_m, double length_m, std::string* why);

/// The four clothoid pieces (segment_index set on each) of a feasible lane change, in closed form (header).
std::array<PieceDesc, 4> lane_change_pieces(double offset_m, double length_m, int segment_index);

}  // namespace huygens
