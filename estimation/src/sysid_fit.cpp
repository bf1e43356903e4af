// identify_sysid(): the voltage model from a SysId log, the leave-one-test-out simulations and the speed lag
// (sysid_fit.hpp).
#include "huygens/estimation/sysid_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "identify_internal.hpp"

namespace huygens {
namespace {

constexpr int kFilterHalfWindow = 8;      // samples: speeds of the positions (identify.hpp, step 1)
constexpr double kMaxLagS = 0.2;          // lag search range of the logged speed [s]
constexpr double kStableStiffness = 2.0;  // h * stiffness kept below RK4's real-axis limit 2.785
constexpr double kMinStepKeptS = 0.5;     // of each step test left to fit after skip_onset_s [s]

IdentifyOptions options_for(const SysIdLog& log, const SysIdFitOptions& o) {
  IdentifyOptions i;
  i.model = DynamicsModel::kVoltage;
  i.geometry = {log.wheel_radius_m(), 1.0};  // the track width is not used by the per-side model
  i.coulomb_width_radps = o.coulomb_width_mps / log.wheel_radius_m();
  i.substeps = o.substeps;
  i.segment_length_s = o.segment_length_s;
  i.held_out_fraction = 0.0;  // held-out data are whole tests here
  i.filter_half_window = kFilterHalfWindow;
  i.max_iterations = o.max_iterations;
  i.deadline = o.deadline;
  return i;
}

/// Open-loop simulation of test `t` from its first sample; speeds and positions per side [m/s, m].
bool simulate_test(const VoltageDynamics& v, const SysIdTest& t, double width_mps, int substeps, double delay_s,
                   std::vector<double>* sl, std::vector<double>* sr, std::vector<double>* pl, std::vector<double>* pr) {
  const RobotDynamics d = v;
  const double r = v.wheel_radius_m;
  const PlantState x0{t.position_left_m[0] / r, t.position_right_m[0] / r, t.speed_left_mps[0] / r,
                      t.speed_right_mps[0] / r};
  std::vector<PlantState> x;
  const double step = (t.t_s.back() - t.t_s.front()) / static_cast<double>(t.size() - 1) / substeps;
  if (!simulate_plant(d, t.t_s, delayed_volts(t, false, delay_s), delayed_volts(t, true, delay_s), x0,
                      {step, width_mps / r}, &x)
           .ok())
    return false;
  sl->clear(), sr->clear(), pl->clear(), pr->clear();
  for (const PlantState& s : x)
    pl->push_back(r * s[0]), pr->push_back(r * s[1]), sl->push_back(r * s[2]), sr->push_back(r * s[3]);
  return true;
}

/// RMS(sim - meas) / std(meas) over both sides.
double nrmse2(const std::vector<double>& sl, const std::vector<double>& ml, const std::vector<double>& sr,
              const std::vector<double>& mr) {
  double se = 0.0, var = 0.0;
  for (const auto& [s, m] : {std::pair{&sl, &ml}, std::pair{&sr, &mr}}) {
    double mean = 0.0;
    for (double x : *m) mean += x / static_cast<double>(m->size());
    for (std::size_t k = 0; k < m->size(); ++k)
      se += ((*s)[k] - (*m)[k]) * ((*s)[k] - (*m)[k]), var += ((*m)[k] - mean) * ((*m)[k] - mean);
  }
  return var > 0.0 ? std::sqrt(se / var) : std::numeric_limits<double>::infinity();
}

/// The shift (multiple of the mean sample interval, 0 to kMaxLagS) minimising the squared difference between
/// the logged speed at k and the positions' speed at k - shift, over the fast tests.
double logged_speed_lag(const SysIdLog& log) {
  double dt = 0.0;
  std::size_t n = 0;
  for (int i = 2; i < 4; ++i) dt += log.tests[i].t_s.back() - log.tests[i].t_s.front(), n += log.tests[i].size() - 1;
  dt /= static_cast<double>(n);
  const int max_shift = static_cast<int>(kMaxLagS / dt);
  std::vector<double> cost(max_shift + 1, 0.0);
  for (int i = 2; i < 4; ++i) {
    const SysIdTest& t = log.tests[i];
    std::vector<double> s[2], a;
    detail::differentiate(t.t_s, t.position_left_m, kFilterHalfWindow, &s[0], &a);
    detail::differentiate(t.t_s, t.position_right_m, kFilterHalfWindow, &s[1], &a);
    const std::vector<double>* logged[2] = {&t.speed_left_mps, &t.speed_right_mps};
    for (int side = 0; side < 2; ++side)
      for (int shift = 0; shift <= max_shift; ++shift)
        for (std::size_t k = max_shift; k < t.size(); ++k) {
          const double e = (*logged[side])[k] - s[side][k - shift];
          cost[shift] += e * e;
        }
  }
  return dt * static_cast<double>(std::min_element(cost.begin(), cost.end()) - cost.begin());
}

/// identify() on the tests `which`, from the equation-error guess with each kA raised to the floor where explicit
/// RK4 stays stable at v = 0 (h kS / (kA width) <= kStableStiffness, h the longest substep): lagged logged speeds
/// make the equation-error kA small (docs/real_logs.md), and from an unstable start the fit cannot move. The
/// report's `initial` values are the equation-error ones, before the floor.
IdentifyReport fit_tests(const SysIdLog& log, const std::vector<int>& which, const IdentifyOptions& io,
                         const SysIdFitOptions& o) {
  const WheelLog w = sysid_wheel_log(log, which, o.input_delay_s, o.skip_onset_s);
  IdentifyOptions ee = io;
  ee.output_error = false;
  const IdentifyReport guess = identify(w, ee);
  if (!guess.status.ok()) return guess;
  double h = 0.0;
  for (auto [begin, end] : w.runs())
    for (std::size_t k = begin + 1; k < end; ++k) h = std::max(h, (w.t_s[k] - w.t_s[k - 1]) / o.substeps);
  VoltageDynamics start = std::get<VoltageDynamics>(guess.estimate);
  for (VoltageSide* side : {&start.left, &start.right})
    side->kA_Vs2pm = std::max(side->kA_Vs2pm, h * side->kS_V / (kStableStiffness * o.coulomb_width_mps));
  IdentifyOptions oe = io;
  oe.initial_guess = start;
  IdentifyReport r = identify(w, oe);
  r.equation_error = guess.estimate;
  for (std::size_t i = 0; i < r.parameters.size() && i < guess.parameters.size(); ++i)
    r.parameters[i].initial = guess.parameters[i].value;
  return r;
}

/// The voltage model `r` estimated, or nullptr when the deadline left it without an estimate.
const VoltageDynamics* estimated(const IdentifyReport& r) {
  return r.parameters.empty() ? nullptr : std::get_if<VoltageDynamics>(&r.estimate);
}

}  // namespace

bool SysIdFitOptions::IsValid(std::string* error) const {
  auto bad = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!(coulomb_width_mps > 0.0 && std::isfinite(coulomb_width_mps)))
    return bad("sgn() smoothing width " + std::to_string(coulomb_width_mps) + " m/s must be positive");
  if (substeps < 1) return bad("substeps " + std::to_string(substeps) + " must be >= 1");
  if (!(input_delay_s >= 0.0 && input_delay_s < 1.0))
    return bad("input delay " + std::to_string(input_delay_s) + " s must be in [0, 1)");
  if (!(skip_onset_s >= 0.0 && skip_onset_s < 1.0))
    return bad("skipped step onset " + std::to_string(skip_onset_s) + " s must be in [0, 1)");
  for (int i : held_out_tests)
    if (i < 0 || i > 3) return bad("held-out test " + std::to_string(i) + " must be 0 to 3");
  std::string why;
  if (reference && !VoltageDynamics{*reference}.IsValid(&why)) return bad("reference: " + why);
  return true;
}

SysIdFitReport identify_sysid(const SysIdLog& log, const SysIdFitOptions& o) {
  SysIdFitReport rep;
  if (std::string why; !o.IsValid(&why)) return rep.status = Status::BadInput("identify_sysid: " + why), rep;
  const IdentifyOptions io = options_for(log, o);
  for (int i = 2; i < 4 && o.skip_onset_s > 0.0; ++i) {
    const SysIdTest& t = log.tests[i];
    const std::size_t onset = step_onset(t);
    if (onset >= t.size() || t.t_s.back() - t.t_s[onset] < o.skip_onset_s + kMinStepKeptS)
      return rep.status = Status::BadInput("identify_sysid: test '" + t.name + "' keeps less than " +
                                           std::to_string(kMinStepKeptS) + " s after skipping " +
                                           std::to_string(o.skip_onset_s) + " s from its step"),
             rep;
  }
  rep.fit = fit_tests(log, {0, 1, 2, 3}, io, o);
  rep.status = rep.fit.status;
  rep.hit_deadline = rep.fit.solver.hit_deadline;
  if (log.angular) rep.track_width = track_width_from_spin(log);
  if (rep.status.code == StatusCode::kBadInput) return rep;
  rep.logged_speed_lag_s = logged_speed_lag(log);
  if (!o.cross_validate) return rep;
  int cut = 0;  // leave-one-test-out fits the deadline stopped
  for (int i : o.held_out_tests) {
    const SysIdTest& t = log.tests[i];
    std::vector<int> others;
    for (int j = 0; j < 4; ++j)
      if (j != i) others.push_back(j);
    const IdentifyReport h = fit_tests(log, others, io, o);
    SysIdTestSimulation s;
    s.test = t.name;
    s.held_out_converged = h.status.ok();
    for (double x : t.t_s) s.t_s.push_back(x - t.t_s.front());
    s.speed_logged_left_mps = t.speed_left_mps;
    s.speed_logged_right_mps = t.speed_right_mps;
    std::vector<double> a;
    detail::differentiate(t.t_s, t.position_left_m, kFilterHalfWindow, &s.speed_positions_left_mps, &a);
    detail::differentiate(t.t_s, t.position_right_m, kFilterHalfWindow, &s.speed_positions_right_mps, &a);
    auto judge = [&](const VoltageDynamics* v, double delay, std::vector<double>* sl, std::vector<double>* sr,
                     double* np, double* ns) {
      std::vector<double> pl, pr;
      if (!v || !v->IsValid(nullptr) ||
          !simulate_test(*v, t, o.coulomb_width_mps, o.substeps, delay, sl, sr, &pl, &pr)) {
        *np = *ns = std::numeric_limits<double>::infinity();
        return;
      }
      *np = nrmse2(pl, t.position_left_m, pr, t.position_right_m);
      *ns = nrmse2(*sl, s.speed_positions_left_mps, *sr, s.speed_positions_right_mps);
    };
    judge(estimated(h), o.input_delay_s, &s.speed_held_out_left_mps, &s.speed_held_out_right_mps,
          &s.nrmse_position_held_out, &s.nrmse_speed_held_out);
    std::vector<double> al, ar;
    judge(estimated(rep.fit), o.input_delay_s, &al, &ar, &s.nrmse_position_all, &s.nrmse_speed_all);
    if (o.reference) {
      VoltageDynamics ref = *o.reference;
      ref.wheel_radius_m = log.wheel_radius_m();
      judge(&ref, 0.0, &s.speed_reference_left_mps, &s.speed_reference_right_mps, &s.nrmse_position_reference,
            &s.nrmse_speed_reference);
    }
    if (h.solver.hit_deadline) ++cut;
    rep.tests.push_back(std::move(s));
  }
  if (cut > 0 && rep.status.ok()) {
    rep.hit_deadline = true;
    rep.status = Status::NotConverged("identify_sysid: the deadline expired during " + std::to_string(cut) +
                                      " of the " + std::to_string(rep.tests.size()) +
                                      " leave-one-test-out fits; their held-out NRMSE are infinity");
  }
  return rep;
}

}  // namespace huygens
