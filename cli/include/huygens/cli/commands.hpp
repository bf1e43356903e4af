#pragma once
// The subcommands of `huygens`. Each lives in its own cli/src/cmd_NAME.cpp with two functions:
//   run_NAME(options, out, err) -> exit code: the command itself, callable from tests without a process;
//   add_NAME_command(app)       -> Command:   declares the subcommand and its flags on the CLI11 app.
// main.cpp lists the add_*_command functions and runs the one the user chose. A later subcommand
// (plan, track, compare, tune, identify, fleet, simulate-log, excite) adds one pair here and one line there.
// Exit codes (DESIGN.md): 0 ok, 1 violation, 2 bad input, 3 no solution, 4 not converged.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace huygens {

/// A declared subcommand: `app` is set once CLI11 parsed it; `run` then does the work and returns the exit code.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// `huygens check FILE.csv (--scenario S.yaml | --v-max X --a-max X --omega-max X --alpha-max X)`.
struct CheckCommandOptions {
  std::string trajectory_csv;        ///< trajectory or tracking file, columns matched by name
  std::string scenario;              ///< optional scenario file supplying the limits
  std::optional<double> v_max_mps;   ///< flags override the scenario's limits of the same name
  std::optional<double> a_max_mps2;
  std::optional<double> omega_max_radps;
  std::optional<double> alpha_max_radps2;
};

/// Prints the worst value of each quantity against its limit with its time, then "OK" or one
/// "VIOLATION: ..." line per failed condition to `out`; errors (one line) to `err`.
/// Returns 0 when within limits, 1 on a violation, 2 on bad input.
int run_check(const CheckCommandOptions& options, std::ostream& out, std::ostream& err);
Command add_check_command(CLI::App& app);

}  // namespace huygens
