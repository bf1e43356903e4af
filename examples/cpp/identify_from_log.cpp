// Reads a shipped wheel log (data/sync_wheels_multisine.csv: the synchronization paper's wheel robot, 4096 counts
// per revolution, data/README.md) and identifies the wheels model from it (estimation/identify.hpp).
// Usage: identify_from_log [LOG.csv]. Exit 0: the fit converged; 2: the log cannot be read; 4: no convergence.
#include <cstdio>
#include <string>

#include "huygens/estimation/identify.hpp"
#include "huygens/estimation/wheel_log.hpp"

#ifndef HUYGENS_EXAMPLE_LOG
#define HUYGENS_EXAMPLE_LOG "data/sync_wheels_multisine.csv"
#endif

int main(int argc, char** argv) {
  using namespace huygens;
  const std::string path = argc > 1 ? argv[1] : HUYGENS_EXAMPLE_LOG;
  WheelLogReadOptions read;
  read.counts_per_rev = 4096;  // the log's encoder resolution: q = 2 pi / 4096 rad
  WheelLog log;
  if (const Status s = read_wheel_log(path, read, &log); !s.ok()) {
    std::printf("identify_from_log: %s\n", s.message.c_str());
    return 2;
  }

  IdentifyOptions options;
  options.model = DynamicsModel::kWheels;
  const IdentifyReport report = identify(log, options);
  std::printf("identify_from_log: %s: %zu rows, %s after %d iterations\n", path.c_str(), log.size(),
              to_string(report.solver.termination), report.solver.iterations);
  for (const ParameterEstimate& p : report.parameters)
    std::printf("  %-16s %10.6f +- %.6f %s%s\n", p.key.c_str(), p.value, p.std, p.unit.c_str(),
                p.identifiable ? "" : " (not identifiable)");
  if (!report.status.ok() || !report.solver.converged()) {
    std::printf("identify_from_log: %s\n", report.status.message.c_str());
    return 4;
  }
  return 0;
}
