// The scenario keys of `huygens fleet` (docs/scenario.md "fleet", docs/fleet.md): robots with their paths and
// starts, the communication graph (connectivity checked here), gains, the leader's speed, the formation schedule,
// noise, friction, communication delay and loss, and the divergence bounds.
#include "scenario_fleet.hpp"
#include "huygens/model/csv.hpp"

#include <cmath>
#include <string>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/fleet_graph.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

using schema::check_keys;
using schema::fail;
using schema::key_node;
using schema::Number;
using schema::read_angle;
using schema::read_number;
using schema::read_positive;
using schema::require;

constexpr const char* kFleet = "fleet";

double read_nonnegative(const YAML::Node& map, const std::string& key, const std::string& ctx, const std::string& unit,
                        double fallback) {
  const Number x = read_number(map, key, ctx, unit, fallback);
  require(x.value >= 0.0, x, ctx, "must be >= 0");
  return x.value;
}

bool read_bool(const YAML::Node& map, const std::string& key, const std::string& ctx, bool fallback) {
  const YAML::Node node = map[key];
  if (!node) return fallback;
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(node, ctx + ": " + key + " '" + schema::text_of(node) + "' must be true or false");
  }
  return value;
}

Pose2 read_pose(const YAML::Node& map, const std::string& key, const std::string& ctx) {
  const YAML::Node node = map[key];
  if (!node) return {};
  const std::string c = ctx + "." + key;
  schema::check_table_keys(node, schema::start_table(), key_node(map, key), c);
  Pose2 p;
  schema::read_fields(node, schema::start_table(), &p, c);
  return p;
}

/// A robot's path: a single-key map {line | sinusoid | tanh | circle | segments: ...}.
FleetPath read_fleet_path(const YAML::Node& robot, const std::string& ctx, const Scenario& scenario) {
  const YAML::Node node = schema::require_key(robot, "path", ctx);
  const std::string pctx = ctx + ".path";
  if (!node.IsMap() || node.size() != 1) {
    fail(key_node(robot, "path"), pctx +
                                      " must be one entry such as 'sinusoid: {amplitude: 10, wavenumber: 0.1}' "
                                      "or 'segments: [...]', got " +
                                      schema::kind_of(node));
  }
  const YAML::Node type_node = node.begin()->first;
  const YAML::Node body = node.begin()->second;
  const std::string type = type_node.Scalar();
  const std::string c = pctx + " (" + type + ")";
  FleetPath p;
  schema::Keys types;
  for (const schema::FleetPathTable& t : schema::fleet_path_tables()) {
    types.emplace_back(t.name);
    if (type != t.name) continue;
    schema::check_table_keys(body, t.table, type_node, c);
    if (t.type == FleetPathType::kTanh && (body["phase"] || body["phase_deg"]))
      fail(type_node, c + ": a tanh path has no phase");
    p.type = t.type;
    schema::read_fields(body, t.table, &p, c);
    if (p.type == FleetPathType::kCircle) {
      const Number rate = read_number(body, "rate", c, "rad/m", 1.0 / p.radius_m);
      require(rate.value != 0.0, rate, c, "must be nonzero");
      p.rate = rate.value;
    }
    return p;
  }
  types.emplace_back("segments");
  if (type == "segments") {
    if (!body.IsSequence() || body.size() == 0) fail(type_node, c + " must be a non-empty list of segments");
    PathSpec spec;
    spec.start = read_pose(robot, "path_start", ctx);
    spec.transitions = scenario.path.transitions;
    int index = 0;
    for (const YAML::Node& item : body) spec.segments.push_back(read_segment(item, ++index));
    const BuildPathResult built = build_path(spec, scenario.limits);
    if (!built.status.ok()) fail(type_node, c + ": " + built.status.message);
    p.type = FleetPathType::kComposite;
    p.composite = std::make_shared<CompositeReferencePath>(built.path);
  } else {
    fail(type_node,
         pctx + ": unknown path type '" + excerpt(type) + "'" + schema::suggestion(type, types, "path types"));
  }
  return p;
}

/// `graph`: line | ring | complete, or a list of [i, j] pairs of 1-based robot ids; must be connected.
std::vector<std::pair<int, int>> read_graph(const YAML::Node& fleet, int n) {
  const YAML::Node node = schema::require_key(fleet, "graph", kFleet);
  const std::string ctx = "fleet.graph";
  std::vector<std::pair<int, int>> edges;
  if (node.IsScalar()) {
    const std::string name = node.Scalar();
    if (name == "line")
      edges = line_edges(n);
    else if (name == "ring")
      edges = ring_edges(n);
    else if (name == "complete" && static_cast<long long>(n) * (n - 1) / 2 > kMaxFleetEdges)
      fail(node, ctx + ": complete on " + std::to_string(n) + " robots has " +
                     std::to_string(static_cast<long long>(n) * (n - 1) / 2) + " edges, more than " +
                     std::to_string(kMaxFleetEdges));
    else if (name == "complete")
      edges = complete_edges(n);
    else
      fail(node, ctx + ": unknown graph '" + excerpt(name) + "'" +
                     schema::suggestion(name, {"line", "ring", "complete"}, "graphs") +
                     ", or give a list of edges [[1, 2], ...]");
  } else if (node.IsSequence()) {
    if (static_cast<long long>(node.size()) > kMaxFleetEdges) {
      fail(node, ctx + ": " + std::to_string(node.size()) + " edges, more than " + std::to_string(kMaxFleetEdges));
    }
    for (const YAML::Node& e : node) {
      int a = 0, b = 0;
      if (!e.IsSequence() || e.size() != 2 || !schema::decode_integer(e[0], &a) || !schema::decode_integer(e[1], &b)) {
        fail(e, ctx + ": an edge is a pair of robot ids such as [1, 2], got " + schema::kind_of(e));
      }
      if (a < 1 || b < 1 || a > n || b > n) {
        fail(e, ctx + ": edge [" + std::to_string(a) + ", " + std::to_string(b) + "] names a robot outside 1.." +
                    std::to_string(n));
      }
      edges.emplace_back(a - 1, b - 1);
    }
  } else {
    fail(key_node(fleet, "graph"),
         ctx + " must be line, ring, complete or a list of edges, got " + schema::kind_of(node));
  }
  CommGraph graph;
  if (const Status s = CommGraph::Make(n, edges, &graph); !s.ok()) fail(node, "fleet." + s.message);
  if (const std::vector<int> cut = graph.unreachable(); !cut.empty()) {
    fail(node, ctx + ": the graph is not connected: robot " + std::to_string(cut.front() + 1) +
                   " cannot be reached from robot 1 (" + std::to_string(cut.size()) + " robot(s) cut off)");
  }
  return edges;
}

void read_gains(const YAML::Node& fleet, FleetOptions* o) {
  const YAML::Node g = fleet["gains"];
  if (!g) return;
  schema::check_table_keys(g, schema::fleet_gains_table(), key_node(fleet, "gains"));
  schema::read_fields(g, schema::fleet_gains_table(), o);
}

void read_leader(const YAML::Node& fleet, LeaderSpeed* l) {
  const YAML::Node node = fleet["leader"];
  if (!node) return;
  const std::string c = "fleet.leader";
  schema::check_table_keys(node, schema::fleet_leader_table(), key_node(fleet, "leader"));
  schema::read_fields(node, schema::fleet_leader_table(), l);  // theta, theta_hat0
  if (const YAML::Node w = node["w"]) {
    schema::check_table_keys(w, schema::fleet_leader_w_table(), key_node(node, "w"));
    l->w0 = 0.0;  // a given w is the keys given: w(t) = constant + ..., each absent term 0
    schema::read_fields(w, schema::fleet_leader_w_table(), l);
  }
  l->followers_know_theta = !read_bool(node, "estimate", c, !l->followers_know_theta);
}

void read_formation(const YAML::Node& fleet, int n, FleetOptions* o) {
  const YAML::Node node = fleet["formation"];
  if (!node) return;
  const std::string c = "fleet.formation";
  schema::check_table_keys(node, schema::fleet_formation_table(), key_node(fleet, "formation"));
  schema::read_fields(node, schema::fleet_formation_table(), o);
  FormationSchedule* f = &o->formation;
  const YAML::Node list = schema::require_key(node, "schedule", c);
  if (!list.IsSequence() || list.size() == 0)
    fail(key_node(node, "schedule"), c + ".schedule must be a non-empty list");
  int index = 0;
  for (const YAML::Node& item : list) {
    const std::string ic = c + ".schedule[" + std::to_string(++index) + "]";
    check_keys(item, {"t", "offsets"}, ic, item);
    FormationStep step;
    const Number t = read_number(item, "t", ic, "s");
    require(t.value >= 0.0, t, ic, "must be >= 0");
    if (!f->steps.empty()) {
      require(t.value >= f->steps.back().t_s + f->switch_duration_s, t, ic,
              "must be at least switch_duration after the step before it (" + format_csv_number(f->steps.back().t_s) +
                  " s)");
    }
    step.t_s = t.value;
    const YAML::Node offsets = schema::require_key(item, "offsets", ic);
    if (!offsets.IsSequence() || static_cast<int>(offsets.size()) != n) {
      fail(key_node(item, "offsets"),
           ic + ".offsets must be a list of " + std::to_string(n) + " numbers (one per robot), got " +
               (offsets.IsSequence() ? std::to_string(offsets.size()) + " entries" : schema::kind_of(offsets)));
    }
    for (const YAML::Node& v : offsets) {
      double x = 0.0;
      if (!schema::decode_number(v, &x) || !std::isfinite(x)) {
        fail(v, ic + ".offsets: '" + schema::text_of(v) + "' is not a finite number");
      }
      step.offsets.push_back(x);
    }
    f->steps.push_back(step);
  }
}

void read_disturbances(const YAML::Node& fleet, FleetOptions* o) {
  if (const YAML::Node node = fleet["noise"]) {
    const std::string c = "fleet.noise";
    schema::check_table_keys(node, schema::fleet_noise_table(), key_node(fleet, "noise"));
    if (node["position_variance"] && node["position_std"])
      fail(node, c + ": give position_variance or position_std, not both");
    if (node["position_variance"])
      o->position_noise_std_m = std::sqrt(read_nonnegative(node, "position_variance", c, "m^2", 0.0));
    else
      schema::read_fields(node, schema::fleet_noise_table(), o);  // position_std
    o->noise_seed =
        static_cast<std::uint64_t>(read_nonnegative(node, "seed", c, "", static_cast<double>(o->noise_seed)));
  }
  if (const YAML::Node node = fleet["friction"]) {
    schema::check_table_keys(node, schema::fleet_friction_table(), key_node(fleet, "friction"));
    schema::read_fields(node, schema::fleet_friction_table(), o);  // an absent key keeps robot.dynamics' value
  }
  if (const YAML::Node node = fleet["communication"]) {
    const std::string c = "fleet.communication";
    schema::check_table_keys(node, schema::fleet_communication_table(), key_node(fleet, "communication"));
    schema::read_fields(node, schema::fleet_communication_table(), o);  // delay
    const Number loss = read_number(node, "packet_loss", c, "", o->channel.packet_loss);
    require(loss.value >= 0.0 && loss.value < 1.0, loss, c, "must be in [0, 1)");
    o->channel.packet_loss = loss.value;
    o->channel.seed =
        static_cast<std::uint64_t>(read_nonnegative(node, "seed", c, "", static_cast<double>(o->channel.seed)));
    o->predict_neighbours = read_bool(node, "predict", c, o->predict_neighbours);
  }
  if (const YAML::Node node = fleet["divergence"]) {
    schema::check_table_keys(node, schema::fleet_divergence_table(), key_node(fleet, "divergence"));
    schema::read_fields(node, schema::fleet_divergence_table(), o);
  }
}

}  // namespace

FleetOptions read_fleet(const YAML::Node& root, const Scenario& scenario) {
  const YAML::Node fleet = root["fleet"];
  schema::check_table_keys(fleet, schema::fleet_table(), key_node(root, "fleet"));
  FleetOptions o;
  if (scenario.robot.dynamics) {
    const UnicycleDynamics* unicycle = std::get_if<UnicycleDynamics>(&*scenario.robot.dynamics);
    if (!unicycle) {
      fail(key_node(root, "robot"),
           "robot.dynamics: huygens fleet needs model unicycle (eq. (1) of the coordination "
           "paper), got " +
               std::string(to_string(model_of(*scenario.robot.dynamics))));
    }
    const double limit = o.plant.torque_limit_Nm;
    o.plant = *unicycle;
    if (!std::isfinite(o.plant.torque_limit_Nm)) o.plant.torque_limit_Nm = limit;
  }
  if (!scenario.robot.dynamics) {  // the geometry acts only through robot.dynamics: never ignore it silently
    const YAML::Node robot = root["robot"];
    for (const char* key : {"wheel_radius", "track_width"}) {
      if (robot && robot.IsMap() && robot[key]) {
        fail(key_node(robot, key), std::string("robot.") + key +
                                       ": huygens fleet drives Table 1's robot of the coordination paper unless "
                                       "robot.dynamics (model unicycle) is given; give robot.dynamics with this "
                                       "geometry, or leave out robot.wheel_radius and robot.track_width");
      }
    }
  }
  o.limits = scenario.limits;
  schema::read_fields(fleet, schema::fleet_table(), &o);  // duration, sample_time, torque_limit
  const Number from = read_number(fleet, "metrics_from", kFleet, "s", 0.5 * o.duration_s);
  require(from.value >= 0.0 && from.value <= o.duration_s, from, kFleet,
          "must be within [0, duration = " + format_csv_number(o.duration_s) + " s]");
  o.metrics_from_s = from.value;

  const YAML::Node robots = schema::require_key(fleet, "robots", kFleet);
  if (!robots.IsSequence() || robots.size() == 0) {
    fail(key_node(fleet, "robots"), "fleet.robots must be a non-empty list of robots, got " + schema::kind_of(robots));
  }
  int index = 0;
  for (const YAML::Node& r : robots) {
    const std::string c = "fleet.robots[" + std::to_string(++index) + "]";
    schema::check_table_keys(r, schema::fleet_robot_table(), r, c);
    FleetRobotSpec spec;
    spec.start = read_pose(r, "start", c);
    schema::read_fields(r, schema::fleet_robot_table(), &spec, c);  // s0
    spec.path = read_fleet_path(r, c, scenario);
    o.robots.push_back(spec);
  }
  const int n = static_cast<int>(o.robots.size());
  o.edges = read_graph(fleet, n);
  read_gains(fleet, &o);
  read_leader(fleet, &o.leader);
  read_formation(fleet, n, &o);
  read_disturbances(fleet, &o);
  return o;
}

}  // namespace huygens
