// refine_min_time(): warm start -> NLP (min_time_nlp.hpp) -> Ipopt -> rebuilt continuous motion -> acceptance checks.
#include "huygens/planner/min_time_refine.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include "min_time_nlp.hpp"

namespace huygens {
namespace {

using namespace refine_detail;

/// T may grow up to this multiple of the warm start's duration (a refinement that needs more has failed anyway).
constexpr double kTimeUpperFactor = 2.0;
/// |v| at or below which a row's curvature is written as 0 (a turn in place, trajectory.hpp) [m/s].
constexpr double kCurvatureSpeedEps = 1e-9;
/// A warm start counts as at rest at an end when |v|, |omega| are within this [m/s, rad/s].
constexpr double kRestEps = 1e-9;
/// Rows closer than this in time are merged [s].
constexpr double kRowMergeS = 1e-9;
/// Share of the time budget the tight clearance scheme (m > 1) may use before the end-node scheme takes over.
constexpr double kTightBudgetShare = 0.5;
/// An interval gets the m clearance sub-intervals when a node of the warm start comes within this many interval
/// lengths (v_max h) of an obstacle, else one. Measured at N = 100, m = 4 on the shipped maps: 2 gives the gains of
/// m = 4 within 0.03 points in 30 % less time; 1 loses up to 0.24 points (the refined path cuts closer than the warm
/// start came) and leaves RefineMinTime.SubIntervalsWasteLessClearance's corridor at the m = 1 margin; 4 makes
/// map_circles at N = 200 fail again (docs/trajectory_optimisation.md). (Measured with the length-based margin of
/// every obstacle, before the convex margin of 2026-12-17; not re-tuned since.)
constexpr double kTightBandIntervals = 2.0;
/// Resolution of the certified clearance check, relative to the duration.
constexpr double kClearanceResolutionRel = 1e-9;
/// Smallest CPU-time backstop handed to Ipopt [s] (it needs a positive max_cpu_time; the deadline stops earlier).
constexpr double kMinCpuBackstopS = 1e-3;

std::string num(double x) {
  std::ostringstream os;
  os.precision(10);
  os << x;
  return os.str();
}

/// The warm start linearly interpolated at time t (samples sorted by time).
TrajectorySample interpolate(const Trajectory& tr, double t) {
  const auto& s = tr.samples;
  if (t <= s.front().t_s) return s.front();
  if (t >= s.back().t_s) return s.back();
  const auto it =
      std::upper_bound(s.begin(), s.end(), t, [](double u, const TrajectorySample& r) { return u < r.t_s; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  auto mix = [f](double p, double q) { return p + f * (q - p); };
  TrajectorySample r;
  r.t_s = t;
  r.x_m = mix(a.x_m, b.x_m);
  r.y_m = mix(a.y_m, b.y_m);
  r.theta_rad = mix(a.theta_rad, b.theta_rad);
  r.v_mps = mix(a.v_mps, b.v_mps);
  r.omega_radps = mix(a.omega_radps, b.omega_radps);
  return r;
}

/// NLP start point from the warm start at t_k = k T / N, clamped to the bounds.
std::vector<double> initial_point(const Trajectory& warm, const Limits& L, int N, double T) {
  std::vector<double> x(1 + 7 * N + 5, 0.0);
  x[kVarT] = T;
  const double h = T / N;
  for (int k = 0; k <= N; ++k) {
    const TrajectorySample s = interpolate(warm, warm.samples.front().t_s + k * h);
    x[var_index(k, kX)] = s.x_m;
    x[var_index(k, kY)] = s.y_m;
    x[var_index(k, kTheta)] = s.theta_rad;
    x[var_index(k, kV)] = std::clamp(s.v_mps, 0.0, L.v_max_mps);
    x[var_index(k, kOmega)] = std::clamp(s.omega_radps, -L.omega_max_radps, L.omega_max_radps);
  }
  for (int k = 0; k < N; ++k) {
    x[var_index(k, kA)] = std::clamp((x[var_index(k + 1, kV)] - x[var_index(k, kV)]) / h, -L.a_max_mps2, L.a_max_mps2);
    x[var_index(k, kAlpha)] = std::clamp((x[var_index(k + 1, kOmega)] - x[var_index(k, kOmega)]) / h,
                                         -L.alpha_max_radps2, L.alpha_max_radps2);
  }
  return x;
}

/// Adds the (interval, sub-point, obstacle) rows, sub-points 0..m_k on interval k (subpoints_of), for every
/// obstacle nearer than required + reach to a node of `x`.
void add_rows(const ObstacleMap& map, double required, double reach, const MinTimeNlpData& data,
              const std::vector<double>& x, std::set<std::tuple<int, int, int>>* rows) {
  const int N = data.intervals;
  const int count = map.obstacle_count() + kWallCount;
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < count; ++i) {
      bool near = false;
      for (int e = 0; e < 2; ++e) {
        const PointDistance d = point_distance(map, i, x[var_index(k + e, kX)], x[var_index(k + e, kY)]);
        near = near || d.d < required + reach;
      }
      for (int j = 0; near && j <= subpoints_of(data, k); ++j) rows->insert({k, j, i});
    }
  }
}

/// The continuous motion of an NLP point (min_time_refine.hpp: node speeds kept, a and alpha recomputed, time scale).
RefinedMotion rebuild(const std::vector<double>& x, const Limits& L, int N, const Pose2& start, int panels,
                      double* time_scale) {
  RefinedMotion m;
  m.panels = panels;
  double h = x[kVarT] / N;
  m.v_mps.resize(N + 1);
  m.omega_radps.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    m.v_mps[k] = std::clamp(x[var_index(k, kV)], 0.0, L.v_max_mps);
    m.omega_radps[k] = std::clamp(x[var_index(k, kOmega)], -L.omega_max_radps, L.omega_max_radps);
  }
  double ratio = 1.0;
  for (int k = 0; k < N; ++k) {
    ratio = std::max(ratio, std::abs(m.v_mps[k + 1] - m.v_mps[k]) / h / L.a_max_mps2);
    ratio = std::max(ratio, std::abs(m.omega_radps[k + 1] - m.omega_radps[k]) / h / L.alpha_max_radps2);
  }
  const double c = std::sqrt(ratio);
  *time_scale = c;
  h *= c;
  m.h_s = h;
  for (int k = 0; k <= N; ++k) {
    m.v_mps[k] /= c;
    m.omega_radps[k] /= c;
  }
  m.a_mps2.resize(N);
  m.alpha_radps2.resize(N);
  m.x_m.assign(N + 1, start.x_m);
  m.y_m.assign(N + 1, start.y_m);
  m.theta_rad.assign(N + 1, start.theta_rad);
  m.s_m.assign(N + 1, 0.0);
  for (int k = 0; k < N; ++k) {
    m.a_mps2[k] = (m.v_mps[k + 1] - m.v_mps[k]) / h;
    m.alpha_radps2[k] = (m.omega_radps[k + 1] - m.omega_radps[k]) / h;
    double dx = 0.0, dy = 0.0;
    unicycle_displacement({m.v_mps[k], m.a_mps2[k], m.theta_rad[k], m.omega_radps[k], m.alpha_radps2[k]}, h, panels,
                          &dx, &dy);
    m.x_m[k + 1] = m.x_m[k] + dx;
    m.y_m[k + 1] = m.y_m[k] + dy;
    m.theta_rad[k + 1] = m.theta_rad[k] + 0.5 * h * (m.omega_radps[k] + m.omega_radps[k + 1]);
    m.s_m[k + 1] = m.s_m[k] + 0.5 * h * (m.v_mps[k] + m.v_mps[k + 1]);
  }
  return m;
}

Status validate_warm_start(const Trajectory& w) {
  if (w.samples.size() < 2) return Status::BadInput("refine: the warm start has fewer than 2 rows");
  for (std::size_t i = 1; i < w.samples.size(); ++i) {
    if (!(w.samples[i].t_s > w.samples[i - 1].t_s)) {
      return Status::BadInput("refine: warm start row " + std::to_string(i) + ": time is not increasing");
    }
  }
  for (const TrajectorySample* s : {&w.samples.front(), &w.samples.back()}) {
    if (std::abs(s->v_mps) > kRestEps || std::abs(s->omega_radps) > kRestEps) {
      return Status::BadInput("refine: the warm start must start and end at rest (v " + num(s->v_mps) + " m/s, omega " +
                              num(s->omega_radps) + " rad/s at t = " + num(s->t_s) + " s)");
    }
  }
  return Status::Ok();
}

/// The first round's NLP data (warm start, bounds, quadrature, clearance rows near the warm start).
MinTimeNlpData make_data(const Trajectory& warm_start, const Limits& limits, const RefineOptions& options,
                         const std::optional<RefineClearance>& clearance, std::set<std::tuple<int, int, int>>* rows) {
  const int N = options.intervals;
  const double T_ws = warm_start.duration();
  const TrajectorySample& first = warm_start.samples.front();
  const TrajectorySample& last = warm_start.samples.back();
  MinTimeNlpData data;
  data.limits = limits;
  data.intervals = N;
  data.start = {first.x_m, first.y_m, first.theta_rad};
  data.goal = {last.x_m, last.y_m, last.theta_rad};
  data.t_max_s = kTimeUpperFactor * T_ws;
  data.panels = choose_panels(data.t_max_s / N, limits, kPoseQuadratureTol);
  data.subpoints = options.clearance_subpoints;
  data.x0 = initial_point(warm_start, limits, N, T_ws);
  if (clearance) {
    data.map = clearance->map;
    const double required = required_distance(clearance->map, clearance->footprint_radius_m);
    data.required_m = required + kClearanceSlack;
    // m sub-intervals where the warm start comes within kTightBandIntervals v_max h of an obstacle (4x the length
    // part of the m = 1 margin, v_max h / 2; the convex margin adds A h^2 / 8 + eps); one elsewhere, where that
    // margin costs nothing.
    const double band = required + kTightBandIntervals * limits.v_max_mps * T_ws / N;
    std::vector<bool> tight(static_cast<std::size_t>(N + 1));  // per node of the warm start
    for (int n = 0; n <= N; ++n) {
      const Point2 p{data.x0[var_index(n, kX)], data.x0[var_index(n, kY)]};
      tight[static_cast<std::size_t>(n)] = nearest_distance(clearance->map, p).distance_m < band;
    }
    data.interval_subpoints.assign(static_cast<std::size_t>(N), 1);
    for (int k = 0; k < N; ++k) {
      if (tight[static_cast<std::size_t>(k)] || tight[static_cast<std::size_t>(k + 1)]) {
        data.interval_subpoints[static_cast<std::size_t>(k)] = data.subpoints;
      }
    }
    add_rows(clearance->map, required, options.obstacle_reach_m, data, data.x0, rows);
    for (const auto& [k, j, i] : *rows) data.rows.push_back({k, j, i});
  }
  return data;
}

/// Options, limits, map and warm start, in that order; the first problem found.
Status validate_inputs(const Trajectory& warm_start, const Limits& limits, const RefineOptions& options,
                       const std::optional<RefineClearance>& clearance) {
  std::string why;
  if (!options.IsValid(&why)) return Status::BadInput("refine: " + why);
  if (!limits.IsValid(&why)) return Status::BadInput("refine: " + why);
  if (clearance) {
    if (Status s = validate_obstacle_map(clearance->map); !s.ok()) return s;
    if (!(clearance->footprint_radius_m >= 0.0) || !std::isfinite(clearance->footprint_radius_m)) {
      return Status::BadInput("refine: footprint radius " + num(clearance->footprint_radius_m) + " m must be >= 0");
    }
  }
  return validate_warm_start(warm_start);
}

}  // namespace

const char* refine_termination_name(RefineTermination termination) {
  switch (termination) {
    case RefineTermination::kImproved:
      return "improved";
    case RefineTermination::kNoGain:
      return "no_gain";
    case RefineTermination::kRejected:
      return "rejected";
    case RefineTermination::kFailed:
      return "failed";
    case RefineTermination::kDeadline:
      return "deadline";
    case RefineTermination::kBadInput:
      return "bad_input";
  }
  return "bad_input";
}

bool RefineOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  if (intervals < 2) {
    os << "intervals " << intervals << " must be >= 2";
  } else if (max_iterations < 1 || max_rounds < 1) {
    os << "max_iterations " << max_iterations << " and max_rounds " << max_rounds << " must be >= 1";
  } else if (!(time_budget_s > 0.0) || !std::isfinite(time_budget_s)) {
    os << "time budget " << time_budget_s << " s must be positive";
  } else if (!(tolerance > 0.0) || !(constraint_tolerance > 0.0)) {
    os << "tolerance " << tolerance << " and constraint tolerance " << constraint_tolerance << " must be positive";
  } else if (!(obstacle_reach_m > 0.0) || !std::isfinite(obstacle_reach_m)) {
    os << "obstacle reach " << obstacle_reach_m << " m must be positive";
  } else if (!(sample_dt_s > 0.0) || !std::isfinite(sample_dt_s)) {
    os << "sample dt " << sample_dt_s << " s must be positive";
  } else if (clearance_subpoints < 1) {
    os << "clearance sub-intervals " << clearance_subpoints << " must be >= 1";
  } else if (print_level < 0 || print_level > 12) {
    os << "print level " << print_level << " must be in 0..12";
  } else if (!(mu_init > 0.0) || !std::isfinite(mu_init)) {
    os << "mu_init " << mu_init << " must be positive";
  } else {
    return true;
  }
  if (error) *error = os.str();
  return false;
}

TrajectorySample RefinedMotion::at(double t) const {
  const int N = static_cast<int>(a_mps2.size());
  t = std::clamp(t, 0.0, duration());
  const int k = std::min(N - 1, static_cast<int>(std::floor(t / h_s)));
  const double tau = std::max(0.0, t - k * h_s);
  TrajectorySample r;
  r.t_s = t;
  r.a_mps2 = a_mps2[k];
  r.alpha_radps2 = alpha_radps2[k];
  r.v_mps = v_mps[k] + a_mps2[k] * tau;
  r.omega_radps = omega_radps[k] + alpha_radps2[k] * tau;
  r.theta_rad = theta_rad[k] + omega_radps[k] * tau + 0.5 * alpha_radps2[k] * tau * tau;
  r.s_m = s_m[k] + v_mps[k] * tau + 0.5 * a_mps2[k] * tau * tau;
  double dx = 0.0, dy = 0.0;
  unicycle_displacement({v_mps[k], a_mps2[k], theta_rad[k], omega_radps[k], alpha_radps2[k]}, tau, panels, &dx, &dy);
  r.x_m = x_m[k] + dx;
  r.y_m = y_m[k] + dy;
  r.kappa_per_m = std::abs(r.v_mps) > kCurvatureSpeedEps ? r.omega_radps / r.v_mps : 0.0;
  return r;
}

Trajectory RefinedMotion::sample(double dt_s) const {
  Trajectory tr;
  const int N = static_cast<int>(a_mps2.size());
  if (N == 0) return tr;
  for (int k = 0; k < N; ++k) {
    const double t0 = k * h_s, t1 = (k + 1) * h_s;
    tr.samples.push_back(at(t0));
    for (double j = std::floor(t0 / dt_s) + 1.0; j * dt_s < t1 - kRowMergeS; j += 1.0) {
      if (j * dt_s > t0 + kRowMergeS) {
        TrajectorySample r = at(j * dt_s);
        tr.samples.push_back(r);
      }
    }
  }
  // The last node exactly, with the last interval's inputs.
  TrajectorySample end;
  end.t_s = duration();
  end.x_m = x_m[N];
  end.y_m = y_m[N];
  end.theta_rad = theta_rad[N];
  end.s_m = s_m[N];
  end.v_mps = v_mps[N];
  end.omega_radps = omega_radps[N];
  end.a_mps2 = a_mps2[N - 1];
  end.alpha_radps2 = alpha_radps2[N - 1];
  end.kappa_per_m = std::abs(end.v_mps) > kCurvatureSpeedEps ? end.omega_radps / end.v_mps : 0.0;
  tr.samples.push_back(end);
  return tr;
}

namespace {

/// The acceptance checks of a rebuilt solution (min_time_refine.hpp): the goal reached, not slower than the warm
/// start, gained or not; the sampled trajectory when gained.
RefineResult finish(RefineResult out, const MinTimeNlpData& data, const Trajectory& warm_start,
                    const RefineOptions& options) {
  const double T_ws = warm_start.duration();
  const RefinedMotion& m = out.motion;
  out.end_position_error_m = std::hypot(m.x_m.back() - data.goal.x_m, m.y_m.back() - data.goal.y_m);
  out.end_heading_error_rad = std::abs(m.theta_rad.back() - data.goal.theta_rad);
  if (out.end_position_error_m > kGoalTolerance || out.end_heading_error_rad > kGoalTolerance) {
    out.termination = RefineTermination::kRejected;
    out.status = Status::NotConverged("refine: the refined trajectory ends " + num(out.end_position_error_m) +
                                      " m and " + num(out.end_heading_error_rad) + " rad from the goal");
    return out;
  }
  if (out.duration_s > T_ws * (1.0 + kNoGainRel)) {
    out.termination = RefineTermination::kRejected;
    out.status = Status::NotConverged("refine: the refined trajectory (" + num(out.duration_s) +
                                      " s) is slower than the warm start (" + num(T_ws) + " s)");
    return out;
  }
  out.status = Status::Ok();
  out.termination = RefineTermination::kNoGain;
  if (out.duration_s >= T_ws * (1.0 - kNoGainRel)) return out;  // as fast as the warm start: nothing gained
  out.termination = RefineTermination::kImproved;
  out.trajectory = m.sample(options.sample_dt_s);
  return out;
}

/// The termination of a solve that did not converge.
RefineTermination unconverged(const solvers::NlpResult& r) {
  return r.termination == solvers::NlpTermination::kDeadline ? RefineTermination::kDeadline
                                                             : RefineTermination::kFailed;
}

/// One refinement with options.clearance_subpoints sub-intervals (inputs already validated), within `deadline`.
RefineResult refine_once(const Trajectory& warm_start, const Limits& limits, const RefineOptions& options,
                         const std::optional<RefineClearance>& clearance, const Deadline& deadline) {
  RefineResult out;
  out.clearance_subpoints = options.clearance_subpoints;
  const int N = options.intervals;
  const double T_ws = warm_start.duration();
  out.warm_start_duration_s = T_ws;
  std::set<std::tuple<int, int, int>> rows;
  MinTimeNlpData data = make_data(warm_start, limits, options, clearance, &rows);
  const double required = clearance ? required_distance(clearance->map, clearance->footprint_radius_m) : 0.0;

  solvers::NlpOptions nlp;
  nlp.max_iterations = options.max_iterations;
  nlp.tolerance = options.tolerance;
  nlp.constraint_tolerance = options.constraint_tolerance;
  nlp.hessian = options.exact_hessian ? solvers::HessianMode::kExact : solvers::HessianMode::kLimitedMemory;
  nlp.print_level = options.print_level;
  nlp.mu_init = options.mu_init;
  nlp.deadline = deadline;

  for (int round = 1; round <= options.max_rounds; ++round) {
    data.rows.clear();
    for (const auto& [k, j, i] : rows) data.rows.push_back({k, j, i});
    const MinTimeNlp problem(data);
    out.variables = problem.variable_count();
    out.constraints = problem.constraint_count();
    out.clearance_constraints = static_cast<int>(data.rows.size());
    // The CPU-time backstop of the wall-clock deadline (Ipopt needs a positive one; an expired deadline stops the
    // solve before it starts).
    nlp.max_cpu_time_s = std::max(deadline.remaining_s(), kMinCpuBackstopS);
    const solvers::NlpResult r = solvers::solve_nlp(problem, nlp);
    out.rounds = round;
    out.iterations += r.iterations;
    out.solve_seconds += r.seconds;
    out.solver_status = r.ipopt_status;
    out.hit_deadline = out.hit_deadline || r.hit_deadline;
    if (!r.status.ok()) {
      out.termination = unconverged(r);
      out.status = Status::NotConverged("refine: " + r.status.message + " after " + std::to_string(out.iterations) +
                                        " iterations");
      if (!r.x.empty()) out.motion = rebuild(r.x, limits, N, data.start, data.panels, &out.time_scale);
      return out;
    }
    out.motion = rebuild(r.x, limits, N, data.start, data.panels, &out.time_scale);
    out.duration_s = out.motion.duration();
    if (clearance) {
      const RefinedMotion& m = out.motion;
      out.clearance = check_curve_clearance(
          clearance->map,
          [&m](double t) {
            const TrajectorySample s = m.at(t);
            return Point2{s.x_m, s.y_m};
          },
          0.0, m.duration(), limits.v_max_mps, required, m.h_s, kClearanceResolutionRel * std::max(1.0, m.duration()));
      if (!out.clearance->ok) {
        const std::size_t before = rows.size();
        add_rows(clearance->map, required, options.obstacle_reach_m, data, r.x, &rows);
        if (rows.size() > before && round < options.max_rounds) {
          if (!deadline.expired()) {
            data.x0 = r.x;  // solve again from this solution with the obstacles it came near
            continue;
          }
          out.hit_deadline = true;  // another round was due but the budget is spent
        }
        out.termination = RefineTermination::kRejected;
        out.status = Status::NotConverged("refine: the refined trajectory comes within " +
                                          num(out.clearance->min_distance_m) + " m of an obstacle (needs " +
                                          num(required) + " m) at t = " + num(out.clearance->min_at) + " s");
        return out;
      }
    }
    break;
  }
  return finish(out, data, warm_start, options);
}

}  // namespace

RefineResult refine_min_time(const Trajectory& warm_start, const Limits& limits, const RefineOptions& options,
                             const std::optional<RefineClearance>& clearance, const Deadline& deadline) {
  if (Status s = validate_inputs(warm_start, limits, options, clearance); !s.ok()) {
    RefineResult out;
    out.status = s;  // termination kBadInput
    return out;
  }
  const Deadline budget = deadline.within(options.time_budget_s);
  if (!clearance || options.clearance_subpoints == 1)
    return refine_once(warm_start, limits, options, clearance, budget);
  // m sub-intervals (smaller margins) first, with half the budget; where it does not converge to something faster than
  // or as fast as the warm start (measured: the interval-to-obstacle assignment of the warm start goes stale as the
  // nodes move along the route, a later round then starts from a point inside an obstacle), the end-node scheme
  // (m = 1) from the warm start with the other half. Both are sound; the result says which one it is.
  RefineResult first =
      refine_once(warm_start, limits, options, clearance, budget.within(kTightBudgetShare * options.time_budget_s));
  if (first.status.ok()) return first;
  RefineOptions plain = options;
  plain.clearance_subpoints = 1;
  // At most the other share, and never past the budget's end.
  RefineResult second = refine_once(warm_start, limits, plain, clearance,
                                    budget.within((1.0 - kTightBudgetShare) * options.time_budget_s));
  second.iterations += first.iterations;
  second.rounds += first.rounds;
  second.solve_seconds += first.solve_seconds;
  second.hit_deadline = second.hit_deadline || first.hit_deadline;
  second.fallback_reason = first.status.message;
  return second;
}

}  // namespace huygens

namespace huygens {

std::unique_ptr<solvers::NlpProblem> min_time_problem(const Trajectory& warm_start, const Limits& limits,
                                                      const RefineOptions& options,
                                                      const std::optional<RefineClearance>& clearance, Status* status) {
  *status = validate_inputs(warm_start, limits, options, clearance);
  if (!status->ok()) return nullptr;
  std::set<std::tuple<int, int, int>> rows;
  return std::make_unique<MinTimeNlp>(make_data(warm_start, limits, options, clearance, &rows));
}

}  // namespace huygens
