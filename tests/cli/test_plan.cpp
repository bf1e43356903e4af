// `huygens plan` end to end: the files it writes, read back as a user would, pass the checker; the
// summary parses and reports the reference optimum; bad input exits 2 and leaves nothing behind.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/scenario/scenario.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

/// (10 + pi/2) / 0.2 + 3: three rest-to-rest runs under v_max = a_max = 0.2 (issue 3, reference case).
constexpr double kReferenceStopDuration = 60.853981634;

/// Plans both bundled scenarios once for the whole suite.
class PlanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>("test_plan");
    for (const char* name : {"default", "reference_stop"}) {
      const RunResult r = run(std::string("plan ") + example(std::string(name) + ".yaml") + " -o " + out(name));
      ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
      ASSERT_TRUE(r.err.empty()) << r.err;  // no PLplot chatter, no warnings
    }
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string out(const std::string& name) { return dir_->file(name); }

  static Trajectory read_trajectory(const std::string& name) {
    CsvTable table;
    Trajectory trajectory;
    const std::string path = out(name) + "/trajectory.csv";
    EXPECT_TRUE(read_csv(path, &table).ok());
    EXPECT_TRUE(trajectory_from_csv(table, &trajectory, path).ok());
    return trajectory;
  }
  static nlohmann::json read_summary(const std::string& name) {
    return nlohmann::json::parse(dir_->read(std::string(name) + "/summary.json"));
  }

  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> PlanTest::dir_;

TEST_F(PlanTest, WritesExactlyItsFourFiles) {
  for (const char* name : {"default", "reference_stop"}) {
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(out(name))) {
      ++entries;
      EXPECT_GT(fs::file_size(e.path()), 0u) << e.path();
    }
    EXPECT_EQ(entries, 4u) << name;  // trajectory.csv, summary.json, plan.png, plan.svg; no temporaries
  }
}

TEST_F(PlanTest, TrajectoryReadBackPassesTheChecker) {
  for (const char* name : {"default", "reference_stop"}) {
    const ScenarioResult scenario = load_scenario_file(example(std::string(name) + ".yaml"));
    ASSERT_TRUE(scenario.status.ok());
    CheckOptions options;
    options.check_consistency = true;
    const CheckReport report = check_trajectory(read_trajectory(name), scenario.scenario.limits, options);
    EXPECT_TRUE(report.ok) << name << "\n" << format_check_report(report, scenario.scenario.limits);
    const RunResult r =
        run("check " + out(name) + "/trajectory.csv --scenario " + example(std::string(name) + ".yaml"));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  }
}

TEST_F(PlanTest, SummaryParsesAndMatchesTheRows) {
  for (const char* name : {"default", "reference_stop"}) {
    const nlohmann::json summary = read_summary(name);
    const Trajectory trajectory = read_trajectory(name);
    ASSERT_FALSE(trajectory.empty());
    EXPECT_EQ(summary["status"], "ok");
    EXPECT_EQ(summary["outcome"], "planned");
    EXPECT_EQ(summary["rows"].get<std::size_t>(), trajectory.samples.size());
    EXPECT_DOUBLE_EQ(trajectory.samples.back().t_s, summary["duration_s"].get<double>());
    for (const char* q : {"v", "a", "omega", "alpha"}) {
      const nlohmann::json& peak = summary["peaks"][q];
      EXPECT_LE(peak["peak"].get<double>(), peak["limit"].get<double>() * (1.0 + 1e-9)) << name << " " << q;
      EXPECT_TRUE(peak["t_s"].is_number() && peak["s_m"].is_number()) << name << " " << q;
    }
  }
  EXPECT_EQ(read_summary("default")["transitions"].size(), 4u);
  EXPECT_EQ(read_summary("default")["used"]["transitions"], "clothoid");
}

TEST_F(PlanTest, ReferenceStopIsTheOptimumWithRowsAtTheSwitches) {
  const nlohmann::json summary = read_summary("reference_stop");
  EXPECT_NEAR(summary["duration_s"].get<double>(), kReferenceStopDuration, 1e-9);
  EXPECT_TRUE(summary["transitions"].empty());
  const Trajectory trajectory = read_trajectory("reference_stop");
  for (double t : {1.0, 25.0}) {  // end of the first acceleration, start of the first braking
    const auto near = [t](const TrajectorySample& s) { return std::abs(s.t_s - t) <= 1e-12; };
    EXPECT_TRUE(std::any_of(trajectory.samples.begin(), trajectory.samples.end(), near)) << "no row at t = " << t;
  }
}

TEST_F(PlanTest, PlotsArePngAndSvg) {
  for (const char* name : {"default", "reference_stop"}) {
    const std::string png = dir_->read(std::string(name) + "/plan.png");
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    const std::string svg = dir_->read(std::string(name) + "/plan.svg");
    EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0) << svg.substr(0, 40);
  }
}

TEST_F(PlanTest, FlagsOverrideTheScenarioAndAreRecorded) {
  const RunResult r = run("plan " + example("default.yaml") + " -o " + out("flags") +
                          " --no-plot --dt 0.05 --transitions stop --v-max 0.1 --v-end 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out("flags") + "/plan.png"));
  const nlohmann::json used = read_summary("flags")["used"];
  EXPECT_EQ(used["transitions"], "stop");
  EXPECT_EQ(used["dt_s"].get<double>(), 0.05);
  EXPECT_EQ(used["limits"]["v_max_mps"].get<double>(), 0.1);
  EXPECT_EQ(used["v_end_mps"].get<double>(), 0.05);
  EXPECT_NEAR(read_trajectory("flags").samples.back().v_mps, 0.05, 1e-12);
}

TEST_F(PlanTest, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string scenario = example("default.yaml");
  for (const std::string& args : {scenario + " --dt 0", scenario + " --dt -1", scenario + " --transitions foo",
                                  scenario + " --v-max 0", out("missing.yaml")}) {
    const RunResult r = run("plan " + args + " -o " + out("bad/nested"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out("bad"))) << args;
  }
}

TEST_F(PlanTest, UnreachableEndSpeedExitsThreeAndWritesNothing) {
  const RunResult r = run("plan " + example("reference_stop.yaml") + " --v-end 1 -o " + out("infeasible"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(out("infeasible")));
}

}  // namespace
}  // namespace huygens
