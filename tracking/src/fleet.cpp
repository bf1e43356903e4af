#include "huygens/tracking/fleet.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "huygens/model/csv.hpp"
#include "huygens/model/diff_drive.hpp"
#include "huygens/model/plant.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/tracking/closed_loop.hpp"
#include "huygens/tracking/fleet_graph.hpp"
#include "huygens/tracking/window_stats.hpp"

namespace huygens {
namespace {

constexpr double kDefaultTorqueLimit_Nm = 20.0;

/// True pose and wheel speeds of one robot.
struct Body {
  double x = 0.0, y = 0.0, psi = 0.0, wl = 0.0, wr = 0.0;
};

/// One RK4 step of the pose kinematics and the wheel dynamics (1) with the torques held.
void rk4_body(const RobotDynamics& plant, const double tau[2], double h, Body* b) {
  const UnicycleDynamics& u = std::get<UnicycleDynamics>(plant);
  const double r = u.wheel_radius_m, hb = u.half_track_m;
  auto f = [&](const double* x, double* dx) {
    const double v = 0.5 * r * (x[4] + x[3]), w = (r / (2.0 * hb)) * (x[4] - x[3]);
    dx[0] = v * std::cos(x[2]);
    dx[1] = v * std::sin(x[2]);
    dx[2] = w;
    plant_accelerations(plant, x + 3, tau, 0.0, dx + 3);  // (w_L, w_R)
  };
  double x0[5] = {b->x, b->y, b->psi, b->wl, b->wr}, k[4][5], xs[5];
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int s = 0; s < 4; ++s) {
    for (int i = 0; i < 5; ++i) xs[i] = s == 0 ? x0[i] : x0[i] + c[s] * h * k[s - 1][i];
    f(xs, k[s]);
  }
  for (int i = 0; i < 5; ++i) x0[i] += (h / 6.0) * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
  *b = {x0[0], x0[1], x0[2], x0[3], x0[4]};
}

double unwrap_near(double angle, double previous) { return previous + std::remainder(angle - previous, 2.0 * M_PI); }

/// The recorded sample of one robot at t; `errors` = (e_x, e_y, e_theta) of (4), `psi_d` the unwrapped target heading.
FleetSample make_sample(double t, const Body& b, const PathGeometry& g, double psi_d,
                        const std::array<double, 3>& errors, const PathFollowingCommand& cmd,
                        const CoordinationState& x, const CoordinationRates& rates, double d,
                        const UnicycleDynamics& plant) {
  FleetSample smp;
  smp.t_s = t;
  smp.truth = {b.x, b.y, b.psi};
  smp.x_d_m = g.x_m;
  smp.y_d_m = g.y_m;
  smp.theta_d_rad = psi_d;
  smp.e_x_m = errors[0];
  smp.e_y_m = errors[1];
  smp.e_theta_rad = errors[2];
  const Twist body = to_twist({plant.wheel_radius_m, 2.0 * plant.half_track_m}, {b.wl, b.wr});  // eq. (4)
  smp.v_mps = body.v_mps;
  smp.omega_radps = body.omega_radps;
  smp.w_left_radps = b.wl;
  smp.w_right_radps = b.wr;
  smp.tau_left_Nm = cmd.tau_left_Nm;
  smp.tau_right_Nm = cmd.tau_right_Nm;
  smp.v_cmd_mps = cmd.v_cmd_mps;
  smp.omega_cmd_radps = cmd.omega_cmd_radps;
  smp.s = x.s;
  smp.s_dot = rates.s_dot;
  smp.xi = x.xi;
  smp.theta_hat = x.theta_hat;
  smp.v_L_hat_mps = rates.v_L_hat;
  smp.d = d;
  return smp;
}

}  // namespace

UnicycleDynamics FleetOptions::default_plant() {
  UnicycleDynamics d = table1_unicycle();
  d.friction = {};
  d.torque_limit_Nm = kDefaultTorqueLimit_Nm;
  return d;
}

Status FleetOptions::Validate() const {
  const int n = static_cast<int>(robots.size());
  if (n < 1) return Status::BadInput("fleet: no robots");
  std::string why;
  for (int i = 0; i < n; ++i) {
    if (!robots[i].path.IsValid(&why)) return Status::BadInput("robot " + std::to_string(i + 1) + ": " + why);
  }
  CommGraph graph;
  if (Status s = CommGraph::Make(n, edges, &graph); !s.ok()) return s;
  if (const std::vector<int> lost = graph.unreachable(); !lost.empty()) {
    return Status::BadInput("graph: not connected: robot " + std::to_string(lost.front() + 1) +
                            " cannot be reached from robot 1 (" + std::to_string(lost.size()) + " robot(s) cut off)");
  }
  if (!plant.IsValid(&why)) return Status::BadInput("robot dynamics: " + why);
  if (!limits.IsValid(&why)) return Status::BadInput("limits: " + why);
  if (!path_following.IsValid(&why) || !coordination.IsValid(&why) || !leader.IsValid(&why) ||
      !formation.IsValid(n, &why)) {
    return Status::BadInput(why);
  }
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (!(position_noise_std_m >= 0.0) || !std::isfinite(position_noise_std_m))
    return Status::BadInput("noise: position std must be >= 0");
  if (!(channel.delay_s >= 0.0) || !std::isfinite(channel.delay_s)) return Status::BadInput("delay must be >= 0");
  if (!(channel.packet_loss >= 0.0 && channel.packet_loss < 1.0))
    return Status::BadInput("packet loss " + format_csv_number(channel.packet_loss) + " must be in [0, 1)");
  if (!positive(duration_s) || !positive(sample_time_s) || !positive(max_step_s))
    return Status::BadInput("duration, sample time and plant step must be positive");
  if (!positive(divergence_position_m) || !positive(divergence_coordination))
    return Status::BadInput("divergence bounds must be positive");
  if (record_every < 0) return Status::BadInput("record_every must be >= 0");
  return check_size();
}

Status FleetOptions::check_size() const {
  const double n = static_cast<double>(robots.size()), directed = 2.0 * static_cast<double>(edges.size());
  if (static_cast<double>(edges.size()) > static_cast<double>(kMaxFleetEdges)) {
    return Status::BadInput("graph: " + std::to_string(edges.size()) + " edges, more than " +
                            std::to_string(kMaxFleetEdges));
  }
  const double samples = duration_s / sample_time_s;  // before sample_count: it may not fit a long long
  const double substeps = std::max(1.0, std::ceil(sample_time_s / max_step_s));
  const std::string run = "duration " + format_csv_number(duration_s) + " s at sample_time " +
                          format_csv_number(sample_time_s) + " s (" + format_csv_number(samples) + " samples) with " +
                          std::to_string(robots.size()) + " robots and " + std::to_string(edges.size()) + " edges";
  if (record_every > 0 && samples / record_every * n > kMaxFleetRecordedRows) {
    return Status::BadInput(run + " records " + format_csv_number(samples / record_every * n) +
                            " robot samples, more than " + format_csv_number(kMaxFleetRecordedRows));
  }
  if (samples * (n * substeps + directed) > kMaxFleetWork) {
    return Status::BadInput(run + " is " + format_csv_number(samples * (n * substeps + directed)) +
                            " robot steps and messages, more than " + format_csv_number(kMaxFleetWork));
  }
  const double queued = directed * (std::ceil(channel.delay_s / sample_time_s) + 1.0);
  if (queued > kMaxFleetQueuedMessages) {
    return Status::BadInput("delay " + format_csv_number(channel.delay_s) + " s at sample_time " +
                            format_csv_number(sample_time_s) + " s over " + std::to_string(edges.size()) +
                            " edges holds " + format_csv_number(queued) + " messages in flight, more than " +
                            format_csv_number(kMaxFleetQueuedMessages));
  }
  return Status::Ok();
}

FleetResult simulate_fleet(const FleetOptions& o) {
  FleetResult result;
  result.status = o.Validate();
  if (!result.status.ok()) return result;
  const int n = static_cast<int>(o.robots.size());
  CommGraph graph;
  (void)CommGraph::Make(n, o.edges, &graph);
  const std::vector<int>& nb = graph.neighbours();
  const RobotDynamics plant = o.plant;
  UnicycleDynamics model = o.plant;  // the controller's model: no body friction
  model.friction = {};
  const double torque_limit = o.plant.torque_limit_Nm;

  std::vector<Body> body(n);
  std::vector<CoordinationState> coord(n);
  std::vector<double> s_dot(n, 0.0);
  std::vector<std::mt19937_64> noise_rng;
  std::vector<FleetMessage> initial(n);
  for (int i = 0; i < n; ++i) {
    const FleetRobotSpec& r = o.robots[i];
    body[i] = {r.start.x_m, r.start.y_m, r.start.theta_rad, 0.0, 0.0};
    coord[i].s = r.s0;
    coord[i].theta_hat = (i == 0 || o.leader.followers_know_theta) ? o.leader.theta : o.leader.theta_hat0;
    s_dot[i] = o.leader.v_L(0.0);
    initial[i] = {i + 1, 0.0, r.s0, true, s_dot[i]};
    std::seed_seq seq{static_cast<std::uint64_t>(o.noise_seed), static_cast<std::uint64_t>(i)};
    noise_rng.emplace_back(seq);
  }
  std::normal_distribution<double> normal(0.0, 1.0);
  MessageChannel channel(graph, o.channel, initial);

  result.samples.assign(n, {});
  result.robots.assign(n, {});
  std::vector<WindowStats> pos_rms(n), head_rms(n), edge_rms(graph.edges().size());
  std::vector<double> d(3 * n), psi_d_prev(n, 0.0), tau(2 * n);
  std::vector<char> first(n, 1);
  std::vector<PathFollowingCommand> cmd(n);
  std::vector<CoordinationRates> rates(n);
  std::vector<PathGeometry> geo(n);
  const long long steps = sample_count(o.duration_s, o.sample_time_s);
  const int substeps = std::max(1, static_cast<int>(sample_count(o.sample_time_s, o.max_step_s)));
  const double h = o.sample_time_s / substeps;

  bool bad = false;
  std::string why;
  auto loop = phase_loop(
      [&](long long, double t) {  // sense: (1) send, (2) deliver; the formation schedule
        result.end_time_s = t;
        for (int i = 0; i < n; ++i) channel.send(i, {i + 1, t, coord[i].s, true, s_dot[i]});
        channel.deliver(t);
        for (int i = 0; i < n; ++i) o.formation.offset(i, t, &d[3 * i], &d[3 * i + 1], &d[3 * i + 2]);
      },
      [&](double t) {  // control: (3) coordination and path following of every robot, from what it knows
        for (int i = 0; i < n; ++i) {
          double sum = 0.0;
          for (int q = graph.offset(i), slot = 0; q < graph.offset(i + 1); ++q, ++slot) {
            const FleetMessage& m = channel.latest(i, slot);
            const double s_j = o.predict_neighbours && m.has_s_dot ? m.s + m.s_dot * (t - m.stamp_s) : m.s;
            sum += s_j - d[3 * nb[q]];  // the schedule d_j(t) is known to every robot
          }
          rates[i] = coordination_law(coord[i], t, sum, graph.degree(i), &d[3 * i], i == 0, o.coordination, o.leader);
          s_dot[i] = rates[i].s_dot;
          geo[i] = o.robots[i].path.eval(coord[i].s);
          RobotMeasurement meas;
          meas.pose = {body[i].x, body[i].y, body[i].psi};
          if (o.position_noise_std_m > 0.0) {
            meas.pose.x_m += o.position_noise_std_m * normal(noise_rng[i]);
            meas.pose.y_m += o.position_noise_std_m * normal(noise_rng[i]);
          }
          meas.w_left_radps = body[i].wl;
          meas.w_right_radps = body[i].wr;
          cmd[i] = path_following_law(meas, {geo[i], rates[i].s_dot, rates[i].s_ddot}, o.path_following, model,
                                      o.limits, torque_limit);
        }
      },
      [] {},  // actuate: the path-following law clamps its torques itself (counted in clamped_samples)
      [&](long long k, double t) {  // record: true errors, metrics, samples; coordination errors per edge
        for (int i = 0; i < n; ++i) {
          // True errors (4): R^T(psi)(eta - eta_d).
          const double dx = body[i].x - geo[i].x_m, dy = body[i].y - geo[i].y_m;
          const double c = std::cos(body[i].psi), sn = std::sin(body[i].psi);
          const double ex = c * dx + sn * dy, ey = -sn * dx + c * dy;
          const double eth = std::remainder(body[i].psi - geo[i].psi_rad, 2.0 * M_PI);
          const double dist = std::hypot(dx, dy);
          if (!std::isfinite(dist) || !std::isfinite(coord[i].s) || !std::isfinite(cmd[i].tau_left_Nm)) {
            bad = true;
            why = "robot " + std::to_string(i + 1) + ": a state is not finite at t = " + format_csv_number(t) + " s";
          } else if (dist > o.divergence_position_m && !bad) {
            bad = true;
            why = "robot " + std::to_string(i + 1) + " is " + std::to_string(dist) +
                  " m from its target at t = " + format_csv_number(t) + " s (bound " +
                  format_csv_number(o.divergence_position_m) + " m)";
          }
          FleetRobotMetrics& rm = result.robots[i];
          rm.final_position_error_m = dist;
          rm.final_heading_error_rad = eth;
          rm.final_theta_hat = coord[i].theta_hat;
          rm.max_abs_tau_Nm =
              std::max({rm.max_abs_tau_Nm, std::abs(cmd[i].tau_left_Nm), std::abs(cmd[i].tau_right_Nm)});
          rm.max_abs_v_cmd_mps = std::max(rm.max_abs_v_cmd_mps, std::abs(cmd[i].v_cmd_mps));
          rm.max_abs_omega_cmd_radps = std::max(rm.max_abs_omega_cmd_radps, std::abs(cmd[i].omega_cmd_radps));
          rm.clamped_samples += cmd[i].clamped ? 1 : 0;
          if (t >= o.metrics_from_s) {
            pos_rms[i].add(dist);
            head_rms[i].add(eth);
          }
          psi_d_prev[i] = first[i] ? geo[i].psi_rad : unwrap_near(geo[i].psi_rad, psi_d_prev[i]);
          first[i] = 0;
          if (o.record_every > 0 && k % o.record_every == 0) {
            result.samples[i].push_back(make_sample(t, body[i], geo[i], psi_d_prev[i], {ex, ey, eth}, cmd[i], coord[i],
                                                    rates[i], d[3 * i], o.plant));
          }
        }
        // Coordination errors per edge (true values, not the delayed ones a robot sees).
        const bool record = o.record_every > 0 && k % o.record_every == 0;
        if (record) {
          result.edge_s_diff.emplace_back(graph.edges().size());
          result.edge_d_diff.emplace_back(graph.edges().size());
        }
        for (std::size_t e = 0; e < graph.edges().size(); ++e) {
          const auto [a, b] = graph.edges()[e];
          const double ds = coord[a].s - coord[b].s, dd = d[3 * a] - d[3 * b], err = ds - dd;
          if (record) {
            result.edge_s_diff.back()[e] = ds;
            result.edge_d_diff.back()[e] = dd;
          }
          if (t >= o.metrics_from_s) edge_rms[e].add(err);
          if (k == steps || bad) result.edges.push_back({a, b, err, kAbsentMetric, kAbsentMetric});
          if (!bad && !(std::abs(err) <= o.divergence_coordination)) {
            bad = true;
            why = "edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) + ": coordination error " +
                  format_csv_number(err) + " at t = " + format_csv_number(t) + " s (bound " +
                  format_csv_number(o.divergence_coordination) + ")";
          }
        }
      },
      [&](long long, double) {  // diverged
        if (!bad) return false;
        result.diverged = true;
        result.status = Status::NotConverged("diverged: " + why);
        if (result.edges.size() != graph.edges().size()) {
          result.edges.clear();
          for (std::size_t e = 0; e < graph.edges().size(); ++e) {
            const auto [a, b] = graph.edges()[e];
            result.edges.push_back(
                {a, b, coord[a].s - coord[b].s - (d[3 * a] - d[3 * b]), kAbsentMetric, kAbsentMetric});
          }
        }
        return true;
      },
      [&](double T) {  // integrate: (4) plants over the sample with the torques held; coordination by explicit Euler
        for (int i = 0; i < n; ++i) {
          const double tq[2] = {cmd[i].tau_left_Nm, cmd[i].tau_right_Nm};
          for (int q = 0; q < substeps; ++q) rk4_body(plant, tq, h, &body[i]);
          coord[i].s += T * rates[i].s_dot;
          coord[i].xi += T * rates[i].xi_dot;
          coord[i].theta_hat += T * rates[i].theta_hat_dot;
        }
      });
  run_closed_loop(loop, steps, o.sample_time_s);
  for (int i = 0; i < n; ++i) {
    result.robots[i].rms_position_error_m = pos_rms[i].rms();
    result.robots[i].rms_heading_error_rad = head_rms[i].rms();
  }
  for (std::size_t e = 0; e < result.edges.size() && e < edge_rms.size(); ++e) {
    result.edges[e].rms_error = edge_rms[e].rms();
    result.edges[e].max_abs_error = edge_rms[e].max_abs();
  }
  result.messages_lost = channel.lost();
  return result;
}

}  // namespace huygens
