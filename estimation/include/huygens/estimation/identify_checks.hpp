#pragma once
// What identify() checks before and after fitting (identify.hpp, "Refusals"; the derivation of each threshold:
// docs/identification.md, "Refusals"). A refusal is one line naming the cause and the measure against its
// threshold; before the fit it is kBadInput (the log cannot identify the model), after it kNotConverged (the
// estimate is not to be used); either way no robot.yaml is written.
//
// Before fitting, on the fitted rows, per wheel, with w and a the derivative filter's speed and acceleration
// (identify.hpp, step 1), sigma the residual sigma (q / sqrt(12) from the encoder) and T = 2 h dt the filter
// window (h = filter_half_window samples, dt the mean interval):
//   moving:      |w| > w_min = kMotionCounts sqrt(12) sigma / T, i.e. the wheel turned kMotionCounts encoder
//                counts within one filter window (below that a speed is not told apart from standing still);
//   directions:  the rows with w > w_min and with w < -w_min, each >= kMinDirectionRows: a model that has never
//                seen a wheel turn one way is not trusted that way (friction is often asymmetric, and a one-way log
//                cannot tell kS sgn(w) from a torque offset); neither direction: kNoMotion, one only:
//                kOneDirection. The models have no offset term, so a short excursion is enough: simulate-log's 20 s
//                multisine (seed 7) turns its left wheel backward on 4 of 1600 fitted rows and identifies within 2 %;
//   speed range: P90(|w|) / P10(|w|) over the moving rows >= kMinSpeedSpread (viscous b w and Coulomb c sgn(w)
//                are collinear at one speed);
//   acceleration: sigma_a = 2 sigma sqrt(S0 / (S0 S4 - S2^2)) is the standard deviation of the cubic filter's
//                acceleration for white angle noise sigma (its quadratic coefficient times 2; S_n = sum_j (j dt)^n
//                over the window's 2h + 1 samples; the cubic term, odd, does not couple to it on a symmetric
//                window). With N fitted rows, N / (2h + 1) of them independent, noise alone gives mean(a^2) =
//                sigma_a^2 with a relative spread sqrt(2 (2h + 1) / N) (chi-square); the log's acceleration is
//                detected when z = (mean(a^2) / sigma_a^2 - 1) / sqrt(2 (2h + 1) / N) >= kMinAccelerationZ (a
//                steps log is at rest most of the time: its RMS(a) / sigma_a may be below 2, its z is large).
// Inter-sample behaviour (a flag, not a refusal): the per-wheel regression above with the other wheel's a and w
// and the input's derivative du/dt (of the paired input: the backward difference for zoh, central for foh) as extra
// columns, y = model + s du/dt, pairs each row with the input at t_k + s: s = 0 when identify.hpp's "Inter-sample
// behaviour" matches the log, s = -1/2 sample when zoh is assumed for a continuous input (the centred held input is the
// input half a sample earlier), +1/2 for foh on a held one (or an input delay of that size). |s| >
// kInputShiftFlagSamples and > kInputShiftSigmas times its least-squares std (white residuals: optimistic, hence the
// absolute bound too) sets inter_sample_mismatch. After fitting:
//   sign:        the per-wheel equation-error regression tau = H a + b w + c sgn(w), before clamping, gives
//                H < 0 on a wheel: its torque and its acceleration have opposite signs (an encoder or a motor wired
//                backwards) -> kSignInverted;
//   evaluation:  Ceres could not evaluate the model (non-finite at the initial guess) -> kFailedEvaluation; no
//                covariance is computed;
//   physical:    a non-finite parameter, a positive one (an inertia, kA, M's eigenvalues) at its fit floor
//                (<= kFloorMargin kPositiveFloor), or an estimate the model refuses (VoltageDynamics: kV > 0)
//                -> kNonPhysical;
//   held out:    a held-out speed NRMSE above kMaxHeldOutSpeedNrmse on either wheel (the model predicts the
//                held-out speeds worse than their mean does) -> kHeldOutMisfit.
#include <string>

namespace huygens {

enum class IdentifyRefusal {
  kNone,
  kNoMotion,          ///< a wheel does not move (neither direction)
  kOneDirection,      ///< a wheel turns one way only
  kNarrowSpeedRange,  ///< a wheel's speed spread is below kMinSpeedSpread (friction not separable)
  kNoAcceleration,    ///< a wheel's acceleration is at the filter's noise level (inertia not identifiable)
  kSignInverted,      ///< torque and acceleration of a wheel have opposite signs
  kFailedEvaluation,  ///< the output-error fit could not evaluate the model
  kNonPhysical,       ///< a non-finite or floored parameter, or an estimate the model refuses
  kHeldOutMisfit,     ///< held-out speed NRMSE above kMaxHeldOutSpeedNrmse
};

/// "none", "no_motion", "one_direction", "narrow_speed_range", "no_acceleration", "sign_inverted",
/// "failed_evaluation", "non_physical", "held_out_misfit".
const char* to_string(IdentifyRefusal refusal);

inline constexpr double kMotionCounts = 2.0;            ///< counts per filter window that make a wheel "moving"
inline constexpr double kMinDirectionRows = 1.0;        ///< fitted rows moving each way (at |w| > w_min)
inline constexpr double kMinSpeedSpread = 2.0;          ///< P90(|w|) / P10(|w|) over the moving rows
inline constexpr double kMinAccelerationZ = 5.0;        ///< the acceleration's detection statistic z
inline constexpr double kFloorMargin = 2.0;             ///< "at its floor": <= kFloorMargin kPositiveFloor
inline constexpr double kMaxHeldOutSpeedNrmse = 1.0;    ///< held-out speed NRMSE, either wheel
inline constexpr double kInputShiftFlagSamples = 0.25;  ///< half the zoh / foh difference
inline constexpr double kInputShiftSigmas = 5.0;

/// The excitation measures of one wheel (see above).
struct WheelExcitation {
  double forward_rows = 0.0, backward_rows = 0.0;          ///< rows with w > w_min, w < -w_min
  double forward_fraction = 0.0, backward_fraction = 0.0;  ///< the same, as fractions of the fitted rows
  double speed_spread = 0.0;                               ///< P90(|w|) / P10(|w|), moving rows; 0 when none
  double acceleration_snr = 0.0;                           ///< RMS(a) / sigma_a
  double acceleration_z = 0.0;                             ///< the detection statistic z (see above)
  double inertia_unclamped = 0.0;  ///< H of the per-wheel regression (the sign check), before clamping
  double input_shift_samples = 0.0, input_shift_std_samples = 0.0;  ///< s and its std (inter-sample behaviour)
};

/// What identify() measured for its refusals (NaN where not reached).
struct IdentifyChecks {
  bool excitation_measured = false;
  double speed_threshold_radps = 0.0;      ///< w_min
  double acceleration_noise_radps2 = 0.0;  ///< sigma_a
  WheelExcitation left, right;
  /// A wheel's input shift is significant (see "Inter-sample behaviour"): the other --input-hold (or an input
  /// delay) describes the log better. Reported, not refused.
  bool inter_sample_mismatch = false;
};

}  // namespace huygens
