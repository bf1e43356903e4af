// `huygens launch fleet`: every robot of a fleet scenario as a `huygens node fleet-member` process
// (run/node_fleet.hpp), supervised by a ProcessGroup (run/process_group.hpp); the members' files joined into the
// fleet's (docs/ros2.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"
#include "huygens/config.hpp"
#include "huygens/model/csv.hpp"
#include "huygens/scenario/scenario.hpp"
#include "report/summary_json.hpp"
#include "run/node_fleet.hpp"
#include "run/process_group.hpp"

#if HUYGENS_HAS_DDS
#include "run/node_common.hpp"
#endif

namespace huygens {
namespace {

int fail(std::ostream& err, const Status& s) {
  err << s.message << "\n";
  return exit_code(s);
}

#if HUYGENS_HAS_DDS
/// This executable's path (the members are this `huygens`).
std::string self_executable() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : std::string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A number as the member's command line takes it (shortest round trip).
std::string arg(double x) { return format_csv_number(x); }
#endif

}  // namespace

int run_launch_fleet(const LaunchFleetCommandOptions& o, std::ostream& out, std::ostream& err) {
#if !HUYGENS_HAS_DDS
  (void)o;
  (void)out;
  return fail(err, Status::BadInput("launch fleet: DDS not built (HUYGENS_WITH_DDS, docs/ros2.md)"));
#else
  // The members' flags are checked here too, before anything starts.
  if (Status s = check_fleet_run_flags(o.run); !s.ok())
    return fail(err, Status::BadInput("launch fleet: " + s.message));
  ScenarioResult loaded = load_scenario_file(o.scenario);
  if (!loaded.status.ok()) return fail(err, loaded.status);
  if (!loaded.scenario.fleet) return fail(err, Status::BadInput(o.scenario + ": no fleet: block (docs/scenario.md)"));
  FleetOptions f = *loaded.scenario.fleet;
  if (o.run.duration_s) f.duration_s = *o.run.duration_s;
  if (Status s = f.Validate(); !s.ok()) return fail(err, Status::BadInput("launch fleet: " + s.message));
  const int n = static_cast<int>(f.robots.size());
  const std::string exe = self_executable();
  if (exe.empty()) return fail(err, Status::BadInput("launch fleet: cannot read /proc/self/exe"));
  const std::string members_dir = o.out_dir + "/members";
  if (Status s = ensure_directory(members_dir); !s.ok()) return fail(err, s);

  const double start_at = epoch_now_s() + kLaunchStartMargin_s;
  ProcessGroup group;
  for (int id = 1; id <= n; ++id) {
    ProcessSpec spec;
    spec.name = "fleet-member " + std::to_string(id);
    spec.log_path = members_dir + "/" + std::to_string(id) + ".log";
    spec.argv = {exe,
                 "node",
                 "fleet-member",
                 o.scenario,
                 "--id",
                 std::to_string(id),
                 "-o",
                 members_dir + "/" + std::to_string(id),
                 "--time-scale",
                 arg(o.run.time_scale),
                 "--delay",
                 arg(o.run.delay_s),
                 "--loss",
                 arg(o.run.loss),
                 "--seed",
                 std::to_string(o.run.seed),
                 "--peer-timeout",
                 arg(o.run.peer_timeout_s),
                 "--lease",
                 arg(o.run.lease_s),
                 "--duration",
                 arg(f.duration_s),
                 "--start-at",
                 arg(start_at)};
    if (o.run.domain_id) {
      spec.argv.push_back("--domain-id");
      spec.argv.push_back(std::to_string(*o.run.domain_id));
    }
    if (Status s = group.start(spec); !s.ok()) return fail(err, s);  // the group's destructor stops the others
  }
  ProcessGroupOptions wait_options;
  wait_options.stop_on_failure = false;  // the others follow the liveliness policy and end by themselves
  // Bound: the start, the peer wait and the run, with as much again for a loaded machine.
  wait_options.deadline_s =
      2.0 * (kLaunchStartMargin_s + o.run.peer_timeout_s + f.duration_s / o.run.time_scale) + 10.0;
  const ProcessGroupResult ended = group.wait(wait_options);
  // Interrupted (Ctrl-C): 128 + its signal, though the members stopped by the group exit 143 each.
  const int code = ended.interrupt_signal != 0 ? 128 + ended.interrupt_signal : ended.exit_code();

  // The fleet's files from the members'.
  using summary::Json;
  using summary::number;
  std::vector<Json> member(n);
  std::vector<CsvTable> rows(n);
  std::vector<bool> has_rows(n, false);
  Json members = Json::array();
  for (int id = 1; id <= n; ++id) {
    const std::string dir = members_dir + "/" + std::to_string(id);
    member[id - 1] = Json::parse(read_text(dir + "/summary.json"), nullptr, false);
    has_rows[id - 1] = read_csv(dir + "/robot_" + std::to_string(id) + ".csv", &rows[id - 1]).ok();
    Json m;
    m["id"] = id;
    for (const ChildOutcome& c : ended.children) {
      if (c.name == "fleet-member " + std::to_string(id)) {
        m["exit_code"] = c.exit_code();
        m["process"] = c.describe();
      }
    }
    m["summary"] = member[id - 1].is_discarded() ? Json() : member[id - 1];
    members.push_back(m);
  }
  OutputDir dir(o.out_dir);
  Status status = Status::Ok();
  for (int id = 1; id <= n && status.ok(); ++id) {
    if (has_rows[id - 1]) status = dir.stage("robot_" + std::to_string(id) + ".csv", write_csv_string(rows[id - 1]));
  }
  // coordination.csv and the final coordination errors, over the edges whose two members wrote their rows.
  CsvTable coordination;
  Json edges = Json::array();
  std::size_t common = 0;
  int first = -1;
  for (int i = 0; i < n; ++i) {
    if (!has_rows[i]) continue;
    common = first < 0 ? rows[i].rows() : std::min(common, rows[i].rows());
    if (first < 0) first = i;
  }
  if (first >= 0 && rows[first].column("t")) {
    const std::vector<double>& t = *rows[first].column("t");
    coordination.add_column("t", std::vector<double>(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(common)));
  }
  for (const auto& [a, b] : f.edges) {
    const std::string name = std::to_string(a + 1) + "-" + std::to_string(b + 1);
    Json e;
    e["edge"] = name;
    if (has_rows[a] && has_rows[b] && rows[a].column("s") && rows[b].column("s") && rows[a].column("d") &&
        rows[b].column("d")) {
      std::vector<double> ds(common), dd(common);
      for (std::size_t k = 0; k < common; ++k) {
        ds[k] = (*rows[a].column("s"))[k] - (*rows[b].column("s"))[k];
        dd[k] = (*rows[a].column("d"))[k] - (*rows[b].column("d"))[k];
      }
      e["final_error"] = common > 0 ? number(ds.back() - dd.back()) : Json();
      coordination.add_column("s_" + std::to_string(a + 1) + "-s_" + std::to_string(b + 1), std::move(ds));
      coordination.add_column("d_" + std::to_string(a + 1) + "-d_" + std::to_string(b + 1), std::move(dd));
    } else {
      e["final_error"] = Json();  // a member wrote no rows (it failed)
    }
    edges.push_back(e);
  }
  if (status.ok()) status = dir.stage("coordination.csv", write_csv_string(coordination));
  Json j;
  j["scenario"] = o.scenario;
  j["status"] = code == 0 ? "ok" : ended.interrupt_signal != 0 ? "interrupted" : "failed";
  j["exit_code"] = code;
  j["message"] = ended.message();
  j["coordination"] = edges;
  j["members"] = members;
  j["values_used"] = {{"robots", n},
                      {"edges", f.edges.size()},
                      {"duration_s", number(f.duration_s)},
                      {"time_scale", number(o.run.time_scale)},
                      {"injected_delay_s", number(o.run.delay_s)},
                      {"injected_loss", number(o.run.loss)},
                      {"lease_s", number(o.run.lease_s)},
                      {"start_at_s", number(start_at)}};
  if (status.ok()) status = dir.stage("summary.json", summary::dump(j));
  if (status.ok()) status = dir.commit();
  if (!status.ok()) return fail(err, status);

  std::ostringstream os;
  os << "launch fleet: " << o.scenario << ": " << n << " members, K = " << o.run.time_scale << "\n";
  for (const Json& m : members) {
    os << "  " << (m.contains("process") ? m["process"].get<std::string>() : "member " + m["id"].dump()) << "\n";
  }
  os << "launch fleet: wrote " << o.out_dir << "/{robot_1.." << n
     << ".csv, coordination.csv, summary.json, members/}\n";
  out << os.str();
  if (code != 0) {
    err << "launch fleet: "
        << (ended.interrupt_signal != 0 ? "interrupted by signal " + std::to_string(ended.interrupt_signal)
                                        : ended.message())
        << "\n";
    return code;
  }
  return exit_code(Status::Ok());
#endif
}

}  // namespace huygens
