// The figure of `huygens plan`: on the left the path to scale (segments, clothoid transitions, segment
// boundaries, turns in place, start and end poses); on the right v, omega, a, alpha against time, evaluated
// exactly from the profile arcs (jumps of a and alpha stay vertical), with their +-limits dashed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "figures/plot_blocks.hpp"
#include "huygens/model/format_number.hpp"
#include "run/plan_route.hpp"
#include "run/plan_run.hpp"

namespace huygens {
namespace {

constexpr int kTimePoints = 4000;          // points over the whole duration in the time panels
constexpr double kLimitHeadroom = 1.3;     // y range of a time panel: +-limit times this
constexpr std::size_t kSharesPerLine = 3;  // constraints per line of the summary text

/// One quantity against time.
struct TimeQuantity {
  const char* title;
  const char* y_label;
  const char* limit_name;
  const char* unit;
  double limit;
  double ProfileState::*value;
  double TrajectorySample::*row;  ///< the same quantity in a trajectory row (the refined trajectory)
};

plot::Panel time_panel(const PlanRun& run, const TimeQuantity& q, int row, bool bottom) {
  const double duration = run.plan.profile.duration_s;
  plot::Panel p = plot::time_panel({row, 2, 1, 3}, q.title, q.y_label, duration, bottom);
  p.y_range = plot::Range{-kLimitHeadroom * q.limit, kLimitHeadroom * q.limit};
  plot::Series s{{}, {}, plot::colour::kBlue, q.title, plot::LineStyle::kSolid, 2.0};
  const double step = duration / kTimePoints;
  for (std::size_t i = 0; i < run.plan.profile.arcs.size(); ++i) {
    const ProfileArc& arc = run.plan.profile.arcs[i];
    if (arc.t1_s <= arc.t0_s) continue;  // an empty arc would draw a spike of zero width
    const int n = std::max(1, static_cast<int>(std::ceil((arc.t1_s - arc.t0_s) / step)));
    for (int k = 0; k <= n; ++k) {  // both ends of every arc: a jump at a switch is drawn vertical
      const ProfileState st = run.plan.profile.at_arc(i, (arc.t1_s - arc.t0_s) * k / n);
      s.x.push_back(st.t_s);
      s.y.push_back(st.*q.value);
    }
  }
  p.series.push_back(std::move(s));
  if (run.plan.refined()) {  // plan --refine: the refined trajectory's rows beside the warm start's profile
    plot::Series r{{}, {}, plot::colour::kSky, "refined (Ipopt)", plot::LineStyle::kSolid, 2.0};
    for (const TrajectorySample& sample : run.plan.trajectory.samples) {
      r.x.push_back(sample.t_s);
      r.y.push_back(sample.*q.row);
    }
    p.series.push_back(std::move(r));
  }
  p.hlines = plot::limit_lines(q.limit, q.limit_name, q.unit);
  return p;
}

/// The route search in one line: planner, seed, iterations, corners.
std::string route_notes(const PlanRoute& route) {
  const RouteResult& r = route.result;
  std::size_t fillets = 0;
  for (const RouteCorner& c : r.corners) fillets += c.fillet ? 1 : 0;
  return route.options.name + " seed " + std::to_string(route.options.seed) + ", " +
         std::to_string(r.stats.iterations) + " iterations" + (r.stats.time_budget_hit ? " (time budget hit)" : "") +
         "; " + std::to_string(fillets) + " fillets, " + std::to_string(r.corners.size() - fillets) +
         " turns in place at corners";
}

/// The route's certified clearance (and how far an approximate route ends from the goal) in one line.
std::string route_clearance_note(const PlanRoute& route) {
  const RouteResult& r = route.result;
  return "clearance ≥ " + format_number(r.clearance.certified_lower_m, 4) + " m along the path (needs " +
         format_number(r.required_distance_m, 4) + " m)" +
         (r.approximate ? "; APPROXIMATE: ends " + format_number(r.goal_distance_m, 3) + " m from the goal" : "");
}

/// The key numbers of the plan, as text under the path.
plot::Panel notes_panel(const PlanRun& run, const plot::Cell& cell) {
  const Limits& l = run.used.limits;
  plot::Panel p;
  p.cell = cell;
  p.title = "summary";
  std::string peaks = "peak / limit:";
  const std::pair<const char*, const char*> quantities[] = {{"v", "v"}, {"a", "a"}, {"omega", "ω"}, {"alpha", "α"}};
  for (const auto& [name, shown] : quantities) {
    if (const QuantityWorst* w = run.plan.report.find(name)) {
      peaks += std::string(peaks.back() == ':' ? " " : ", ") + shown + " " + format_fixed(w->worst_abs / w->limit, 4);
    }
  }
  std::size_t shortened = 0;
  for (const TransitionInfo& t : run.plan.built.transitions) shortened += t.shortened ? 1 : 0;
  std::vector<std::pair<double, std::string>> shares;  // largest first
  for (const auto& [constraint, t] : time_by_constraint(run.plan.profile)) {
    if (t > 0.0) shares.emplace_back(t, profile_constraint_name(constraint));
  }
  std::sort(shares.rbegin(), shares.rend());
  std::vector<std::string> time;  // kSharesPerLine to a line
  for (std::size_t i = 0; i < shares.size(); ++i) {
    const std::string item =
        shares[i].second + " " + format_fixed(100.0 * shares[i].first / run.plan.profile.duration_s, 1) + " %";
    if (i % kSharesPerLine != 0) {
      time.back() += ", " + item;
    } else {
      time.push_back((i == 0 ? "time by constraint: " : "    ") + item);
    }
  }
  const std::string rows = std::to_string(run.plan.trajectory.samples.size()) + " rows";
  p.text_lines = {
      run.plan.refined() && !run.plan.trajectory.samples.empty()
          ? "refined: " + format_number(run.plan.trajectory.duration(), 6) + " s, " +
                format_number(run.plan.trajectory.samples.back().s_m, 6) + " m, " + rows + "; warm start " +
                format_number(run.plan.profile.duration_s, 6) + " s, " + format_number(run.plan.profile.length_m, 6) +
                " m"
          : format_number(run.plan.profile.duration_s, 6) + " s, " + format_number(run.plan.profile.length_m, 6) +
                " m, " + rows + " (every " + format_number(run.used.dt_s, 6) + " s and at switches)",
      "limits: v " + format_number(l.v_max_mps, 4) + " m/s, a " + format_number(l.a_max_mps2, 4) + " m/s², ω " +
          format_number(l.omega_max_radps, 4) + " rad/s, α " + format_number(l.alpha_max_radps2, 4) + " rad/s²",
      peaks,
      run.plan.route ? route_notes(*run.plan.route)
      : run.used.transitions == TransitionMode::kStop
          ? std::string("transitions: stop (exact geometry; the profile stops at every curvature jump)")
          : std::to_string(run.plan.built.transitions.size()) + " clothoid transitions (" + std::to_string(shortened) +
                " shortened), end pose moved " + format_number(1000.0 * run.plan.built.end_position_shift_m, 3) +
                " mm, " + format_number(run.plan.built.end_heading_shift_rad, 3) + " rad"};
  if (run.plan.route) p.text_lines.push_back(route_clearance_note(*run.plan.route));
  p.text_lines.insert(p.text_lines.end(), time.begin(), time.end());
  return p;
}

}  // namespace

plot::Figure plan_figure(const PlanRun& run) {
  plot::Figure f;
  f.rows = 4;
  f.cols = 5;
  f.title = "huygens plan: " + plot::literal(std::filesystem::path(run.used.scenario_file).filename().string()) + ", " +
            format_number(run.plan.profile.length_m, 4) + " m in " + format_number(run.plan.profile.duration_s, 4) +
            " s (transitions: " + transition_mode_name(run.used.transitions) + ")" +
            (run.plan.refined() ? ", refined (Ipopt): " + format_number(run.plan.trajectory.duration(), 4) + " s" : "");
  f.panels.push_back(plan_path_panel(run, {0, 0, 3, 2}));
  f.panels.push_back(notes_panel(run, {3, 0, 1, 2}));
  const Limits& l = run.used.limits;
  const TimeQuantity quantities[] = {
      {"linear speed v", "v [m/s]", "v#dmax#u", "m/s", l.v_max_mps, &ProfileState::v_mps, &TrajectorySample::v_mps},
      {"angular velocity ω", "ω [rad/s]", "ω#dmax#u", "rad/s", l.omega_max_radps, &ProfileState::omega_radps,
       &TrajectorySample::omega_radps},
      {"linear acceleration a", "a [m/s²]", "a#dmax#u", "m/s²", l.a_max_mps2, &ProfileState::a_mps2,
       &TrajectorySample::a_mps2},
      {"angular acceleration α", "α [rad/s²]", "α#dmax#u", "rad/s²", l.alpha_max_radps2, &ProfileState::alpha_radps2,
       &TrajectorySample::alpha_radps2}};
  for (int i = 0; i < 4; ++i) f.panels.push_back(time_panel(run, quantities[i], i, i == 3));
  return f;
}

}  // namespace huygens
