// The scenario's `fleet:` block (docs/scenario.md): every key read, defaults, and one bad-value test per key,
// each error one line naming file:line:col, the key and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "huygens/scenario/scenario.hpp"
#include "huygens/scenario/schema_keys.hpp"

namespace huygens {
namespace {

const std::string kLimits = "limits: {v_max: 4, a_max: 2, omega_max: 2, alpha_max: 4}\n";
const std::string kRobots =
    "  robots:\n"
    "    - {start: {x: 0, y: 0}, path: {line: {y0: 0}}}\n"
    "    - {start: {x: 0, y: 5}, path: {line: {y0: 5}}}\n"
    "    - {start: {x: 0, y: 10}, path: {line: {y0: 10}}}\n";

/// A fleet scenario with `extra` appended to the fleet block (each line indented by 2), the graph `graph`.
std::string fleet_yaml(const std::string& extra, const std::string& graph = "line") {
  return kLimits + "fleet:\n" + kRobots + "  graph: " + graph + "\n" + extra;
}

void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const ScenarioResult r = parse_scenario(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_EQ(r.status.message.find('\n'), std::string::npos) << r.status.message;
  EXPECT_EQ(r.status.message.rfind("bad.yaml:", 0), 0u) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(ScenarioFleet, DefaultsAndNoPathNeeded) {
  const ScenarioResult r = parse_scenario(fleet_yaml(""), "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.scenario.fleet.has_value());
  const FleetOptions& o = *r.scenario.fleet;
  EXPECT_EQ(o.robots.size(), 3u);
  EXPECT_EQ(o.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(o.duration_s, 60.0);
  EXPECT_EQ(o.metrics_from_s, 30.0);
  EXPECT_EQ(o.plant.torque_limit_Nm, 20.0);
  EXPECT_NEAR(o.plant.m11_kgm2, 0.37955, 1e-5);  // Table 1
  EXPECT_NEAR(o.plant.m12_kgm2, -0.01455, 1e-5);
  EXPECT_EQ(o.plant.friction.a1_N, 0.0);
  EXPECT_EQ(o.limits.v_max_mps, 4.0);
  EXPECT_TRUE(o.leader.followers_know_theta);
  EXPECT_TRUE(o.formation.steps.empty());
  EXPECT_EQ(o.channel.delay_s, 0.0);
}

TEST(ScenarioFleet, ParsesEveryKey) {
  const std::string yaml = kLimits +
                           "fleet:\n"
                           "  duration: 80\n"
                           "  sample_time: 0.005\n"
                           "  metrics_from: 40\n"
                           "  torque_limit: 30\n"
                           "  robots:\n"
                           "    - {start: {x: 1, y: 2, theta_deg: 90}, s0: 3, path: {sinusoid: {amplitude: 10, "
                           "wavenumber: 0.1, phase_deg: 90, x0: 1, y0: 2}}}\n"
                           "    - {path: {tanh: {amplitude: 20, wavenumber: 0.2, x0: -1, y0: 5}}}\n"
                           "    - {path: {circle: {cx: 1, cy: 50, radius: 25, rate: 0.04, phase: -1.5}}}\n"
                           "    - {path: {line: {x0: 1, y0: 2, heading_deg: 45}}}\n"
                           "    - {path_start: {x: 0, y: 3, theta: 0}, path: {segments: [{line: {length: 5}}, {arc: "
                           "{radius: 4, angle_deg: 90}}]}}\n"
                           "  graph: [[1, 2], [2, 3], [3, 4], [4, 5]]\n"
                           "  gains: {k1: 1.5, k2: 0.7, k3: 2.5, k_wheel: 12, k_xi: 0.5, k_cc: 1.5, gamma: 2}\n"
                           "  leader: {theta: 4, w: {constant: 0.5, amplitude: 1, frequency: 2, phase_deg: 30}, "
                           "estimate: true, theta_hat0: 1}\n"
                           "  formation: {switch_duration: 4, schedule: [{t: 0, offsets: [0, 0, 0, 0, 0]}, {t: 50, "
                           "offsets: [5, 0, 0, 1, 2]}]}\n"
                           "  noise: {position_variance: 0.2, seed: 9}\n"
                           "  friction: {a1: 0.05, b1: 0.01, a2: 0.25, b2: 0.3}\n"
                           "  communication: {delay: 0.2, packet_loss: 0.1, seed: 4, predict: true}\n"
                           "  divergence: {position: 20, coordination: 10}\n";
  const ScenarioResult r = parse_scenario(yaml, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const FleetOptions& o = *r.scenario.fleet;
  EXPECT_EQ(o.duration_s, 80.0);
  EXPECT_EQ(o.sample_time_s, 0.005);
  EXPECT_EQ(o.metrics_from_s, 40.0);
  EXPECT_EQ(o.plant.torque_limit_Nm, 30.0);
  ASSERT_EQ(o.robots.size(), 5u);
  EXPECT_EQ(o.robots[0].path.type, FleetPathType::kSinusoid);
  EXPECT_NEAR(o.robots[0].start.theta_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(o.robots[0].s0, 3.0);
  EXPECT_NEAR(o.robots[0].path.phase_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(o.robots[1].path.type, FleetPathType::kTanh);
  EXPECT_EQ(o.robots[1].path.wavenumber, 0.2);
  EXPECT_EQ(o.robots[2].path.type, FleetPathType::kCircle);
  EXPECT_EQ(o.robots[2].path.rate, 0.04);
  EXPECT_EQ(o.robots[2].path.phase_rad, -1.5);
  EXPECT_EQ(o.robots[3].path.type, FleetPathType::kLine);
  EXPECT_NEAR(o.robots[3].path.theta0_rad, M_PI / 4, 1e-12);
  EXPECT_EQ(o.robots[4].path.type, FleetPathType::kComposite);
  EXPECT_EQ(o.robots[4].path.composite->start_pose().y_m, 3.0);
  EXPECT_EQ(o.edges.size(), 4u);
  EXPECT_EQ(o.path_following.k1_per_s, 1.5);
  EXPECT_EQ(o.path_following.k2_per_m2, 0.7);
  EXPECT_EQ(o.path_following.k3_per_s, 2.5);
  EXPECT_EQ(o.path_following.k_wheel_per_s, 12.0);
  EXPECT_EQ(o.coordination.k_xi_per_s, 0.5);
  EXPECT_EQ(o.coordination.k_cc_per_s2, 1.5);
  EXPECT_EQ(o.coordination.gamma, 2.0);
  EXPECT_EQ(o.leader.theta, 4.0);
  EXPECT_EQ(o.leader.w0, 0.5);
  EXPECT_EQ(o.leader.w_amplitude, 1.0);
  EXPECT_EQ(o.leader.w_frequency_radps, 2.0);
  EXPECT_NEAR(o.leader.w_phase_rad, M_PI / 6, 1e-12);
  EXPECT_FALSE(o.leader.followers_know_theta);
  EXPECT_EQ(o.leader.theta_hat0, 1.0);
  EXPECT_EQ(o.formation.switch_duration_s, 4.0);
  ASSERT_EQ(o.formation.steps.size(), 2u);
  EXPECT_EQ(o.formation.steps[1].offsets[4], 2.0);
  EXPECT_NEAR(o.position_noise_std_m, std::sqrt(0.2), 1e-12);
  EXPECT_EQ(o.noise_seed, 9u);
  EXPECT_EQ(o.plant.friction.a2_Nm, 0.25);
  EXPECT_EQ(o.plant.friction.b2_Nms, 0.3);
  EXPECT_EQ(o.channel.delay_s, 0.2);
  EXPECT_EQ(o.channel.packet_loss, 0.1);
  EXPECT_EQ(o.channel.seed, 4u);
  EXPECT_TRUE(o.predict_neighbours);
  EXPECT_EQ(o.divergence_position_m, 20.0);
  EXPECT_EQ(o.divergence_coordination, 10.0);
  EXPECT_TRUE(o.Validate().ok()) << o.Validate().message;
}

/// A `robot:` block with `geometry` lines ("  wheel_radius: 0.1\n") and a unicycle model of friction a1, b1, a2, b2.
std::string unicycle_robot(const std::string& geometry, const std::string& friction) {
  return "robot:\n" + geometry + "  dynamics: {model: unicycle, m11: 0.4, m12: -0.01, c: 0, d11: 0.1, d22: 0.1, " +
         friction + "}\n";
}

// issue 19: without robot.dynamics the fleet drives Table 1's robot, so a geometry of the scenario's own would be
// ignored; it is refused, naming the key. With robot.dynamics (model unicycle) the geometry is the model's.
TEST(ScenarioFleet, GeometryWithoutDynamicsIsRefused) {
  expect_bad("robot: {wheel_radius: 0.1}\n" + fleet_yaml(""),
             {"bad.yaml:1:9:", "robot.wheel_radius", "robot.dynamics"});
  expect_bad("robot:\n  track_width: 0.6\n" + fleet_yaml(""), {"bad.yaml:2:3:", "robot.track_width"});
  EXPECT_TRUE(parse_scenario("robot: {footprint_radius: 0.3}\n" + fleet_yaml(""), "ok.yaml").status.ok());
  const ScenarioResult r = parse_scenario(
      unicycle_robot("  wheel_radius: 0.1\n  track_width: 0.6\n", "a1: 0, b1: 0, a2: 0, b2: 0") + fleet_yaml(""),
      "ok.yaml");
  EXPECT_TRUE(r.status.ok()) << r.status.message;
}

// summary.json's values_used names of the table-driven blocks, derived from key and unit (KEY_UNIT), as they were
// written by hand before.
TEST(ScenarioFleet, ValuesUsedNamesComeFromTheTables) {
  FleetOptions o;
  o.coordination.gamma = 0.25;
  o.plant.friction.b1_Nspm = 0.01;
  const auto names = [](const SchemaValues& values) {
    std::vector<std::string> out;
    for (const auto& v : values) out.push_back(v.first);
    return out;
  };
  EXPECT_EQ(names(fleet_gains_values(o)),
            (std::vector<std::string>{"k1_per_s", "k2_per_m2", "k3_per_s", "k_wheel_per_s", "k_xi_per_s", "k_cc_per_s2",
                                      "gamma"}));
  EXPECT_EQ(fleet_gains_values(o).back().second, 0.25);
  EXPECT_EQ(names(fleet_friction_values(o)), (std::vector<std::string>{"a1_N", "b1_Nspm", "a2_Nm", "b2_Nms"}));
  EXPECT_EQ(fleet_friction_values(o)[1].second, 0.01);
  EXPECT_EQ(names(fleet_divergence_values(o)),
            (std::vector<std::string>{"divergence_position_m", "divergence_coordination"}));
}

// docs/scenario.md: a key fleet.friction leaves out keeps robot.dynamics' value (it was reset to 0 before the field
// tables, which read every absent key as the member's current value).
TEST(ScenarioFleet, FrictionKeysOverRobotDynamics) {
  const ScenarioResult r = parse_scenario(
      unicycle_robot("", "a1: 0.05, b1: 0.01, a2: 0.25, b2: 0.3") + fleet_yaml("  friction: {b1: 0.2}\n"), "ok.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const BodyFriction& f = r.scenario.fleet->plant.friction;
  EXPECT_EQ(f.a1_N, 0.05);
  EXPECT_EQ(f.b1_Nspm, 0.2);
  EXPECT_EQ(f.a2_Nm, 0.25);
  EXPECT_EQ(f.b2_Nms, 0.3);
}

TEST(ScenarioFleet, NamedGraphs) {
  for (const auto& [name, edges] : {std::pair{"ring", 3u}, std::pair{"complete", 3u}, std::pair{"line", 2u}}) {
    const ScenarioResult r = parse_scenario(fleet_yaml("", name), "good.yaml");
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.scenario.fleet->edges.size(), edges) << name;
  }
}

TEST(ScenarioFleet, DisconnectedGraphNamesTheRobotCutOff) {
  expect_bad(fleet_yaml("", "[[1, 2]]"), {"bad.yaml:7:", "fleet.graph", "not connected", "robot 3"});
}

TEST(ScenarioFleet, BadGraphs) {
  expect_bad(fleet_yaml("", "star"), {"unknown graph 'star'"});
  expect_bad(fleet_yaml("", "[[1, 4], [2, 3]]"), {"[1, 4]", "outside 1..3"});
  expect_bad(fleet_yaml("", "[[1, 2], [2, 1], [2, 3]]"), {"edge 2-1", "repeated"});
  expect_bad(fleet_yaml("", "[[1, 1], [2, 3]]"), {"self loop"});
  expect_bad(fleet_yaml("", "[[1, 2, 3]]"), {"pair of robot ids"});
  expect_bad(kLimits + "fleet:\n" + kRobots, {"graph"});
}

TEST(ScenarioFleet, BadTopLevelValues) {
  expect_bad(fleet_yaml("  duration: -1\n"), {"duration", "-1"});
  expect_bad(fleet_yaml("  sample_time: 0\n"), {"sample_time", "0"});
  expect_bad(fleet_yaml("  metrics_from: 100\n"), {"metrics_from", "100", "[0, duration = 60 s]"});
  expect_bad(fleet_yaml("  torque_limit: 0\n"), {"torque_limit"});
  expect_bad(fleet_yaml("  robot: []\n"), {"robot", "did you mean 'robots'"});
  expect_bad(kLimits + "fleet:\n  robots: []\n  graph: line\n", {"fleet.robots", "non-empty list"});
  expect_bad(kLimits +
                 "robot: {dynamics: {model: wheels, H_left: 0.5, viscous_left: 0, coulomb_left: 0, H_right: 0.5, "
                 "viscous_right: 0, coulomb_right: 0}}\n" +
                 "fleet:\n" + kRobots + "  graph: line\n",
             {"needs model unicycle"});
}

TEST(ScenarioFleet, BadRobotValues) {
  const auto robot = [](const std::string& r) {
    return kLimits + "fleet:\n  robots:\n    - " + r + "\n  graph: line\n";
  };
  expect_bad(robot("{start: {x: a}, path: {line: {}}}"), {"fleet.robots[1].start", "x"});
  expect_bad(robot("{s0: nan, path: {line: {}}}"), {"s0"});
  expect_bad(robot("{speed: 1, path: {line: {}}}"), {"speed"});
  expect_bad(robot("{start: {x: 0}}"), {"path"});
  expect_bad(robot("{path: {spiral: {}}}"), {"unknown path type 'spiral'"});
  expect_bad(robot("{path: {line: {y0: 0}, circle: {radius: 1}}}"), {"must be one entry"});
  expect_bad(robot("{path: {line: {heading: 1, heading_deg: 2}}}"), {"heading"});
  expect_bad(robot("{path: {line: {slope: 1}}}"), {"slope"});
  expect_bad(robot("{path: {sinusoid: {wavenumber: 0.1}}}"), {"amplitude"});
  expect_bad(robot("{path: {sinusoid: {amplitude: 1}}}"), {"wavenumber"});
  expect_bad(robot("{path: {sinusoid: {amplitude: 1, wavenumber: x}}}"), {"wavenumber", "'x'"});
  expect_bad(robot("{path: {sinusoid: {amplitude: 1, wavenumber: 1, x0: inf}}}"), {"x0"});
  expect_bad(robot("{path: {sinusoid: {amplitude: 1, wavenumber: 1, y0: []}}}"), {"y0"});
  expect_bad(robot("{path: {sinusoid: {amplitude: 1, wavenumber: 1, phase: a}}}"), {"phase"});
  expect_bad(robot("{path: {tanh: {amplitude: 1, wavenumber: 1, phase: 1}}}"), {"no phase"});
  expect_bad(robot("{path: {circle: {radius: -2}}}"), {"radius", "-2", "positive"});
  expect_bad(robot("{path: {circle: {radius: 2, rate: 0}}}"), {"rate", "nonzero"});
  expect_bad(robot("{path: {circle: {radius: 2, cx: a}}}"), {"cx"});
  expect_bad(robot("{path: {circle: {radius: 2, cy: a}}}"), {"cy"});
  expect_bad(robot("{path: {segments: []}}"), {"non-empty list of segments"});
  expect_bad(robot("{path: {segments: [{line: {length: -1}}]}}"), {"segment 1 (line)", "length", "-1"});
  expect_bad(robot("{path_start: {x: q}, path: {segments: [{line: {length: 1}}]}}"), {"path_start", "x"});
}

TEST(ScenarioFleet, BadGainsLeaderFormation) {
  for (const char* k : {"k1", "k2", "k3", "k_wheel", "k_xi", "k_cc", "gamma"}) {
    expect_bad(fleet_yaml(std::string("  gains: {") + k + ": 0}\n"), {"fleet.gains", k, "0"});
  }
  expect_bad(fleet_yaml("  gains: {kp: 1}\n"), {"kp"});
  expect_bad(fleet_yaml("  leader: {theta: x}\n"), {"fleet.leader", "theta"});
  expect_bad(fleet_yaml("  leader: {speed: 2}\n"), {"speed"});
  for (const char* k : {"constant", "amplitude", "frequency", "phase"}) {
    expect_bad(fleet_yaml(std::string("  leader: {w: {") + k + ": x}}\n"), {"fleet.leader.w", k});
  }
  expect_bad(fleet_yaml("  leader: {estimate: maybe}\n"), {"estimate", "'maybe'", "true or false"});
  expect_bad(fleet_yaml("  leader: {theta_hat0: x}\n"), {"theta_hat0"});
  expect_bad(fleet_yaml("  formation: {switch_duration: 0, schedule: [{t: 0, offsets: [0, 0, 0]}]}\n"),
             {"switch_duration"});
  expect_bad(fleet_yaml("  formation: {}\n"), {"schedule"});
  expect_bad(fleet_yaml("  formation: {schedule: [{t: -1, offsets: [0, 0, 0]}]}\n"), {"schedule[1]", "t", "-1"});
  expect_bad(fleet_yaml("  formation: {schedule: [{t: 0, offsets: [0, 0]}]}\n"), {"offsets", "3 numbers", "2 entries"});
  expect_bad(fleet_yaml("  formation: {schedule: [{t: 0, offsets: [0, a, 0]}]}\n"), {"'a'", "not a finite number"});
  expect_bad(fleet_yaml("  formation: {schedule: [{t: 10, offsets: [0, 0, 0]}, {t: 12, offsets: [1, 0, 0]}]}\n"),
             {"schedule[2]", "switch_duration"});
  expect_bad(fleet_yaml("  formation: {schedule: [{time: 0, offsets: [0, 0, 0]}]}\n"), {"time"});
}

TEST(ScenarioFleet, BadDisturbances) {
  expect_bad(fleet_yaml("  noise: {position_variance: -0.2}\n"), {"position_variance", "-0.2", ">= 0"});
  expect_bad(fleet_yaml("  noise: {position_std: -1}\n"), {"position_std"});
  expect_bad(fleet_yaml("  noise: {position_std: 1, position_variance: 1}\n"), {"not both"});
  expect_bad(fleet_yaml("  noise: {seed: -1}\n"), {"seed"});
  for (const char* k : {"a1", "b1", "a2", "b2"}) {
    expect_bad(fleet_yaml(std::string("  friction: {") + k + ": -1}\n"), {"fleet.friction", k, ">= 0"});
  }
  expect_bad(fleet_yaml("  friction: {c1: 1}\n"), {"c1"});
  expect_bad(fleet_yaml("  communication: {delay: -0.1}\n"), {"delay", "-0.1"});
  expect_bad(fleet_yaml("  communication: {packet_loss: 1}\n"), {"packet_loss", "[0, 1)"});
  expect_bad(fleet_yaml("  communication: {seed: x}\n"), {"seed"});
  expect_bad(fleet_yaml("  communication: {predict: 3}\n"), {"predict", "true or false"});
  expect_bad(fleet_yaml("  communication: {jitter: 1}\n"), {"jitter"});
  expect_bad(fleet_yaml("  divergence: {position: 0}\n"), {"divergence", "position"});
  expect_bad(fleet_yaml("  divergence: {coordination: -1}\n"), {"coordination"});
}

TEST(ScenarioFleet, PathStillRequiredWithoutFleet) {
  const ScenarioResult r = parse_scenario(kLimits, "bad.yaml");
  EXPECT_EQ(r.status.code, StatusCode::kBadInput);
  EXPECT_NE(r.status.message.find("path"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace huygens
