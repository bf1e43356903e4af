#pragma once
// A time-sampled trajectory: the data every planner produces and every controller follows.
// Columns match `trajectory.csv` (docs/design.md): t,s,x,y,theta,kappa,v,a,omega,alpha, SI units, theta unwrapped.
#include <vector>

namespace huygens {

struct TrajectorySample {
  double t_s = 0.0;
  double s_m = 0.0;  ///< arc length travelled
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;    ///< unwrapped
  double kappa_per_m = 0.0;  ///< path curvature (0 during a turn in place, where it is undefined)
  double v_mps = 0.0;
  double a_mps2 = 0.0;
  double omega_radps = 0.0;
  double alpha_radps2 = 0.0;
};

struct Trajectory {
  std::vector<TrajectorySample> samples;
  /// Optional wheel angles [rad], same length as `samples` when present (columns phi_left, phi_right).
  std::vector<double> phi_left_rad;
  std::vector<double> phi_right_rad;

  bool empty() const { return samples.empty(); }
  double duration() const { return samples.empty() ? 0.0 : samples.back().t_s - samples.front().t_s; }
};

}  // namespace huygens
