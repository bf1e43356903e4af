#include "min_time_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "gauss_legendre.hpp"
#include "huygens/planner/unicycle_interval.hpp"

namespace huygens::refine_detail {
namespace {

using cplx = std::complex<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The interval variables q the pose integral depends on, in this order.
enum Q { kQv = 0, kQa, kQtheta, kQomega, kQalpha, kQT, kQCount };
/// A nearest point closer than this to a polygon vertex (relative to the map's scale) is that vertex [m].
constexpr double kVertexEps = 1e-12;

/// S = int_0^h v e^{i theta} by the quadrature (c, w on [0, 1], h = T / N), its gradient dS and Hessian ddS in q
/// (when asked). With tau = beta T (beta = c / N) and weight gamma T (gamma = w / N), each term is P e^{i phi},
/// P = gamma T (v + a beta T), phi = theta + omega beta T + alpha beta^2 T^2 / 2.
void pose_integral(const double q[kQCount], int n, const std::vector<double>& c, const std::vector<double>& w,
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
      case 0: out.d = x - map.x_min_m, out.gx = 1.0; break;
      case 1: out.d = map.x_max_m - x, out.gx = -1.0; break;
      case 2: out.d = y - map.y_min_m, out.gy = 1.0; break;
      default: out.d = map.y_max_m - y, out.gy = -1.0; break;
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
  if (rho != 0.0) {
    out.hxx = (1.0 - out.gx * out.gx) / rho;
    out.hxy = -out.gx * out.gy / rho;
    out.hyy = (1.0 - out.gy * out.gy) / rho;
  }
  return out;
}

MinTimeNlp::MinTimeNlp(MinTimeNlpData data) : data_(std::move(data)) {
  for (int p = 0; p < data_.panels; ++p) {
    for (int j = 0; j < kGaussNodes; ++j) {
      c_.push_back((p + gauss::kNodes[j]) / data_.panels);
      w_.push_back(gauss::kWeights[j] / data_.panels);
    }
  }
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
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    const ClearanceRow& row = data_.rows[r];
    const int node = row.interval + row.end;
    const PointDistance pd = point_distance(data_.map, row.obstacle, x[var_index(node, kX)], x[var_index(node, kY)]);
    const double half_arc = T * (x[var_index(row.interval, kV)] + x[var_index(row.interval + 1, kV)]) / (4.0 * N);
    g[kDefects * N + r] = pd.d - half_arc;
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
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    const ClearanceRow& row = data_.rows[r];
    const int g = kDefects * N + static_cast<int>(r), node = row.interval + row.end;
    s.push_back({g, var_index(node, kX)});
    s.push_back({g, var_index(node, kY)});
    s.push_back({g, var_index(row.interval, kV)});
    s.push_back({g, var_index(row.interval + 1, kV)});
    s.push_back({g, kVarT});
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
  for (const ClearanceRow& row : data_.rows) {
    const int node = row.interval + row.end;
    const PointDistance pd = point_distance(data_.map, row.obstacle, x[var_index(node, kX)], x[var_index(node, kY)]);
    v[n++] = pd.gx;
    v[n++] = pd.gy;
    v[n++] = -T / (4.0 * N);
    v[n++] = -T / (4.0 * N);
    v[n++] = -(x[var_index(row.interval, kV)] + x[var_index(row.interval + 1, kV)]) / (4.0 * N);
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
  for (const ClearanceRow& row : data_.rows) {
    const int node = row.interval + row.end;
    s.push_back(lower(var_index(node, kX), var_index(node, kX)));
    s.push_back(lower(var_index(node, kY), var_index(node, kX)));
    s.push_back(lower(var_index(node, kY), var_index(node, kY)));
    s.push_back(lower(var_index(row.interval, kV), kVarT));
    s.push_back(lower(var_index(row.interval + 1, kV), kVarT));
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
  for (std::size_t r = 0; r < data_.rows.size(); ++r) {
    const ClearanceRow& row = data_.rows[r];
    const double l = lambda[kDefects * N + r];
    const int node = row.interval + row.end;
    const PointDistance pd = point_distance(data_.map, row.obstacle, x[var_index(node, kX)], x[var_index(node, kY)]);
    v[n++] = l * pd.hxx;
    v[n++] = l * pd.hxy;
    v[n++] = l * pd.hyy;
    v[n++] = -l / (4.0 * N);
    v[n++] = -l / (4.0 * N);
  }
}

}  // namespace huygens::refine_detail
