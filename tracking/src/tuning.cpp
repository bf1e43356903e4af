#include "huygens/tracking/tuning.hpp"

#include <cmath>
#include <random>

#include "huygens/solvers/bounded_minimize.hpp"

namespace huygens {
namespace {

constexpr double kLateralScale_m = 0.01;
constexpr double kHeadingScale_rad = 0.05;
constexpr double kFinalScale_m = 0.01;

double run_cost(const SimulationResult& r) {
  // rms(e_y) and the final distance are in the run's metrics; rms(e_theta) is not (the metrics keep its max).
  double eth = 0.0;
  for (const TrackingSample& s : r.samples) eth += s.errors.e_theta_rad * s.errors.e_theta_rad;
  const double n = static_cast<double>(r.samples.size());
  return r.metrics.rms_lateral_m / kLateralScale_m + std::sqrt(eth / n) / kHeadingScale_rad +
         r.metrics.final_position_error_m / kFinalScale_m;
}

}  // namespace

std::vector<Pose2> seeded_offsets(int count, std::uint64_t seed, double position_m, double heading_rad) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose2> out;
  for (int i = 0; i < count; ++i) out.push_back({position_m * u(rng), position_m * u(rng), heading_rad * u(rng)});
  return out;
}

CostBreakdown tracking_cost(const TrackingProblem& p, const std::string& controller, const ControllerGains& gains,
                            const std::vector<Pose2>& offsets) {
  CostBreakdown c;
  double sum = 0.0;
  for (const Pose2& offset : offsets) {
    auto ctl = make_controller(controller, gains);
    SimulationOptions opt = p.simulation;
    opt.start_offset = offset;
    const SimulationResult r = simulate_tracking(*p.reference, p.robot, p.limits, *ctl, opt);
    ++c.runs;
    std::string why;
    if (!r.status.ok())
      why = r.status.message;
    else if (r.metrics.clipped_commands > 0)
      why = std::to_string(r.metrics.clipped_commands) + " clipped commands";
    else if (p.simulation.plant.model == PlantModel::kKinematic &&
             !check_trajectory(r.truth(), p.limits, truth_check_options()).ok)
      why = "the true motion fails the checker";
    if (!why.empty()) {
      if (c.rejected++ == 0) c.rejection = why;
      continue;
    }
    sum += run_cost(r);
  }
  c.cost = (c.rejected > 0 || c.runs == 0) ? kRejectedCost : sum / c.runs;
  return c;
}

const char* to_string(TuneTermination termination) {
  switch (termination) {
    case TuneTermination::kConverged:
      return "converged";
    case TuneTermination::kEvaluationBudget:
      return "evaluation_budget";
    case TuneTermination::kDeadline:
      return "deadline";
    case TuneTermination::kFailed:
      return "failed";
  }
  return "?";
}

TuneReport tune_gains(const TrackingProblem& p, const ControllerGains& start, const TuneOptions& o) {
  TuneReport report;
  report.initial = tunable_gains(o.controller, start);
  if (report.initial.names.empty()) {
    report.status = Status::BadInput("controller '" + o.controller + "' has no tunable gains");
    return report;
  }
  if (o.offsets.empty()) {
    report.status = Status::BadInput("tuning needs at least one start offset");
    return report;
  }
  report.initial_cost = tracking_cost(p, o.controller, start, o.offsets).cost;
  solvers::BoundedMinimizeOptions mo;
  mo.x0 = report.initial.values;
  mo.lower = report.initial.lower;
  mo.upper = report.initial.upper;
  mo.max_evaluations = o.max_evaluations;
  mo.deadline = o.deadline;
  mo.progress = o.progress;
  const auto f = [&](const std::vector<double>& x) {
    return tracking_cost(p, o.controller, with_tuned_values(o.controller, start, x), o.offsets).cost;
  };
  const solvers::BoundedMinimizeResult m = solvers::minimize_bounded(f, mo);
  report.status = m.status;
  report.evaluations = m.evaluations;
  report.seconds = m.seconds;
  report.hit_deadline = m.hit_deadline;
  report.termination = m.termination;
  report.outcome = !m.status.ok()            ? TuneTermination::kFailed
                   : m.hit_deadline          ? TuneTermination::kDeadline
                   : m.hit_evaluation_budget ? TuneTermination::kEvaluationBudget
                                             : TuneTermination::kConverged;
  // Keep the start when the search found nothing better (never hand back worse gains).
  const bool improved = m.status.ok() && m.value < report.initial_cost;
  report.best = report.initial;
  if (improved) report.best.values = m.x;
  report.best_cost = improved ? m.value : report.initial_cost;
  report.gains = with_tuned_values(o.controller, start, report.best.values);
  return report;
}

}  // namespace huygens
