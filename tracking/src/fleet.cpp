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
#include "huygens/tracking/fleet_member.hpp"
#include "huygens/tracking/window_stats.hpp"

namespace huygens {
namespace {

constexpr double kDefaultTorqueLimit_Nm = 20.0;

using Body = FleetMember::Body;  ///< true pose and wheel speeds of one robot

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

FleetMember::FleetMember(const FleetOptions& o, int i) : o_(&o), i_(i), plant_(o.plant), model_(o.plant) {
  model_.friction = {};
  substeps_ = std::max(1, static_cast<int>(sample_count(o.sample_time_s, o.max_step_s)));
  h_s_ = o.sample_time_s / substeps_;
  const FleetRobotSpec& r = o.robots[i];
  body_ = {r.start.x_m, r.start.y_m, r.start.theta_rad, 0.0, 0.0};
  coord_.s = r.s0;
  coord_.theta_hat = (i == 0 || o.leader.followers_know_theta) ? o.leader.theta : o.leader.theta_hat0;
  s_dot_ = o.leader.v_L(0.0);
  std::seed_seq seq{static_cast<std::uint64_t>(o.noise_seed), static_cast<std::uint64_t>(i)};
  noise_rng_.seed(seq);
}

FleetMessage FleetMember::initial_message() const { return {i_ + 1, 0.0, o_->robots[i_].s0, true, s_dot_}; }

FleetMessage FleetMember::message(double t_s) const { return {i_ + 1, t_s, coord_.s, true, s_dot_}; }

double FleetMember::neighbour_s_tilde(const FleetMessage& m, int j, double t_s) const {
  const double s_j = o_->predict_neighbours && m.has_s_dot ? m.s + m.s_dot * (t_s - m.stamp_s) : m.s;
  double d_j[3];
  o_->formation.offset(j, t_s, &d_j[0], &d_j[1], &d_j[2]);
  return s_j - d_j[0];  // the schedule d_j(t) is known to every robot
}

void FleetMember::control(double t_s, double neighbour_s_tilde_sum, int degree) {
  o_->formation.offset(i_, t_s, &d_[0], &d_[1], &d_[2]);
  rates_ =
      coordination_law(coord_, t_s, neighbour_s_tilde_sum, degree, d_.data(), i_ == 0, o_->coordination, o_->leader);
  s_dot_ = rates_.s_dot;
  geo_ = o_->robots[i_].path.eval(coord_.s);
  RobotMeasurement meas;
  meas.pose = {body_.x, body_.y, body_.psi};
  if (o_->position_noise_std_m > 0.0) {
    meas.pose.x_m += o_->position_noise_std_m * normal_(noise_rng_);
    meas.pose.y_m += o_->position_noise_std_m * normal_(noise_rng_);
  }
  meas.w_left_radps = body_.wl;
  meas.w_right_radps = body_.wr;
  cmd_ = path_following_law(meas, {geo_, rates_.s_dot, rates_.s_ddot}, o_->path_following, model_, o_->limits,
                            o_->plant.torque_limit_Nm);
}

FleetMemberHealth FleetMember::record(long long k, double t, std::string* why) {
  // True errors (4): R^T(psi)(eta - eta_d).
  const double dx = body_.x - geo_.x_m, dy = body_.y - geo_.y_m;
  const double c = std::cos(body_.psi), sn = std::sin(body_.psi);
  const double ex = c * dx + sn * dy, ey = -sn * dx + c * dy;
  const double eth = std::remainder(body_.psi - geo_.psi_rad, 2.0 * M_PI);
  const double dist = std::hypot(dx, dy);
  FleetMemberHealth health = FleetMemberHealth::kOk;
  if (!std::isfinite(dist) || !std::isfinite(coord_.s) || !std::isfinite(cmd_.tau_left_Nm)) {
    health = FleetMemberHealth::kNotFinite;
    *why = "robot " + std::to_string(i_ + 1) + ": a state is not finite at t = " + format_csv_number(t) + " s";
  } else if (dist > o_->divergence_position_m) {
    health = FleetMemberHealth::kTooFar;
    *why = "robot " + std::to_string(i_ + 1) + " is " + std::to_string(dist) +
           " m from its target at t = " + format_csv_number(t) + " s (bound " +
           format_csv_number(o_->divergence_position_m) + " m)";
  }
  FleetRobotMetrics& rm = metrics_;
  rm.final_position_error_m = dist;
  rm.final_heading_error_rad = eth;
  rm.final_theta_hat = coord_.theta_hat;
  rm.max_abs_tau_Nm = std::max({rm.max_abs_tau_Nm, std::abs(cmd_.tau_left_Nm), std::abs(cmd_.tau_right_Nm)});
  rm.max_abs_v_cmd_mps = std::max(rm.max_abs_v_cmd_mps, std::abs(cmd_.v_cmd_mps));
  rm.max_abs_omega_cmd_radps = std::max(rm.max_abs_omega_cmd_radps, std::abs(cmd_.omega_cmd_radps));
  rm.clamped_samples += cmd_.clamped ? 1 : 0;
  if (t >= o_->metrics_from_s) {
    pos_rms_.add(dist);
    head_rms_.add(eth);
  }
  psi_d_prev_ = first_ ? geo_.psi_rad : unwrap_near(geo_.psi_rad, psi_d_prev_);
  first_ = false;
  if (o_->record_every > 0 && k % o_->record_every == 0) {
    samples_.push_back(make_sample(t, body_, geo_, psi_d_prev_, {ex, ey, eth}, cmd_, coord_, rates_, d_[0], o_->plant));
  }
  return health;
}

void FleetMember::integrate() {
  const double tq[2] = {cmd_.tau_left_Nm, cmd_.tau_right_Nm};
  for (int q = 0; q < substeps_; ++q) rk4_body(plant_, tq, h_s_, &body_);
  const double T = o_->sample_time_s;
  coord_.s += T * rates_.s_dot;
  coord_.xi += T * rates_.xi_dot;
  coord_.theta_hat += T * rates_.theta_hat_dot;
}

FleetRobotMetrics FleetMember::metrics() const {
  FleetRobotMetrics m = metrics_;
  m.rms_position_error_m = pos_rms_.rms();
  m.rms_heading_error_rad = head_rms_.rms();
  return m;
}

FleetResult simulate_fleet(const FleetOptions& o) {
  FleetResult result;
  result.status = o.Validate();
  if (!result.status.ok()) return result;
  const int n = static_cast<int>(o.robots.size());
  CommGraph graph;
  (void)CommGraph::Make(n, o.edges, &graph);
  const std::vector<int>& nb = graph.neighbours();

  std::vector<FleetMember> member;
  member.reserve(n);
  std::vector<FleetMessage> initial(n);
  for (int i = 0; i < n; ++i) {
    member.emplace_back(o, i);
    initial[i] = member[i].initial_message();
  }
  MessageChannel channel(graph, o.channel, initial);

  std::vector<WindowStats> edge_rms(graph.edges().size());
  const long long steps = sample_count(o.duration_s, o.sample_time_s);

  bool bad = false;
  std::string why;
  auto loop = phase_loop(
      [&](long long, double t) {  // sense: (1) send, (2) deliver
        result.end_time_s = t;
        for (int i = 0; i < n; ++i) channel.send(i, member[i].message(t));
        channel.deliver(t);
      },
      [&](double t) {  // control: (3) coordination and path following of every robot, from what it knows
        for (int i = 0; i < n; ++i) {
          double sum = 0.0;
          for (int q = graph.offset(i), slot = 0; q < graph.offset(i + 1); ++q, ++slot) {
            sum += member[i].neighbour_s_tilde(channel.latest(i, slot), nb[q], t);
          }
          member[i].control(t, sum, graph.degree(i));
        }
      },
      [] {},  // actuate: the path-following law clamps its torques itself (counted in clamped_samples)
      [&](long long k, double t) {  // record: true errors, metrics, samples; coordination errors per edge
        for (int i = 0; i < n; ++i) {
          std::string robot_why;
          const FleetMemberHealth health = member[i].record(k, t, &robot_why);
          if (health == FleetMemberHealth::kNotFinite || (health == FleetMemberHealth::kTooFar && !bad)) {
            bad = true;
            why = robot_why;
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
          const double ds = member[a].s() - member[b].s(), dd = member[a].d() - member[b].d(), err = ds - dd;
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
                {a, b, member[a].s() - member[b].s() - (member[a].d() - member[b].d()), kAbsentMetric, kAbsentMetric});
          }
        }
        return true;
      },
      [&](double) {  // integrate: (4) plants over the sample with the torques held; coordination by explicit Euler
        for (FleetMember& m : member) m.integrate();
      });
  run_closed_loop(loop, steps, o.sample_time_s);
  result.samples.reserve(n);
  result.robots.reserve(n);
  for (FleetMember& m : member) {
    result.samples.push_back(m.take_samples());
    result.robots.push_back(m.metrics());
  }
  for (std::size_t e = 0; e < result.edges.size() && e < edge_rms.size(); ++e) {
    result.edges[e].rms_error = edge_rms[e].rms();
    result.edges[e].max_abs_error = edge_rms[e].max_abs();
  }
  result.messages_lost = channel.lost();
  return result;
}

}  // namespace huygens
