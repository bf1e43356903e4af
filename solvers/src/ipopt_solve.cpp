// The Ipopt adapter behind solve_nlp(): an Ipopt::TNLP that forwards to an NlpProblem. The only file that includes
// Ipopt's headers (solvers/CMakeLists.txt links PkgConfig::IPOPT privately).
#include "huygens/config.hpp"
#if HUYGENS_HAS_IPOPT
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "huygens/solvers/nlp.hpp"

namespace huygens::solvers {
#if HUYGENS_HAS_IPOPT
namespace {

/// Ipopt reads |bound| >= 1e19 as "no bound" (its nlp_lower/upper_bound_inf defaults).
constexpr double kIpoptInfinity = 1e19;

double to_ipopt_bound(double b) {
  if (b >= kIpoptInfinity) return kIpoptInfinity;
  if (b <= -kIpoptInfinity) return -kIpoptInfinity;
  return b;
}

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(const NlpProblem& problem, bool exact_hessian, const Deadline& deadline, NlpResult* result)
      : problem_(problem), exact_hessian_(exact_hessian), deadline_(deadline), result_(result) {
    jac_ = problem.jacobian_structure();
    if (exact_hessian) {
      // Problems may list a Hessian entry many times (one per term: min_time_nlp has one 9 x 9 block per clearance
      // row, and an interval's rows share their variables). Ipopt would pass every repeat on to the linear solver;
      // the adapter sums them into one entry per distinct (row, column) instead.
      hess_terms_ = problem.hessian_structure();
      for (SparseIndex& e : hess_terms_) {
        if (e.first < e.second) std::swap(e.first, e.second);  // (c, r) above the diagonal is (r, c) below it
      }
      hess_ = hess_terms_;
      std::sort(hess_.begin(), hess_.end());
      hess_.erase(std::unique(hess_.begin(), hess_.end()), hess_.end());
      hess_slot_.reserve(hess_terms_.size());
      for (const SparseIndex& e : hess_terms_) {
        hess_slot_.push_back(static_cast<std::size_t>(std::lower_bound(hess_.begin(), hess_.end(), e) - hess_.begin()));
      }
      hess_values_.resize(hess_terms_.size());
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.variable_count();
    m = problem_.constraint_count();
    nnz_jac_g = static_cast<Ipopt::Index>(jac_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(hess_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    std::vector<double> xl, xu, gl, gu;
    problem_.bounds(&xl, &xu, &gl, &gu);
    if (static_cast<int>(xl.size()) != n || static_cast<int>(xu.size()) != n || static_cast<int>(gl.size()) != m ||
        static_cast<int>(gu.size()) != m) {
      return false;
    }
    for (int i = 0; i < n; ++i) {
      x_l[i] = to_ipopt_bound(xl[i]);
      x_u[i] = to_ipopt_bound(xu[i]);
    }
    for (int i = 0; i < m; ++i) {
      g_l[i] = to_ipopt_bound(gl[i]);
      g_u[i] = to_ipopt_bound(gu[i]);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;  // no warm start of the multipliers is asked for
    const std::vector<double> x0 = problem_.start();
    if (static_cast<int>(x0.size()) != n) return false;
    std::copy(x0.begin(), x0.end(), x);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    obj_value = problem_.objective(x);
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    problem_.objective_gradient(x, grad_f);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    problem_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < jac_.size(); ++k) {
        i_row[k] = jac_[k].first;
        j_col[k] = jac_[k].second;
      }
    } else {
      problem_.jacobian_values(x, values);
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col,
              Ipopt::Number* values) override {
    if (!exact_hessian_) return false;
    if (values == nullptr) {
      for (std::size_t k = 0; k < hess_.size(); ++k) {
        i_row[k] = hess_[k].first;
        j_col[k] = hess_[k].second;
      }
    } else {
      problem_.hessian_values(x, obj_factor, lambda, hess_values_.data());
      std::fill(values, values + hess_.size(), 0.0);
      for (std::size_t k = 0; k < hess_terms_.size(); ++k) values[hess_slot_[k]] += hess_values_[k];
    }
    return true;
  }

  /// Called by Ipopt once per iteration (restoration phase included): false stops the solve (User_Requested_Stop).
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (!deadline_.expired()) return true;
    stopped_on_deadline_ = true;
    return false;
  }
  bool stopped_on_deadline() const { return stopped_on_deadline_; }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_->x.assign(x, x + n);
    result_->multipliers.assign(lambda, lambda + m);
    result_->objective = obj_value;
  }

 private:
  const NlpProblem& problem_;
  bool exact_hessian_;
  const Deadline& deadline_;
  bool stopped_on_deadline_ = false;
  NlpResult* result_;
  std::vector<SparseIndex> jac_;
  std::vector<SparseIndex> hess_terms_;  ///< the problem's Hessian structure, repeats included
  std::vector<SparseIndex> hess_;        ///< its distinct entries, sorted: what Ipopt sees
  std::vector<std::size_t> hess_slot_;   ///< entry of hess_ that each term of hess_terms_ adds to
  std::vector<double> hess_values_;      ///< the problem's values, per term
};

/// Ipopt's ApplicationReturnStatus, in words, as a termination and as the toolkit's Status (model/status.hpp).
/// `on_deadline`: the adapter's callback asked for the stop (User_Requested_Stop) because the deadline expired.
void map_status(Ipopt::ApplicationReturnStatus s, bool on_deadline, NlpResult* r) {
  using A = Ipopt::ApplicationReturnStatus;
  struct Entry {
    A code;
    const char* name;
  };
  static const Entry kNames[] = {
      {Ipopt::Solve_Succeeded, "Solve_Succeeded"},
      {Ipopt::Solved_To_Acceptable_Level, "Solved_To_Acceptable_Level"},
      {Ipopt::Infeasible_Problem_Detected, "Infeasible_Problem_Detected"},
      {Ipopt::Search_Direction_Becomes_Too_Small, "Search_Direction_Becomes_Too_Small"},
      {Ipopt::Diverging_Iterates, "Diverging_Iterates"},
      {Ipopt::User_Requested_Stop, "User_Requested_Stop"},
      {Ipopt::Feasible_Point_Found, "Feasible_Point_Found"},
      {Ipopt::Maximum_Iterations_Exceeded, "Maximum_Iterations_Exceeded"},
      {Ipopt::Restoration_Failed, "Restoration_Failed"},
      {Ipopt::Error_In_Step_Computation, "Error_In_Step_Computation"},
      {Ipopt::Maximum_CpuTime_Exceeded, "Maximum_CpuTime_Exceeded"},
      {Ipopt::Not_Enough_Degrees_Of_Freedom, "Not_Enough_Degrees_Of_Freedom"},
      {Ipopt::Invalid_Problem_Definition, "Invalid_Problem_Definition"},
      {Ipopt::Invalid_Option, "Invalid_Option"},
      {Ipopt::Invalid_Number_Detected, "Invalid_Number_Detected"},
      {Ipopt::Unrecoverable_Exception, "Unrecoverable_Exception"},
      {Ipopt::NonIpopt_Exception_Thrown, "NonIpopt_Exception_Thrown"},
      {Ipopt::Insufficient_Memory, "Insufficient_Memory"},
      {Ipopt::Internal_Error, "Internal_Error"},
  };
  r->ipopt_status = "status " + std::to_string(static_cast<int>(s));
  for (const Entry& e : kNames) {
    if (e.code == s) r->ipopt_status = e.name;
  }
  const std::string what = "Ipopt: " + r->ipopt_status;
  using T = NlpTermination;
  switch (s) {
    case A::Solve_Succeeded:
      r->termination = T::kSolved;
      r->status = Status::Ok();
      break;
    case A::Solved_To_Acceptable_Level:
      r->termination = T::kAcceptable;
      r->status = Status::Ok();
      break;
    case A::Infeasible_Problem_Detected:
      r->termination = T::kInfeasible;
      r->status = Status::NoSolution(what + " (locally infeasible)");
      break;
    case A::Maximum_Iterations_Exceeded:
      r->termination = T::kIterationLimit;
      r->status = Status::NotConverged(what);
      break;
    case A::Maximum_CpuTime_Exceeded:  // the CPU-time backstop of the deadline
      r->termination = T::kDeadline;
      r->status = Status::NotConverged(what);
      break;
    case A::User_Requested_Stop:  // only the deadline's callback asks for a stop
      r->termination = on_deadline ? T::kDeadline : T::kFailed;
      r->status = Status::NotConverged(what + (on_deadline ? " (the deadline expired)" : ""));
      break;
    case A::Not_Enough_Degrees_Of_Freedom:
    case A::Invalid_Problem_Definition:
    case A::Invalid_Option:
      r->termination = T::kInvalid;
      r->status = Status::BadInput(what);
      break;
    default:
      r->termination = T::kFailed;
      r->status = Status::NotConverged(what);
      break;
  }
  r->hit_deadline = r->termination == T::kDeadline;
}

}  // namespace
#endif  // HUYGENS_HAS_IPOPT

const char* nlp_termination_name(NlpTermination termination) {
  switch (termination) {
    case NlpTermination::kSolved:
      return "solved";
    case NlpTermination::kAcceptable:
      return "acceptable";
    case NlpTermination::kDeadline:
      return "deadline";
    case NlpTermination::kIterationLimit:
      return "iteration_limit";
    case NlpTermination::kInfeasible:
      return "infeasible";
    case NlpTermination::kFailed:
      return "failed";
    case NlpTermination::kInvalid:
      return "invalid";
  }
  return "invalid";
}

bool NlpOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  if (max_iterations < 0) {
    os << "max_iterations " << max_iterations << " must be >= 0";
  } else if (!(max_cpu_time_s > 0.0) || !std::isfinite(max_cpu_time_s)) {
    os << "max_cpu_time " << max_cpu_time_s << " s must be positive and finite";
  } else if (!(tolerance > 0.0) || !(constraint_tolerance > 0.0)) {
    os << "tolerance " << tolerance << " and constraint_tolerance " << constraint_tolerance << " must be positive";
  } else if (print_level < 0 || print_level > 12) {
    os << "print_level " << print_level << " must be in 0..12";
  } else if (!(mu_init > 0.0) || !std::isfinite(mu_init)) {
    os << "mu_init " << mu_init << " must be positive and finite";
  } else {
    return true;
  }
  if (error) *error = os.str();
  return false;
}

NlpResult solve_nlp(const NlpProblem& problem, const NlpOptions& options) {
  NlpResult r;
#if !HUYGENS_HAS_IPOPT  // docs/architecture.md, "Optional components"
  static_cast<void>(problem);
  static_cast<void>(options);
  r.status = Status::BadInput("solve_nlp: Ipopt not built (HUYGENS_WITH_IPOPT=OFF)");
  return r;
#else
  std::string why;
  if (!options.IsValid(&why)) {
    r.status = Status::BadInput("solve_nlp: " + why);
    return r;
  }
  if (options.hessian == HessianMode::kExact && !problem.has_hessian()) {
    r.status = Status::BadInput("solve_nlp: hessian 'exact' asked for a problem without second derivatives");
    return r;
  }
  if (options.deadline.expired()) {
    r.termination = NlpTermination::kDeadline;
    r.hit_deadline = true;
    r.ipopt_status = "not run";
    r.status = Status::NotConverged("Ipopt: not run: the deadline had expired");
    return r;
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetNumericValue("max_cpu_time", options.max_cpu_time_s);
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  o.SetStringValue("linear_solver", "mumps");
  o.SetStringValue("hessian_approximation", options.hessian == HessianMode::kExact ? "exact" : "limited-memory");
  if (options.exact_bounds) o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetNumericValue("mu_init", options.mu_init);
  // Initialize() would read an "ipopt.opt" file from the working directory: the options above are the only ones.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    r.termination = NlpTermination::kFailed;
    r.status = Status::NotConverged("Ipopt: initialisation failed");
    return r;
  }
  auto* adapter = new Adapter(problem, options.hessian == HessianMode::kExact, options.deadline, &r);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = adapter;  // owns it
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(tnlp);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    r.iterations = stats->IterationCount();
  }
  map_status(s, adapter->stopped_on_deadline(), &r);
  if (r.status.ok() && r.x.empty()) {
    r.termination = NlpTermination::kFailed;
    r.status = Status::NotConverged("Ipopt: reported success without a solution");
  }
  return r;
#endif  // HUYGENS_HAS_IPOPT
}

}  // namespace huygens::solvers
