#include "huygens/planner/trajectory_sampler.hpp"

#include <cmath>

namespace huygens {

TrajectorySample sample_at(const CompositePath& path, const ProfileState& st) {
  TrajectorySample row;
  row.t_s = st.t_s;
  row.s_m = st.s_m;
  row.v_mps = st.v_mps;
  row.a_mps2 = st.a_mps2;
  row.omega_radps = st.omega_radps;
  row.alpha_radps2 = st.alpha_radps2;
  row.kappa_per_m = st.kappa_per_m;
  if (path.empty()) return row;
  const PathPiece& piece = path.pieces().at(st.piece);
  Pose2 pose;
  if (piece.kind == PieceKind::kTurn) {
    pose = piece.start;
    pose.theta_rad += st.turned_rad;
  } else {
    pose = path.eval_piece(st.piece, st.s_m - piece.s0_m).pose;
  }
  row.x_m = pose.x_m;
  row.y_m = pose.y_m;
  row.theta_rad = pose.theta_rad;
  return row;
}

Trajectory sample_trajectory(const CompositePath& path, const ProfileResult& profile, const SampleOptions& options) {
  Trajectory traj;
  const auto& arcs = profile.arcs;
  if (arcs.empty()) return traj;
  const double dt = options.dt_s;
  double last_t = -1.0;
  auto push = [&](const ProfileState& st) {
    if (!traj.samples.empty() && st.t_s - last_t < options.min_spacing_s) return;
    traj.samples.push_back(sample_at(path, st));
    last_t = st.t_s;
  };
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const ProfileArc& a = arcs[i];
    push(profile.at_arc(i, 0.0));  // the switch itself
    // Regular rows k dt strictly inside the arc.
    const double first = std::floor(a.t0_s / dt) + 1.0;
    for (double k = first; k * dt < a.t1_s - options.min_spacing_s; k += 1.0) push(profile.at_arc(i, k * dt - a.t0_s));
  }
  const ProfileArc& end = arcs.back();
  ProfileState final_state = profile.at_arc(arcs.size() - 1, end.t1_s - end.t0_s);
  if (!traj.samples.empty() && final_state.t_s - last_t < options.min_spacing_s) traj.samples.pop_back();
  traj.samples.push_back(sample_at(path, final_state));
  return traj;
}

}  // namespace huygens
