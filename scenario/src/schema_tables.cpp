// The field tables of the scenario schema (docs/scenario.md lists the same keys; tests/scenario checks it).
// A row's default is the member's initial value in the object the block is read into: the struct's own default
// member initialiser, shown by describe(); a default_note says a default that is derived instead.
#include "schema_tables.hpp"

namespace huygens::schema {
namespace {

// Pose keys {x, y, theta | theta_deg} [m, m, rad]; `required` for the goal.
std::vector<Field<Pose2>> pose_fields(bool required, const char* what) {
  return {{"x", "m", Rule::kFinite, [](Pose2& p) -> double& { return p.x_m; }, what, nullptr, required},
          {"y", "m", Rule::kFinite, [](Pose2& p) -> double& { return p.y_m; }, what, nullptr, required},
          {"theta", "rad", Rule::kAngle, [](Pose2& p) -> double& { return p.theta_rad; },
           "heading, counter-clockwise from x", nullptr, required}};
}

// The four limits {v_max, a_max, omega_max, alpha_max}, each > 0.
std::vector<Field<Limits>> limit_fields(bool required, const char* note) {
  return {{"v_max", "m/s", Rule::kPositive, [](Limits& l) -> double& { return l.v_max_mps; }, "|v|, linear speed", note,
           required},
          {"a_max", "m/s^2", Rule::kPositive, [](Limits& l) -> double& { return l.a_max_mps2; },
           "|a|, linear acceleration", note, required},
          {"omega_max", "rad/s", Rule::kPositive, [](Limits& l) -> double& { return l.omega_max_radps; },
           "|omega|, angular velocity", note, required},
          {"alpha_max", "rad/s^2", Rule::kPositive, [](Limits& l) -> double& { return l.alpha_max_radps2; },
           "|alpha|, angular acceleration", note, required}};
}

}  // namespace

const Table<RobotSpec>& robot_table() {
  static const Table<RobotSpec> t{
      "robot",
      {{"wheel_radius", "m", Rule::kPositive, [](RobotSpec& r) -> double& { return r.wheel_radius_m; },
        "R, radius of each driven wheel"},
       {"track_width", "m", Rule::kPositive, [](RobotSpec& r) -> double& { return r.track_width_m; },
        "l_A, distance between the wheel contact points"},
       {"footprint_radius", "m", Rule::kCode, nullptr,
        "radius of the disc about the centre that holds the robot (>= 0)", "half of `track_width`"},
       {"dynamics", "map", Rule::kCode, nullptr, "the robot's plant (model/dynamics_params.hpp tables)", "none"},
       {"encoder", "map", Rule::kCode, nullptr, "the wheel encoders", "see below"}}};
  return t;
}

const Table<EncoderSpec>& encoder_table() {
  static const Table<EncoderSpec> t{
      "robot.encoder",
      {{"counts_per_rev", "counts", Rule::kCode, [](EncoderSpec& e) -> double& { return e.counts_per_rev; },
        "resolution (EncoderSpec::IsValid: whole number in [0, 1e9]; 0 exact angles)"},
       {"noise_std", "rad", Rule::kCode, [](EncoderSpec& e) -> double& { return e.noise_std_rad; },
        "standard deviation of the Gaussian noise on each reading (>= 0)"},
       {"seed", "", Rule::kCode, nullptr, "seed of that noise (whole number >= 0)", "1"}}};
  return t;
}

const Table<Limits>& limits_table() {
  static const Table<Limits> t{"limits", limit_fields(true, nullptr)};
  return t;
}

const std::vector<SegmentTable>& segment_tables() {
  using S = SegmentSpec;
  static const Field<S> length{"length",
                               "m",
                               Rule::kPositive,
                               [](S& s) -> double& { return s.length_m; },
                               "straight run along the current heading",
                               nullptr,
                               true};
  static const std::vector<SegmentTable> t{
      {"line", SegmentType::kLine, {"path.line", {length}}},
      {"arc",
       SegmentType::kArc,
       {"path.arc",
        {{"radius", "m", Rule::kPositive, [](S& s) -> double& { return s.radius_m; }, "circular arc of this radius",
          nullptr, true},
         {"angle", "rad", Rule::kNonZeroAngle, [](S& s) -> double& { return s.angle_rad; },
          "heading change; positive turns left", nullptr, true}}}},
      {"lane_change",
       SegmentType::kLaneChange,
       {"path.lane_change",
        {{"offset", "m", Rule::kNonZero, [](S& s) -> double& { return s.offset_m; },
          "lateral shift, positive to the left (|offset| < 0.8541 length: read by its code)", nullptr, true},
         {"length", "m", Rule::kPositive, [](S& s) -> double& { return s.length_m; },
          "forward distance along the initial heading", nullptr, true}}}},
      {"turn",
       SegmentType::kTurn,
       {"path.turn",
        {{"angle", "rad", Rule::kNonZeroAngle, [](S& s) -> double& { return s.angle_rad; },
          "rotation in place (v = 0); positive is counter-clockwise", nullptr, true}}}}};
  return t;
}

const Table<Limits>& reference_limits_table() {
  static const Table<Limits> t{"tracking.reference_limits", limit_fields(false, "half of `limits`")};
  return t;
}

const Table<Pose2>& start_table() {
  static const Table<Pose2> t{"start", pose_fields(false, "start position")};
  return t;
}

const Table<Pose2>& goal_table() {
  static const Table<Pose2> t{"goal", pose_fields(true, "goal position")};
  return t;
}

const Table<Pose2>& start_offset_table() {
  static const Table<Pose2> t{"tracking.start_offset", pose_fields(false, "start pose in the reference's start frame")};
  return t;
}

const Table<ObstacleMap>& map_table() {
  static const Table<ObstacleMap> t{
      "map",
      {{"bounds", "m", Rule::kCode, nullptr, "[x_min, y_min, x_max, y_max]: the workspace, its edges walls", nullptr,
        true},
       {"obstacles", "", Rule::kCode, nullptr, "circles {x, y, r} and polygons [[x, y], ...]", "none"},
       {"clearance", "m", Rule::kNonNegative, [](ObstacleMap& m) -> double& { return m.clearance_m; },
        "margin kept beyond robot.footprint_radius"}}};
  return t;
}

const Table<RoutePlannerOptions>& planner_table() {
  static const Table<RoutePlannerOptions> t{
      "planner",
      {{"name", "", Rule::kCode, nullptr, "rrt_star or rrt_connect", "`rrt_star`"},
       {"iterations", "", Rule::kCode, nullptr, "iterations of the planner's loop (whole number in [1, 1e8])", "3000"},
       {"time_budget", "s", Rule::kPositive, [](RoutePlannerOptions& o) -> double& { return o.time_budget_s; },
        "safety cap on the search's wall time"},
       {"seed", "", Rule::kCode, nullptr, "seed of the sampler (whole number in [0, 4294967295])", "1"},
       {"tangent_route", "", Rule::kCode, nullptr, "true or false", "`true`"}}};
  return t;
}

const Table<TimeLawSpec>& time_law_table() {
  static const Table<TimeLawSpec> t{
      "reference.time_law",
      {{"coefficients", "m, m/s, m/s^2, …", Rule::kCode, nullptr, "s(t) = sum_k c_k t^k (at least 2 numbers)", nullptr,
        true},
       {"duration", "s", Rule::kPositive, [](TimeLawSpec& s) -> double& { return s.duration_s; },
        "T: the law ends there", "the first rest point"}}};
  return t;
}

const Table<TrackingSettings>& tracking_table() {
  static const Table<TrackingSettings> t{
      "tracking",
      {{"controller", "", Rule::kCode, nullptr, "a controller of the registry", "`linear`"},
       {"sample_time", "s", Rule::kPositive, [](TrackingSettings& s) -> double& { return s.simulation.sample_time_s; },
        "T_s: controller period"},
       {"reference_limits", "map", Rule::kCode, nullptr, "the reference is planned under these", "half of `limits`"},
       {"encoder", "", Rule::kCode, nullptr, "moved to robot.encoder: an error that says so", "—"},
       {"start_offset", "map", Rule::kCode, nullptr, "the robot's start pose in the reference's start frame", "zero"},
       {"settle_time", "s", Rule::kNonNegative,
        [](TrackingSettings& s) -> double& { return s.simulation.settle_time_s; },
        "simulated time after the reference ends"},
       {"gains", "map", Rule::kCode, nullptr, "controller gains", "see below"},
       {"initial_wheel_error", "map", Rule::kCode, nullptr, "synchronization only: e(0)", "zero"},
       {"estimator", "", Rule::kCode, nullptr, "odometry or banded", "`odometry`"},
       {"plant", "map", Rule::kCode, nullptr, "the plant the closed loop drives", "`{model: kinematic}`"}}};
  return t;
}

const Table<TrackingSettings>& initial_wheel_error_table() {
  static const Table<TrackingSettings> t{
      "tracking.initial_wheel_error",
      {{"left", "rad", Rule::kFinite, [](TrackingSettings& s) -> double& { return s.initial_wheel_error_rad[0]; },
        "phi_left(0) - phi_d,left(0)"},
       {"right", "rad", Rule::kFinite, [](TrackingSettings& s) -> double& { return s.initial_wheel_error_rad[1]; },
        "phi_right(0) - phi_d,right(0)"}}};
  return t;
}

const Table<ServoOptions>& servo_table() {
  static const Table<ServoOptions> t{
      "tracking.plant.servo",
      {{"rate", "Hz", Rule::kPositive, [](ServoOptions& s) -> double& { return s.rate_hz; }, "wheel-speed servo rate"},
       {"kp", "input unit s/rad", Rule::kCode, nullptr, "P gain of both wheels (>= 0)", "derived"},
       {"ki", "input unit/rad", Rule::kCode, nullptr, "I gain of both wheels (>= 0)", "derived"}}};
  return t;
}

const Table<SimulationOptions>& plant_table() {
  using O = SimulationOptions;
  static const Table<O> t{
      "tracking.plant",
      {{"model", "", Rule::kCode, nullptr, "kinematic or dynamics", "`kinematic`"},
       {"robot_file", "", Rule::kCode, nullptr, "a robot file with robot.dynamics (relative to the scenario's folder)",
        "this scenario's `robot.dynamics`"},
       {"servo", "map", Rule::kCode, nullptr, "the wheel-speed servo", "below"},
       {"radius_error", "map", Rule::kCode, nullptr, "relative wheel radius errors", "zero"},
       {"track_width_error", "", Rule::kCode, [](O& o) -> double& { return o.plant.imperfections.track_width_error; },
        "true track width = nominal (1 + error), > -1"},
       {"latency", "s", Rule::kNonNegative, [](O& o) -> double& { return o.plant.imperfections.latency_s; },
        "transport delay from command to drive"},
       {"traction_mu", "", Rule::kPositive, [](O& o) -> double& { return o.plant.imperfections.traction_mu; },
        "traction limit mu g on each contact's acceleration", "none (no slip)"},
       {"input_noise", "map", Rule::kCode, nullptr, "seeded Gaussian noise on each drive input", "none"},
       {"saturated_fraction_max", "", Rule::kCode, [](O& o) -> double& { return o.saturated_fraction_max; },
        "largest fraction of servo ticks saturated before the run is `saturated` (in [0, 1])"}}};
  return t;
}

const Table<SimulationOptions>& radius_error_table() {
  using O = SimulationOptions;
  static const Table<O> t{
      "tracking.plant.radius_error",
      {{"left", "", Rule::kCode, [](O& o) -> double& { return o.plant.imperfections.radius_error_left; },
        "true left radius = nominal (1 + error), > -1"},
       {"right", "", Rule::kCode, [](O& o) -> double& { return o.plant.imperfections.radius_error_right; },
        "true right radius = nominal (1 + error), > -1"}}};
  return t;
}

const Table<SimulationOptions>& input_noise_table() {
  using O = SimulationOptions;
  static const Table<O> t{
      "tracking.plant.input_noise",
      {{"std", "", Rule::kNonNegative, [](O& o) -> double& { return o.plant.imperfections.input_noise_std; },
        "standard deviation, in the drive input's unit (N m, or V)"},
       {"seed", "", Rule::kCode, nullptr, "seed of that noise (whole number >= 0)", "1"}}};
  return t;
}

const Table<FleetOptions>& fleet_table() {
  static const Table<FleetOptions> t{
      "fleet",
      {{"duration", "s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.duration_s; }, "simulated time"},
       {"sample_time", "s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.sample_time_s; },
        "controller and channel period T"},
       {"metrics_from", "s", Rule::kCode, [](FleetOptions& o) -> double& { return o.metrics_from_s; },
        "RMS errors are over [metrics_from, end] (in [0, duration])", "duration / 2"},
       {"torque_limit", "N m", Rule::kPositive, [](FleetOptions& o) -> double& { return o.plant.torque_limit_Nm; },
        "clamp of each wheel torque", "`robot.dynamics.torque_limit`, else 20"},
       {"robots", "", Rule::kCode, nullptr, "one map per robot", nullptr, true},
       {"graph", "", Rule::kCode, nullptr, "line, ring, complete or a list of edges (connected)", nullptr, true},
       {"gains", "", Rule::kCode, nullptr, "gains of both laws", "below"},
       {"leader", "", Rule::kCode, nullptr, "the formation speed v_L(t) = w(t) theta", "v_L = 1 m/s known to all"},
       {"formation", "", Rule::kCode, nullptr, "schedule of formation offsets", "all offsets 0"},
       {"noise", "", Rule::kCode, nullptr, "Gaussian noise on the measured x and y", "none"},
       {"friction", "", Rule::kCode, nullptr, "the plant's body friction", "`robot.dynamics`' (0 by default)"},
       {"communication", "", Rule::kCode, nullptr, "the channel of the exchanged s_j", "no delay, no loss"},
       {"divergence", "", Rule::kCode, nullptr, "bounds beyond which a run diverged (exit 4)", "50, 50"}}};
  return t;
}

const Table<FleetRobotSpec>& fleet_robot_table() {
  static const Table<FleetRobotSpec> t{
      "fleet.robots[i]",
      {{"start", "map", Rule::kCode, nullptr, "true start pose (at rest), keys as `start`", "origin, 0"},
       {"s0", "units of s", Rule::kFinite, [](FleetRobotSpec& r) -> double& { return r.s0; },
        "the target's path parameter at t = 0"},
       {"path", "", Rule::kCode, nullptr, "exactly one path entry", nullptr, true},
       {"path_start", "map", Rule::kCode, nullptr, "start pose of a `segments` path, keys as `start`", "origin, 0"}}};
  return t;
}

const std::vector<FleetPathTable>& fleet_path_tables() {
  using P = FleetPath;
  const auto wave = [](const char* block, bool phase) {
    Table<P> t{block,
               {{"amplitude", "m", Rule::kFinite, [](P& p) -> double& { return p.amplitude_m; }, "A", nullptr, true},
                {"wavenumber", "rad/m", Rule::kFinite, [](P& p) -> double& { return p.wavenumber; }, "k, per unit of s",
                 nullptr, true},
                {"phase", "rad", Rule::kAngle, [](P& p) -> double& { return p.phase_rad; }, "phi"},
                {"x0", "m", Rule::kFinite, [](P& p) -> double& { return p.x0_m; }, "x at s = 0"},
                {"y0", "m", Rule::kFinite, [](P& p) -> double& { return p.y0_m; }, "y of the axis"}}};
    if (!phase) {  // the keys stay known, so that the message says why they do not apply
      t.fields[1].unit = "1/m";
      t.fields[2] = {"phase", "rad / deg", Rule::kCode, nullptr, "an error: a tanh path has no phase", "—"};
      t.fields.insert(t.fields.begin() + 3,
                      Field<P>{"phase_deg", "rad / deg", Rule::kCode, nullptr, "an error, as phase", "—"});
    }
    return t;
  };
  static const std::vector<FleetPathTable> t{
      {"line",
       FleetPathType::kLine,
       {"fleet.robots[i].path.line",
        {{"x0", "m", Rule::kFinite, [](P& p) -> double& { return p.x0_m; }, "x at s = 0"},
         {"y0", "m", Rule::kFinite, [](P& p) -> double& { return p.y0_m; }, "y at s = 0"},
         {"heading", "rad", Rule::kAngle, [](P& p) -> double& { return p.theta0_rad; }, "direction h"}}}},
      {"sinusoid", FleetPathType::kSinusoid, wave("fleet.robots[i].path.sinusoid", true)},
      {"tanh", FleetPathType::kTanh, wave("fleet.robots[i].path.tanh", false)},
      {"circle",
       FleetPathType::kCircle,
       {"fleet.robots[i].path.circle",
        {{"cx", "m", Rule::kFinite, [](P& p) -> double& { return p.cx_m; }, "centre x"},
         {"cy", "m", Rule::kFinite, [](P& p) -> double& { return p.cy_m; }, "centre y"},
         {"radius", "m", Rule::kPositive, [](P& p) -> double& { return p.radius_m; }, "R", nullptr, true},
         {"rate", "rad/m", Rule::kCode, nullptr, "rho per unit of s, != 0; > 0 counter-clockwise", "1/radius"},
         {"phase", "rad", Rule::kAngle, [](P& p) -> double& { return p.phase_rad; }, "phi"}}}}};
  return t;
}

const Table<FleetOptions>& fleet_gains_table() {
  static const Table<FleetOptions> t{
      "fleet.gains",
      {{"k1", "1/s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.path_following.k1_per_s; },
        "along-path error gain of v_c"},
       {"k2", "1/m^2", Rule::kPositive, [](FleetOptions& o) -> double& { return o.path_following.k2_per_m2; },
        "lateral error gain of omega_c"},
       {"k3", "1/s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.path_following.k3_per_s; },
        "heading error gain of omega_c"},
       {"k_wheel", "1/s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.path_following.k_wheel_per_s; },
        "rate of the wheel-speed error at the torque level"},
       {"k_xi", "1/s", Rule::kPositive, [](FleetOptions& o) -> double& { return o.coordination.k_xi_per_s; },
        "k_xi of (8)"},
       {"k_cc", "1/s^2", Rule::kPositive, [](FleetOptions& o) -> double& { return o.coordination.k_cc_per_s2; },
        "k_cc of (9)"},
       {"gamma", "", Rule::kPositive, [](FleetOptions& o) -> double& { return o.coordination.gamma; },
        "adaptive gain of (19)"}}};
  return t;
}

const Table<LeaderSpeed>& fleet_leader_table() {
  static const Table<LeaderSpeed> t{
      "fleet.leader",
      {{"theta", "m/s per unit of w", Rule::kFinite, [](LeaderSpeed& l) -> double& { return l.theta; },
        "theta (known to robot 1)"},
       {"w", "map", Rule::kCode, nullptr, "w(t) = constant + amplitude sin(frequency t + phase)", "w ≡ 1 when absent"},
       {"estimate", "true/false", Rule::kCode, nullptr, "true: robots 2..n estimate theta by (19)", "false"},
       {"theta_hat0", "as theta", Rule::kFinite, [](LeaderSpeed& l) -> double& { return l.theta_hat0; },
        "the followers' initial estimate"}}};
  return t;
}

const Table<LeaderSpeed>& fleet_leader_w_table() {
  static const Table<LeaderSpeed> t{
      "fleet.leader.w",
      {{"constant", "", Rule::kFinite, [](LeaderSpeed& l) -> double& { return l.w0; }, "constant part of w",
        "0 when `w` is given"},
       {"amplitude", "", Rule::kFinite, [](LeaderSpeed& l) -> double& { return l.w_amplitude; }, "amplitude of w"},
       {"frequency", "rad/s", Rule::kFinite, [](LeaderSpeed& l) -> double& { return l.w_frequency_radps; },
        "frequency of w"},
       {"phase", "rad", Rule::kAngle, [](LeaderSpeed& l) -> double& { return l.w_phase_rad; }, "phase of w"}}};
  return t;
}

const Table<FleetOptions>& fleet_formation_table() {
  static const Table<FleetOptions> t{"fleet.formation",
                                     {{"switch_duration", "s", Rule::kPositive,
                                       [](FleetOptions& o) -> double& { return o.formation.switch_duration_s; },
                                       "each change of offsets runs along a quintic smoothstep over this time"},
                                      {"schedule", "", Rule::kCode, nullptr, "list of {t, offsets}", nullptr, true}}};
  return t;
}

const Table<FleetOptions>& fleet_noise_table() {
  static const Table<FleetOptions> t{
      "fleet.noise",
      {{"position_variance", "m^2", Rule::kCode, nullptr,
        "variance of the noise on x and y (>= 0; not with position_std)", "0"},
       {"position_std", "m", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.position_noise_std_m; },
        "its standard deviation"},
       {"seed", "", Rule::kCode, nullptr, "seed of the noise (>= 0)", "1"}}};
  return t;
}

const Table<FleetOptions>& fleet_friction_table() {
  static const Table<FleetOptions> t{
      "fleet.friction",
      {{"a1", "N", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.plant.friction.a1_N; },
        "Coulomb friction on v", "0 (or `robot.dynamics`')"},
       {"b1", "N s/m", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.plant.friction.b1_Nspm; },
        "viscous friction on v", "0 (or `robot.dynamics`')"},
       {"a2", "N m", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.plant.friction.a2_Nm; },
        "Coulomb friction on omega", "0 (or `robot.dynamics`')"},
       {"b2", "N m s", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.plant.friction.b2_Nms; },
        "viscous friction on omega", "0 (or `robot.dynamics`')"}}};
  return t;
}

const Table<FleetOptions>& fleet_communication_table() {
  static const Table<FleetOptions> t{
      "fleet.communication",
      {{"delay", "s", Rule::kNonNegative, [](FleetOptions& o) -> double& { return o.channel.delay_s; },
        "a message sent at t is used from t + delay on"},
       {"packet_loss", "", Rule::kCode, [](FleetOptions& o) -> double& { return o.channel.packet_loss; },
        "probability that one message to one neighbour is lost (in [0, 1))"},
       {"seed", "", Rule::kCode, nullptr, "seed of the losses (>= 0)", "1"},
       {"predict", "true/false", Rule::kCode, nullptr, "use s_j + s_j' (t - stamp) instead of the received s_j",
        "false"}}};
  return t;
}

const Table<FleetOptions>& fleet_divergence_table() {
  static const Table<FleetOptions> t{
      "fleet.divergence",
      {{"position", "m", Rule::kPositive, [](FleetOptions& o) -> double& { return o.divergence_position_m; },
        "largest distance robot-target"},
       {"coordination", "", Rule::kPositive, [](FleetOptions& o) -> double& { return o.divergence_coordination; },
        "largest coordination error on an edge"}}};
  return t;
}

}  // namespace huygens::schema

namespace huygens {

const std::vector<SchemaKey>& scenario_schema_keys() {
  static const std::vector<SchemaKey> keys = [] {
    using namespace schema;
    std::vector<SchemaKey> all;
    const auto add = [&](std::vector<SchemaKey> block) { all.insert(all.end(), block.begin(), block.end()); };
    add(describe(robot_table()));
    add(describe(encoder_table()));
    add(describe(limits_table()));
    add(describe(start_table()));
    for (const SegmentTable& s : segment_tables()) add(describe(s.table));
    add(describe(time_law_table()));
    add(describe(tracking_table()));
    add(describe(reference_limits_table()));
    add(describe(start_offset_table()));
    add(describe(initial_wheel_error_table()));
    add(describe(plant_table()));
    add(describe(servo_table()));
    add(describe(radius_error_table()));
    add(describe(input_noise_table()));
    add(describe(goal_table()));
    add(describe(map_table()));
    add(describe(planner_table()));
    add(describe(fleet_table()));
    add(describe(fleet_robot_table()));
    for (const FleetPathTable& p : fleet_path_tables()) add(describe(p.table));
    add(describe(fleet_gains_table()));
    add(describe(fleet_leader_table()));
    add(describe(fleet_leader_w_table()));
    add(describe(fleet_formation_table()));
    add(describe(fleet_noise_table()));
    add(describe(fleet_friction_table()));
    add(describe(fleet_communication_table()));
    add(describe(fleet_divergence_table()));
    return all;
  }();
  return keys;
}

SchemaValues fleet_gains_values(const FleetOptions& o) { return schema::values_of(schema::fleet_gains_table(), o); }
SchemaValues fleet_friction_values(const FleetOptions& o) {
  return schema::values_of(schema::fleet_friction_table(), o);
}
SchemaValues fleet_divergence_values(const FleetOptions& o) {
  return schema::values_of(schema::fleet_divergence_table(), o, "divergence_");
}

}  // namespace huygens
