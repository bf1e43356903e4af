#include "huygens/solvers/bounded_minimize.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace huygens::solvers {
namespace {

struct Context {
  const std::function<double(const std::vector<double>&)>* f = nullptr;
  const BoundedMinimizeOptions* options = nullptr;
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  bool hit_deadline = false;
};

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* c = static_cast<Context*>(data);
  if (c->options->deadline.expired()) {  // NLopt's C++ wrapper turns this into NLOPT_FORCED_STOP
    c->hit_deadline = true;
    throw nlopt::forced_stop();
  }
  const double v = (*c->f)(x);
  ++c->evaluations;
  if (v < c->best) {
    c->best = v;
    c->best_x = x;
  }
  if (c->options->progress) c->options->progress(c->evaluations, c->best);
  return std::isfinite(v) ? v : std::numeric_limits<double>::max();
}

const char* describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "function tolerance reached";
    case nlopt::XTOL_REACHED:
      return "step tolerance reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget reached";
    default:
      return "failure";
  }
}

}  // namespace

bool BoundedMinimizeOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  if (x0.empty() || lower.size() != x0.size() || upper.size() != x0.size()) {
    os << "bounded minimisation needs x0, lower and upper of one size (got " << x0.size() << ", " << lower.size()
       << ", " << upper.size() << ")";
  } else if (algorithm != "sbplx" && algorithm != "bobyqa") {
    os << "algorithm '" << algorithm << "' must be 'sbplx' or 'bobyqa'";
  } else if (max_evaluations <= 0) {
    os << "max_evaluations " << max_evaluations << " must be positive";
  } else {
    for (std::size_t i = 0; i < x0.size(); ++i) {
      if (!(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] <= x0[i] && x0[i] <= upper[i])) {
        os << "variable " << i << ": start " << x0[i] << " must lie in [" << lower[i] << ", " << upper[i] << "]";
        break;
      }
    }
    if (os.str().empty()) return true;
  }
  if (error) *error = os.str();
  return false;
}

BoundedMinimizeResult minimize_bounded(const std::function<double(const std::vector<double>&)>& f,
                                       const BoundedMinimizeOptions& options) {
  BoundedMinimizeResult r;
  std::string why;
  if (!options.IsValid(&why)) {
    r.status = Status::BadInput(why);
    return r;
  }
  nlopt::opt opt(options.algorithm == "bobyqa" ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX,
                 static_cast<unsigned>(options.x0.size()));
  opt.set_lower_bounds(options.lower);
  opt.set_upper_bounds(options.upper);
  opt.set_maxeval(options.max_evaluations);
  opt.set_xtol_rel(options.xtol_rel);
  Context c;
  c.f = &f;
  c.options = &options;
  opt.set_min_objective(trampoline, &c);
  std::vector<double> x = options.x0;
  double value = 0.0;
  const auto start = std::chrono::steady_clock::now();
  nlopt::result res = nlopt::FAILURE;
  try {
    res = opt.optimize(x, value);
  } catch (const std::exception& e) {  // NLopt reports roundoff-limited stops and failures by exception
    r.termination = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.evaluations = c.evaluations;
  r.x = c.best_x.empty() ? options.x0 : c.best_x;
  r.value = c.best;
  if (r.termination.empty()) r.termination = describe(res);
  r.hit_deadline = c.hit_deadline;
  if (c.hit_deadline) r.termination = "deadline reached";
  r.hit_evaluation_budget = res == nlopt::MAXEVAL_REACHED;
  if (c.best_x.empty()) r.status = Status::NotConverged("minimisation made no evaluation: " + r.termination);
  return r;
}

}  // namespace huygens::solvers
