// Seeds for fuzz_trajectory_csv that no file in the tree holds: `huygens plan`'s trajectory.csv for each scenario
// given (those with a `path`), planned and sampled as cmd_plan.cpp does, cut to its first rows so that a seed stays
// small (a prefix of a trajectory within limits is one too). Usage: fuzz_seed_trajectories OUT_DIR SCENARIO.yaml...
// (scripts/fuzz runs it).
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "huygens/scenario/scenario.hpp"

namespace {

constexpr double kSeedDt_s = 0.25;     ///< row spacing of the seeds [s]
constexpr std::size_t kSeedRows = 50;  ///< rows kept

/// The first kSeedRows rows of `full`.
huygens::Trajectory prefix_of(const huygens::Trajectory& full) {
  huygens::Trajectory cut = full;
  if (cut.samples.size() > kSeedRows) cut.samples.resize(kSeedRows);
  return cut;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_seed_trajectories OUT_DIR SCENARIO.yaml...\n");
    return 2;
  }
  int written = 0;
  for (int i = 2; i < argc; ++i) {
    const huygens::ScenarioResult loaded = huygens::load_scenario_file(argv[i]);
    if (!loaded.status.ok() || loaded.scenario.path.segments.empty()) continue;
    const huygens::BuildPathResult built = huygens::build_path(loaded.scenario.path, loaded.scenario.limits);
    if (!built.status.ok()) continue;
    const huygens::ProfileResult profile = huygens::compute_speed_profile(built.path, loaded.scenario.limits);
    if (!profile.status.ok()) continue;
    const huygens::Trajectory full = huygens::sample_trajectory(built.path, profile, {kSeedDt_s});
    const std::string name = std::string(argv[1]) + "/planned_" + std::to_string(written++) + ".csv";
    std::ofstream(name) << huygens::write_csv_string(huygens::trajectory_to_csv(prefix_of(full)));
  }
  std::printf("fuzz_seed_trajectories: %d trajectories\n", written);
  return 0;
}
