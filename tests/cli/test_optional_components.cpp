// The optional components (docs/architecture.md, "Optional components"): built without one, the CLI refuses what
// needs it with one line and exit 2, writing nothing, and the rest still works. Each test runs in the configuration it
// is about (HUYGENS_WITH_OMPL=OFF, HUYGENS_WITH_IPOPT=OFF, HUYGENS_WITH_PLOTS=OFF: huygens/config.hpp) and is
// skipped in the others, where the component's own tests (test_plan_route, test_plan_refine, ...) run instead.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "huygens/cli/commands.hpp"
#include "huygens/config.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

TEST(OptionalComponents, WithoutOmplARouteScenarioIsOneLineExitTwoAndNothingWritten) {
  if (HUYGENS_HAS_OMPL) GTEST_SKIP() << "built with OMPL: test_plan_route plans the maps";
  const testing::TempDir dir("test_optional_ompl");
  for (const std::string command : {"plan", "track"}) {
    const RunResult r =
        testing::run_huygens(dir, command + " " + example("map_circles.yaml") + " -o " + dir.file(command));
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_EQ(r.err, "`huygens " + command + "`: route planning not built (HUYGENS_WITH_OMPL=OFF)\n");
    EXPECT_FALSE(fs::exists(dir.file(command)));
  }
  // A scenario with a path needs no route search.
  const RunResult path = testing::run_huygens(dir, "plan " + example("default.yaml") + " -o " + dir.file("path"));
  EXPECT_EQ(path.exit_code, 0) << path.err;
  EXPECT_TRUE(fs::exists(dir.file("path/trajectory.csv")));
}

TEST(OptionalComponents, WithoutIpoptRefinementIsOneLineExitTwoAndNothingWritten) {
  if (HUYGENS_HAS_IPOPT) GTEST_SKIP() << "built with Ipopt: test_plan_refine refines";
  const testing::TempDir dir("test_optional_ipopt");
  const RunResult r =
      testing::run_huygens(dir, "plan " + example("default.yaml") + " -o " + dir.file("out") + " --refine");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "`huygens plan`: refinement not built (HUYGENS_WITH_IPOPT=OFF)\n");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(OptionalComponents, WithoutPlotsCommandsWriteTheirFilesButNoFigure) {
  if (HUYGENS_HAS_PLOTS) GTEST_SKIP() << "built with PLplot: test_plan and test_track check the figures";
  EXPECT_FALSE(PlanCommandOptions{}.plot);
  EXPECT_FALSE(TrackingCommandOptions{}.plot);
  const testing::TempDir dir("test_optional_plots");
  const RunResult r = testing::run_huygens(dir, "plan " + example("default.yaml") + " -o " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("out/trajectory.csv")));
  EXPECT_TRUE(fs::exists(dir.file("out/summary.json")));
  EXPECT_FALSE(fs::exists(dir.file("out/plan.png")));
  EXPECT_FALSE(fs::exists(dir.file("out/plan.svg")));
  EXPECT_EQ(r.out.find("plan.png"), std::string::npos) << r.out;  // the summary names only the files written
}

}  // namespace
}  // namespace huygens
