#include "min_time_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "huygens/model/gauss_legendre.hpp"
#include "huygens/model/unicycle_interval.hpp"

namespace huygens::refine_detail {
namespace {

using cplx = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The interval variables q the pose integral depends on, in this order.
enum Q { kQv = 0, kQa, kQtheta, kQomega, kQalpha, kQT, kQCount };
/// A nearest point closer than this to a polygon vertex (relative to the map's scale) is that vertex [m].
constexpr double kVertexEps = 1e-12;

/// S = int_0^{T / n} v e^{i theta} by the quadrature (c, w on [0, 1]; n = N for the whole interval h = T / N,
/// n = N m / j for its first j / m), its gradient dS and Hessian ddS in q (when asked). With tau = beta T
/// (beta = c / n) and weight gamma T (gamma = w / n), each term is P e^{i phi}, P = gamma T (v + a beta T),
/// phi = theta + omega beta T + alpha beta^2 T^2 / 2.
void pose_integral(const double q[kQCount], double n, const std::vector<double>& c, const std::vector<double>& w,
                   int order, cplx* s, cplx ds[kQCount], cplx dds[kQCount][kQCount]) {
  *s = 0.0;
  if (order >= 1) std::fill(ds, ds + kQCount, cplx(0.0));
  if (order >= 2) {
    for (int i = 0; i < kQCount; ++i) std::fill(dds[i], dds[i] + kQCount, cplx(0.0));
  }
  const double v = q[kQv], a = q[kQa], th = q[kQtheta], om = q[kQomega], al = q[kQalpha], T = q[kQT];
  for (std::size_t j = 0; j < c.size(); ++j) {
    const double beta = c[j] / n, gamma = w[j] / n;
    const double V = v + a * beta * T;
    const double phi = th + om * beta * T + 0.5 * al * beta * beta * T * T;
    const cplx e(std::cos(phi), std::sin(phi));
    const double P = gamma * T * V;
    *s += P * e;
    if (order < 1) continue;
    const double dP[kQCount] = {gamma * T, gamma * beta * T * T, 0.0, 0.0, 0.0, gamma * (V + a * beta * T)};
    const double dphi[kQCount] = {0.0, 0.0, 1.0, beta * T, 0.5 * beta * beta * T * T, om * beta + al * beta * beta * T};
    for (int i = 0; i < kQCount; ++i) ds[i] += cplx(dP[i], P * dphi[i]) * e;
    if (order < 2) continue;
    double ddP[kQCount][kQCount] = {}, ddphi[kQCount][kQCount] = {};
    ddP[kQv][kQT] = ddP[kQT][kQv] = gamma;
    ddP[kQa][kQT] = ddP[kQT][kQa] = 2.0 * gamma * beta * T;
    ddP[kQT][kQT] = 2.0 * gamma * a * beta;
    ddphi[kQomega][kQT] = ddphi[kQT][kQomega] = beta;
    ddphi[kQalpha][kQT] = ddphi[kQT][kQalpha] = beta * beta * T;
    ddphi[kQT][kQT] = al * beta * beta;
    for (int r = 0; r < kQCount; ++r) {
      for (int k = 0; k <= r; ++k) {
        dds[r][k] += cplx(ddP[r][k] - P * dphi[r] * dphi[k], dP[r] * dphi[k] + dP[k] * dphi[r] + P * ddphi[r][k]) * e;
      }
    }
  }
}

/// Variable index of each q of interval k.
void q_vars(int k, int idx[kQCount]) {
  idx[kQv] = var_index(k, kV);
  idx[kQa] = var_index(k, kA);
  idx[kQtheta] = var_index(k, kTheta);
  idx[kQomega] = var_index(k, kOmega);
  idx[kQalpha] = var_index(k, kAlpha);
  idx[kQT] = kVarT;
}

void q_values(const double* x, int k, double q[kQCount]) {
  int idx[kQCount];
  q_vars(k, idx);
  for (int i = 0; i < kQCount; ++i) q[i] = x[idx[i]];
}

solvers::SparseIndex lower(int a, int b) { return {std::max(a, b), std::min(a, b)}; }

}  // namespace

PointDistance point_distance(const ObstacleMap& map, int index, double x, double y) {
  PointDistance out;
  const int n = map.obstacle_count();
  if (index >= n) {  // walls: x - x_min, x_max - x, y - y_min, y_max - y (linear)
    switch (index - n) {
      case 0:
        out.d = x - map.x_min_m, out.gx = 1.0;
        break;
      case 1:
        out.d = map.x_max_m - x, out.gx = -1.0;
        break;
      case 2:
        out.d = y - map.y_min_m, out.gy = 1.0;
        break;
      default:
        out.d = map.y_max_m - y, out.gy = -1.0;
        break;
    }
    return out;
  }
  const MapDistance md = obstacle_distance(map, index, {x, y});
  out.d = md.distance_m;
  out.gx = md.gradient.x_m;
  out.gy = md.gradient.y_m;
  // Hessian of a distance to a point c at range rho: (I - g g^T) / rho. For a circle rho = d + radius; for a polygon,
  // where the nearest boundary point is a vertex, rho = d (signed); on an edge the distance is linear (Hessian 0).
  double rho = 0.0;
  const int n_circles = static_cast<int>(map.circles.size());
  if (index < n_circles) {
    rho = out.d + map.circles[static_cast<std::size_t>(index)].radius_m;
  } else {
    const double qx = x - out.d * out.gx, qy = y - out.d * out.gy;
    for (const Point2& v : map.polygons[static_cast<std::size_t>(index - n_circles)].vertices) {
      if (std::hypot(qx - v.x_m, qy - v.y_m) <= kVertexEps * (1.0 + std::hypot(v.x_m, v.y_m))) rho = out.d;
    }
  }
  out.rho = rho;
  if (rho != 0.0) {
    out.hxx = (1.0 - out.gx * out.gx) / rho;
    out.hxy = -out.gx * out.gy / rho;
    out.hyy = (1.0 - out.gy * out.gy) / rho;
  }
  return out;
}

MinTimeNlp::MinTimeNlp(MinTimeNlpData data)
    : data_(std::move(data)), max_acceleration_(data_.limits.planar_acceleration_bound_mps2()) {
  convex_.assign(static_cast<std::size_t>(data_.map.obstacle_count() + kWallCount), 1);
  for (std::size_t p = 0; p < data_.map.polygons.size(); ++p) {
    convex_[data_.map.circles.size() + p] = is_convex(data_.map.polygons[p]) ? 1 : 0;
  }
  for (int p = 0; p < data_.panels; ++p) {
    for (int j = 0; j < kGaussNodes; ++j) {
      c_.push_back((p + gauss::kNodes[j]) / data_.panels);
      w_.push_back(gauss::kWeights[j] / data_.panels);
    }
  }
  const int m = data_.subpoints;  // the key space: k (m + 1) + j for every m_k <= m
  for (const ClearanceRow& row : data_.rows) {
    const int j = row.point;
    if (j > 0 && j < subpoints_of(data_, row.interval)) sub_points_.push_back(row.interval * (m + 1) + j);
  }
  std::sort(sub_points_.begin(), sub_points_.end());
  sub_points_.erase(std::unique(sub_points_.begin(), sub_points_.end()), sub_points_.end());
  for (const ClearanceRow& row : data_.rows) {
    const int j = row.point, key = row.interval * (m + 1) + j;
    row_integral_.push_back(
        j > 0 && j < subpoints_of(data_, row.interval)
            ? static_cast<int>(std::lower_bound(sub_points_.begin(), sub_points_.end(), key) - sub_points_.begin())
            : -1);
  }
}

std::vector<SubPointIntegral> MinTimeNlp::sub_point_integrals(const double* x, int order) const {
  const int N = data_.intervals, m = data_.subpoints;
  std::vector<SubPointIntegral> out(sub_points_.size());
  for (std::size_t i = 0; i < sub_points_.size(); ++i) {
    const int k = sub_points_[i] / (m + 1), j = sub_points_[i] % (m + 1);
    double q[kQCount];
    q_values(x, k, q);
    SubPointIntegral& p = out[i];
    pose_integral(q, static_cast<double>(N) * subpoints_of(data_, k) / j, c_, w_, order, &p.s, p.ds, p.dds);
  }
  return out;
}

void MinTimeNlp::bounds(std::vector<double>* xl, std::vector<double>* xu, std::vector<double>* gl,
                        std::vector<double>* gu) const {
  const int N = data_.intervals;
  const Limits& L = data_.limits;
  xl->assign(variable_count(), -kInf);
  xu->assign(variable_count(), kInf);
  (*xl)[kVarT] = 0.0;
  (*xu)[kVarT] = data_.t_max_s;
  for (int k = 0; k <= N; ++k) {
    (*xl)[var_index(k, kV)] = 0.0;
    (*xu)[var_index(k, kV)] = L.v_max_mps;
    (*xl)[var_index(k, kOmega)] = -L.omega_max_radps;
    (*xu)[var_index(k, kOmega)] = L.omega_max_radps;
    if (k < N) {
      (*xl)[var_index(k, kA)] = -L.a_max_mps2;
      (*xu)[var_index(k, kA)] = L.a_max_mps2;
      (*xl)[var_index(k, kAlpha)] = -L.alpha_max_radps2;
      (*xu)[var_index(k, kAlpha)] = L.alpha_max_radps2;
    }
  }
  for (const auto& [k, pose] : {std::pair{0, data_.start}, std::pair{N, data_.goal}}) {  // at rest at both ends
    const double fixed[5] = {pose.x_m, pose.y_m, pose.theta_rad, 0.0, 0.0};
    for (int f = 0; f < 5; ++f) (*xl)[var_index(k, f)] = (*xu)[var_index(k, f)] = fixed[f];
  }
  gl->assign(constraint_count(), 0.0);
  gu->assign(constraint_count(), 0.0);
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    (*gl)[kDefects * N + r] = data_.required_m;
    (*gu)[kDefects * N + r] = kInf;
  }
}

void MinTimeNlp::objective_gradient(const double*, double* g) const {
  std::fill(g, g + variable_count(), 0.0);
  g[kVarT] = 1.0;
}

void MinTimeNlp::constraints(const double* x, double* g) const {
  const int N = data_.intervals;
  const double T = x[kVarT], h = T / N;
  for (int k = 0; k < N; ++k) {
    double q[kQCount];
    q_values(x, k, q);
    cplx s;
    pose_integral(q, N, c_, w_, 0, &s, nullptr, nullptr);
    double* d = g + kDefects * k;
    d[0] = x[var_index(k + 1, kX)] - x[var_index(k, kX)] - s.real();
    d[1] = x[var_index(k + 1, kY)] - x[var_index(k, kY)] - s.imag();
    d[2] = x[var_index(k + 1, kTheta)] - x[var_index(k, kTheta)] - q[kQomega] * h - 0.5 * q[kQalpha] * h * h;
    d[3] = x[var_index(k + 1, kV)] - x[var_index(k, kV)] - q[kQa] * h;
    d[4] = x[var_index(k + 1, kOmega)] - x[var_index(k, kOmega)] - q[kQalpha] * h;
  }
  int vars[kRowVars];
  double grad[kRowVars];
  const std::vector<SubPointIntegral> integrals = sub_point_integrals(x, 0);
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    g[kDefects * N + r] = row_terms(r, x, integrals, vars, grad, nullptr);
  }
}

std::vector<solvers::SparseIndex> MinTimeNlp::jacobian_structure() const {
  const int N = data_.intervals;
  std::vector<solvers::SparseIndex> s;
  for (int k = 0; k < N; ++k) {
    int idx[kQCount];
    q_vars(k, idx);
    const int r = kDefects * k;
    for (int f : {kX, kY}) {
      const int row = r + f;
      s.push_back({row, var_index(k, f)});
      s.push_back({row, var_index(k + 1, f)});
      for (int i = 0; i < kQCount; ++i) s.push_back({row, idx[i]});
    }
    s.push_back({r + 2, var_index(k, kTheta)});
    s.push_back({r + 2, var_index(k + 1, kTheta)});
    s.push_back({r + 2, var_index(k, kOmega)});
    s.push_back({r + 2, var_index(k, kAlpha)});
    s.push_back({r + 2, kVarT});
    s.push_back({r + 3, var_index(k, kV)});
    s.push_back({r + 3, var_index(k + 1, kV)});
    s.push_back({r + 3, var_index(k, kA)});
    s.push_back({r + 3, kVarT});
    s.push_back({r + 4, var_index(k, kOmega)});
    s.push_back({r + 4, var_index(k + 1, kOmega)});
    s.push_back({r + 4, var_index(k, kAlpha)});
    s.push_back({r + 4, kVarT});
  }
  int vars[kRowVars];
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    row_vars(data_.rows[r], vars);
    for (int i = 0; i < kRowVars; ++i) s.push_back({kDefects * N + static_cast<int>(r), vars[i]});
  }
  return s;
}

void MinTimeNlp::jacobian_values(const double* x, double* v) const {
  const int N = data_.intervals;
  const double T = x[kVarT], h = T / N;
  std::size_t n = 0;
  for (int k = 0; k < N; ++k) {
    double q[kQCount];
    q_values(x, k, q);
    cplx s, ds[kQCount];
    pose_integral(q, N, c_, w_, 1, &s, ds, nullptr);
    for (int f : {kX, kY}) {
      v[n++] = -1.0;
      v[n++] = 1.0;
      for (int i = 0; i < kQCount; ++i) v[n++] = f == kX ? -ds[i].real() : -ds[i].imag();
    }
    v[n++] = -1.0;  // theta defect
    v[n++] = 1.0;
    v[n++] = -h;
    v[n++] = -0.5 * h * h;
    v[n++] = -(q[kQomega] + q[kQalpha] * h) / N;
    v[n++] = -1.0;  // v defect
    v[n++] = 1.0;
    v[n++] = -h;
    v[n++] = -q[kQa] / N;
    v[n++] = -1.0;  // omega defect
    v[n++] = 1.0;
    v[n++] = -h;
    v[n++] = -q[kQalpha] / N;
  }
  int vars[kRowVars];
  double grad[kRowVars];
  const std::vector<SubPointIntegral> integrals = sub_point_integrals(x, 1);
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    row_terms(r, x, integrals, vars, grad, nullptr);
    for (int i = 0; i < kRowVars; ++i) v[n++] = grad[i];
  }
}

std::vector<solvers::SparseIndex> MinTimeNlp::hessian_structure() const {
  const int N = data_.intervals;
  std::vector<solvers::SparseIndex> s;
  for (int k = 0; k < N; ++k) {  // one dense 6 x 6 block in q per interval: every defect of the interval lives in it
    int idx[kQCount];
    q_vars(k, idx);
    for (int r = 0; r < kQCount; ++r) {
      for (int c = 0; c <= r; ++c) s.push_back(lower(idx[r], idx[c]));
    }
  }
  int vars[kRowVars];
  for (const ClearanceRow& row : data_.rows) {
    row_vars(row, vars);
    for (int r = 0; r < kRowVars; ++r) {
      for (int c = 0; c <= r; ++c) s.push_back(lower(vars[r], vars[c]));
    }
  }
  return s;
}

void MinTimeNlp::hessian_values(const double* x, double /*sigma_f*/, const double* lambda, double* v) const {
  // The objective T is linear: only the constraints contribute.
  const int N = data_.intervals;
  const double T = x[kVarT];
  std::size_t n = 0;
  for (int k = 0; k < N; ++k) {
    double q[kQCount];
    q_values(x, k, q);
    cplx s, ds[kQCount], dds[kQCount][kQCount];
    pose_integral(q, N, c_, w_, 2, &s, ds, dds);
    const double* l = lambda + kDefects * k;
    double block[kQCount][kQCount] = {};
    for (int r = 0; r < kQCount; ++r) {
      for (int c = 0; c <= r; ++c) block[r][c] = -l[0] * dds[r][c].real() - l[1] * dds[r][c].imag();
    }
    // theta defect: -omega T / N - alpha T^2 / (2 N^2); v defect: -a T / N; omega defect: -alpha T / N.
    block[kQT][kQomega] += -l[2] / N;
    block[kQT][kQalpha] += -l[2] * T / (static_cast<double>(N) * N) - l[4] / N;
    block[kQT][kQT] += -l[2] * q[kQalpha] / (static_cast<double>(N) * N);
    block[kQT][kQa] += -l[3] / N;
    for (int r = 0; r < kQCount; ++r) {
      for (int c = 0; c <= r; ++c) v[n++] = block[r][c];
    }
  }
  int vars[kRowVars];
  double grad[kRowVars], hess[kRowVars][kRowVars];
  const std::vector<SubPointIntegral> integrals = sub_point_integrals(x, 2);
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    const double l = lambda[kDefects * N + r];
    row_terms(r, x, integrals, vars, grad, hess);
    for (int i = 0; i < kRowVars; ++i) {
      for (int c = 0; c <= i; ++c) v[n++] = l * hess[i][c];
    }
  }
}

void MinTimeNlp::row_vars(const ClearanceRow& row, int vars[kRowVars]) const {
  const int k = row.interval, j = row.point;
  const int base = j == subpoints_of(data_, k) ? k + 1 : k;
  int idx[kQCount];
  q_vars(k, idx);
  vars[0] = var_index(base, kX);
  vars[1] = var_index(base, kY);
  for (int i = 0; i < kQCount; ++i) vars[2 + i] = idx[i];
  vars[8] = var_index(k + 1, kV);
}

double MinTimeNlp::row_terms(std::size_t r_index, const double* x, const std::vector<SubPointIntegral>& integrals,
                             int vars[kRowVars], double grad[kRowVars], double hess[kRowVars][kRowVars]) const {
  // g = d(P) - M_j with P the sub-point j (time fraction j / m of interval k, by the same quadrature as the
  // defects), tau = h / m the sub-intervals' duration. Each half of a sub-interval next to P (the half that is
  // nearer P in time, on either side; the interval's nodes cover only their own interval's side) must keep
  // d >= required, and M_j says by how much d can drop there:
  //  * convex obstacle (circle, convex polygon, wall): d is convex, so d(p) >= d(P) + grad d(P) . (p - P), and
  //    p(P + t) - P = t v_j e^{i theta_j} + r with |r| <= A t^2 / 2, A = |d^2 p / dt^2| max = sqrt(a_max^2 +
  //    (v_max omega_max)^2). Over |t| <= tau / 2: d >= d(P) - |z| - A tau^2 / 8, z = (tau / 2) v_j grad d . e^{i
  //    theta_j}; M_j = sqrt(z^2 + eps^2) + A tau^2 / 8 >= |z| + A tau^2 / 8 (smooth). Passing an obstacle
  //    tangentially costs only eps + A tau^2 / 8, not half the sub-interval's length;
  //  * other polygons: d is 1-Lipschitz and every point of sub-interval i is within S_i / 2 of arc length of one of
  //    its ends, S_i = tau ((1 - c_i) v_k + c_i v_{k+1}), c_i = (i + 1/2) / m (v is linear in time); P ends
  //    sub-intervals j - 1 and j, and M_j = (tau / 2) ((1 - c_{j-1}) v_k + c_j v_{k+1}) (c_{-1} := c_0, c_m :=
  //    c_{m-1}) is at least both halves (v >= 0), linear, and exceeds the larger by at most h v_max / (2 m^2).
  // One row per sub-point and obstacle: m + 1 rows per interval.
  const ClearanceRow& row = data_.rows[r_index];
  const int N = data_.intervals, k = row.interval, j = row.point, m = subpoints_of(data_, k);
  row_vars(row, vars);
  double q[kQCount];
  q_values(x, k, q);
  static const SubPointIntegral kNode{};  // j = 0 and j = m: the node itself
  const int slot = row_integral_[r_index];
  const SubPointIntegral& sp = slot >= 0 ? integrals[static_cast<std::size_t>(slot)] : kNode;
  const cplx s = sp.s;
  const auto& ds = sp.ds;
  const auto& dds = sp.dds;
  const PointDistance pd = point_distance(data_.map, row.obstacle, x[vars[0]] + s.real(), x[vars[1]] + s.imag());
  const double T = x[kVarT], vk = q[kQv], vk1 = x[vars[8]];
  const int iv = 2 + kQv, ia = 2 + kQa, ith = 2 + kQtheta, iom = 2 + kQomega, ial = 2 + kQalpha, iT = 2 + kQT;
  double px[kRowVars] = {1.0, 0.0}, py[kRowVars] = {0.0, 1.0};  // dP / d(vars)
  for (int i = 0; i < kQCount; ++i) {
    px[2 + i] = ds[i].real();
    py[2 + i] = ds[i].imag();
  }
  for (int i = 0; i < kRowVars; ++i) grad[i] = pd.gx * px[i] + pd.gy * py[i];
  if (hess) {
    for (int r = 0; r < kRowVars; ++r) {
      for (int cc = 0; cc <= r; ++cc) {
        hess[r][cc] = pd.hxx * px[r] * px[cc] + pd.hxy * (px[r] * py[cc] + py[r] * px[cc]) + pd.hyy * py[r] * py[cc];
      }
    }
    for (int r = 0; r < kQCount; ++r) {
      for (int cc = 0; cc <= r; ++cc) hess[2 + r][2 + cc] += pd.gx * dds[r][cc].real() + pd.gy * dds[r][cc].imag();
    }
  }
  const double u = 1.0 / (2.0 * N * m);  // tau / 2 = u T
  if (!convex_[static_cast<std::size_t>(row.obstacle)]) {
    const double wk = 1.0 - (std::max(j - 1, 0) + 0.5) / m, wk1 = (std::min(j, m - 1) + 0.5) / m;
    grad[iv] -= u * T * wk;
    grad[iT] -= u * (wk * vk + wk1 * vk1);
    grad[8] -= u * T * wk1;
    if (hess) {
      hess[iT][iv] -= u * wk;
      hess[8][iT] -= u * wk1;
    }
    return pd.d - u * T * (wk * vk + wk1 * vk1);
  }
  // Convex: speed and heading at P, their derivatives (beta T = the time of P in the interval).
  const double beta = static_cast<double>(j) / (static_cast<double>(N) * m);
  const double a = q[kQa], om = q[kQomega], al = q[kQalpha];
  const double vj = vk + a * beta * T;
  const double th = q[kQtheta] + om * beta * T + 0.5 * al * beta * beta * T * T;
  double dv[kRowVars] = {}, dth[kRowVars] = {}, dT[kRowVars] = {};
  dv[iv] = 1.0, dv[ia] = beta * T, dv[iT] = beta * a;
  dth[ith] = 1.0, dth[iom] = beta * T, dth[ial] = 0.5 * beta * beta * T * T, dth[iT] = om * beta + al * beta * beta * T;
  dT[iT] = 1.0;
  const double ex = std::cos(th), ey = std::sin(th);
  const double c = pd.gx * ex + pd.gy * ey, sn = -pd.gx * ey + pd.gy * ex;          // grad d . e, grad d . e'
  const double hex = pd.hxx * ex + pd.hxy * ey, hey = pd.hxy * ex + pd.hyy * ey;    // H e
  const double hpx = -pd.hxx * ey + pd.hxy * ex, hpy = -pd.hxy * ey + pd.hyy * ex;  // H e'
  double dc[kRowVars];
  for (int i = 0; i < kRowVars; ++i) dc[i] = hex * px[i] + hey * py[i] + sn * dth[i];
  const double z = u * T * vj * c;
  double dz[kRowVars];
  for (int i = 0; i < kRowVars; ++i) dz[i] = u * (dT[i] * vj * c + T * dv[i] * c + T * vj * dc[i]);
  const double phi = std::hypot(z, kMarginSmoothingM), dphi = z / phi;
  const double acc = max_acceleration_;
  const double tau = 2.0 * u * T, dtau = 2.0 * u;  // d tau / dT
  for (int i = 0; i < kRowVars; ++i) grad[i] -= dphi * dz[i];
  grad[iT] -= 0.25 * acc * tau * dtau;
  if (hess) {
    const double ddphi = kMarginSmoothingM * kMarginSmoothingM / (phi * phi * phi);
    auto dd = [&](int r, int cc, const double(&f)[kQCount][kQCount]) {  // a q-block entry (0 outside it)
      return r >= 2 && cc >= 2 && r < 2 + kQCount && cc < 2 + kQCount ? f[r - 2][cc - 2] : 0.0;
    };
    double dds_x[kQCount][kQCount] = {}, dds_y[kQCount][kQCount] = {};
    for (int r = 0; r < kQCount; ++r) {
      for (int cc = 0; cc <= r; ++cc) {
        dds_x[r][cc] = dds_x[cc][r] = dds[r][cc].real();
        dds_y[r][cc] = dds_y[cc][r] = dds[r][cc].imag();
      }
    }
    for (int r = 0; r < kRowVars; ++r) {
      for (int cc = 0; cc <= r; ++cc) {
        // Second derivatives of v_j, theta_j (T is linear).
        double ddv = 0.0, ddth = 0.0;
        auto pair = [&](int p, int qq) { return (r == p && cc == qq) || (r == qq && cc == p); };
        if (pair(ia, iT)) ddv = beta;
        if (pair(iom, iT)) ddth = beta;
        if (pair(ial, iT)) ddth = beta * beta * T;
        if (r == iT && cc == iT) ddth = al * beta * beta;
        // Third derivatives of d along (e, P_r, P_cc): -((He.Pr)(g.Pc) + (He.Pc)(g.Pr) + (Pr H Pc) c) / rho.
        double third = 0.0;
        if (pd.rho != 0.0) {
          const double he_r = hex * px[r] + hey * py[r], he_c = hex * px[cc] + hey * py[cc];
          const double g_r = pd.gx * px[r] + pd.gy * py[r], g_c = pd.gx * px[cc] + pd.gy * py[cc];
          const double h_rc =
              pd.hxx * px[r] * px[cc] + pd.hxy * (px[r] * py[cc] + py[r] * px[cc]) + pd.hyy * py[r] * py[cc];
          third = -(he_r * g_c + he_c * g_r + h_rc * c) / pd.rho;
        }
        const double ddc = third + hex * dd(r, cc, dds_x) + hey * dd(r, cc, dds_y) +
                           (hpx * px[r] + hpy * py[r]) * dth[cc] + (hpx * px[cc] + hpy * py[cc]) * dth[r] -
                           c * dth[r] * dth[cc] + sn * ddth;
        const double ddz = u * (ddv * T * c + T * vj * ddc + dT[r] * (dv[cc] * c + vj * dc[cc]) +
                                dT[cc] * (dv[r] * c + vj * dc[r]) + T * (dv[r] * dc[cc] + dv[cc] * dc[r]));
        hess[r][cc] -= ddphi * dz[r] * dz[cc] + dphi * ddz;
      }
    }
    hess[iT][iT] -= 0.25 * acc * dtau * dtau;
  }
  return pd.d - phi - 0.125 * acc * tau * tau;
}

}  // namespace huygens::refine_detail
