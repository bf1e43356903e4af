#pragma once
// Tolerances, named once per quantity (STYLE.md item 5). Every comparison against a limit or
// a geometric identity in the library uses one of these, never a bare literal.

namespace huygens::tol {

/// Relative slack allowed on a hard limit (|v| <= v_max (1 + kLimitRel)): docs/design.md, "Limits are hard".
inline constexpr double kLimitRel = 1e-9;
/// Arc length below which a path piece is treated as empty [m].
inline constexpr double kLengthEps = 1e-12;
/// Curvature below which a piece is a straight line [1/m].
inline constexpr double kCurvatureEps = 1e-12;
/// Heading below which a turn in place is empty [rad].
inline constexpr double kAngleEps = 1e-12;
/// Angular velocity below which the odometry update is treated as straight [rad/s].
inline constexpr double kOmegaEps = 1e-12;
/// A quotient duration / sample time within this many samples above a whole number counts as that number
/// (sample_count, model/sampling.hpp): the round-off of the division, e.g. 0.14 / 0.02 = 7.000000000000001.
inline constexpr double kSampleCountEps = 1e-9;
/// Quadrature error allowed on the true pose over one sample of a closed loop [m] (unicycle_interval.hpp's proven
/// bound): below the round-off of a position of a metre or more (2.2e-16 m per metre), so the pose is exact to it.
inline constexpr double kPoseQuadrature_m = 1e-16;

}  // namespace huygens::tol
