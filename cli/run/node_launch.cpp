// `huygens launch track` (node_launch.hpp).
#include "huygens/config.hpp"
#if HUYGENS_HAS_DDS
#include "run/node_launch.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "huygens/cli/exit_codes.hpp"
#include "run/node_commands.hpp"
#include "run/process_group.hpp"
#include "run/track_run.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCommand = "launch track";

/// This executable, as the kernel knows it (so that the nodes are the same build).
Status own_executable(std::string* path) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return Status::BadInput(std::string(kCommand) + ": cannot find this executable: " + ec.message());
  *path = exe.string();
  return Status::Ok();
}

/// A fresh scratch directory for the nodes' files, in the system's temporary folder.
Status make_scratch(std::string* dir) {
  std::string templ = (fs::temp_directory_path() / "huygens-launch-XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr)
    return Status::BadInput(std::string(kCommand) + ": cannot create a scratch directory in " +
                            fs::temp_directory_path().string());
  *dir = templ;
  return Status::Ok();
}

/// The arguments both nodes take: the scenario, the namespace, the domain id, the time scale.
std::vector<std::string> node_args(const std::string& exe, const std::string& kind, const LaunchTrackOptions& o,
                                   int domain_id) {
  std::vector<std::string> args = {exe,           "node",    kind,          o.scenario,
                                   "--namespace", o.node.ns, "--domain-id", std::to_string(domain_id)};
  if (o.node.time_scale) {
    std::ostringstream k;
    k.precision(17);
    k << *o.node.time_scale;
    args.insert(args.end(), {"--time-scale", k.str()});
  }
  return args;
}

/// The last line of the file at `path` that is not empty ("" when none): a node's one-line error.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

/// Stages `from` (when it exists) as `name` in `dir`.
Status stage_copy(OutputDir& dir, const std::string& from, const std::string& name) {
  std::ifstream in(from, std::ios::binary);
  if (!in) return Status::Ok();
  std::ostringstream text;
  text << in.rdbuf();
  return dir.stage(name, text.str());
}

}  // namespace

int run_launch_track(const LaunchTrackOptions& o, std::ostream& out, std::ostream& err) {
  if (Status s = check_node_flags(kCommand, o.node); !s.ok()) return report_failure(err, s);
  if (!(std::isfinite(o.wait_for_robot_s) && o.wait_for_robot_s > 0.0))
    return report_failure(err, Status::BadInput(std::string(kCommand) + ": --wait-for-robot " +
                                                format_csv_number(o.wait_for_robot_s) + " s must be positive"));
  TrackSetup setup;  // the scenario checked and planned once here, so that a bad one fails before any process
  if (Status s = prepare_tracking(kCommand, o.scenario, {}, "", &setup); !s.ok()) return report_failure(err, s);
  int domain_id = 0;
  if (Status s = node_domain_id(kCommand, o.node, &domain_id); !s.ok()) return report_failure(err, s);
  std::string exe, scratch;
  if (Status s = own_executable(&exe); !s.ok()) return report_failure(err, s);
  if (Status s = make_scratch(&scratch); !s.ok()) return report_failure(err, s);

  ProcessGroup group;
  std::vector<std::string> robot = node_args(exe, "robot", o, domain_id);
  robot.insert(robot.end(), {"-o", scratch + "/robot"});
  std::vector<std::string> track = node_args(exe, "track", o, domain_id);
  std::ostringstream wait;
  wait.precision(17);
  wait << o.wait_for_robot_s;
  track.insert(track.end(), {"-o", scratch + "/track", "--wait-for-robot", wait.str()});
  Status started = group.start({"robot", robot, scratch + "/robot.log", false});
  if (started.ok()) started = group.start({"track", track, scratch + "/track.log", true});
  if (started.ok()) {
    const std::vector<pid_t> pids = group.running_pids();
    out << kCommand << ": robot pid " << pids[0] << ", track pid " << pids[1] << " on domain " << domain_id << ", "
        << o.node.ns << (o.node.time_scale ? ", time scale " + format_csv_number(*o.node.time_scale) : "") << "\n"
        << std::flush;
  }
  ProcessGroupOptions wait_options;
  const SimulationOptions& sim = setup.scenario.tracking.simulation;
  wait_options.deadline_s = (setup.reference_duration() + sim.settle_time_s) / o.node.scale() + o.wait_for_robot_s +
                            2.0 * kDiscoveryWait_s + kLaunchMargin_s;
  wait_options.grace_s = o.grace_s;
  const ProcessGroupResult result = group.wait(wait_options);  // also when a start failed: reaps what started

  OutputDir dir(o.out_dir);
  Status status = started;
  for (const auto& [from, name] :
       std::vector<std::pair<std::string, std::string>>{{"/track/tracking.csv", "tracking.csv"},
                                                        {"/track/summary.json", "summary.json"},
                                                        {"/robot/robot.csv", "robot.csv"},
                                                        {"/robot.log", "logs/robot.log"},
                                                        {"/track.log", "logs/track.log"}}) {
    if (status.ok()) status = stage_copy(dir, scratch + from, name);
  }
  if (status.ok()) status = dir.commit();
  const ChildOutcome* failed = result.first_failure();
  const std::string failed_line = failed ? last_line(scratch + "/" + failed->name + ".log") : "";
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  if (!status.ok()) return report_failure(err, status);
  for (const ChildOutcome& c : result.children) out << kCommand << ": " << c.describe() << "\n";
  if (const int code = result.exit_code(); code != 0) {
    err << kCommand << ": " << result.message() << (failed_line.empty() ? "" : ": " + failed_line) << " (logs in "
        << o.out_dir << "/logs/)\n";
    return code;
  }
  out << kCommand << ": wrote " << o.out_dir << "/{tracking.csv, summary.json, robot.csv, logs/}\n";
  return exit_code(ExitCode::kOk);
}

Command add_launch_track_command(CLI::App& launch) {
  auto o = std::make_shared<LaunchTrackOptions>();
  CLI::App* sub = launch.add_subcommand(
      "track",
      "The robot node and the track node on one domain; their files and logs into OUTDIR; stops both when the run "
      "ends or on Ctrl-C; exits non-zero when one failed");
  sub->add_option("scenario", o->scenario, "scenario YAML (docs/scenario.md)")->required();
  sub->add_option("-o,--out", o->out_dir, "output directory, created when the files are written")->required();
  add_node_flags(sub, &o->node);
  sub->add_option("--wait-for-robot", o->wait_for_robot_s, "the track node's --wait-for-robot [s]")
      ->capture_default_str();
  return {sub, [o] { return run_launch_track(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
#endif  // HUYGENS_HAS_DDS
