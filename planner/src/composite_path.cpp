#include "huygens/planner/composite_path.hpp"

#include <algorithm>
#include <cmath>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/clothoid.hpp"
#include "huygens/planner/path_spec.hpp"

namespace huygens {
namespace {

Pose2 advance_curve(const PathPiece& p, double ds) {
  const std::complex<double> d = clothoid_displacement(p.kappa0_per_m, p.sigma_per_m2, ds);
  const std::complex<double> rotated = std::polar(1.0, p.start.theta_rad) * d;
  return {p.start.x_m + rotated.real(), p.start.y_m + rotated.imag(),
          p.start.theta_rad + p.kappa0_per_m * ds + 0.5 * p.sigma_per_m2 * ds * ds};
}

}  // namespace

const char* segment_type_name(SegmentType type) {
  switch (type) {
    case SegmentType::kLine:
      return "line";
    case SegmentType::kArc:
      return "arc";
    case SegmentType::kLaneChange:
      return "lane_change";
    case SegmentType::kTurn:
      return "turn";
  }
  return "?";
}

CompositePath::CompositePath(const Pose2& start, const std::vector<PieceDesc>& pieces) : start_(start), end_(start) {
  for (const PieceDesc& d : pieces) {
    if (d.kind == PieceKind::kCurve && !(d.length_m > tol::kLengthEps)) continue;
    if (d.kind == PieceKind::kTurn && !(std::abs(d.turn_angle_rad) > tol::kAngleEps)) continue;
    PathPiece p;
    p.kind = d.kind;
    p.role = d.role;
    p.segment_index = d.segment_index;
    p.s0_m = length_m_;
    p.start = end_;
    if (d.kind == PieceKind::kCurve) {
      p.length_m = d.length_m;
      p.kappa0_per_m = d.kappa0_per_m;
      p.sigma_per_m2 = d.sigma_per_m2;
      end_ = advance_curve(p, p.length_m);
      length_m_ += p.length_m;
    } else {
      p.turn_angle_rad = d.turn_angle_rad;
      end_.theta_rad += d.turn_angle_rad;
    }
    pieces_.push_back(p);
  }
}

PathPoint CompositePath::eval_piece(std::size_t index, double ds) const {
  const PathPiece& p = pieces_.at(index);
  if (p.kind == PieceKind::kTurn) {
    Pose2 pose = p.start;
    pose.theta_rad += p.turn_angle_rad;
    return {pose, 0.0, 0.0};
  }
  ds = std::clamp(ds, 0.0, p.length_m);
  return {advance_curve(p, ds), p.kappa_at(ds), p.sigma_per_m2};
}

PathPoint CompositePath::eval(double s) const {
  if (pieces_.empty()) return {start_, 0.0, 0.0};
  s = std::clamp(s, 0.0, length_m_);
  // Last piece starting at or before s: after every turn sitting at s.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                             [](double value, const PathPiece& p) { return value < p.s0_m; });
  const std::size_t index = (it == pieces_.begin()) ? 0 : static_cast<std::size_t>(it - pieces_.begin()) - 1;
  return eval_piece(index, s - pieces_[index].s0_m);
}

double CompositePath::total_turning() const {
  double total = 0.0;
  for (const PathPiece& p : pieces_) {
    if (p.kind == PieceKind::kTurn) {
      total += std::abs(p.turn_angle_rad);
      continue;
    }
    // |kappa| is linear: integrate |kappa0 + sigma u| exactly, splitting at its zero.
    const double k0 = p.kappa0_per_m, k1 = p.kappa1();
    if (k0 * k1 >= 0) {
      total += 0.5 * (std::abs(k0) + std::abs(k1)) * p.length_m;
    } else {
      const double z = -k0 / p.sigma_per_m2;
      total += 0.5 * std::abs(k0) * z + 0.5 * std::abs(k1) * (p.length_m - z);
    }
  }
  return total;
}

}  // namespace huygens
