// `huygens node fleet-member`: one robot of a fleet scenario as its own process over DDS (run/node_fleet.hpp,
// docs/ros2.md "Fleet members"). The robot is tracking/'s FleetMember, the same code simulate_fleet runs in process;
// what is here is the transport: topics, the start, the receive path (checks, injected loss and delay, stale
// messages), liveliness, and the member's files.
#include "run/node_fleet.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <thread>
#include <vector>

#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/config.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/model/sampling.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/fleet_graph.hpp"
#include "huygens/tracking/fleet_member.hpp"
#include "report/summary_json.hpp"
#include "run/fleet_run.hpp"
#include "run/process_group.hpp"

#if HUYGENS_HAS_DDS
#include "huygens/nodes/conversions.hpp"
#include "huygens/nodes/participant.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/subscription.hpp"
#include "huygens/nodes/wait_set.hpp"
#include "run/node_common.hpp"
#endif

namespace huygens {

std::string fleet_member_topic(int id) { return "/fleet/robot" + std::to_string(id) + "/path_parameter"; }

namespace {

int fail(std::ostream& err, const Status& s) {
  err << s.message << "\n";
  return exit_code(s);
}

}  // namespace

Status check_fleet_run_flags(const FleetRunFlags& o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!(o.time_scale > 0.0) || !finite(o.time_scale))
    return Status::BadInput("--time-scale " + format_csv_number(o.time_scale) + " must be positive");
  if (!(o.delay_s >= 0.0) || !finite(o.delay_s))
    return Status::BadInput("--delay " + format_csv_number(o.delay_s) + " s must be >= 0");
  if (!(o.loss >= 0.0 && o.loss < 1.0))
    return Status::BadInput("--loss " + format_csv_number(o.loss) + " must be in [0, 1)");
  if (!(o.peer_timeout_s > 0.0) || !finite(o.peer_timeout_s))
    return Status::BadInput("--peer-timeout " + format_csv_number(o.peer_timeout_s) + " s must be positive");
  if (!(o.lease_s > 0.0) || !finite(o.lease_s))
    return Status::BadInput("--lease " + format_csv_number(o.lease_s) + " s must be positive");
  if (o.duration_s && (!(*o.duration_s > 0.0) || !finite(*o.duration_s)))
    return Status::BadInput("--duration " + format_csv_number(*o.duration_s) + " s must be positive");
  return Status::Ok();
}

namespace {

Status check_options(const FleetMemberCommandOptions& o) {
  if (Status s = check_fleet_run_flags(o.run); !s.ok()) return Status::BadInput("fleet-member: " + s.message);
  if (o.start_at_s && !std::isfinite(*o.start_at_s))
    return Status::BadInput("fleet-member: --start-at " + format_csv_number(*o.start_at_s) + " must be finite");
  return Status::Ok();
}

}  // namespace

#if !HUYGENS_HAS_DDS

int run_node_fleet_member(const FleetMemberCommandOptions& o, std::ostream&, std::ostream& err) {
  if (Status s = check_options(o); !s.ok()) return fail(err, s);
  return fail(err, Status::BadInput("fleet-member: DDS not built (HUYGENS_WITH_DDS, docs/ros2.md)"));
}

#else

namespace {

using Steady = std::chrono::steady_clock;

/// The resolution of a builtin_interfaces/Time stamp: a message due at t (stamp + delay == t after the stamp's
/// rounding to the nanosecond) is used at t.
constexpr double kStampResolution_s = 2e-9;

double seconds_since(Steady::time_point t0, Steady::time_point t) {
  return std::chrono::duration<double>(t - t0).count();
}

/// The q-quantile (0..1) of `v` by the nearest rank; NaN when empty.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::min(
      v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0.0 ? 1 : 0));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// One neighbour as this member sees it.
struct Link {
  int j = 0;  ///< 0-based
  nodes::Subscription<nodes::msg::PathParameter> sub;
  std::vector<FleetMessage> held;  ///< received, kept until stamp + delay
  FleetMessage latest;             ///< in use (the hand-shake's initial message until the first one)
  double latest_stamp_s = -std::numeric_limits<double>::infinity();
  double newest_received_stamp_s = -std::numeric_limits<double>::infinity();
  Steady::time_point last_receive{};
  long long received = 0, malformed = 0, injected_lost = 0, stale = 0, used = 0;
  bool lost = false;  ///< liveliness ran out: dropped from the consensus
  double lost_at_t_s = std::numeric_limits<double>::quiet_NaN();
  double silent_for_wall_s = std::numeric_limits<double>::quiet_NaN();  ///< from its last message to the detection
  double final_coordination_error = std::numeric_limits<double>::quiet_NaN();
  double max_abs_coordination_error = 0.0;
};

struct Run {
  std::vector<double> delay_wall_s;  ///< receive - send, per received message
  long long sent = 0, publish_errors = 0;
  double max_late_wall_s = 0.0;  ///< the latest a sample ran after its scheduled time
  std::string status = "ok", message;
  double end_time_s = 0.0;
};

summary::Json member_summary(const FleetMemberCommandOptions& o, const FleetOptions& f, int domain_id, double start_at,
                             const FleetMember& m, const std::vector<std::unique_ptr<Link> >& links, const Run& run) {
  using summary::number;
  const FleetRobotMetrics rm = m.metrics();
  summary::Json j;
  j["scenario"] = o.scenario;
  j["id"] = o.id;
  j["status"] = run.status;
  j["message"] = run.message;
  j["end_time_s"] = number(run.end_time_s);
  j["final_s"] = number(m.s());
  j["final_d"] = number(m.d());
  j["robot"] = {{"final_position_error_m", number(rm.final_position_error_m)},
                {"final_heading_error_rad", number(rm.final_heading_error_rad)},
                {"rms_position_error_m", number(rm.rms_position_error_m)},
                {"rms_heading_error_rad", number(rm.rms_heading_error_rad)},
                {"final_theta_hat", number(rm.final_theta_hat)},
                {"max_abs_tau_Nm", number(rm.max_abs_tau_Nm)},
                {"clamped_samples", rm.clamped_samples}};
  long long received = 0, malformed = 0, lost = 0, stale = 0;
  summary::Json neighbours = summary::Json::array(), events = summary::Json::array();
  for (const auto& l : links) {
    received += l->received;
    malformed += l->malformed;
    lost += l->injected_lost;
    stale += l->stale;
    neighbours.push_back({{"id", l->j + 1},
                          {"received", l->received},
                          {"malformed", l->malformed},
                          {"lost", l->injected_lost},
                          {"stale", l->stale},
                          {"used", l->used},
                          {"liveliness_lost", l->lost},
                          {"final_coordination_error", number(l->final_coordination_error)},
                          {"max_abs_coordination_error", number(l->max_abs_coordination_error)}});
    if (l->lost) {
      events.push_back(
          {{"id", l->j + 1}, {"t_s", number(l->lost_at_t_s)}, {"silent_for_wall_s", number(l->silent_for_wall_s)}});
    }
  }
  j["neighbours"] = neighbours;
  j["neighbour_loss_events"] = events;
  j["messages"] = {{"sent", run.sent}, {"received", received}, {"malformed", malformed},
                   {"lost", lost},     {"stale", stale},       {"publish_errors", run.publish_errors}};
  const double k = o.run.time_scale;
  j["delay"] = {{"measured", static_cast<long long>(run.delay_wall_s.size())},
                {"median_wall_s", number(quantile(run.delay_wall_s, 0.5))},
                {"p99_wall_s", number(quantile(run.delay_wall_s, 0.99))},
                {"max_wall_s", number(quantile(run.delay_wall_s, 1.0))},
                {"median_s", number(k * quantile(run.delay_wall_s, 0.5))},
                {"p99_s", number(k * quantile(run.delay_wall_s, 0.99))}};
  j["max_late_wall_s"] = number(run.max_late_wall_s);
  j["values_used"] = {{"topic", fleet_member_topic(o.id)},
                      {"domain_id", domain_id},
                      {"start_at_s", number(start_at)},
                      {"time_scale", number(o.run.time_scale)},
                      {"duration_s", number(f.duration_s)},
                      {"sample_time_s", number(f.sample_time_s)},
                      {"injected_delay_s", number(o.run.delay_s)},
                      {"injected_loss", number(o.run.loss)},
                      {"seed", o.run.seed},
                      {"lease_s", number(o.run.lease_s)},
                      {"peer_timeout_s", number(o.run.peer_timeout_s)},
                      {"policy", "a neighbour whose liveliness ran out is dropped from the consensus"}};
  return j;
}

/// A received sample as a FleetMessage; false (malformed) unless it is from robot `id`, with a valid stamp and finite
/// values.
bool accept(const nodes::msg::PathParameter& p, int id, FleetMessage* m) {
  constexpr std::uint32_t kNanosecondsPerSecond = 1'000'000'000u;
  if (p.header.stamp.nanosec >= kNanosecondsPerSecond) return false;  // not a builtin_interfaces/Time
  const double stamp = nodes::to_seconds(p.header.stamp);
  if (static_cast<long long>(p.robot_id) != id || !std::isfinite(stamp) || !std::isfinite(p.s)) return false;
  if (p.has_s_dot && !std::isfinite(p.s_dot)) return false;
  *m = {id, stamp, p.s, p.has_s_dot, p.has_s_dot ? p.s_dot : 0.0};
  return true;
}

}  // namespace

int run_node_fleet_member(const FleetMemberCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (Status s = check_options(o); !s.ok()) return fail(err, s);
  ScenarioResult loaded = load_scenario_file(o.scenario);
  if (!loaded.status.ok()) return fail(err, loaded.status);
  if (!loaded.scenario.fleet) return fail(err, Status::BadInput(o.scenario + ": no fleet: block (docs/scenario.md)"));
  FleetOptions f = *loaded.scenario.fleet;
  if (o.run.duration_s) {
    f.metrics_from_s *= *o.run.duration_s / f.duration_s;  // the same share of the run, as `huygens fleet --duration`
    f.duration_s = *o.run.duration_s;
  }
  if (Status s = f.Validate(); !s.ok()) return fail(err, Status::BadInput("fleet-member: " + s.message));
  const int n = static_cast<int>(f.robots.size());
  const std::string me = "fleet-member " + std::to_string(o.id);
  if (o.id < 1 || o.id > n) {
    return fail(err, Status::BadInput("fleet-member: --id " + std::to_string(o.id) + " is not a robot of " +
                                      o.scenario + "'s fleet (ids 1.." + std::to_string(n) + ")"));
  }
  const int i = o.id - 1;
  CommGraph graph;
  (void)CommGraph::Make(n, f.edges, &graph);

  nodes::ParticipantOptions po;
  po.domain_id = o.run.domain_id;
  nodes::Participant participant;
  if (Status s = participant.Open(po); !s.ok()) return fail(err, Status{s.code, me + ": " + s.message});
  const nodes::Qos qos = nodes::Qos::Default().with_liveliness_lease(o.run.lease_s);
  nodes::Publisher<nodes::msg::PathParameter> pub;
  if (Status s = pub.Open(participant, fleet_member_topic(o.id), qos); !s.ok()) return fail(err, s);
  FleetMember member(f, i);
  std::vector<std::unique_ptr<Link> > links;
  nodes::WaitSet wait_set;
  for (int q = graph.offset(i); q < graph.offset(i + 1); ++q) {
    auto l = std::make_unique<Link>();
    l->j = graph.neighbours()[q];
    l->latest = FleetMember(f, l->j).initial_message();
    if (Status s = l->sub.Open(participant, fleet_member_topic(l->j + 1), qos); !s.ok()) return fail(err, s);
    if (Status s = wait_set.Attach(l->sub); !s.ok()) return fail(err, s);
    links.push_back(std::move(l));
  }
  // SIGINT/SIGTERM/SIGHUP (the CLI: Ctrl-C, `launch fleet` stopping its members) end the loop at the next sample, and
  // the files are written; the output cleanup's handlers are back before they are.
  std::optional<ScopedInterruptHandlers> interrupts;
  if (o.handle_signals) interrupts.emplace();
  const auto stop_signal = [&] { return interrupts ? ScopedInterruptHandlers::signal_number() : 0; };

  // Start: every neighbour's writer is matched and every neighbour reads ours, within the timeout.
  const Deadline peers = Deadline::after(o.run.peer_timeout_s);
  const auto missing = [&] {
    std::string ids;
    for (const auto& l : links) {
      if (l->sub.matched_publications() < 1) ids += (ids.empty() ? "" : ", ") + std::to_string(l->j + 1);
    }
    return ids;
  };
  while (!(missing().empty() && pub.matched_subscriptions() >= static_cast<int>(links.size()))) {
    if (stop_signal() != 0) return 128 + stop_signal();
    if (peers.expired()) {
      const std::string ids = missing();
      return fail(err, Status::NoSolution(me + ": " +
                                          (ids.empty() ? "a neighbour does not read " + fleet_member_topic(o.id)
                                                       : "neighbour(s) " + ids + " did not appear") +
                                          " within " + format_csv_number(o.run.peer_timeout_s) + " s (domain " +
                                          std::to_string(participant.domain_id()) +
                                          ", topics /fleet/robot<id>/path_parameter)"));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // The common start on this host's steady clock.
  const double now_epoch = epoch_now_s();
  const double start_at = o.start_at_s ? *o.start_at_s : now_epoch;
  const Steady::time_point start =
      Steady::now() + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(start_at - now_epoch));
  const double K = o.run.time_scale, T = f.sample_time_s;
  const auto scenario_time = [&](Steady::time_point w) { return K * seconds_since(start, w); };

  Run run;
  std::seed_seq loss_seq{o.run.seed, static_cast<std::uint64_t>(o.id)};
  std::mt19937_64 loss_rng(loss_seq);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto drain = [&] {
    nodes::msg::PathParameter p;
    for (auto& l : links) {
      while (l->sub.Take(&p)) {
        const Steady::time_point now = Steady::now();
        FleetMessage m;
        if (!accept(p, l->j + 1, &m)) {
          ++l->malformed;
          continue;
        }
        ++l->received;
        l->last_receive = now;
        l->newest_received_stamp_s = std::max(l->newest_received_stamp_s, m.stamp_s);
        run.delay_wall_s.push_back((scenario_time(now) - m.stamp_s) / K);
        if (o.run.loss > 0.0 && uniform(loss_rng) < o.run.loss) {
          ++l->injected_lost;
          continue;
        }
        l->held.push_back(m);
      }
    }
  };

  const long long steps = sample_count(f.duration_s, T);
  const double t_end = static_cast<double>(steps) * T;
  std::string why;
  for (long long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * T;
    const Steady::time_point due =
        start + std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(t / K));
    for (;;) {  // until the sample's time, taking what arrives
      drain();
      const Steady::time_point now = Steady::now();
      if (now >= due || stop_signal() != 0) break;
      wait_set.Wait(Deadline::after(seconds_since(now, due)));
    }
    if (stop_signal() != 0) {
      run.status = "stopped";
      run.message =
          me + ": stopped by signal " + std::to_string(stop_signal()) + " at t = " + format_csv_number(t) + " s";
      break;
    }
    run.max_late_wall_s = std::max(run.max_late_wall_s, seconds_since(due, Steady::now()));
    run.end_time_s = t;
    // (1) send.
    nodes::msg::PathParameter p;
    const FleetMessage mine = member.message(t);
    p.header.stamp = nodes::to_time_msg(mine.stamp_s);
    p.robot_id = static_cast<std::uint32_t>(o.id);
    p.s = mine.s;
    p.has_s_dot = mine.has_s_dot;
    p.s_dot = mine.s_dot;
    if (pub.Publish(p).ok()) {
      ++run.sent;
    } else {
      ++run.publish_errors;
    }
    drain();
    // (2) what is due of what arrived; liveliness.
    double sum = 0.0;
    int degree = 0;
    for (auto& l : links) {
      std::sort(l->held.begin(), l->held.end(),
                [](const FleetMessage& a, const FleetMessage& b) { return a.stamp_s < b.stamp_s; });
      std::size_t due_count = 0;
      while (due_count < l->held.size() && l->held[due_count].stamp_s + o.run.delay_s <= t + kStampResolution_s) {
        const FleetMessage& m = l->held[due_count++];
        if (m.stamp_s <= l->latest_stamp_s) {
          ++l->stale;
        } else {
          l->latest = m;
          l->latest_stamp_s = m.stamp_s;
          ++l->used;
        }
      }
      l->held.erase(l->held.begin(), l->held.begin() + static_cast<std::ptrdiff_t>(due_count));
      if (!l->lost && l->sub.alive_publications() < 1 && l->newest_received_stamp_s < t_end - kStampResolution_s) {
        l->lost = true;
        l->lost_at_t_s = t;
        l->silent_for_wall_s = l->received > 0 ? seconds_since(l->last_receive, Steady::now()) : 0.0;
        l->held.clear();
        err << me << ": neighbour " << l->j + 1 << " lost (liveliness, lease " << o.run.lease_s
            << " s) at t = " << format_csv_number(t) << " s, silent for " << l->silent_for_wall_s
            << " s; dropped from the consensus\n";
      }
      if (l->lost) continue;
      sum += member.neighbour_s_tilde(l->latest, l->j, t);
      ++degree;
    }
    // (3) control; the true errors of this robot; coordination errors with the neighbours as received.
    member.control(t, sum, degree);
    const FleetMemberHealth health = member.record(k, t, &why);
    for (auto& l : links) {
      if (l->lost) continue;
      const double e = (member.s() - member.d()) - member.neighbour_s_tilde(l->latest, l->j, t);
      l->final_coordination_error = e;
      l->max_abs_coordination_error = std::max(l->max_abs_coordination_error, std::abs(e));
    }
    if (health != FleetMemberHealth::kOk) {
      run.status = "diverged";
      run.message = me + ": diverged: " + why;
      break;
    }
    // (4) integrate.
    if (k < steps) member.integrate();
  }
  const int stopped_by = stop_signal();
  interrupts.reset();
  pub.Close();  // the neighbours see this writer unregister: a member that ended is not waited for

  FleetResult rows;  // this robot's rows of the fleet's robot_<id>.csv
  rows.samples.resize(n);
  rows.samples[i] = member.samples();
  OutputDir dir(o.out_dir);
  Status status = dir.stage("robot_" + std::to_string(o.id) + ".csv", fleet_robot_csv(rows, i));
  if (status.ok()) {
    status = dir.stage("summary.json",
                       summary::dump(member_summary(o, f, participant.domain_id(), start_at, member, links, run)));
  }
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return fail(err, status);
  const FleetRobotMetrics rm = member.metrics();
  out << me << ": " << run.status << " at t = " << run.end_time_s << " s, final distance to target "
      << rm.final_position_error_m << " m, " << run.sent << " sent, " << links.size() << " neighbour(s); wrote "
      << o.out_dir << "/{robot_" << o.id << ".csv, summary.json}\n";
  if (run.status == "diverged") return fail(err, Status::NotConverged(run.message));
  if (run.status == "stopped") {
    err << run.message << " (files written)\n";
    return 128 + stopped_by;
  }
  return exit_code(Status::Ok());
}

#endif

}  // namespace huygens
