// `huygens excite`: an excitation torque sequence to play on a real robot (multisine with zero crossings on both
// wheels plus slow ramps, or random steps; estimation/synthetic_log.hpp), written atomically as t,tau_left,tau_right.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "commands/excitation_flags.hpp"
#include "huygens/cli/exit_codes.hpp"
#include "huygens/cli/output.hpp"

namespace huygens {

int run_excite(const ExciteCommandOptions& options, std::ostream& out, std::ostream& err) {
  ExcitationOptions excitation;
  Status status = excitation_options(options.excitation, "excite", &excitation);
  const Excitation e = status.ok() ? make_excitation(excitation) : Excitation{};
  if (status.ok()) status = write_file_atomic(options.out_csv, write_csv_string(excitation_to_csv(e)));
  if (!status.ok()) {
    err << status.message << "\n";
    return exit_code(status);
  }
  // With -o - the CSV is on standard output: the summary goes to stderr, so that the output stays a CSV.
  std::ostream& said = options.out_csv == kStdoutPath ? err : out;
  said << "excite: " << to_string(excitation.kind) << ", " << e.t_s.size() << " rows over " << excitation.duration_s
       << " s at " << excitation.rate_hz << " Hz, seed " << excitation.seed << "; wrote " << options.out_csv << "\n";
  return 0;
}

Command add_excite_command(CLI::App& app) {
  auto o = std::make_shared<ExciteCommandOptions>();
  CLI::App* sub = app.add_subcommand("excite",
                                     "Write an excitation torque sequence t,tau_left,tau_right to play on a "
                                     "robot for identification");
  sub->add_option("-o,--out", o->out_csv, "output CSV file ('-': standard output)")->required();
  add_excitation_flags(sub, &o->excitation);
  return {sub, [o] { return run_excite(*o, std::cout, std::cerr); }};
}

}  // namespace huygens
