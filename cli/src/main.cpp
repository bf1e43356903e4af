// huygens: the command-line program. Parsing only: each subcommand is declared and run by its
// cmd_*.cpp (see huygens/cli/commands.hpp). Any command-line error is one line on stderr and exit 2.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "huygens/cli/commands.hpp"
#include "huygens/cli/identify_commands.hpp"
#include "huygens/cli/number_flags.hpp"
#include "huygens/cli/output.hpp"

namespace {

constexpr int kExitBadInput = 2;  // docs/design.md: bad file, flag or value

/// CLI11's message on one line.
std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message;
}

/// The subcommand names, for the message on an unknown one (CLI11 would only say one is required).
std::string command_names(const std::vector<huygens::Command>& commands) {
  std::string names;
  for (const huygens::Command& c : commands) names += (names.empty() ? "" : ", ") + c.app->get_name();
  return names;
}

bool is_command(const std::vector<huygens::Command>& commands, const std::string& word) {
  const auto named = [&](const huygens::Command& c) { return c.app->check_name(word); };
  return std::any_of(commands.begin(), commands.end(), named);
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
/// LeakSanitizer (scripts/test --sanitize): fontconfig's font cache and libltdl's driver handles, loaded
/// by PLplot's cairo drivers, live until exit by design; they are not leaks of huygens.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\nleak:libltdl.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }  // stderr stays one line
#endif

int main(int argc, char** argv) {
  huygens::install_output_cleanup_on_signals();  // Ctrl-C / SIGTERM: no temporary or empty output folder left
  CLI::App app{"huygens: plan, check and track time-optimal trajectories of differential-drive robots"};
  app.set_version_flag("--version", std::string("huygens ") + HUYGENS_VERSION);
  app.require_subcommand(1);

  const std::vector<huygens::Command> commands = {
      huygens::add_check_command(app),   huygens::add_plan_command(app),     huygens::add_track_command(app),
      huygens::add_compare_command(app), huygens::add_tune_command(app),     huygens::add_simulate_log_command(app),
      huygens::add_excite_command(app),  huygens::add_identify_command(app), huygens::add_fleet_command(app),
      huygens::add_node_command(app),    huygens::add_launch_command(app),
  };
  huygens::require_decimal_numbers(&app);  // --seed -1, --dt 0x10: errors, not 2^64 - 1 and 16

  if (argc > 1 && argv[1][0] != '-' && !is_command(commands, argv[1])) {
    std::cerr << "huygens: unknown command '" << argv[1] << "'; commands: " << command_names(commands) << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "huygens: " << one_line(e.what()) << " (see huygens --help)\n";
    return kExitBadInput;
  }
  for (const huygens::Command& command : commands) {
    if (command.app->parsed()) return command.run();
  }
  return kExitBadInput;  // unreachable: require_subcommand(1)
}
