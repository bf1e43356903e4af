// synchronization.png / .svg of `huygens track --controller synchronization`: the paper's Fig. 3 (e_1, e_2 and
// epsilon against time), the torques and the observers' velocity-estimate errors, over the first seconds.
#include <algorithm>
#include <string>

#include "figures/plot_tracking.hpp"
#include "huygens/model/format_number.hpp"

namespace huygens {
namespace {

constexpr double kWindowS = 2.0;  // the transient of the paper's Fig. 3 is over well within this

using WheelField = double (*)(const WheelSimSample&);

plot::Series wheel_series(const WheelSimResult& wheels, double t_end, WheelField field, const plot::Rgb& colour,
                          const std::string& label) {
  plot::Series s;
  s.colour = colour;
  s.label = label;
  for (const WheelSimSample& w : wheels.samples) {
    if (w.t_s > t_end) break;
    s.x.push_back(w.t_s);
    s.y.push_back(field(w));
  }
  return s;
}

plot::Panel pair_panel(const WheelSimResult& wheels, double t_end, int row, const std::string& title,
                       const std::string& y_label, WheelField left, WheelField right, const std::string& left_label,
                       const std::string& right_label) {
  plot::Panel p = plot::time_panel({row, 0, 1, 1}, title, y_label, t_end, row == 3);
  p.series.push_back(wheel_series(wheels, t_end, left, plot::colour::kBlue, left_label));
  p.series.push_back(wheel_series(wheels, t_end, right, plot::colour::kVermillion, right_label));
  p.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  p.legend = plot::LegendPlace::kTopRight;
  return p;
}

}  // namespace

plot::Figure synchronization_figure(const TrackSetup& setup, const ControllerRun& run) {
  const WheelSimResult& w = *run.wheels;
  const double t_end = std::min(kWindowS, run_end_time(setup));
  plot::Figure f;
  f.rows = 4;
  f.cols = 1;
  f.title = "huygens track: synchronization, ε(0) = " + format_fixed(w.metrics.eps0_rad, 4) +
            " rad, |e#di#u| < 0.01 rad from " + value_text(3, w.metrics.e_settle_s) + " s, |ε| from " +
            value_text(3, w.metrics.eps_settle_s) + " s";
  f.panels.push_back(pair_panel(
      w, t_end, 0, "wheel errors e#di#u = φ#di#u − φ#ddi#u", "e [rad]",
      [](const WheelSimSample& s) { return s.e_rad[0]; }, [](const WheelSimSample& s) { return s.e_rad[1]; },
      "e#d1#u (left)", "e#d2#u (right)"));
  plot::Panel eps = plot::time_panel({1, 0, 1, 1}, "synchronization error ε = c#d1#u e#d1#u + c#d2#u e#d2#u", "ε [rad]",
                                     t_end, false);
  eps.series.push_back(wheel_series(
      w, t_end, [](const WheelSimSample& s) { return s.eps_rad; }, plot::colour::kGreen, "ε"));
  eps.hlines = {{0.0, plot::colour::kGrey, "", plot::LineStyle::kSolid, 1.0}};
  f.panels.push_back(eps);
  f.panels.push_back(pair_panel(
      w, t_end, 2, "torques (peak " + format_number(w.metrics.peak_torque_Nm, 4) + " N m)", "τ [N m]",
      [](const WheelSimSample& s) { return s.tau_Nm[0]; }, [](const WheelSimSample& s) { return s.tau_Nm[1]; },
      "τ#d1#u", "τ#d2#u"));
  f.panels.push_back(pair_panel(
      w, t_end, 3, "observer velocity-estimate errors", "[rad/s]",
      [](const WheelSimSample& s) { return s.omega_hat_radps[0] - s.omega_true_radps[0]; },
      [](const WheelSimSample& s) { return s.omega_hat_radps[1] - s.omega_true_radps[1]; }, "left", "right"));
  return f;
}

}  // namespace huygens
