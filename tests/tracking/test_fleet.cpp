// Coordinated path following (tracking/fleet.hpp, docs/fleet.md): consensus of the path parameters on seeded random
// connected graphs of 2-50 robots, formation offsets reached, the leader's theta recovered under persistent
// excitation, no command beyond its limit, smooth formation switches, and a delay beyond the threshold reported as
// diverged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "huygens/tracking/fleet.hpp"
#include "huygens/tracking/fleet_graph.hpp"
#include "support/random_paths.hpp"

namespace huygens {
namespace {

constexpr double kConsensusTol = 1e-3;   // |s_i - s_j - (d_i - d_j)| at the end [units of s]
constexpr double kPositionTol_m = 1e-2;  // robot-target distance at the end
constexpr double kThetaTol = 1e-3;

/// n robots on parallel lines 4 m apart, each starting at rest at its target (s0 random in [-5, 5]).
FleetOptions parallel_lines(int n, std::mt19937_64& rng) {
  FleetOptions o;
  std::uniform_real_distribution<double> s0(-5.0, 5.0);
  for (int i = 0; i < n; ++i) {
    FleetRobotSpec r;
    r.path.type = FleetPathType::kLine;
    r.path.y0_m = 4.0 * i;
    r.s0 = s0(rng);
    r.start = {r.s0, r.path.y0_m, 0.0};
    o.robots.push_back(r);
  }
  o.coordination = {2.0, 2.0, 1.0};
  o.sample_time_s = 0.02;
  o.max_step_s = 0.01;
  o.metrics_from_s = 0.0;
  return o;
}

void expect_within_limits(const FleetOptions& o, const FleetResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    EXPECT_LE(r.robots[i].max_abs_tau_Nm, o.plant.torque_limit_Nm) << name << " robot " << i + 1;
    EXPECT_LE(r.robots[i].max_abs_v_cmd_mps, o.limits.v_max_mps) << name << " robot " << i + 1;
    EXPECT_LE(r.robots[i].max_abs_omega_cmd_radps, o.limits.omega_max_radps) << name << " robot " << i + 1;
  }
}

/// Every pair, not only the edges: s_i - s_j - (d_i - d_j) at the end.
double worst_pair_error(const FleetOptions& o, const FleetResult& r) {
  double worst = 0.0;
  const double t = r.end_time_s;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    for (std::size_t j = i + 1; j < r.samples.size(); ++j) {
      double di = 0, dj = 0, x = 0, y = 0;
      o.formation.offset(static_cast<int>(i), t, &di, &x, &y);
      o.formation.offset(static_cast<int>(j), t, &dj, &x, &y);
      worst = std::max(worst, std::abs(r.samples[i].back().s - r.samples[j].back().s - (di - dj)));
    }
  }
  return worst;
}

TEST(Fleet, ConsensusAndOffsetsOnRandomConnectedGraphs) {
  const int cases = testing::random_case_count(6);
  for (int c = 0; c < cases; ++c) {
    std::mt19937_64 rng(1000 + c);
    const int n = c == 0 ? 2 : c == 1 ? 50 : std::uniform_int_distribution<int>(2, 50)(rng);
    FleetOptions o = parallel_lines(n, rng);
    o.edges = random_connected_edges(n, n, 77 + c);
    o.duration_s = 60.0;
    const bool offsets = c % 2 == 1;
    if (offsets) {
      FormationStep step;
      std::uniform_real_distribution<double> d(-3.0, 3.0);
      for (int i = 0; i < n; ++i) step.offsets.push_back(d(rng));
      o.formation.steps = {step};
    }
    const std::string name = "case " + std::to_string(c) + ": " + std::to_string(n) + " robots, " +
                             std::to_string(o.edges.size()) + " edges" + (offsets ? ", offsets" : "");
    const FleetResult r = simulate_fleet(o);
    ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message;
    EXPECT_LT(worst_pair_error(o, r), kConsensusTol) << name;
    for (int i = 0; i < n; ++i) {
      EXPECT_LT(r.robots[i].final_position_error_m, kPositionTol_m) << name << " robot " << i + 1;
      EXPECT_NEAR(r.samples[i].back().s_dot, o.leader.v_L(r.end_time_s), kConsensusTol) << name;
    }
    expect_within_limits(o, r, name);
    if (c < 2) {  // mutant: the consensus term of (9)/(13) off (k_cc ~ 0): the initial s differences stay
      o.coordination.k_cc_per_s2 = 1e-9;
      const FleetResult m = simulate_fleet(o);
      EXPECT_GT(worst_pair_error(o, m), kConsensusTol) << name << " without consensus";
    }
  }
}

TEST(Fleet, LeaderThetaRecoveredUnderPersistentExcitation) {
  const int cases = testing::random_case_count(3);
  for (int c = 0; c < cases; ++c) {
    std::mt19937_64 rng(2000 + c);
    const int n = std::uniform_int_distribution<int>(2, 6)(rng);
    FleetOptions o = parallel_lines(n, rng);
    o.edges = random_connected_edges(n, n, 5 + c);
    o.leader.theta = std::uniform_real_distribution<double>(1.0, 4.0)(rng);
    o.leader.w0 = 0.0;
    o.leader.w_amplitude = 1.0;  // w = sin t: persistently exciting (16)
    o.leader.w_frequency_radps = 1.0;
    o.leader.followers_know_theta = false;
    o.leader.theta_hat0 = 0.0;
    o.limits.v_max_mps = 6.0;
    o.plant.torque_limit_Nm = 40.0;
    o.duration_s = 150.0;  // the slowest seeded graphs need ~120 s to bring theta^ within 1e-3
    const std::string name = "case " + std::to_string(c) + ": theta " + std::to_string(o.leader.theta);
    const FleetResult r = simulate_fleet(o);
    ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message;
    for (int i = 1; i < n; ++i) EXPECT_NEAR(r.robots[i].final_theta_hat, o.leader.theta, kThetaTol) << name;
    EXPECT_EQ(r.robots[0].final_theta_hat, o.leader.theta);  // the leader knows it
    EXPECT_LT(worst_pair_error(o, r), kConsensusTol) << name;
    expect_within_limits(o, r, name);
    if (c == 0) {  // mutant: the update law (19) off (gamma ~ 0): theta^ stays at theta_hat0 = 0
      o.coordination.gamma = 1e-9;
      const FleetResult m = simulate_fleet(o);
      for (int i = 1; i < n; ++i) EXPECT_GT(std::abs(m.robots[i].final_theta_hat - o.leader.theta), kThetaTol) << name;
    }
  }
}

TEST(Fleet, WithoutExcitationThetaIsNotIdentified) {
  // w = 0 from t = 0: the followers' estimate has nothing to learn from and stays where it started.
  std::mt19937_64 rng(3);
  FleetOptions o = parallel_lines(3, rng);
  o.edges = line_edges(3);
  o.leader = {};
  o.leader.theta = 2.0;
  o.leader.w0 = 0.0;
  o.leader.followers_know_theta = false;
  o.leader.theta_hat0 = 0.5;
  o.duration_s = 20.0;
  const FleetResult r = simulate_fleet(o);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.robots[1].final_theta_hat, 0.5);
}

/// The coordination subsystem alone (the path-following loop does not act on s, docs/fleet.md): n robots on the
/// complete graph, constant offsets d, theta known, every law integrated by explicit Euler at T as simulate_fleet does.
/// Returns s_i and s_i' at t_end.
std::vector<std::pair<double, double>> coordinate(const CoordinationGains& g, const std::vector<double>& d,
                                                  double t_end) {
  const int n = static_cast<int>(d.size());
  const double T = 0.01;
  LeaderSpeed speed;  // v_L = 1
  std::vector<CoordinationState> x(n);
  std::vector<CoordinationRates> r(n);
  const long long steps = std::llround(t_end / T);
  for (long long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * T;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) sum += x[j].s - d[j];
    for (int i = 0; i < n; ++i) {
      const double di[3] = {d[i], 0.0, 0.0};
      r[i] = coordination_law(x[i], t, sum - (x[i].s - d[i]), n - 1, di, i == 0, g, speed);
    }
    for (int i = 0; i < n; ++i) {
      x[i].s += T * r[i].s_dot;
      x[i].xi += T * r[i].xi_dot;
    }
  }
  std::vector<std::pair<double, double>> out;
  for (int i = 0; i < n; ++i) out.emplace_back(x[i].s, r[i].s_dot);
  return out;
}

TEST(Fleet, PrintedFormationLawSettlesWithABias) {
  // (13) as printed, v_cc = d' + k_xi d - k_cc L s~, on the complete graph of 3 with d = (5, 0, 0), k_xi = 1,
  // k_cc = 0.5, v_L = 1: the derivation in fleet_coordination.hpp gives s_i' -> v_L + mean(d) = 8/3 and
  // s_1 - s_2 -> 5 (1 + k_xi / (3 k_cc)) = 25/3. Our reading reaches the offsets (s_1 - s_2 -> 5) at s' -> v_L.
  // After 60 s the slowest mode of (14) (real part -k_xi / 2) has decayed by e^-30: tolerance 1e-6.
  constexpr double kTol = 1e-6;
  CoordinationGains printed{1.0, 0.5, 0.5};
  printed.formation_law = FormationLaw::kPrinted;
  const auto p = coordinate(printed, {5.0, 0.0, 0.0}, 60.0);
  EXPECT_NEAR(p[0].first - p[1].first, 25.0 / 3.0, kTol);
  EXPECT_NEAR(p[0].first - p[2].first, 25.0 / 3.0, kTol);
  EXPECT_NEAR(p[1].first - p[2].first, 0.0, kTol);
  for (const auto& [s, s_dot] : p) EXPECT_NEAR(s_dot, 8.0 / 3.0, kTol) << s;
  // The bias scales with k_xi / k_cc as derived: k_cc = 2 gives 5 (1 + 1/6).
  printed.k_cc_per_s2 = 2.0;
  const auto q = coordinate(printed, {5.0, 0.0, 0.0}, 60.0);
  EXPECT_NEAR(q[0].first - q[1].first, 5.0 * 7.0 / 6.0, kTol);
  const auto ours = coordinate(CoordinationGains{1.0, 0.5, 0.5}, {5.0, 0.0, 0.0}, 60.0);
  EXPECT_NEAR(ours[0].first - ours[1].first, 5.0, kTol);
  for (const auto& [s, s_dot] : ours) EXPECT_NEAR(s_dot, 1.0, kTol) << s;
}

/// Largest change of any torque between consecutive samples over [t0, t1].
double max_torque_step(const FleetResult& r, double t0, double t1) {
  double worst = 0.0;
  for (const std::vector<FleetSample>& s : r.samples) {
    for (std::size_t k = 1; k < s.size(); ++k) {
      if (s[k].t_s < t0 || s[k].t_s > t1) continue;
      worst = std::max({worst, std::abs(s[k].tau_left_Nm - s[k - 1].tau_left_Nm),
                        std::abs(s[k].tau_right_Nm - s[k - 1].tau_right_Nm)});
    }
  }
  return worst;
}

TEST(Fleet, FormationSwitchIsSmoothAndReached) {
  std::mt19937_64 rng(4);
  FleetOptions o = parallel_lines(3, rng);
  for (FleetRobotSpec& r : o.robots) {
    r.s0 = 0.0;
    r.start.x_m = 0.0;
  }
  o.edges = complete_edges(3);
  o.duration_s = 50.0;
  o.sample_time_s = 0.01;
  o.formation.steps = {{0.0, {0.0, 0.0, 0.0}}, {10.0, {3.0, 0.0, 0.0}}};
  o.formation.switch_duration_s = 5.0;
  const FleetResult smooth = simulate_fleet(o);
  ASSERT_TRUE(smooth.status.ok()) << smooth.status.message;
  EXPECT_LT(worst_pair_error(o, smooth), kConsensusTol);
  EXPECT_NEAR(smooth.samples[0].back().s - smooth.samples[1].back().s, 3.0, kConsensusTol);
  // The same switch made abruptly (over one sample) jumps the torques; the smooth one keeps each step small.
  FleetOptions abrupt = o;
  abrupt.formation.switch_duration_s = o.sample_time_s;
  const FleetResult jump = simulate_fleet(abrupt);
  const double smooth_step = max_torque_step(smooth, 9.0, 20.0), jump_step = max_torque_step(jump, 9.0, 20.0);
  EXPECT_LT(smooth_step, 0.05 * jump_step) << "smooth " << smooth_step << " N m, abrupt " << jump_step << " N m";
  EXPECT_LT(smooth_step, 0.05);  // N m per sample
}

/// The delay threshold of a mode of the linear coordination subsystem (docs/fleet.md, "Delay"): the smallest tau > 0
/// with a root lambda = j omega of lambda^2 + k_xi lambda + k_cc (delta - alpha e^{-lambda tau}) = 0; infinity when
/// there is none. omega^2 = u solves u^2 + (k_xi^2 - 2 k_cc delta) u + k_cc^2 (delta^2 - alpha^2) = 0.
double predicted_delay_threshold_s(double k_xi, double k_cc, double delta, double alpha) {
  const double b = k_xi * k_xi - 2.0 * k_cc * delta, c = k_cc * k_cc * (delta * delta - alpha * alpha);
  const double disc = b * b - 4.0 * c;
  double best = std::numeric_limits<double>::infinity();
  if (disc < 0.0) return best;
  for (double u : {0.5 * (-b + std::sqrt(disc)), 0.5 * (-b - std::sqrt(disc))}) {
    if (!(u > 0.0)) continue;
    const double w = std::sqrt(u);
    double phase = std::atan2(-k_xi * w / (k_cc * alpha), (k_cc * delta - u) / (k_cc * alpha));
    if (phase <= 0.0) phase += 2.0 * M_PI;
    best = std::min(best, phase / w);
  }
  return best;
}

/// The delay tests' fleet: three robots on parallel lines whose targets start 6 m apart (s0 = 0, 6, -6), complete
/// graph, T = 0.01 s, coordination divergence bound 30; the gains are the caller's.
FleetOptions delay_fleet(double duration_s) {
  std::mt19937_64 rng(5);
  FleetOptions o = parallel_lines(3, rng);
  o.robots[0].s0 = o.robots[0].start.x_m = 0.0;
  o.robots[1].s0 = o.robots[1].start.x_m = 6.0;
  o.robots[2].s0 = o.robots[2].start.x_m = -6.0;
  o.edges = complete_edges(3);
  o.sample_time_s = 0.01;
  o.duration_s = duration_s;
  o.divergence_coordination = 30.0;
  return o;
}

TEST(Fleet, DelayThresholdFollowsTheGains) {
  // Three robots on parallel lines, complete graph (delta = 2, disagreement modes alpha = -1). For each pair of gains
  // the linear analysis predicts tau*; runs at 0.85 tau* stay bounded, runs at 1.15 tau* are reported diverged, and
  // gains with no crossing (k_cc < 2 k_xi^2 here) survive a delay of 1 s. Mutant: with the threshold of the tuned
  // gains (0.581 s) applied to k_cc = 2 (0.268 s) the 1.15 x run of the other would be predicted stable and fails.
  FleetOptions o = delay_fleet(150.0);
  const double tuned = predicted_delay_threshold_s(0.5, 1.0, 2.0, -1.0);
  EXPECT_NEAR(tuned, 0.581, 1e-3);  // docs/fleet.md's table
  for (const auto& [k_xi, k_cc] : {std::pair<double, double>{0.5, 1.0}, {0.5, 2.0}}) {
    o.coordination.k_xi_per_s = k_xi;
    o.coordination.k_cc_per_s2 = k_cc;
    const double tau = predicted_delay_threshold_s(k_xi, k_cc, 2.0, -1.0);
    const std::string name = "k_xi " + std::to_string(k_xi) + ", k_cc " + std::to_string(k_cc);
    o.channel.delay_s = 0.85 * tau;
    const FleetResult below = simulate_fleet(o);
    EXPECT_TRUE(below.status.ok()) << name << ", tau " << o.channel.delay_s << ": " << below.status.message;
    o.channel.delay_s = 1.15 * tau;
    const FleetResult above = simulate_fleet(o);
    EXPECT_TRUE(above.diverged) << name << ", tau " << o.channel.delay_s;
    EXPECT_EQ(above.status.code, StatusCode::kNotConverged);
    EXPECT_NE(above.status.message.find("coordination error"), std::string::npos) << above.status.message;
    if (k_cc == 2.0) {
      EXPECT_LT(1.15 * tau, 0.85 * tuned);  // the mutant above: one threshold for all gains is wrong
    }
  }
  o.coordination.k_xi_per_s = 1.0;
  o.coordination.k_cc_per_s2 = 0.5;
  EXPECT_TRUE(std::isinf(predicted_delay_threshold_s(1.0, 0.5, 2.0, -1.0)));
  o.channel.delay_s = 1.0;
  const FleetResult independent = simulate_fleet(o);
  EXPECT_TRUE(independent.status.ok()) << independent.status.message;
  EXPECT_LT(std::abs(independent.edges[0].final_error), 1e-3);
}

TEST(Fleet, DelayBeyondThresholdDiverges) {
  // k_xi = 0.5, k_cc = 1 (tau* = 0.581 s): converges at 0.3 s, diverges at 0.7 s; predicting the neighbours' s_j from
  // their s_j' (the message's optional field) removes most of the delay's effect.
  FleetOptions o = delay_fleet(120.0);
  o.coordination.k_xi_per_s = 0.5;
  o.coordination.k_cc_per_s2 = 1.0;
  o.channel.delay_s = 0.3;
  const FleetResult stable = simulate_fleet(o);
  ASSERT_TRUE(stable.status.ok()) << stable.status.message;
  EXPECT_LT(std::abs(stable.edges[0].final_error), 1e-3);
  o.channel.delay_s = 0.7;
  o.metrics_from_s = 100.0;  // a window the diverging run never reaches: its metrics are absent (NaN), not 0
  const FleetResult unstable = simulate_fleet(o);
  EXPECT_TRUE(unstable.diverged);
  ASSERT_LT(unstable.end_time_s, o.metrics_from_s);
  for (const FleetRobotMetrics& m : unstable.robots) {
    EXPECT_TRUE(std::isnan(m.rms_position_error_m) && std::isnan(m.rms_heading_error_rad)) << m.rms_position_error_m;
    EXPECT_GT(m.final_position_error_m, 0.0);
  }
  for (const FleetEdgeMetrics& e : unstable.edges) {
    EXPECT_TRUE(std::isnan(e.rms_error) && std::isnan(e.max_abs_error)) << e.rms_error;
    EXPECT_TRUE(std::isfinite(e.final_error));
  }
  o.predict_neighbours = true;
  const FleetResult predicted = simulate_fleet(o);
  EXPECT_TRUE(predicted.status.ok()) << predicted.status.message;
}

TEST(Fleet, DisconnectedGraphIsBadInput) {
  std::mt19937_64 rng(6);
  FleetOptions o = parallel_lines(4, rng);
  o.edges = {{0, 1}, {2, 3}};
  const FleetResult r = simulate_fleet(o);
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_NE(r.status.message.find("not connected"), std::string::npos) << r.status.message;
}

// Issue 23: `fleet --duration 1e9` grew by 33 MB/s until memory ran out. Each size bound refuses before the run starts
// and names what it counted; a run just inside the bounds still starts (the bounds are not off by a factor).
TEST(Fleet, RunsBeyondTheSizeBoundsAreRefusedBeforeTheyStart) {
  std::mt19937_64 rng(7);
  FleetOptions base = parallel_lines(3, rng);
  base.edges = complete_edges(3);
  const auto refused = [](const FleetOptions& o, const std::string& words) {
    const Status s = o.Validate();
    EXPECT_EQ(s.code, StatusCode::kBadInput) << words;
    EXPECT_NE(s.message.find(words), std::string::npos) << s.message;
  };
  FleetOptions o = base;
  o.duration_s = 1e9;
  refused(o, "robot samples, more than");
  o.record_every = 0;  // nothing recorded: the work bound still holds
  refused(o, "robot steps and messages, more than");
  o = base;
  o.duration_s = kMaxFleetRecordedRows / 3.0 * o.sample_time_s * 0.99;  // 4.95e6 rows, 1.6e6 samples: inside both
  EXPECT_TRUE(o.check_size().ok()) << o.check_size().message;
  o.duration_s *= 1.02;
  refused(o, "robot samples");
  o = base;
  o.channel.delay_s = kMaxFleetQueuedMessages * o.sample_time_s;  // 6 directed edges, 1e7 samples of delay
  refused(o, "messages in flight");
  o = base;
  o.edges.assign(static_cast<std::size_t>(kMaxFleetEdges) + 1, {0, 1});  // the count alone: check_size
  EXPECT_NE(o.check_size().message.find("edges, more than"), std::string::npos) << o.check_size().message;
}

TEST(Fleet, PacketLossLeavesALagUnlessNeighboursArePredicted) {
  // A lost message leaves the receiver with a neighbour's s_j that lags by about v_L times its age: the coordination
  // error keeps fluctuating at that size. Predicting s_j + s_j' (t - stamp) from the message removes the lag.
  std::mt19937_64 rng(8);
  FleetOptions o = parallel_lines(3, rng);
  o.edges = line_edges(3);
  o.channel.packet_loss = 0.3;
  o.sample_time_s = 0.01;
  o.duration_s = 60.0;
  o.metrics_from_s = 30.0;
  const FleetResult lagged = simulate_fleet(o);
  ASSERT_TRUE(lagged.status.ok()) << lagged.status.message;
  EXPECT_GT(lagged.messages_lost, 1000);
  EXPECT_GT(lagged.edges[0].max_abs_error, kConsensusTol);
  EXPECT_LT(lagged.edges[0].max_abs_error, 0.1);  // a few samples' travel at v_L = 1 m/s
  o.predict_neighbours = true;
  const FleetResult predicted = simulate_fleet(o);
  ASSERT_TRUE(predicted.status.ok()) << predicted.status.message;
  EXPECT_LT(predicted.edges[0].max_abs_error, kConsensusTol);
}

TEST(Fleet, NoiseAndFrictionKeepTheFormation) {
  std::mt19937_64 rng(7);
  FleetOptions o = parallel_lines(3, rng);
  o.edges = line_edges(3);
  o.position_noise_std_m = std::sqrt(0.2);
  o.plant.friction = {0.05, 0.01, 0.25, 0.3};
  o.sample_time_s = 0.01;
  o.duration_s = 60.0;
  o.metrics_from_s = 30.0;
  const FleetResult r = simulate_fleet(o);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_LT(worst_pair_error(o, r), kConsensusTol);
  for (const FleetRobotMetrics& m : r.robots) {
    EXPECT_LT(m.rms_position_error_m, 0.2);   // bounded (UUB), well below the noise's std 0.45 m
    EXPECT_GT(m.rms_position_error_m, 1e-3);  // and not zero: the noise does reach the robots
  }
  expect_within_limits(o, r, "noise");
}

TEST(FleetGraph, AdjacencyAndConnectivity) {
  CommGraph g;
  ASSERT_TRUE(CommGraph::Make(5, ring_edges(5), &g).ok());
  EXPECT_TRUE(g.connected());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.degree(i), 2);
  ASSERT_TRUE(CommGraph::Make(4, {{0, 1}, {2, 3}}, &g).ok());
  EXPECT_FALSE(g.connected());
  EXPECT_EQ(g.unreachable(), (std::vector<int>{2, 3}));
  EXPECT_EQ(CommGraph::Make(3, {{0, 0}}, &g).code, StatusCode::kBadInput);
  EXPECT_EQ(CommGraph::Make(3, {{0, 1}, {1, 0}}, &g).code, StatusCode::kBadInput);
  EXPECT_EQ(CommGraph::Make(3, {{0, 3}}, &g).code, StatusCode::kBadInput);
  for (int seed = 0; seed < 20; ++seed) {
    const int n = 2 + seed * 2;
    ASSERT_TRUE(CommGraph::Make(n, random_connected_edges(n, n / 2, seed), &g).ok());
    EXPECT_TRUE(g.connected()) << seed;
  }
}

TEST(FleetChannel, DelayAndLoss) {
  CommGraph g;
  ASSERT_TRUE(CommGraph::Make(2, {{0, 1}}, &g).ok());
  MessageChannel ch(g, {0.05, 0.0, 1}, {{1, 0.0, 10.0}, {2, 0.0, 20.0}});
  EXPECT_EQ(ch.latest(1, 0).s, 10.0);  // the hand-shake value
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.01 * k;
    ch.send(0, {1, t, 100.0 + k});
    ch.deliver(t);
    // At t the receiver holds what was sent at t - 0.05 (or the hand-shake before that).
    EXPECT_EQ(ch.latest(1, 0).s, k >= 5 ? 100.0 + (k - 5) : 10.0) << "t = " << t;
  }
  MessageChannel lossy(g, {0.0, 0.25, 9}, {{1, 0.0, 0.0}, {2, 0.0, 0.0}});
  const int sent = 20000;
  for (int k = 0; k < sent; ++k) lossy.send(0, {1, 0.0, 0.0});
  EXPECT_NEAR(static_cast<double>(lossy.lost()) / sent, 0.25, 0.015);
}

TEST(FleetPath, DerivativesMatchFiniteDifferences) {
  std::vector<FleetPath> paths(4);
  paths[0].type = FleetPathType::kSinusoid;
  paths[0].amplitude_m = 10.0;
  paths[0].wavenumber = 0.1;
  paths[0].phase_rad = 0.3;
  paths[1].type = FleetPathType::kTanh;
  paths[1].amplitude_m = 20.0;
  paths[1].wavenumber = 0.1;
  paths[2].type = FleetPathType::kCircle;
  paths[2].radius_m = 20.0;
  paths[2].rate = -0.04;
  paths[3].type = FleetPathType::kLine;
  paths[3].theta0_rad = 0.7;
  const double h = 1e-4;
  for (const FleetPath& p : paths) {
    for (double s : {-7.0, 0.0, 3.0, 12.5, 40.0}) {
      const PathGeometry g = p.eval(s), gp = p.eval(s + h), gm = p.eval(s - h);
      const std::string at = std::string(to_string(p.type)) + " at s = " + std::to_string(s);
      EXPECT_NEAR(g.sigma, std::hypot(gp.x_m - gm.x_m, gp.y_m - gm.y_m) / (2 * h), 1e-6) << at;
      EXPECT_NEAR(g.dsigma, (gp.sigma - gm.sigma) / (2 * h), 1e-6) << at;
      EXPECT_NEAR(g.dpsi, std::remainder(gp.psi_rad - gm.psi_rad, 2 * M_PI) / (2 * h), 1e-6) << at;
      EXPECT_NEAR(g.ddpsi, (gp.dpsi - gm.dpsi) / (2 * h), 1e-6) << at;
    }
  }
}

}  // namespace
}  // namespace huygens
