// summary.json of `huygens plan` (docs/cli.md lists every key; conventions in summary_json.hpp).
#include <cmath>

#include "report/summary_json.hpp"
#include "run/plan_refine.hpp"
#include "run/plan_route.hpp"
#include "run/plan_run.hpp"

namespace huygens {
namespace {

using summary::Json;
using summary::number;
using summary::pose_json;

/// One limited quantity as the checker saw it: its peak |value| over the rows, peak / limit (1 when the
/// limit is reached; the checker allows 1 + 1e-9), and where it occurs.
struct PeakSpec {
  const char* name;  ///< the checker's quantity name, also the key in "peaks"
  const char* unit;
};
constexpr PeakSpec kPeaks[] = {{"v", "m/s"}, {"a", "m/s^2"}, {"omega", "rad/s"}, {"alpha", "rad/s^2"}};

Json peaks_json(const PlanRun& run) {
  Json peaks = Json::object();
  for (const PeakSpec& spec : kPeaks) {
    const QuantityWorst* worst = run.plan.report.find(spec.name);
    if (!worst) continue;
    const auto& rows = run.plan.trajectory.samples;
    const double s = worst->row < rows.size() ? rows[worst->row].s_m : NAN;
    peaks[spec.name] = {{"peak", number(worst->worst_abs)},
                        {"limit", number(worst->limit)},
                        {"ratio", number(worst->worst_abs / worst->limit)},
                        {"unit", spec.unit},
                        {"t_s", number(worst->time_s)},
                        {"s_m", number(s)}};
  }
  return peaks;
}

Json transitions_json(const BuildPathResult& built) {
  Json list = Json::array();
  for (const TransitionInfo& t : built.transitions) {
    list.push_back({{"before_segment", t.before_segment + 1},  // numbered from 1, as in scenario messages
                    {"kappa_from_per_m", number(t.kappa_from_per_m)},
                    {"kappa_to_per_m", number(t.kappa_to_per_m)},
                    {"length_m", number(t.length_m)},
                    {"desired_length_m", number(t.desired_length_m)},
                    {"shortened", t.shortened}});
  }
  return list;
}

/// Arc count and, per constraint that shapes some arc, its total time and share of the duration.
Json profile_json(const ProfileResult& profile) {
  Json by_constraint = Json::object();
  for (const auto& [constraint, t] : time_by_constraint(profile)) {
    const double share = profile.duration_s > 0.0 ? t / profile.duration_s : NAN;
    by_constraint[profile_constraint_name(constraint)] = {{"time_s", number(t)}, {"share", number(share)}};
  }
  return {{"arcs", profile.arcs.size()}, {"time_by_constraint", by_constraint}};
}

Json end_pose_json(const BuildPathResult& built) {
  return {{"requested", pose_json(built.requested_end)},
          {"realised", pose_json(built.realised_end)},
          {"position_shift_m", number(built.end_position_shift_m)},
          {"heading_shift_rad", number(built.end_heading_shift_rad)}};
}

Json used_json(const PlanInputs& used) {
  return {{"scenario", used.scenario_file},
          {"limits", summary::limits_json(used.limits)},
          {"dt_s", number(used.dt_s)},
          {"transitions", transition_mode_name(used.transitions)},
          {"v_start_mps", number(used.speeds.v_start_mps)},
          {"v_end_mps", number(used.speeds.v_end_mps)}};
}

}  // namespace

std::map<ProfileConstraint, double> time_by_constraint(const ProfileResult& profile) {
  std::map<ProfileConstraint, double> time_s;
  for (const ProfileArc& arc : profile.arcs) time_s[arc.constraint] += arc.t1_s - arc.t0_s;
  return time_s;
}

const char* transition_mode_name(TransitionMode mode) { return mode == TransitionMode::kStop ? "stop" : "clothoid"; }

std::string plan_summary_json(const PlanRun& run) {
  const PlanResult& plan = run.plan;
  const bool approximate = plan.route && plan.route->result.approximate;
  Json json = {{"status", !plan.report.ok ? "violation"
                          : approximate   ? "approximate"
                                          : "ok"},
               {"outcome", plan_outcome_name(plan.outcome)},
               {"duration_s", number(plan.profile.duration_s)},
               {"length_m", number(plan.profile.length_m)},
               {"rows", plan.trajectory.samples.size()}};
  json["peaks"] = peaks_json(run);
  json["transitions"] = transitions_json(plan.built);
  json["end_pose"] = end_pose_json(plan.built);
  json["profile"] = profile_json(plan.profile);
  json["used"] = used_json(run.used);
  if (plan.route) json["route"] = route_summary_json(*plan.route);
  if (const std::optional<PlanRefinement>& r = plan.refinement) {
    if (r->refined()) {  // the rows are the refined trajectory's; profile, transitions and end_pose the warm start's
      json["duration_s"] = number(r->result.duration_s);
      json["length_m"] = number(r->result.trajectory.samples.back().s_m);
    } else if (!r->no_gain()) {
      json["status"] = "not_converged";
    }
    json["refine"] = refine_summary_json(*r);
  }
  return summary::dump(json);
}

}  // namespace huygens
