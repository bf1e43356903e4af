#pragma once
// WPILib SysId's drivetrain regression (SysId 2022-2023: FilteringUtils.cpp InitialTrimAndFilter and
// TrimStepVoltageData, then one OLS), re-implemented to reproduce the gains the teams published and to run it on
// variants of its window (issue 10; ../shared/data/real/README.md steps 1-6, docs/real_logs.md item 6).
//
// SysId's (as we read it and as the published gains confirm to 4 digits on the 2022 files):
//  1. Speed threshold: the noise floor of the slow tests' logged speeds, the smallest over both ramps and both sides;
//     the noise floor of x is the RMS of x[k - 4] minus the 9-sample moving average ending at x[k] (the moving
//     average starts from zeros, as WPILib's LinearFilter), over k >= 4, divided by n - 4.
//  2. Ramps: keep the samples with |V| > 0 and |v| >= threshold.
//  3. Acceleration: central difference of the logged speed, a[k] = (v[k+1] - v[k-1]) / (2 h), with h the mean of the
//     positive time steps below 0.5 s, v[-1] = v[0] and a[n-1] = 0 (on the kept ramp samples; on the whole steps).
//  4. Steps: cut each at its largest |a| (the first one). One step duration for all four step series (the first
//     series decides it, later ones only when their cut comes after it): from the cut to the last |a| above the
//     noise floor of a after the cut, plus the cut's time after the step, plus 1 s, at most the longest step test.
//     Keep the samples from the cut while (t - t_cut) + (t_cut - t_step) <= duration.
//  5. One OLS over both sides and the four tests: a = alpha v + beta V + gamma sgn(v) (sgn 0 = 0), then
//     kS = -gamma / beta, kV = -alpha / beta, kA = 1 / beta.
// Ours (the experiments of docs/real_logs.md item 6, both off by default): `delay_s` starts each step's window that
// much after SysId's cut (the first sample at or after t_cut + delay; the duration of step 4 is then computed from
// that start), and `window_s` keeps, of the step samples step 4 kept, only those [first, second) s after the step
// (the first non-zero voltage). The ramp samples are always all in. `step_duration_s` sets step 4's duration, as
// SysId's GUI can.
// The logged speed is used as it is (no speed variants); sides are not fitted apart, as SysId does.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "huygens/estimation/sysid_log.hpp"
#include "huygens/model/status.hpp"

namespace huygens {

struct SysIdPipelineOptions {
  /// Keep only the step samples whose time since the step is in [first, second) [s]; none: SysId's window.
  std::optional<std::pair<double, double>> window_s;
  /// Start each step's window this much after SysId's cut [s], >= 0 (0: SysId's).
  double delay_s = 0.0;
  /// Step 4's duration [s], > 0, instead of SysId's rule (SysId's GUI lets the user set it); none: the rule.
  std::optional<double> step_duration_s;

  /// delay finite and >= 0, window finite with 0 <= first < second, duration finite and > 0; else names the bad one.
  bool IsValid(std::string* error) const;
};

/// One step series (test and side) as step 4 trimmed it.
struct SysIdPipelineStep {
  std::string test;               ///< "fast-forward", "fast-backward"
  bool right = false;             ///< the side
  double start_after_step_s = 0;  ///< the window's first sample, time since the step
  std::size_t samples = 0;        ///< kept by step 4 (before window_s)
};

struct SysIdPipelineResult {
  Status status;  ///< kBadInput (one line): no step, too few samples, a singular regression
  double kS_V = 0.0, kV_Vspm = 0.0, kA_Vs2pm = 0.0;
  double r_squared = 0.0;                                    ///< of the acceleration regression
  double speed_threshold_mps = 0.0;                          ///< step 1
  double step_duration_s = 0.0;                              ///< step 4
  std::size_t quasistatic_samples = 0, dynamic_samples = 0;  ///< rows in the OLS (both sides)
  std::vector<SysIdPipelineStep> steps;                      ///< fast-forward left, right, fast-backward left, right
};

/// SysId's gains from a linear drivetrain log (the same for both sides), with `options`' variants of its window.
SysIdPipelineResult sysid_pipeline(const SysIdLog& log, const SysIdPipelineOptions& options = {});

}  // namespace huygens
