// The path panel of `huygens plan`'s figure: the path to scale, a polyline per run of pieces of one role
// (requested segments, clothoid transitions), segment numbers and boundaries, turns in place, and the
// start and end poses as arrows.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "figures/plot_blocks.hpp"
#include "run/plan_route.hpp"
#include "run/plan_run.hpp"

namespace huygens {
namespace {

constexpr double kPathStepM = 0.01;  // polyline step along the path [m]
constexpr int kMaxPointsPerPiece = 2000;
constexpr double kLabelOffsetMm = 3.5;  // segment numbers, from the path

/// Each requested segment's number (from 1, as in scenario messages) beside the middle of its pieces.
std::vector<plot::Label> segment_numbers(const CompositePath& path) {
  std::map<int, plot::Range> span;  // arc length covered by each segment's own pieces (not transitions)
  for (const PathPiece& piece : path.pieces()) {
    if (piece.role != PieceRole::kSegment) continue;
    const double end = piece.s0_m + piece.length_m;
    const auto [it, fresh] = span.try_emplace(piece.segment_index, plot::Range{piece.s0_m, end});
    if (!fresh) it->second.hi = end;
  }
  std::vector<plot::Label> labels;
  for (const auto& [segment, s] : span) {
    const Pose2 mid = path.eval(0.5 * (s.lo + s.hi)).pose;
    const double left = mid.theta_rad + M_PI / 2.0;  // beside the path, left of the direction of travel
    labels.push_back({mid.x_m, mid.y_m, std::to_string(segment + 1), plot::colour::kGrey, kLabelOffsetMm, left});
  }
  return labels;
}

}  // namespace

/// The path as polylines, one per run of pieces of the same role, plus boundaries and turns.
plot::Panel plan_path_panel(const PlanRun& run, const plot::Cell& cell) {
  const CompositePath& path = run.plan.built.path;
  plot::Panel p = plot::path_panel(cell);
  plot::Markers boundaries{{}, {}, plot::colour::kBlack, "segment boundary", plot::MarkerShape::kCircle, 0.5};
  plot::Markers turns{{}, {}, plot::colour::kPurple, "turn in place", plot::MarkerShape::kDiamond, 1.4};
  const PathPiece* previous = nullptr;
  for (std::size_t i = 0; i < path.pieces().size(); ++i) {
    const PathPiece& piece = path.pieces()[i];
    if (previous && (piece.role != previous->role || piece.segment_index != previous->segment_index)) {
      boundaries.x.push_back(piece.start.x_m);
      boundaries.y.push_back(piece.start.y_m);
    }
    previous = &piece;
    if (piece.kind == PieceKind::kTurn) {
      turns.x.push_back(piece.start.x_m);
      turns.y.push_back(piece.start.y_m);
      continue;
    }
    const bool transition = piece.role == PieceRole::kTransition;
    if (p.series.empty() || (p.series.back().label == "clothoid transition") != transition) {
      p.series.push_back({{},
                          {},
                          transition ? plot::colour::kOrange : plot::colour::kBlue,
                          transition ? "clothoid transition" : "segment",
                          plot::LineStyle::kSolid,
                          transition ? 5.0 : 2.5});
    }
    const int n = std::clamp(static_cast<int>(std::ceil(piece.length_m / kPathStepM)), 1, kMaxPointsPerPiece);
    for (int k = 0; k <= n; ++k) {
      const Pose2 pose = path.eval_piece(i, piece.length_m * k / n).pose;
      p.series.back().x.push_back(pose.x_m);
      p.series.back().y.push_back(pose.y_m);
    }
  }
  p.markers = {boundaries, turns};
  p.labels = segment_numbers(path);
  const Pose2& a = path.start_pose();
  const Pose2& b = path.end_pose();
  p.arrows = {{a.x_m, a.y_m, a.theta_rad, plot::colour::kGreen, "start pose"},
              {b.x_m, b.y_m, b.theta_rad, plot::colour::kBlack, "end pose"}};
  if (run.plan.route) add_route_layers(*run.plan.route, &p);
  if (run.plan.refined()) {  // plan --refine: the refined trajectory over the warm start's path
    plot::Series refined{{}, {}, plot::colour::kSky, "refined (Ipopt)", plot::LineStyle::kSolid, 2.5};
    for (const TrajectorySample& row : run.plan.trajectory.samples) {
      refined.x.push_back(row.x_m);
      refined.y.push_back(row.y_m);
    }
    p.series.push_back(std::move(refined));
  }
  return p;
}

}  // namespace huygens
