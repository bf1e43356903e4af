#pragma once
// Lane change: a lateral shift with the heading unchanged, built from four clothoids of equal arc length
// l with curvature 0 -> +k -> 0 -> -k -> 0 (mirrored for a negative offset). Curvature is continuous
// (piecewise linear), so the time-optimal profile over it is well defined. The shape depends only on
// the peak heading theta_m = k l; the forward distance and the offset both scale with l. Given
// (offset, length) the builder solves offset/length = Y(theta_m)/X(theta_m) for theta_m in (0, pi/2) by
// bisection on the exact (Fresnel) geometry, then l = length / X(theta_m).
#include <string>
#include <vector>

#include "huygens/planner/composite_path.hpp"

namespace huygens {

/// True when a lane change of this offset over this forward length exists (0 < |offset| < ratio limit
/// times length); otherwise explains why in *why ("offset 3 m is too large for length 2 m ...").
bool lane_change_feasible(double offset_m, double length_m, std::string* why);

/// The four clothoid pieces (segment_index set on each) of a feasible lane change.
std::vector<PieceDesc> lane_change_pieces(double offset_m, double length_m, int segment_index);

}  // namespace huygens
