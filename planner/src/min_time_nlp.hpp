#pragma once
// The NLP of the minimum-time transcription (min_time_refine.hpp states it): variables, bounds, constraints and their
// exact first and second derivatives. Private to planner/.
#include <complex>
#include <vector>

#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/planner/obstacle_map.hpp"
#include "huygens/solvers/nlp.hpp"

namespace huygens::refine_detail {

/// Fields of node k, at variable 1 + 7 k + field (node N has only the five state fields).
enum Field { kX = 0, kY, kTheta, kV, kOmega, kA, kAlpha };
inline int var_index(int k, int field) { return 1 + 7 * k + field; }
inline constexpr int kVarT = 0;
/// Defect rows of interval k: 5 k + {x, y, theta, v, omega}.
inline constexpr int kDefects = 5;

/// Obstacles of the map are indexed 0..obstacle_count()-1; the four walls follow (x_min, x_max, y_min, y_max).
inline constexpr int kWallCount = 4;

/// Signed distance from p to obstacle `index` (walls after the obstacles), its gradient and its Hessian.
struct PointDistance {
  double d = 0.0, gx = 0.0, gy = 0.0, hxx = 0.0, hxy = 0.0, hyy = 0.0;
  /// The range to the nearest point (circle centre or polygon vertex) the distance is measured from, 0 where the
  /// distance is linear (a polygon's edge, a wall): then the Hessian and the third derivatives are 0, else the
  /// third derivatives are -(H_ik g_l + H_il g_k + H_kl g_i) / rho.
  double rho = 0.0;
};

/// Smoothing of |z| in the convex clearance margin (min_time_nlp.cpp, row_terms): sqrt(z^2 + eps^2) wastes at most
/// this [m].
inline constexpr double kMarginSmoothingM = 5e-4;
PointDistance point_distance(const ObstacleMap& map, int index, double x, double y);

/// One clearance constraint: obstacle `obstacle` at sub-point `point` (0..m) of interval `interval`, time fraction
/// point / m of the interval (0 and m are its nodes), with the margin that covers the sub-intervals on both sides of
/// it (min_time_nlp.cpp, row_terms).
struct ClearanceRow {
  int interval = 0, point = 0, obstacle = 0;
};
/// Variables a clearance row depends on, in this order: the x and y of its base node (node `interval`, or node
/// `interval + 1` for point m), v_k, a_k, theta_k, omega_k, alpha_k, T, v_{k+1}.
inline constexpr int kRowVars = 9;

struct MinTimeNlpData {
  Limits limits;
  int intervals = 0;
  Pose2 start, goal;
  double t_max_s = 0.0;  ///< upper bound of T
  int panels = 1;        ///< Gauss-Legendre panels per interval
  int subpoints = 1;     ///< m: clearance sub-intervals per interval (the most, with the next)
  /// m_k of each interval, 1 <= m_k <= subpoints; empty: `subpoints` on every interval.
  std::vector<int> interval_subpoints;
  ObstacleMap map;          ///< what the clearance rows refer to (a copy: the problem owns it)
  double required_m = 0.0;  ///< required distance + kClearanceSlack
  std::vector<ClearanceRow> rows;
  std::vector<double> x0;  ///< start point
};

/// The pose integral over the first j / m of interval k (0 < j < m) and its first and second derivatives in the
/// interval's q (min_time_nlp.cpp): shared by every clearance row at that sub-point.
struct SubPointIntegral {
  std::complex<double> s;
  std::complex<double> ds[6];
  std::complex<double> dds[6][6];
};

/// m_k: the clearance sub-intervals of interval k.
inline int subpoints_of(const MinTimeNlpData& data, int k) {
  return data.interval_subpoints.empty() ? data.subpoints : data.interval_subpoints[static_cast<std::size_t>(k)];
}

class MinTimeNlp : public solvers::NlpProblem {
 public:
  explicit MinTimeNlp(MinTimeNlpData data);

  int variable_count() const override { return 1 + 7 * data_.intervals + 5; }
  int constraint_count() const override { return kDefects * data_.intervals + static_cast<int>(data_.rows.size()); }
  void bounds(std::vector<double>* xl, std::vector<double>* xu, std::vector<double>* gl,
              std::vector<double>* gu) const override;
  std::vector<double> start() const override { return data_.x0; }
  double objective(const double* x) const override { return x[kVarT]; }
  void objective_gradient(const double* x, double* g) const override;
  void constraints(const double* x, double* g) const override;
  std::vector<solvers::SparseIndex> jacobian_structure() const override;
  void jacobian_values(const double* x, double* values) const override;
  bool has_hessian() const override { return true; }
  std::vector<solvers::SparseIndex> hessian_structure() const override;
  void hessian_values(const double* x, double sigma_f, const double* lambda, double* values) const override;

 private:
  /// The variable indices of clearance row `row`.
  void row_vars(const ClearanceRow& row, int vars[kRowVars]) const;
  /// The pose integrals of every sub-point a row uses, at x, to derivative order `order` (in sub_points_ order).
  std::vector<SubPointIntegral> sub_point_integrals(const double* x, int order) const;
  /// Value, gradient (kRowVars) and, when `hess` is not null, the lower triangle of the Hessian (kRowVars^2, row
  /// major) of clearance row data_.rows[r_index] at x, from the sub-point integrals at x; `vars` gets the variable
  /// indices.
  double row_terms(std::size_t r_index, const double* x, const std::vector<SubPointIntegral>& integrals,
                   int vars[kRowVars], double grad[kRowVars], double hess[kRowVars][kRowVars]) const;

  MinTimeNlpData data_;
  std::vector<double> c_, w_;      ///< quadrature nodes and weights on [0, 1] (all panels)
  std::vector<int> sub_points_;    ///< k (m + 1) + j of every inner sub-point (0 < j < m) a row uses, once each
  std::vector<int> row_integral_;  ///< per row: its sub-point's position in sub_points_ (-1: a node, no integral)
  std::vector<char> convex_;  ///< per obstacle and wall: the distance to it is convex (circle, convex polygon, wall)
  double max_acceleration_;   ///< A = sqrt(a_max^2 + (v_max omega_max)^2), the largest |d^2 p / dt^2| (row_terms)
};

}  // namespace huygens::refine_detail
