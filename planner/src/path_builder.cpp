#include "huygens/planner/path_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/lane_change.hpp"

namespace huygens {
namespace {

/// The exact pieces of one requested segment, and what the transition logic needs to know about it.
struct SegmentGeometry {
  std::vector<PieceDesc> pieces;
  bool is_turn = false;
  bool shortenable = false;  ///< line or arc: a transition may take length from it
  double length_m = 0.0;
  double kappa_start = 0.0;
  double kappa_end = 0.0;
};

std::string describe(std::size_t index, const SegmentSpec& seg) {
  std::ostringstream os;
  os << "segment " << index + 1 << " (" << segment_type_name(seg.type) << "): ";
  return os.str();
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

SegmentGeometry segment_geometry(const SegmentSpec& seg, int index) {
  SegmentGeometry g;
  PieceDesc d;
  d.segment_index = index;
  switch (seg.type) {
    case SegmentType::kLine:
      d.length_m = seg.length_m;
      g.shortenable = true;
      break;
    case SegmentType::kArc:
      d.length_m = seg.radius_m * std::abs(seg.angle_rad);
      d.kappa0_per_m = (seg.angle_rad > 0 ? 1.0 : -1.0) / seg.radius_m;
      g.shortenable = true;
      break;
    case SegmentType::kTurn:
      d.kind = PieceKind::kTurn;
      d.turn_angle_rad = seg.angle_rad;
      g.is_turn = true;
      break;
    case SegmentType::kLaneChange: {
      const std::array<PieceDesc, 4> lane = lane_change_pieces(seg.offset_m, seg.length_m, index);
      g.pieces.assign(lane.begin(), lane.end());
      for (const PieceDesc& p : g.pieces) g.length_m += p.length_m;
      return g;  // curvature 0 at both ends
    }
  }
  g.pieces.push_back(d);
  g.length_m = d.length_m;
  g.kappa_start = g.kappa_end = d.kappa0_per_m;
  return g;
}

// Heading is rounded by curvature x ulp(s) ~ curvature x s x 1.1e-16 where s is the absolute arc length:
// curvature x path length up to this keeps it near 1e-10 rad, a tenth of the checker's heading tolerance.
constexpr double kMaxCurvatureTimesLength = 1e6;

// What is wrong with one segment on its own, "" when nothing is (messages are formatted only then).
std::string segment_problem(const SegmentSpec& seg) {
  const auto say = [](const auto&... parts) {
    std::ostringstream os;
    (os << ... << parts);
    return os.str();
  };
  const bool angle_ok = std::isfinite(seg.angle_rad) && std::abs(seg.angle_rad) > tol::kAngleEps;
  switch (seg.type) {
    case SegmentType::kLine:
      if (!positive(seg.length_m)) return say("length ", seg.length_m, " m must be positive");
      // A shorter line would be dropped as round-off (CompositePath), leaving a path of no length.
      if (!(seg.length_m > tol::kLengthEps)) {
        return say("length ", seg.length_m, " m must exceed ", tol::kLengthEps, " m");
      }
      break;
    case SegmentType::kArc:
      if (!positive(seg.radius_m)) return say("radius ", seg.radius_m, " m must be positive");
      if (!angle_ok) return say("angle ", seg.angle_rad, " rad must be finite and non-zero");
      if (!(seg.radius_m * std::abs(seg.angle_rad) > tol::kLengthEps)) {
        return say("length ", seg.radius_m * std::abs(seg.angle_rad), " m (radius x angle) must exceed ",
                   tol::kLengthEps, " m");
      }
      break;
    case SegmentType::kTurn:
      if (!angle_ok) return say("angle ", seg.angle_rad, " rad must be finite and non-zero");
      break;
    case SegmentType::kLaneChange: {
      std::string why;
      if (!lane_change_feasible(seg.offset_m, seg.length_m, &why)) return why;
      const double piece = lane_change_pieces(seg.offset_m, seg.length_m, 0)[0].length_m;
      if (!(piece > tol::kLengthEps)) {
        return say("length ", seg.length_m, " m is too short: its clothoids of ", piece, " m must exceed ",
                   tol::kLengthEps, " m");
      }
      break;
    }
  }
  return {};
}

// Arc length and largest |curvature| of a valid segment (a lane change by its forward length).
struct SegmentSize {
  double length_m = 0.0;
  double peak_curvature_per_m = 0.0;
};

SegmentSize segment_size(const SegmentSpec& seg) {
  switch (seg.type) {
    case SegmentType::kLine:
      return {seg.length_m, 0.0};
    case SegmentType::kArc:
      return {seg.radius_m * std::abs(seg.angle_rad), 1.0 / seg.radius_m};
    case SegmentType::kLaneChange:
      return {seg.length_m, std::abs(lane_change_pieces(seg.offset_m, seg.length_m, 0)[1].kappa0_per_m)};
    case SegmentType::kTurn:
      break;
  }
  return {};
}

}  // namespace

Status validate_path_spec(const PathSpec& spec) {
  if (!std::isfinite(spec.start.x_m) || !std::isfinite(spec.start.y_m) || !std::isfinite(spec.start.theta_rad)) {
    return Status::BadInput("start pose must be finite");
  }
  if (spec.segments.empty()) return Status::BadInput("path has no segments");
  double path_length = 0.0;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const std::string why = segment_problem(spec.segments[i]);
    if (!why.empty()) return Status::BadInput(describe(i, spec.segments[i]) + why);
    path_length += segment_size(spec.segments[i]).length_m;
  }
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const SegmentSpec& seg = spec.segments[i];
    const double kappa = segment_size(seg).peak_curvature_per_m;
    if (kappa == 0.0 || kappa * path_length <= kMaxCurvatureTimesLength) continue;
    std::ostringstream os;
    os << describe(i, seg);
    if (seg.type == SegmentType::kArc) {
      os << "radius " << seg.radius_m << " m";
    } else {
      os << "peak curvature " << kappa << " 1/m";
    }
    os << " is too tight for a path of " << path_length << " m: curvature x path length " << kappa * path_length
       << " exceeds " << kMaxCurvatureTimesLength << " (headings are evaluated at absolute arc length s, "
       << "rounded by curvature x ulp(s))";
    return Status::BadInput(os.str());
  }
  return Status::Ok();
}

double transition_length_m(double kappa_from_per_m, double kappa_to_per_m, const Limits& limits) {
  const double jump = std::abs(kappa_to_per_m - kappa_from_per_m);
  const double kmax = std::max(std::abs(kappa_from_per_m), std::abs(kappa_to_per_m));
  const double v_star = std::min(limits.v_max_mps, limits.omega_max_radps / kmax);
  return jump * v_star * v_star / limits.alpha_max_radps2;
}

BuildPathResult build_path(const PathSpec& spec, const Limits& limits) {
  BuildPathResult result;
  result.status = validate_path_spec(spec);
  if (!result.status.ok()) return result;
  std::string why;
  if (spec.transitions == TransitionMode::kClothoid && !limits.IsValid(&why)) {
    result.status = Status::BadInput("limits: " + why);
    return result;
  }

  const std::size_t n = spec.segments.size();
  std::vector<SegmentGeometry> geo;
  std::vector<PieceDesc> exact;
  for (std::size_t i = 0; i < n; ++i) {
    geo.push_back(segment_geometry(spec.segments[i], static_cast<int>(i)));
    exact.insert(exact.end(), geo.back().pieces.begin(), geo.back().pieces.end());
  }
  result.requested_end = CompositePath(spec.start, exact).end_pose();

  if (spec.transitions == TransitionMode::kStop) {
    result.path = CompositePath(spec.start, exact);
  } else {
    // Junction j sits before segment j (1 <= j < n). Desired length from the sizing rule (header).
    std::vector<double> length(n, 0.0);
    for (std::size_t j = 1; j < n; ++j) {
      const SegmentGeometry &a = geo[j - 1], &b = geo[j];
      if (a.is_turn || b.is_turn) continue;  // the robot is at rest around a turn in place
      if (std::abs(b.kappa_start - a.kappa_end) <= tol::kCurvatureEps) continue;
      length[j] = transition_length_m(a.kappa_end, b.kappa_start, limits);
    }
    // Each shortenable side gives up half of a transition; scale transitions that a segment cannot feed.
    std::vector<double> factor(n, 1.0);
    for (std::size_t j = 1; j < n; ++j) {
      if (length[j] == 0.0) continue;
      for (std::size_t side : {j - 1, j}) {
        if (!geo[side].shortenable) continue;
        const double demand = 0.5 * (length[side] + (side + 1 < n ? length[side + 1] : 0.0));
        if (demand > geo[side].length_m) factor[j] = std::min(factor[j], geo[side].length_m / demand);
      }
    }
    std::vector<PieceDesc> pieces;
    for (std::size_t i = 0; i < n; ++i) {
      const double before = length[i] * factor[i];
      const double after = (i + 1 < n) ? length[i + 1] * factor[i + 1] : 0.0;
      if (before > 0.0) {
        const double ka = geo[i - 1].kappa_end, kb = geo[i].kappa_start;
        PieceDesc t;
        t.role = PieceRole::kTransition;
        t.segment_index = static_cast<int>(i);
        t.length_m = before;
        t.kappa0_per_m = ka;
        t.sigma_per_m2 = (kb - ka) / before;
        pieces.push_back(t);
        result.transitions.push_back({static_cast<int>(i), ka, kb, before, length[i], factor[i] < 1.0});
      }
      std::vector<PieceDesc> own = geo[i].pieces;
      if (geo[i].shortenable) own.front().length_m = std::max(0.0, own.front().length_m - 0.5 * (before + after));
      pieces.insert(pieces.end(), own.begin(), own.end());
    }
    result.path = CompositePath(spec.start, pieces);
  }
  result.realised_end = result.path.end_pose();
  result.end_position_shift_m = std::hypot(result.realised_end.x_m - result.requested_end.x_m,
                                           result.realised_end.y_m - result.requested_end.y_m);
  result.end_heading_shift_rad = result.realised_end.theta_rad - result.requested_end.theta_rad;
  return result;
}

}  // namespace huygens
