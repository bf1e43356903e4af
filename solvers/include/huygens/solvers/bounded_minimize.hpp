#pragma once
// Derivative-free bounded minimisation (an adapter over NLopt; no NLopt header leaks from here).
//
// The default algorithm is Subplex (NLopt's LN_SBPLX, Rowan 1990): Nelder-Mead on subspaces, which copes
// with objectives that are noisy or piecewise constant in places — a tracking cost computed by simulation,
// with rejected points returned as a large penalty. BOBYQA (LN_BOBYQA, Powell 2009) builds quadratic models
// and is faster on smooth objectives; it is available as "bobyqa".
#include <functional>
#include <string>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/model/status.hpp"

namespace huygens::solvers {

struct BoundedMinimizeOptions {
  std::vector<double> lower, upper;  ///< bounds, one per variable (finite)
  std::vector<double> x0;            ///< start, inside the bounds
  std::string algorithm = "sbplx";   ///< "sbplx" or "bobyqa"
  int max_evaluations = 200;         ///< > 0
  /// Wall-clock budget (model/deadline.hpp), polled before every evaluation: once it has expired (or its cancellation
  /// flag is set) the search stops with the best point so far, so it overshoots by at most one evaluation.
  Deadline deadline;
  double xtol_rel = 1e-4;  ///< stop when a step changes every variable by less than this (relative)
  /// Called after every evaluation with (evaluations so far, best value so far); may be empty.
  std::function<void(int, double)> progress;

  bool IsValid(std::string* error) const;
};

struct BoundedMinimizeResult {
  Status status;          ///< kBadInput for bad options; kNotConverged when NLopt failed outright
  std::vector<double> x;  ///< best point found
  double value = 0.0;     ///< objective there
  int evaluations = 0;
  double seconds = 0.0;
  bool hit_deadline = false;  ///< stopped because options.deadline expired
  bool hit_evaluation_budget = false;
  std::string termination;  ///< NLopt's reason, in words
};

/// Minimises f over the box. f must be deterministic; it may return large values to reject points.
BoundedMinimizeResult minimize_bounded(const std::function<double(const std::vector<double>&)>& f,
                                       const BoundedMinimizeOptions& options);

}  // namespace huygens::solvers
