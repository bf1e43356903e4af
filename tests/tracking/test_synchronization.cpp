// Synchronization controller with velocity observers (docs/synchronization.md): the paper's circle, both turn
// directions and a straight line, both forms of the beta term, a composite path, seeded random initial errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "huygens/estimation/wheel_observer.hpp"
#include "support/random_paths.hpp"
#include "sync_cases.hpp"

namespace huygens {
namespace {

constexpr double kSettled = 0.01;  // |e_i| bound after 2 s [rad] (the issue's)
// |eps| < 0.01 rad from this time on: synchronization removes eps at ~2 beta = 1000 /s (measured 0.010 s on the paper's
// circle); without it (beta = 0) eps decays with e at the PD loop's slow pole 10.6 /s (measured 0.202 s).
constexpr double kEpsSettled_s = 0.05;
// max |eps| over t >= 50 ms relative to |eps(0)|: 0.043 with beta = 500 on every seeded case (the decay at ~2 beta),
// 0.62 with beta = 0 (the PD loop's pole 10.6 /s).
constexpr double kEpsDecay = 0.1;

double eps_decay(const WheelSimResult& r, double from_s) {
  double late = 0.0;
  for (const WheelSimSample& s : r.samples)
    if (s.t_s >= from_s) late = std::max(late, std::abs(s.eps_rad));
  return late / std::abs(r.metrics.eps0_rad);
}

/// Mutants of the credited mechanisms (docs/synchronization.md, "Tests and the mutants they kill").
SynchronizationOptions without_synchronization(SynchronizationOptions o) {  // beta = 0: plain computed torque
  o.left.beta_per_s = o.right.beta_per_s = 0.0;
  return o;
}
SynchronizationOptions without_observer_correction(SynchronizationOptions o) {  // (19)-(20) run open loop on the model
  o.left.mu1_per_s = o.right.mu1_per_s = 1e-9;
  o.left.mu2_per_s2 = o.right.mu2_per_s2 = 1e-9;
  o.check_sampled_stability = false;  // its marginal modes (rho = 1) would be refused: the mutant must run
  return o;
}

TEST(Synchronization, EpsilonAtStartMatchesThePaper) {
  MotionState m;
  m.kappa_per_m = -0.5;  // R_c = 2 m clockwise
  const WheelReference r = wheel_reference(m, testing::paper_robot());
  EXPECT_NEAR(r.c[0], 2.0 / 2.145, 1e-15);
  EXPECT_NEAR(r.c[1], -2.0 / 1.855, 1e-15);
  EXPECT_NEAR(synchronization_error(r, 0.2, 0.1), 0.0787, 2e-4);
  m.kappa_per_m = 0.0;
  const WheelReference s = wheel_reference(m, testing::paper_robot());
  EXPECT_EQ(s.c[0], 1.0);
  EXPECT_EQ(s.c[1], -1.0);
}

TEST(Synchronization, PaperTimeLaw) {
  const auto law = testing::paper_circle();
  EXPECT_NEAR(law->duration(), 2.0 * 0.3571 / (3.0 * 0.0119), 1e-9);  // 20.006 s
  const MotionState end = law->at(law->duration());
  EXPECT_NEAR(end.heading_change_rad, -0.953, 1e-3);
  EXPECT_EQ(end.v_mps, 0.0);
  // The wheel references equal the paper's phi_d1 = p(t)(R_c + R)/R_c, phi_d2 = p(t)(R_c - R)/R_c.
  const double t = 7.3, p = 0.3571 * t * t - 0.0119 * t * t * t;
  const WheelReference w = wheel_reference(law->at(t), testing::paper_robot());
  EXPECT_NEAR(w.phi[0], p * 2.145 / 2.0, 1e-12);
  EXPECT_NEAR(w.phi[1], p * 1.855 / 2.0, 1e-12);
  EXPECT_FALSE(make_time_law(law->composite(), {0.0, 0.0, 1.0}, 10.0).status.ok());  // s(10) = 100 m > 2 m
  EXPECT_FALSE(make_time_law(law->composite(), {0.0, 0.1, -0.1}, 5.0).status.ok());  // s decreases
}

// Every derivative of the wheel reference against central differences on the clothoids and lane change.
TEST(Synchronization, WheelReferenceDerivativesOnACompositePath) {
  const auto motion = testing::composite_motion();
  const DiffDriveGeometry g = testing::paper_robot();
  const double h = 1e-5;
  for (double t = 0.3; t < motion->duration(); t += 0.37) {
    const WheelReference a = wheel_reference(motion->at(t - h), g), b = wheel_reference(motion->at(t), g),
                         c = wheel_reference(motion->at(t + h), g);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR((c.phi[i] - a.phi[i]) / (2 * h), b.dphi[i], 1e-5) << t;
      EXPECT_NEAR((c.dphi[i] - a.dphi[i]) / (2 * h), b.ddphi[i], 1e-3) << t;
      EXPECT_NEAR((c.c[i] - a.c[i]) / (2 * h), b.dc[i], 1e-6) << t;
      EXPECT_NEAR((c.dc[i] - a.dc[i]) / (2 * h), b.ddc[i], 1e-4) << t;
    }
  }
}

// The angle form measures the same cross component as (11): c_angle = c_(11) (1 - k^2 R^2) / sqrt(1 + k^2 R^2) for
// |kappa| R < 1, c1^2 + c2^2 = 2 everywhere, and its derivatives match central differences on the tight path
// (turns in place, |kappa| R = 1.21 and 1).
TEST(Synchronization, AngleCouplingScalesEquation11AndIsDefinedEverywhere) {
  const DiffDriveGeometry g = testing::paper_robot();
  const double R = 0.5 * g.track_width_m;
  for (double kR : {-0.95, -0.5, -0.0725, 0.0, 0.3, 0.9}) {
    MotionState m;
    m.kappa_per_m = kR / R;
    const WheelReference a = wheel_reference(m, g, CouplingForm::kAngle), c = wheel_reference(m, g);
    const double scale = (1.0 - kR * kR) / std::sqrt(1.0 + kR * kR);
    EXPECT_NEAR(a.c[0], scale * c.c[0], 1e-14) << kR;
    EXPECT_NEAR(a.c[1], scale * c.c[1], 1e-14) << kR;
  }
  const auto motion = testing::tight_motion();
  EXPECT_EQ(resolve_coupling_form(CouplingForm::kAuto, motion->path(), g), CouplingForm::kAngle);
  EXPECT_EQ(resolve_coupling_form(CouplingForm::kAuto, testing::composite_motion()->path(), g),
            CouplingForm::kCurvature);
  const double h = 1e-5;
  int compared = 0, turning = 0;
  for (double t = 0.05; t < motion->duration(); t += 0.011) {
    const MotionState mb = motion->at(t);
    const WheelReference b = wheel_reference(mb, g, CouplingForm::kAngle);
    EXPECT_NEAR(b.c[0] * b.c[0] + b.c[1] * b.c[1], 2.0, 1e-12) << t;
    if (mb.turning_in_place) {
      ++turning;
      EXPECT_NEAR(b.c[0], mb.turn_sign, 1e-15) << t;  // (1, 1) counter-clockwise, (-1, -1) clockwise
      EXPECT_NEAR(b.c[1], mb.turn_sign, 1e-15) << t;
    }
    const MotionState ma = motion->at(t - h), mc = motion->at(t + h);
    if (ma.turning_in_place != mc.turning_in_place || ma.dkappa_ds_per_m2 != mc.dkappa_ds_per_m2) continue;
    const WheelReference a = wheel_reference(ma, g, CouplingForm::kAngle),
                         c = wheel_reference(mc, g, CouplingForm::kAngle);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR((c.c[i] - a.c[i]) / (2 * h), b.dc[i], 1e-5) << t;
      EXPECT_NEAR((c.dc[i] - a.dc[i]) / (2 * h), b.ddc[i], 1e-3) << t;
    }
    ++compared;
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(turning, 50);
}

// The tight path at the paper's gains with e(0) = (0.2, 0.1): kAuto runs it with the angle form and it settles like
// the circle; the curvature form (11) is refused with a line that says why. Where a turn in place begins or ends, c
// jumps (at rest) from (1, -1) to +-(1, 1) and back, so the along-path part of e (e1 = e2 on a line) becomes cross
// error for a moment: |eps| <= |c| |e| <= 2 max |e_i| there, decaying at ~2 beta (measured: 10 ms above 2e-4 rad); away
// from those instants |eps| stays below 1e-4 rad after 1 s (measured 5.2e-5).
TEST(Synchronization, TurnsInPlaceAndTightArcsWithTheAngleForm) {
  const auto motion = testing::tight_motion();
  const WheelSimResult r =
      simulate_synchronization(*motion, testing::paper_robot(), testing::paper_gains(), testing::paper_sim());
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.coupling, CouplingForm::kAngle);
  EXPECT_LT(r.metrics.max_abs_e_after_2s_rad, kSettled);
  EXPECT_LT(r.metrics.eps_settle_s, 0.05);
  double eps_smooth = 0.0, eps_at_jumps = 0.0, e_max = 0.0;
  for (const WheelSimSample& smp : r.samples) {
    if (smp.t_s < 1.0) continue;
    const bool near_jump = motion->at(smp.t_s).turning_in_place != motion->at(smp.t_s - 0.03).turning_in_place;
    (near_jump ? eps_at_jumps : eps_smooth) = std::fmax(near_jump ? eps_at_jumps : eps_smooth, std::abs(smp.eps_rad));
    e_max = std::fmax(e_max, std::fmax(std::abs(smp.e_rad[0]), std::abs(smp.e_rad[1])));
  }
  EXPECT_LT(eps_smooth, 1e-4);
  EXPECT_LE(eps_at_jumps, 2.0 * e_max);  // |c| |e|_2 <= sqrt(2) sqrt(2) max |e_i|
  EXPECT_GT(eps_at_jumps, eps_smooth);   // the jumps are where the largest |eps| comes from
  SynchronizationOptions eq11 = testing::paper_gains();
  eq11.coupling = CouplingForm::kCurvature;
  const WheelSimResult refused = simulate_synchronization(*motion, testing::paper_robot(), eq11, testing::paper_sim());
  EXPECT_EQ(refused.status.code, StatusCode::kBadInput);
  EXPECT_NE(refused.status.message.find("coupling 'curvature'"), std::string::npos) << refused.status.message;
}

TEST(Synchronization, ObserverConvergesOnAKnownTorque) {
  WheelObserverOptions o;  // H = 0.5, mu = (20, 500), T = 1 ms
  WheelObserver obs(o, 0.0, 0.0);
  double phi = 0.0, w = 1.0;  // the true wheel starts moving; the observer thinks it is at rest
  const double T = o.sample_time_s, tau = 0.3;
  double err_early = 0.0, err_late = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double err = std::abs(obs.velocity() - w);
    if (k < 100) err_early = std::fmax(err_early, err);
    if (k > 2000) err_late = std::fmax(err_late, err);
    obs.update(phi, tau);
    phi += w * T + 0.5 * tau / o.inertia_kgm2 * T * T;  // exact H phi'' = tau
    w += tau / o.inertia_kgm2 * T;
  }
  EXPECT_GT(err_early, 0.5);
  EXPECT_LT(err_late, 1e-3);  // e^{-10 t} decay, down to the O(T) lag of the held measurement
  std::string error;
  o.mu2_per_s2 = -1.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("mu2"), std::string::npos) << error;
}

/// Fig. 3's properties on one run: eps(0), |e_i| and |eps| settling, the observer's convergence, the unclipped peak.
::testing::AssertionResult figure3_reproduced(const SynchronizationOptions& gains) {
  const WheelSimResult r =
      simulate_synchronization(*testing::paper_circle(), testing::paper_robot(), gains, testing::paper_sim());
  const WheelSimMetrics& m = r.metrics;
  if (!r.status.ok()) return ::testing::AssertionFailure() << r.status.message;
  if (!(std::abs(m.eps0_rad - 0.0787) < 2e-4)) return ::testing::AssertionFailure() << "eps(0) " << m.eps0_rad;
  if (!(m.max_abs_e_after_2s_rad < kSettled))
    return ::testing::AssertionFailure() << "max |e| after 2 s " << m.max_abs_e_after_2s_rad;
  if (!(m.e_settle_s < 1.0)) return ::testing::AssertionFailure() << "e settles at " << m.e_settle_s;  // Fig. 3
  if (!(m.eps_settle_s < kEpsSettled_s)) return ::testing::AssertionFailure() << "eps settles at " << m.eps_settle_s;
  if (!(m.max_velocity_error_after_1s_radps < 1e-3 &&
        m.max_velocity_error_after_1s_radps < 0.1 * m.max_velocity_error_radps)) {
    return ::testing::AssertionFailure() << "observer error after 1 s " << m.max_velocity_error_after_1s_radps
                                         << " (peak " << m.max_velocity_error_radps << ")";
  }
  if (!(m.peak_torque_Nm > 1000.0)) return ::testing::AssertionFailure() << "peak torque " << m.peak_torque_Nm;
  return ::testing::AssertionSuccess();
}

TEST(Synchronization, PaperCircleFigure3) {
  SynchronizationOptions printed = testing::paper_gains();  // the paper's (17): the reproduction of Fig. 3
  printed.beta_form = BetaForm::kExtraction;
  EXPECT_TRUE(figure3_reproduced(printed));
  EXPECT_FALSE(figure3_reproduced(without_synchronization(printed)));  // mutant: beta = 0
  EXPECT_TRUE(figure3_reproduced(testing::paper_gains()));             // our coupling-weighted correction
  std::string why;
  ASSERT_TRUE(without_synchronization(testing::paper_gains()).IsValid(&why)) << why;  // the mutant runs
  // Mutant: without synchronization eps settles at 0.202 s and the torque peak is 200 N m.
  EXPECT_FALSE(figure3_reproduced(without_synchronization(testing::paper_gains())));
}

// Coupling-weighted (shipped): clockwise, counter-clockwise and straight all converge. The extraction's form:
// clockwise converges, counter-clockwise diverges, straight leaves a common offset e1 = e2 with eps = 0.
TEST(Synchronization, BetaFormsOnBothTurnDirectionsAndStraight) {
  const DiffDriveGeometry g = testing::paper_robot();
  SynchronizationOptions extraction = testing::paper_gains();
  extraction.beta_form = BetaForm::kExtraction;
  for (double dir : {-1.0, 1.0, 0.0}) {
    const auto ref = testing::paper_circle(dir);
    const WheelSimResult c = simulate_synchronization(*ref, g, testing::paper_gains(), testing::paper_sim());
    ASSERT_TRUE(c.status.ok()) << dir << ": " << c.status.message;
    EXPECT_LT(c.metrics.max_abs_e_after_2s_rad, kSettled) << dir;
    EXPECT_LT(c.metrics.max_abs_eps_after_1s_rad, 1e-5) << dir;
    const WheelSimResult x = simulate_synchronization(*ref, g, extraction, testing::paper_sim());
    if (dir < 0) {
      EXPECT_TRUE(x.status.ok());
      EXPECT_LT(x.metrics.max_abs_e_after_2s_rad, kSettled);
    } else if (dir > 0) {
      EXPECT_EQ(x.status.code, StatusCode::kNotConverged);
      // It diverged before t = 1 s: the figures over t >= 1 s and t >= 2 s are absent (NaN), never 0.
      ASSERT_LT(x.samples.back().t_s, 1.0);
      EXPECT_TRUE(std::isnan(x.metrics.max_abs_e_after_2s_rad)) << x.metrics.max_abs_e_after_2s_rad;
      EXPECT_TRUE(std::isnan(x.metrics.max_abs_eps_after_1s_rad)) << x.metrics.max_abs_eps_after_1s_rad;
      EXPECT_TRUE(std::isnan(x.metrics.max_velocity_error_after_1s_radps));
      EXPECT_GT(x.metrics.max_abs_eps_rad, 0.0);
    } else {
      EXPECT_GT(x.metrics.max_abs_e_after_2s_rad, 1.0);  // the uncorrected common offset
      EXPECT_LT(x.metrics.max_abs_eps_after_1s_rad, 1e-4);
    }
  }
}

// Composite path (clothoids, lane change, both turn directions) at the paper's gains: |eps| < 1e-4 rad after 1 s
// (measured 1.7e-5), |e_i| < 1e-3 rad after 2 s (measured 6.4e-4, the lag of the observer on the profile's jumps in a).
TEST(Synchronization, CompositePathKeepsEpsilonSmall) {
  const WheelSimResult r = simulate_synchronization(*testing::composite_motion(), testing::paper_robot(),
                                                    testing::paper_gains(), testing::paper_sim(0.1, 0.0));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_LT(r.metrics.max_abs_eps_after_1s_rad, 1e-4);
  EXPECT_LT(r.metrics.max_abs_e_after_2s_rad, 1e-3);
  // Mutant: without synchronization max |eps| after 1 s is 3.8e-4 rad.
  const WheelSimResult m =
      simulate_synchronization(*testing::composite_motion(), testing::paper_robot(),
                               without_synchronization(testing::paper_gains()), testing::paper_sim(0.1, 0.0));
  EXPECT_FALSE(m.metrics.max_abs_eps_after_1s_rad < 1e-4) << m.metrics.max_abs_eps_after_1s_rad;
}

/// Assumption 7 (initial errors close to zero): |e_i(0)| <= 0.3 rad, seeded, count from HUYGENS_RANDOM_CASES.
::testing::AssertionResult random_initial_errors_converge(const SynchronizationOptions& gains, int cases) {
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(-0.3, 0.3), dir(-1.0, 1.0);
  for (int c = 0; c < cases; ++c) {
    const double d = dir(rng), e1 = u(rng), e2 = u(rng);
    const auto ref = testing::paper_circle(d < -0.33 ? -1.0 : d > 0.33 ? 1.0 : 0.0);
    const WheelSimResult r = simulate_synchronization(*ref, testing::paper_robot(), gains, testing::paper_sim(e1, e2));
    const WheelSimMetrics& m = r.metrics;
    if (!r.status.ok() || !(m.max_abs_e_after_2s_rad < kSettled) || !(m.max_abs_eps_after_1s_rad < 1e-5) ||
        !(eps_decay(r, 0.05) < kEpsDecay)) {
      return ::testing::AssertionFailure()
             << "case " << c << " e0 " << e1 << ", " << e2 << ": " << r.status.message << " max |e| after 2 s "
             << m.max_abs_e_after_2s_rad << ", max |eps| after 1 s " << m.max_abs_eps_after_1s_rad
             << ", max |eps| after 50 ms / |eps(0)| " << eps_decay(r, 0.05);
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Synchronization, RandomInitialErrorsConverge) {
  EXPECT_TRUE(random_initial_errors_converge(testing::paper_gains(), testing::random_case_count(12)));
  EXPECT_FALSE(random_initial_errors_converge(without_synchronization(testing::paper_gains()), 3));  // mutant
}

/// Unmodelled friction, +-10 % H and a 1024-count encoder still settle below 0.01 rad after 2 s; eps is down to 10 % of
/// eps(0) after 50 ms (but with 1024 counts).
::testing::AssertionResult robust_to_mismatch(const SynchronizationOptions& gains) {
  const auto ref = testing::paper_circle();
  const DiffDriveGeometry g = testing::paper_robot();
  // With 1024 counts |eps| hovers at one to two counts (6.1e-3 rad each): its decay is not checked there.
  const auto check = [](const char* what, const WheelSimResult& r,
                        bool quantised = false) -> ::testing::AssertionResult {
    if (r.status.ok() && r.metrics.max_abs_e_after_2s_rad < kSettled && (quantised || eps_decay(r, 0.05) < kEpsDecay))
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << ": " << r.status.message << " max |e| after 2 s "
                                         << r.metrics.max_abs_e_after_2s_rad << ", max |eps| after 50 ms / |eps(0)| "
                                         << eps_decay(r, 0.05);
  };
  for (double scale : {0.9, 1.1}) {
    SynchronizationOptions x = gains;
    x.left.inertia_kgm2 *= scale;
    x.right.inertia_kgm2 *= scale;
    if (auto a = check(scale < 1 ? "H -10 %" : "H +10 %", simulate_synchronization(*ref, g, x, testing::paper_sim()));
        !a)
      return a;
  }
  WheelSimOptions o = testing::paper_sim();
  o.plant = synchronization_wheels();
  if (auto a = check("friction", simulate_synchronization(*ref, g, gains, o)); !a) return a;
  o.encoder.counts_per_rev = 1024;
  return check("friction, 1024 counts", simulate_synchronization(*ref, g, gains, o), true);
}

TEST(Synchronization, RobustToMismatchFrictionAndQuantisation) {
  EXPECT_TRUE(robust_to_mismatch(testing::paper_gains()));
  EXPECT_FALSE(robust_to_mismatch(without_synchronization(testing::paper_gains())));      // mutant: beta = 0
  EXPECT_FALSE(robust_to_mismatch(without_observer_correction(testing::paper_gains())));  // mutant: open-loop observer
}

/// The sample time in [lo, hi] at which `unstable(T)` switches from false to true, by bisection to `tol_s`.
template <class F>
double threshold_sample_time(F unstable, double lo, double hi, double tol_s) {
  while (hi - lo > tol_s) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// The sampled loop (torques held, observers' ZOH update, Euler integral of eps) loses stability well before the
// integral's own bound T (beta_1 + beta_2) < 2 (T = 2 ms): the spectral radius of the linearised loop predicts the
// sample time from which the paper's run diverges in simulation (the simulated plant: RK4, not the exact
// discretisation the prediction uses), and IsValid rejects it.
TEST(Synchronization, SampledLoopStabilityPredictsTheDivergenceThreshold) {
  const DiffDriveGeometry g = testing::paper_robot();
  const double R = 0.5 * g.track_width_m, kappa = -0.5;  // the paper's clockwise circle, eq. (11)
  const double c1 = 1.0 / (1.0 - kappa * R), c2 = -1.0 / (1.0 + kappa * R);
  SynchronizationOptions o = testing::paper_gains();
  o.check_sampled_stability = false;
  const auto rho_at = [&](double T, double a, double b) {
    SynchronizationOptions x = o;
    x.sample_time_s = T;
    return sampled_loop_spectral_radius(x, a, b);
  };
  EXPECT_LT(rho_at(1e-3, c1, c2), 1.0);
  const double predicted =
      threshold_sample_time([&](double T) { return rho_at(T, c1, c2) >= 1.0; }, 1e-3, 1.999e-3, 1e-7);
  const auto ref = testing::paper_circle();
  const auto diverges = [&](double T) {
    SynchronizationOptions x = o;
    x.sample_time_s = T;
    const WheelSimResult r = simulate_synchronization(*ref, g, x, testing::paper_sim());
    EXPECT_NE(r.status.code, StatusCode::kBadInput) << r.status.message;
    return r.status.code == StatusCode::kNotConverged;
  };
  const double simulated = threshold_sample_time(diverges, 1e-3, 1.999e-3, 1e-6);
  std::printf("sampled loop: predicted threshold %.4f ms (circle), %.4f ms (line); simulated %.4f ms\n",
              1e3 * predicted,
              1e3 * threshold_sample_time([&](double T) { return rho_at(T, 1.0, -1.0) >= 1.0; }, 1e-3, 1.999e-3, 1e-7),
              1e3 * simulated);
  EXPECT_NEAR(simulated, predicted, 0.005 * predicted);  // measured: 1.6512 vs 1.6506 ms
  EXPECT_LT(predicted, 1.9e-3);                          // well inside T (beta_1 + beta_2) < 2
  EXPECT_TRUE(diverges(1.05 * predicted));
  EXPECT_FALSE(diverges(0.95 * predicted));
  // IsValid evaluates the straight line's c = (1, -1).
  o.check_sampled_stability = true;
  const double line =
      threshold_sample_time([&](double T) { return rho_at(T, 1.0, -1.0) >= 1.0; }, 1e-3, 1.999e-3, 1e-7);
  std::string why;
  o.sample_time_s = 0.99 * line;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.sample_time_s = 1.01 * line;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("spectral radius"), std::string::npos) << why;
  // The printed form's own loop has rho = 1 on a line at every T (its uncorrected common offset; 1 + 8e-14 at 1.6 ms):
  // the check evaluates the coupling-weighted loop for it too, so round-off does not decide.
  o.beta_form = BetaForm::kExtraction;
  o.sample_time_s = 1.6e-3;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.sample_time_s = 1.01 * line;
  EXPECT_FALSE(o.IsValid(&why));
}

TEST(Synchronization, BadOptionsAreNamed) {
  SynchronizationOptions o = testing::paper_gains();
  std::string error;
  o.sample_time_s = 3e-3;  // T (beta_1 + beta_2) = 3
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("sample time"), std::string::npos) << error;
  o = testing::paper_gains();
  o.right.kd_Nms_per_rad = 0.0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("right wheel: K_d"), std::string::npos) << error;
  const WheelSimResult r = simulate_synchronization(*testing::paper_circle(), testing::paper_robot(), o);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace huygens
