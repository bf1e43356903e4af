// Output-error multiple-shooting fit in Ceres and its covariance (identify.hpp, steps 2-3).
#include <ceres/ceres.h>

#include <Eigen/Sparse>
#include <array>

#include <algorithm>
#include <cmath>
#include <memory>

#include "identify_internal.hpp"

namespace huygens::detail {
namespace {

/// Jet width of the cost's automatic derivatives: one pass covers z (8 for the unicycle) and two segment states.
constexpr int kJetStride = 16;
/// B's LDLT pivots below this times the largest mean a (near) singular J^T J (cluster_robust_covariance).
constexpr double kSingularPivotRel = 1e-12;

/// Residuals of one segment: angles at its rows, then (unless last) the continuity defect to the next segment.
/// Parameter blocks: z (FitLayout), the segment's initial state x0, and (has_next) the next segment's x1.
template <typename Model>
struct SegmentCost {
  const WheelLog* log;
  const FitLayout* layout;
  const std::vector<double>* p0;  // the held parameters' values
  std::size_t first, count;       // rows [first, first + count); integrates to row first + count when has_next
  bool has_next;
  double inv_sigma, w_angle, w_speed;
  IntervalModel model;

  template <typename T>
  bool operator()(T const* const* blocks, T* res) const {
    const T* z = blocks[0];
    const T* x0 = blocks[1];
    T p[kMaxParams];
    layout->to_p(z, *p0, p);
    T x[4] = {x0[0], x0[1], x0[2], x0[3]};
    const std::size_t steps = has_next ? count : count - 1;
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t k = first + j;
      res[2 * j] = (x[0] - log->phi_left_rad[k]) * inv_sigma;
      res[2 * j + 1] = (x[1] - log->phi_right_rad[k]) * inv_sigma;
      if (j >= steps) break;
      integrate_interval<Model>(p, x, *log, k, model);
    }
    if (has_next) {
      const T* x1 = blocks[2];
      for (int i = 0; i < 4; ++i) res[2 * count + i] = (x[i] - x1[i]) * (i < 2 ? w_angle : w_speed);
    }
    using std::isfinite;
    for (int i = 0; i < 4; ++i)
      if (!isfinite(x[i])) return false;  // a trial step that blew the integration up: Ceres rejects it quietly
    return true;
  }
  static constexpr int kMaxParams = 16;  // >= every table's size
};

/// Stops the solver at its next iteration once the deadline has expired (or was cancelled), keeping the last
/// iterate (SOLVER_TERMINATE_SUCCESSFULLY: Ceres returns USER_SUCCESS and updates the parameter blocks).
class DeadlineCallback final : public ceres::IterationCallback {
 public:
  explicit DeadlineCallback(const Deadline& deadline) : deadline_(deadline) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    if (!deadline_.expired()) return ceres::SOLVER_CONTINUE;
    hit = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  bool hit = false;

 private:
  const Deadline& deadline_;
};

/// Cluster-robust ("sandwich") covariance of z with the multiple-shooting segments as clusters
/// (docs/identification.md, "Uncertainty"): the residuals of one segment are correlated (the logged torque's noise
/// acts as process noise, integrated over the segment), those of different segments nearly independent (each
/// segment starts from its own free state). With J the Jacobian over every parameter block (z and the segment
/// states), B = J^T J and g_s = J_s^T r_s the gradient of segment s,
///     Cov = B^-1 (sum_s g_s g_s^T) B^-1 * S / (S - 1)            (Liang & Zeger 1986; S segments),
/// of which the z block is returned (row-major nz x nz); empty when B is singular (the caller keeps Ceres's).
std::vector<double> cluster_robust_covariance(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& ids,
                                              std::vector<double>& z, std::vector<std::array<double, 4>>& x0) {
  ceres::Problem::EvaluateOptions eo;
  eo.residual_blocks = ids;
  eo.parameter_blocks.push_back(z.data());
  for (auto& x : x0) eo.parameter_blocks.push_back(x.data());
  std::vector<double> r;
  ceres::CRSMatrix jac;
  if (!problem.Evaluate(eo, nullptr, &r, nullptr, &jac)) return {};
  const int nz = static_cast<int>(z.size()), n = jac.num_cols, clusters = static_cast<int>(ids.size());
  if (clusters < 2) return {};
  std::vector<int> cluster_of_row(jac.num_rows);
  for (int c = 0, row = 0; c < clusters; ++c)
    for (int k = 0; k < problem.GetCostFunctionForResidualBlock(ids[c])->num_residuals(); ++k)
      cluster_of_row[row++] = c;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, clusters);
  for (int i = 0; i < jac.num_rows; ++i)
    for (int k = jac.rows[i]; k < jac.rows[i + 1]; ++k) {
      triplets.emplace_back(i, jac.cols[k], jac.values[k]);
      g(jac.cols[k], cluster_of_row[i]) += jac.values[k] * r[i];
    }
  Eigen::SparseMatrix<double> j(jac.num_rows, n);
  j.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SparseMatrix<double> b = Eigen::SparseMatrix<double>(j.transpose()) * j;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(b);
  if (ldlt.info() != Eigen::Success) return {};
  const Eigen::MatrixXd x = ldlt.solve(g);  // B^-1 g_s, one column per cluster
  if (ldlt.info() != Eigen::Success || !x.allFinite()) return {};
  const Eigen::VectorXd d = ldlt.vectorD();
  if ((d.array() <= kSingularPivotRel * d.cwiseAbs().maxCoeff()).any())
    return {};  // (near) singular: not positive definite
  const Eigen::MatrixXd xz = x.topRows(nz);
  const Eigen::MatrixXd c = xz * xz.transpose() * (static_cast<double>(clusters) / (clusters - 1));
  std::vector<double> out(nz * nz);
  for (int a = 0; a < nz; ++a)
    for (int e = 0; e < nz; ++e) out[a * nz + e] = c(a, e);
  return out;
}

/// identify.hpp's IdentifyTermination of a Ceres run; `stopped` when the deadline callback or the deadline ended it.
IdentifyTermination termination_of(const ceres::Solver::Summary& sum, bool stopped) {
  switch (sum.termination_type) {
    case ceres::CONVERGENCE:
      return IdentifyTermination::kConverged;
    case ceres::NO_CONVERGENCE:
    case ceres::USER_SUCCESS:  // only DeadlineCallback asks for it
      return stopped ? IdentifyTermination::kDeadline : IdentifyTermination::kNoConvergence;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      return IdentifyTermination::kFailedEvaluation;
  }
  return IdentifyTermination::kFailedEvaluation;
}

}  // namespace

template <typename Model>
OutputErrorResult output_error_fit(const WheelLog& log, std::size_t n_fit, const WheelDerivatives& d,
                                   const IdentifyOptions& o, const std::vector<double>& p0, double sigma) {
  const FitLayout layout = make_fit_layout(param_table<Model>());
  std::vector<double> z = layout.to_z(p0);
  const int nz = layout.nz();
  const std::vector<double> t(log.t_s.begin(), log.t_s.begin() + n_fit);
  const std::vector<double>&wl = d.speed_left, &wr = d.speed_right;
  // Segment boundaries: each run's first row, then rows where t crosses multiples of segment_length_s; a segment
  // that ends at a run's end (or the fitted rows' end) has no continuity defect.
  std::vector<std::size_t> starts;
  std::vector<bool> linked;  // segment s continues into s + 1
  for (auto [begin, end] : log.runs()) {
    end = std::min(end, n_fit);
    if (end < begin + 4) continue;
    if (!linked.empty()) linked.back() = false;
    starts.push_back(begin), linked.push_back(true);
    for (std::size_t k = begin + 1; k + 1 < end; ++k)
      if (t[k] - t[starts.back()] >= o.segment_length_s && end - k >= 4) starts.push_back(k), linked.push_back(true);
  }
  linked.back() = false;
  std::vector<std::size_t> ends(starts.size());
  for (std::size_t s = 0; s < starts.size(); ++s) {
    std::size_t e = s + 1 < starts.size() ? starts[s + 1] : n_fit;
    if (!linked[s])
      for (auto [begin, end] : log.runs())
        if (starts[s] >= begin && starts[s] < end) e = std::min(end, n_fit);
    ends[s] = e;
  }
  const std::size_t ns = starts.size();
  std::vector<std::array<double, 4>> x0(ns);
  const double half_q = 0.5 * log.angle_resolution_rad;  // floor() quantisation: the mean angle is half a count up
  for (std::size_t s = 0; s < ns; ++s)
    x0[s] = {log.phi_left_rad[starts[s]] + half_q, log.phi_right_rad[starts[s]] + half_q, wl[starts[s]], wr[starts[s]]};
  double dt_mean = 0.0;  // mean logged interval within runs
  for (std::size_t s = 0; s < ns; ++s) dt_mean += t[ends[s] - 1] - t[starts[s]];
  dt_mean /= static_cast<double>(n_fit - ns);
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> blocks_of_segment(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const bool next = linked[s];
    auto* c = new ceres::DynamicAutoDiffCostFunction<SegmentCost<Model>, kJetStride>(new SegmentCost<Model>{
        &log, &layout, &p0, starts[s], ends[s] - starts[s], next, 1.0 / sigma, o.continuity_weight / sigma,
        o.continuity_weight * dt_mean / sigma, IntervalModel::of(o)});
    c->AddParameterBlock(nz);
    c->AddParameterBlock(4);
    if (next) c->AddParameterBlock(4);
    c->SetNumResiduals(static_cast<int>(2 * (ends[s] - starts[s]) + (next ? 4 : 0)));
    std::vector<double*> blocks{z.data(), x0[s].data()};
    if (next) blocks.push_back(x0[s + 1].data());
    blocks_of_segment[s] = problem.AddResidualBlock(c, nullptr, blocks);
  }
  for (int i = 0; i < nz; ++i) {
    if (!std::isfinite(layout.lower[i])) continue;  // free (the Coriolis c)
    z[i] = std::max(z[i], layout.lower[i]);
    problem.SetParameterLowerBound(z.data(), i, layout.lower[i]);
  }

  OutputErrorResult out;
  out.summary.num_segments = static_cast<int>(ns);
  std::vector<double> p = p0;
  if (o.deadline.expired()) {  // no time left for the fit: the initial guess, as it is
    out.summary.termination = IdentifyTermination::kDeadline;
    out.summary.detail = "DEADLINE";
    out.summary.hit_deadline = true;
    out.p = p0;
    return out;
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o.max_iterations;
  so.max_solver_time_in_seconds = std::min(o.deadline.remaining_s(), so.max_solver_time_in_seconds);
  so.function_tolerance = 1e-10;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;  // a failed evaluation is reported in the summary (one line), not by glog
  DeadlineCallback on_deadline(o.deadline);
  so.callbacks.push_back(&on_deadline);
  ceres::Solver::Summary sum;
  {
    // Ceres logs a failed first evaluation through glog at ERROR whatever logging_type says; the summary reports it
    // (one line from the CLI), so glog is held to FATAL for the solve.
    const int level = FLAGS_minloglevel;
    FLAGS_minloglevel = google::GLOG_FATAL;
    ceres::Solve(so, &problem, &sum);
    FLAGS_minloglevel = level;
  }

  out.summary.iterations = std::max(0, static_cast<int>(sum.iterations.size()) - 1);  // none: -1 from Ceres
  out.summary.time_s = sum.total_time_in_seconds;
  out.summary.detail = ceres::TerminationTypeToString(sum.termination_type);
  const bool stopped = on_deadline.hit || (o.deadline.expired() && out.summary.iterations < o.max_iterations);
  out.summary.termination = termination_of(sum, stopped);
  out.summary.hit_deadline = out.summary.termination == IdentifyTermination::kDeadline;
  out.summary.initial_cost = sum.initial_cost;
  out.summary.final_cost = sum.final_cost;
  const double dof = std::max(1.0, static_cast<double>(sum.num_residuals - sum.num_effective_parameters));
  out.residual_variance = 2.0 * sum.final_cost / dof;
  layout.to_p(z.data(), p0, p.data());
  out.p = p;
  // No covariance after a failed solve (its point is no minimum) or once the deadline has expired.
  if (o.deadline.expired()) out.summary.hit_deadline = true;
  if (out.summary.termination == IdentifyTermination::kFailedEvaluation || out.summary.hit_deadline) return out;

  // Covariance of z, then of the physical parameters (dp/dz: FitLayout; held parameters: zero).
  std::vector<double> cz(nz * nz, 0.0);
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::SPARSE_QR;
  std::vector<std::pair<const double*, const double*>> blocks{{z.data(), z.data()}};
  auto cov = std::make_unique<ceres::Covariance>(co);
  out.covariance_ok = cov->Compute(blocks, &problem) && cov->GetCovarianceBlock(z.data(), z.data(), cz.data());
  if (!out.covariance_ok) {
    out.summary.covariance_rank_deficient = true;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    cov = std::make_unique<ceres::Covariance>(co);
    out.covariance_ok = cov->Compute(blocks, &problem) && cov->GetCovarianceBlock(z.data(), z.data(), cz.data());
  }
  if (o.deadline.expired()) {  // no time for the cluster-robust one: no std rather than the white one alone
    out.covariance_ok = false;
    out.summary.hit_deadline = true;
    return out;
  }
  const int np = static_cast<int>(p.size());
  const std::vector<std::vector<double>> jac = layout.jacobian();  // dp/dz
  const std::vector<double> cz_robust = cluster_robust_covariance(problem, blocks_of_segment, z, x0);
  const bool robust = !cz_robust.empty();
  auto to_physical = [&](const std::vector<double>& c, double scale) {
    std::vector<std::vector<double>> cp(np, std::vector<double>(np, 0.0));
    for (int i = 0; i < np; ++i)
      for (int j = 0; j < np; ++j)
        for (int a = 0; a < nz; ++a)
          for (int b = 0; b < nz; ++b) cp[i][j] += jac[i][a] * c[a * nz + b] * jac[j][b] * scale;
    return cp;
  };
  out.covariance_white = to_physical(cz, out.residual_variance);
  out.covariance = robust ? to_physical(cz_robust, 1.0) : out.covariance_white;
  out.covariance_ok = out.covariance_ok || robust;
  out.summary.covariance_computed = out.covariance_ok;
  return out;
}

template OutputErrorResult output_error_fit<WheelDynamics>(const WheelLog&, std::size_t, const WheelDerivatives&,
                                                           const IdentifyOptions&, const std::vector<double>&, double);
template OutputErrorResult output_error_fit<UnicycleDynamics>(const WheelLog&, std::size_t, const WheelDerivatives&,
                                                              const IdentifyOptions&, const std::vector<double>&,
                                                              double);

}  // namespace huygens::detail
