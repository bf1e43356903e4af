#pragma once
// CompositePath: a sequence of pieces with piecewise-linear curvature (lines, arcs, clothoids) and turns
// in place, parameterised by arc length and evaluated exactly at any s (clothoids through Fresnel
// integrals, see clothoid.hpp). Position and heading are continuous by construction.
#include <vector>

#include "huygens/model/pose.hpp"

namespace huygens {

enum class PieceKind {
  kCurve,  ///< kappa(s) = kappa0 + sigma (s - s0): a line (kappa0 = sigma = 0), an arc (sigma = 0) or a clothoid
  kTurn,   ///< rotation in place by turn_angle_rad, zero length
};

/// Where a piece came from.
enum class PieceRole {
  kSegment,     ///< part of the requested segment `segment_index`
  kTransition,  ///< a clothoid inserted at the junction before segment `segment_index`
};

struct PathPiece {
  PieceKind kind = PieceKind::kCurve;
  PieceRole role = PieceRole::kSegment;
  int segment_index = 0;        ///< index into the requested segments
  double s0_m = 0.0;            ///< arc length at the start of the piece
  double length_m = 0.0;        ///< arc length (0 for a turn)
  double kappa0_per_m = 0.0;    ///< curvature at the start
  double sigma_per_m2 = 0.0;    ///< d kappa / d s, constant over the piece
  double turn_angle_rad = 0.0;  ///< kTurn only
  Pose2 start;                  ///< pose at the start of the piece

  double kappa_at(double ds) const { return kappa0_per_m + sigma_per_m2 * ds; }
  double kappa1() const { return kappa_at(length_m); }
};

/// Pose and curvature at one arc length.
struct PathPoint {
  Pose2 pose;
  double kappa_per_m = 0.0;
  double dkappa_ds_per_m2 = 0.0;
};

/// Description of one piece to append: geometry only; poses and s are derived.
struct PieceDesc {
  PieceKind kind = PieceKind::kCurve;
  PieceRole role = PieceRole::kSegment;
  int segment_index = 0;
  double length_m = 0.0;
  double kappa0_per_m = 0.0;
  double sigma_per_m2 = 0.0;
  double turn_angle_rad = 0.0;
};

class CompositePath {
 public:
  CompositePath() = default;
  /// Chains the pieces from `start`; zero-length curves and zero-angle turns are dropped.
  CompositePath(const Pose2& start, const std::vector<PieceDesc>& pieces);

  const std::vector<PathPiece>& pieces() const { return pieces_; }
  double length() const { return length_m_; }
  const Pose2& start_pose() const { return start_; }
  const Pose2& end_pose() const { return end_; }
  bool empty() const { return pieces_.empty(); }

  /// Exact evaluation at local arc length `ds` (0 <= ds <= length) of piece `index`; for a turn, `ds` is
  /// ignored and the pose after the rotation is returned.
  PathPoint eval_piece(std::size_t index, double ds) const;
  /// Exact evaluation at arc length s (clamped to [0, length]). At an s shared by a turn, the pose after
  /// every turn at that s is returned.
  PathPoint eval(double s) const;

  /// Total absolute heading change over the path (turns included) [rad].
  double total_turning() const;

 private:
  Pose2 start_;
  Pose2 end_;
  double length_m_ = 0.0;
  std::vector<PathPiece> pieces_;
};

}  // namespace huygens
