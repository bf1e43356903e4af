// `huygens plan --refine` end to end: the refined trajectory passes `huygens check`, is faster than the warm start
// (written beside it), the same inputs give byte-identical files, a failed refinement writes the warm start and
// exits 4 with one line, and bad refine flags exit 2 with nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/scenario.hpp"
#include "run_huygens.hpp"
#include "support/random_maps.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

class PlanRefineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = std::make_unique<testing::TempDir>("test_plan_refine"); }
  static void TearDownTestSuite() { dir_.reset(); }
  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string out(const std::string& name) { return dir_->file(name); }
  static nlohmann::json summary(const std::string& name) {
    return nlohmann::json::parse(dir_->read(name + "/summary.json"));
  }
  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> PlanRefineTest::dir_;

TEST_F(PlanRefineTest, RefinedTrajectoryPassesTheCheckerAndIsFaster) {
  const RunResult r = run("plan " + example("default.yaml") + " -o " + out("default") + " --refine --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const RunResult check = run("check " + out("default") + "/trajectory.csv --scenario " + example("default.yaml"));
  EXPECT_EQ(check.exit_code, 0) << check.out;
  const RunResult check_warm = run("check " + out("default") + "/warm_start.csv --scenario " + example("default.yaml"));
  EXPECT_EQ(check_warm.exit_code, 0) << check_warm.out;
  const nlohmann::json s = summary("default");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["outcome"], "planned");
  const nlohmann::json& refine = s["refine"];
  EXPECT_EQ(refine["status"], "ok");
  EXPECT_EQ(refine["termination"], "improved");
  EXPECT_EQ(refine["hit_deadline"], false);
  EXPECT_EQ(refine["intervals"], 100);
  EXPECT_LT(refine["duration_s"].get<double>(), refine["warm_start_duration_s"].get<double>());
  EXPECT_GT(refine["time_gained_s"].get<double>(), 0.0);
  EXPECT_EQ(s["duration_s"].get<double>(), refine["duration_s"].get<double>());
  EXPECT_NE(dir_->read("default/trajectory.csv"), dir_->read("default/warm_start.csv"));
}

TEST_F(PlanRefineTest, RouteScenarioIsRefinedClearOfItsMap) {
  const std::string scenario = example("map_narrow.yaml");
  const RunResult r = run("plan " + scenario + " -o " + out("narrow") + " --refine --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const RunResult check = run("check " + out("narrow") + "/trajectory.csv --scenario " + scenario);
  EXPECT_EQ(check.exit_code, 0) << check.out;
  const nlohmann::json s = summary("narrow");
  const nlohmann::json& refine = s["refine"];
  ASSERT_EQ(refine["status"], "ok") << refine.dump();
  EXPECT_GT(refine["clearance_constraints"].get<int>(), 0);
  const double required = s["route"]["required_distance_m"].get<double>();
  EXPECT_TRUE(refine["clearance"]["ok"].get<bool>());
  EXPECT_GE(refine["clearance"]["certified_lower_m"].get<double>(), required);
  EXPECT_LT(refine["duration_s"].get<double>(), refine["warm_start_duration_s"].get<double>());
  // Every row of the written file keeps the footprint + clearance, by the independent distance of the route tests.
  const ScenarioResult loaded = load_scenario_file(scenario);
  ASSERT_TRUE(loaded.status.ok() && loaded.scenario.route);
  CsvTable table;
  Trajectory trajectory;
  ASSERT_TRUE(read_csv(out("narrow") + "/trajectory.csv", &table).ok());
  ASSERT_TRUE(trajectory_from_csv(table, &trajectory, "trajectory.csv").ok());
  for (const TrajectorySample& row : trajectory.samples) {
    ASSERT_GE(testing::independent_clearance(loaded.scenario.route->map, {row.x_m, row.y_m}), required)
        << "t " << row.t_s;
  }
}

TEST_F(PlanRefineTest, SameInputsGiveByteIdenticalFiles) {
  for (const char* name : {"same_a", "same_b"}) {
    const RunResult r =
        run("plan " + example("default.yaml") + " -o " + out(name) + " --refine --no-plot --refine-intervals 60");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(dir_->read("same_a/trajectory.csv"), dir_->read("same_b/trajectory.csv"));
  nlohmann::json a = summary("same_a"), b = summary("same_b");
  a["refine"].erase("solve_time_s");  // wall-clock time, the one value that may differ
  b["refine"].erase("solve_time_s");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST_F(PlanRefineTest, FailedRefinementWritesTheWarmStartAndExitsFour) {
  // An iteration budget cannot be set from the command line; a wall-clock budget this small has expired before
  // Ipopt starts (or stops it at its first iteration).
  const RunResult r =
      run("plan " + example("default.yaml") + " -o " + out("budget") + " --refine --no-plot --refine-time-budget 1e-9");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("deadline"), std::string::npos) << r.err;
  EXPECT_EQ(dir_->read("budget/trajectory.csv"), dir_->read("budget/warm_start.csv"));
  const nlohmann::json s = summary("budget");
  EXPECT_EQ(s["status"], "not_converged");
  EXPECT_EQ(s["outcome"], "planned_refine_fell_back");
  EXPECT_EQ(s["refine"]["status"], "not_converged");
  EXPECT_EQ(s["refine"]["termination"], "deadline");
  EXPECT_EQ(s["refine"]["hit_deadline"], true);
  EXPECT_FALSE(s["refine"]["reason"].get<std::string>().empty());
  EXPECT_EQ(s["refine"]["duration_s"].get<double>(), s["refine"]["warm_start_duration_s"].get<double>());
  const RunResult check = run("check " + out("budget") + "/trajectory.csv --scenario " + example("default.yaml"));
  EXPECT_EQ(check.exit_code, 0) << check.out;
}

TEST_F(PlanRefineTest, TimeOptimalWarmStartIsKept) {
  // A 0.1 m line under v_max = a_max = 0.2: the warm start is the bang-bang triangle, switching at t = T/2. With an
  // even N the transcription holds it exactly (no gain: exit 0); with N = 11 the switch falls inside an interval and
  // the transcription's optimum is slower (exit 4). Both write the warm start.
  const std::string scenario = dir_->write("line.yaml",
                                           "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.8, alpha_max: 0.8}\n"
                                           "path:\n  - line: {length: 0.1}\n");
  const RunResult even = run("plan " + scenario + " -o " + out("line10") + " --refine --no-plot --refine-intervals 10");
  EXPECT_EQ(even.exit_code, 0) << even.out << even.err;
  EXPECT_EQ(summary("line10")["refine"]["status"], "no_gain");
  EXPECT_EQ(summary("line10")["refine"]["termination"], "no_gain");
  EXPECT_EQ(summary("line10")["status"], "ok");
  EXPECT_EQ(summary("line10")["outcome"], "planned");
  EXPECT_EQ(dir_->read("line10/trajectory.csv"), dir_->read("line10/warm_start.csv"));
  const RunResult odd = run("plan " + scenario + " -o " + out("line11") + " --refine --no-plot --refine-intervals 11");
  EXPECT_EQ(odd.exit_code, 4) << odd.out << odd.err;
  EXPECT_NE(odd.err.find("slower than the warm start"), std::string::npos) << odd.err;
  EXPECT_EQ(summary("line11")["refine"]["termination"], "rejected");
  EXPECT_EQ(summary("line11")["outcome"], "planned_refine_fell_back");
  EXPECT_GT(summary("line11")["refine"]["refined_duration_s"].get<double>(),
            summary("line11")["refine"]["warm_start_duration_s"].get<double>());
  EXPECT_EQ(dir_->read("line11/trajectory.csv"), dir_->read("line11/warm_start.csv"));
}

TEST_F(PlanRefineTest, BadRefineFlagsExitTwoAndWriteNothing) {
  const std::string scenario = example("default.yaml") + " --refine";
  for (const std::string& args :
       {scenario + " --refine-intervals 1", scenario + " --refine-hessian newton", scenario + " --refine-time-budget 0",
        scenario + " --refine-time-budget -1", scenario + " --v-end 0.1"}) {
    const RunResult r = run("plan " + args + " -o " + out("bad/nested"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out("bad"))) << args;
  }
  // A refinement flag without --refine would be ignored: refused instead.
  for (const char* flag : {"--refine-intervals 50", "--refine-hessian lbfgs", "--refine-time-budget 5"}) {
    const RunResult r = run("plan " + example("default.yaml") + " " + flag + " -o " + out("bad/nested"));
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.err;
    EXPECT_NE(r.err.find("requires --refine"), std::string::npos) << flag << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << flag << ": " << r.err;
    EXPECT_FALSE(fs::exists(out("bad"))) << flag;
  }
}

}  // namespace
}  // namespace huygens
