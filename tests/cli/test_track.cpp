// `huygens track` and `huygens compare` end to end on the bundled default scenario: every controller's
// tracking.csv, read back as a user would, passes the checker; the summary has its keys and zero clipped
// commands; compare writes one row per controller; bad input exits 2 and writes nothing; a run that
// diverges exits 4 and says so in its files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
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

constexpr const char* kColumns[] = {
    "t",     "x",     "y",         "theta", "v",         "omega",    "a",        "alpha",    // true state
    "x_ref", "y_ref", "theta_ref", "v_ref", "omega_ref", "e_x",      "e_y",      "e_theta",  // target, errors
    "x_est", "y_est", "theta_est", "v_cmd", "omega_cmd", "phi_left", "phi_right"};           // estimate, command

/// Tracks the default scenario with each controller, and compares them, when a test first asks (CTest runs
/// each test in its own process: a test pays only for the runs it reads).
class TrackTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = std::make_unique<testing::TempDir>("test_track"); }
  static void TearDownTestSuite() { dir_.reset(); }

  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string out(const std::string& name) { return dir_->file(name); }

  /// OUTDIR of `huygens track default.yaml --controller NAME` (plots for linear only: they cost most).
  static std::string tracked(const std::string& name) {
    const std::string plot = name == "linear" ? "" : " --no-plot";
    return once(name, "track " + example("default.yaml") + " --controller " + name + plot);
  }
  /// OUTDIR of `huygens compare default.yaml`.
  static std::string compared() { return once("compare", "compare " + example("default.yaml")); }

  /// Contents of the file at `path` ("" when it cannot be read).
  static std::string text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  /// examples/default.yaml with its tracking block replaced by `tracking` (YAML text from "tracking:").
  static std::string default_with_tracking(const std::string& tracking) {
    const std::string yaml = text(example("default.yaml"));
    return yaml.substr(0, yaml.find("\ntracking:") + 1) + tracking;
  }
  static nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(text(dir + "/summary.json")); }
  static CsvTable table(const std::string& dir) {
    CsvTable t;
    EXPECT_TRUE(read_csv(dir + "/tracking.csv", &t).ok()) << dir;
    return t;
  }

  /// Runs `huygens ARGS -o OUT(name)` the first time `name` is asked for; expects exit 0 and silence.
  static std::string once(const std::string& name, const std::string& args) {
    if (!fs::exists(out(name))) {
      const RunResult r = run(args + " -o " + out(name));
      EXPECT_EQ(r.exit_code, 0) << args << ": " << r.out << r.err;
      EXPECT_TRUE(r.err.empty()) << r.err;  // no PLplot chatter, no warnings
    }
    return out(name);
  }

  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> TrackTest::dir_;

TEST_F(TrackTest, TrackingFilesPassTheChecker) {
  const ScenarioResult scenario = load_scenario_file(example("default.yaml"));
  ASSERT_TRUE(scenario.status.ok());
  for (const std::string& name : kTrackingControllers) {
    const std::string dir = tracked(name);
    Trajectory truth;
    TrajectoryCsvColumns present;
    ASSERT_TRUE(trajectory_from_csv(table(dir), &truth, name, &present).ok()) << name;
    EXPECT_TRUE(present.has_wheels && !present.has_s && !present.has_kappa) << name;
    CheckOptions options;  // consistency on; no s or kappa columns to check
    options.check_arc_length = false;
    options.check_curvature = false;
    const CheckReport report = check_trajectory(truth, scenario.scenario.limits, options);
    EXPECT_TRUE(report.ok) << name << "\n" << format_check_report(report, scenario.scenario.limits);
    const RunResult r = run("check " + dir + "/tracking.csv --scenario " + example("default.yaml"));
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.out << r.err;
  }
}

TEST_F(TrackTest, TrackingCsvHasEveryColumnByName) {
  for (const std::string& name : kTrackingControllers) {
    const CsvTable t = table(tracked(name));
    for (const char* column : kColumns) EXPECT_GE(t.column_index(column), 0) << name << ": no column " << column;
    EXPECT_EQ(t.rows(), summary(tracked(name))["rows"].get<std::size_t>()) << name;
    const std::vector<double>& time = *t.column("t");
    EXPECT_NEAR(time[1] - time[0], 0.02, 1e-15);  // the scenario's sample time
  }
}

TEST_F(TrackTest, SummaryHasItsKeysAndNoClippedCommand) {
  for (const std::string& name : kTrackingControllers) {
    const nlohmann::json s = summary(tracked(name));
    EXPECT_EQ(s["status"], "ok") << name;
    EXPECT_EQ(s["controller"], name);
    EXPECT_EQ(s["clipped_commands"].get<int>(), 0) << name;
    for (const char* key : {"rms_lateral_error_m", "max_lateral_error_m", "max_heading_error_rad", "settling_time_s",
                            "completion_time_s", "final_distance_m", "reference_duration_s"}) {
      EXPECT_TRUE(s[key].is_number()) << name << ": " << key;  // every run settles and completes on default.yaml
    }
    for (const char* key : {"e_x_m", "e_y_m", "e_theta_rad"}) EXPECT_TRUE(s["final_errors"][key].is_number()) << key;
    const nlohmann::json& used = s["used"];
    for (const char* key :
         {"scenario", "limits", "reference_limits", "sample_time_s", "encoder", "start_offset", "gains"}) {
      EXPECT_TRUE(used.contains(key)) << name << ": used." << key;
    }
    EXPECT_FALSE(used["gains"].empty()) << name;
    EXPECT_EQ(used["start_offset"]["y_m"].get<double>(), 0.05);
    EXPECT_EQ(used["reference_limits"]["v_max_mps"].get<double>(), 0.1);  // half of limits
    EXPECT_LE(s["max_lateral_error_m"].get<double>(), 0.06) << name;      // the 5 cm start offset, caught up
  }
}

// One reference (issue 17): a kinematic controller follows reference.time_law (the synchronization paper's circle,
// s(t) comes to rest at 1.905 m after 20.006 s) through the same MotionReference, with the example's exact encoders.
TEST_F(TrackTest, KinematicControllersFollowTheTimeLaw) {
  const std::string dir = out("circle_linear");
  const RunResult r =
      run("track " + example("synchronization_circle.yaml") + " --controller linear --no-plot -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = summary(dir);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["reference_duration_s"].get<double>(), 2.0 * 0.3571 / (3.0 * 0.0119), 1e-6);
  EXPECT_EQ(s["used"]["encoder"]["counts_per_rev"].get<int>(), 0);
  EXPECT_LT(s["max_lateral_error_m"].get<double>(), 1e-3);  // it starts on the reference
  const CsvTable t = table(dir);
  const std::vector<double>& v_ref = *t.column("v_ref");
  double peak = 0.0;
  for (double v : v_ref) peak = std::max(peak, v);
  const double c2 = 0.014284, c3 = -0.000476;      // the example's s(t) = c2 t^2 + c3 t^3
  EXPECT_NEAR(peak, c2 * c2 / (-3.0 * c3), 1e-6);  // max s'(t): the time law's speed, not a profile's v_max
  EXPECT_GT(s["completion_time_s"].get<double>(), 20.0);
}

TEST_F(TrackTest, TrackWritesItsPlots) {
  EXPECT_EQ(text(tracked("linear") + "/tracking.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(text(tracked("linear") + "/tracking.svg").rfind("<?xml", 0), 0u);
  EXPECT_FALSE(fs::exists(tracked("bang_bang") + "/tracking.png"));  // --no-plot
}

TEST_F(TrackTest, FlagsOverrideTheScenarioAndAreRecorded) {
  const std::string dir = out("flags");
  const RunResult r =
      run("track " + example("default.yaml") + " --no-plot --sample-time 0.05 --counts-per-rev 1024 -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = summary(dir);
  EXPECT_EQ(s["used"]["sample_time_s"].get<double>(), 0.05);
  EXPECT_EQ(s["used"]["encoder"]["counts_per_rev"].get<int>(), 1024);
  EXPECT_EQ(s["controller"], "linear");  // the scenario's
  EXPECT_NEAR((*table(dir).column("t"))[1], 0.05, 1e-15);
}

TEST_F(TrackTest, CompareWritesOneRowPerController) {
  const std::string dir = compared();
  const std::string md = text(dir + "/comparison.md");
  int rows = 0;
  for (const std::string& name : kTrackingControllers) {
    EXPECT_NE(md.find(std::string("| ") + name + " | ok |"), std::string::npos) << md;
    ++rows;
    EXPECT_TRUE(fs::exists(dir + "/" + name + "/tracking.csv")) << name;
    EXPECT_EQ(summary(dir + "/" + name)["status"], "ok") << name;
  }
  EXPECT_EQ(rows, 3);
  std::istringstream lines(md);
  int table_lines = 0;
  for (std::string line; std::getline(lines, line);) table_lines += line.rfind('|', 0) == 0 ? 1 : 0;
  EXPECT_EQ(table_lines, 2 + rows);  // header, alignment row, one row per controller
  const std::string csv = text(dir + "/comparison.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "controller,status,rms_lateral_m,max_lateral_m,max_heading_rad,settling_time_s,completion_time_s,"
            "final_lateral_m,final_distance_m,clipped_commands");
  EXPECT_EQ(testing::line_count(csv), 1 + rows);
  EXPECT_EQ(text(dir + "/comparison.png").substr(0, 4), "\x89PNG");
  EXPECT_TRUE(fs::exists(dir + "/comparison.svg"));
}

TEST_F(TrackTest, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string scenario = example("default.yaml");
  const std::string zero_sample_time =
      dir_->write("zero_ts.yaml", default_with_tracking("tracking: {sample_time: 0}\n"));
  for (const std::string& args :
       {"track " + scenario + " --controller foo", "track " + scenario + " --sample-time -1",
        "track " + scenario + " --counts-per-rev -1", "track " + scenario + " --counts-per-rev 2.5",
        "track " + zero_sample_time, "compare " + zero_sample_time, "compare " + scenario + " --sample-time 0",
        "track " + out("missing.yaml")}) {
    const RunResult r = run(args + " -o " + out("bad/nested"));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out("bad"))) << args;
  }
  const RunResult r = run("track " + scenario + " --controller pure_persuit -o " + out("bad"));
  EXPECT_NE(r.err.find("did you mean 'pure_pursuit'"), std::string::npos) << r.err;
  // A run too long to simulate names what makes it long: here the settling time, not the sample time.
  const std::string settle = dir_->write("settle.yaml", default_with_tracking("tracking: {settle_time: 1e9}\n"));
  const RunResult s = run("track " + settle + " -o " + out("bad"));
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_EQ(s.err.rfind("track: tracking.settle_time 1e+09 s (after a reference of ", 0), 0u) << s.err;
  EXPECT_NE(s.err.find("gives more than 1e+06 samples at the sample time 0.02 s"), std::string::npos) << s.err;
}

TEST_F(TrackTest, ADivergingRunExitsFourAndSaysSoInItsFiles) {
  // 2 m off the reference: beyond the simulator's 1 m divergence distance from the first sample on.
  const std::string far = dir_->write("far.yaml", default_with_tracking("tracking: {start_offset: {y: 2}}\n"));
  const RunResult r = run("track " + far + " --no-plot -o " + out("diverged"));
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  const nlohmann::json s = summary(out("diverged"));
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_NE(s["message"].get<std::string>().find("diverged at t = "), std::string::npos) << s["message"];
  EXPECT_TRUE(s["completion_time_s"].is_null());
  EXPECT_GE(table(out("diverged")).rows(), 1u);

  const RunResult c = run("compare " + far + " --no-plot -o " + out("diverged_compare"));
  EXPECT_EQ(c.exit_code, 0) << c.err;  // a diverging controller is a row, not a failure
  EXPECT_NE(text(out("diverged_compare") + "/comparison.md").find("| bang_bang | diverged |"), std::string::npos);
}

}  // namespace
}  // namespace huygens
