// `huygens track --controller synchronization` end to end on examples/synchronization_circle.yaml (the paper's
// circle and printed beta law (17), docs/synchronization.md): the documented exit code (1: the torque-level body
// motion exceeds the scenario's limits in the first milliseconds, a finding that is written, not hidden), a diverged
// run exiting 4 as "diverged" with null windows, the extra tracking.csv columns, the summary's synchronization
// figures, and bad inputs exiting 2 with one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/csv.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

class TrackSyncTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = std::make_unique<testing::TempDir>("test_track_sync"); }
  static void TearDownTestSuite() { dir_.reset(); }

  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string out(const std::string& name) { return dir_->file(name); }
  static std::string text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  /// The example with `from` replaced by `to` (which must occur), written as NAME.yaml.
  static std::string variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string yaml = text(example("synchronization_circle.yaml"));
    const std::size_t at = yaml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) yaml.replace(at, from.size(), to);
    return dir_->write(name + ".yaml", yaml);
  }
  /// OUTDIR of the example's run (once per process).
  static const std::string& circle() {
    static const std::string dir = [] {
      const std::string d = out("circle");
      circle_result_ = run("track " + example("synchronization_circle.yaml") + " --controller synchronization -o " + d);
      return d;
    }();
    return dir;
  }

  static std::unique_ptr<testing::TempDir> dir_;
  static RunResult circle_result_;
};
std::unique_ptr<testing::TempDir> TrackSyncTest::dir_;
RunResult TrackSyncTest::circle_result_;

TEST_F(TrackSyncTest, PaperCircleWritesItsFilesAndReportsTheLimitViolation) {
  const std::string dir = circle();
  // The paper's torques (4141 N m at t = 0) accelerate the body far beyond a_max, omega_max, alpha_max for a few
  // milliseconds: exit 1 with the files written, as `track` does for a violation.
  EXPECT_EQ(circle_result_.exit_code, 1) << circle_result_.out << circle_result_.err;
  EXPECT_NE(circle_result_.err.find("exceeds the scenario's limits"), std::string::npos) << circle_result_.err;
  for (const char* file :
       {"tracking.csv", "summary.json", "tracking.png", "tracking.svg", "synchronization.png", "synchronization.svg"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + file)) << file;
  }
  const nlohmann::json s = nlohmann::json::parse(text(dir + "/summary.json"));
  EXPECT_EQ(s["status"], "violation");
  EXPECT_EQ(s["controller"], "synchronization");
  for (const char* key : {"rms_lateral_error_m", "max_lateral_error_m", "max_heading_error_rad", "final_distance_m",
                          "reference_duration_s"}) {
    EXPECT_TRUE(s[key].is_number()) << key;
  }
  EXPECT_NEAR(s["reference_duration_s"].get<double>(), 20.006, 1e-3);
  const nlohmann::json& sync = s["synchronization"];
  EXPECT_NEAR(sync["epsilon0_rad"].get<double>(), 0.0787, 2e-4);
  EXPECT_LT(sync["e_settle_s"].get<double>(), 2.0);
  EXPECT_LT(sync["epsilon_settle_s"].get<double>(), 0.05);  // 0.010 s; beta = 0 gives 0.202 s (mutant)
  EXPECT_LT(sync["max_abs_e_after_2s_rad"].get<double>(), 0.01);
  EXPECT_GT(sync["peak_torque_Nm"].get<double>(), 1000.0);  // not clipped
  EXPECT_EQ(sync["clamped_torques"].get<int>(), 0);
  EXPECT_EQ(sync["coupling"], "curvature");  // auto: the paper's (11) on its circle
  EXPECT_EQ(s["used"]["gains"]["right.beta"].get<double>(), 500.0);
}

TEST_F(TrackSyncTest, DivergedRunExitsFourWithStatusDivergedAndNullWindows) {
  // The example's printed beta law (17) on a counter-clockwise circle diverges (|e| = 100 rad at about 0.07 s); its
  // start transient also exceeds the limits, as the converging run's does. Divergence wins: exit 4, status
  // "diverged", and the figures over windows the run never reached (after 1 s, after 2 s) are null, not 0.
  std::string yaml = text(example("synchronization_circle.yaml"));
  ASSERT_NE(yaml.find("beta_form: extraction"), std::string::npos);
  const std::size_t at = yaml.find("angle: -1.0");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 11, "angle: 1.0");
  const std::string d = out("diverged");
  const RunResult r = run("track " + dir_->write("diverged.yaml", yaml) + " --no-plot -o " + d);
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(": diverged;"), std::string::npos) << r.out;
  const nlohmann::json s = nlohmann::json::parse(text(d + "/summary.json"));
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_NE(s["message"].get<std::string>().find("diverged at t = "), std::string::npos) << s["message"];
  ASSERT_LT(s["simulated_s"].get<double>(), 1.0);
  const nlohmann::json& sync = s["synchronization"];
  for (const char* key :
       {"max_abs_e_after_2s_rad", "max_abs_epsilon_after_1s_rad", "max_velocity_error_after_1s_radps", "e_settle_s"}) {
    EXPECT_TRUE(sync[key].is_null()) << key << " " << sync[key];
  }
  EXPECT_TRUE(sync["max_abs_epsilon_rad"].is_number());  // over the whole run, which has samples
}

TEST_F(TrackSyncTest, TrackingCsvHasTheWheelColumns) {
  CsvTable t;
  ASSERT_TRUE(read_csv(circle() + "/tracking.csv", &t).ok());
  for (const char* column : {"t", "x", "y", "theta", "x_ref", "e_y", "e_theta", "phi_left", "phi_right", "phi_left_ref",
                             "phi_right_ref", "tau_left", "tau_right", "epsilon", "e_left", "e_right"}) {
    EXPECT_GE(t.column_index(column), 0) << column;
  }
  const std::vector<double>& time = *t.column("t");
  EXPECT_NEAR(time[1] - time[0], 0.001, 1e-12);
  EXPECT_NEAR((*t.column("epsilon"))[0], 0.0787, 2e-4);
  EXPECT_NEAR((*t.column("phi_left"))[0] - (*t.column("phi_left_ref"))[0], 0.2, 1e-12);
}

TEST_F(TrackSyncTest, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string args[] = {
      variant("form", "beta_form: extraction", "beta_form: weighted"),
      variant("coupling", "beta_form: extraction", "beta_form: extraction\n      coupling: angel"),
      variant("negative", "k_d: 100", "k_d: -100"),
      variant("decreasing", "[0.0, 0.0, 0.014284, -0.000476]", "[0.0, 0.0, 0.014284, -0.000476]\n    duration: 30"),
      variant("fast_sample", "sample_time: 0.001", "sample_time: 0.01"),
      variant("left_key", "k_p: 1000", "k_p: 1000\n      left: {k_q: 1}"),
  };
  std::string no_dynamics = text(example("synchronization_circle.yaml"));
  const std::size_t from = no_dynamics.find("  dynamics:"), to = no_dynamics.find("\nlimits:");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos);
  no_dynamics.erase(from, to + 1 - from);
  std::vector<std::string> files(std::begin(args), std::end(args));
  files.push_back(dir_->write("no_dynamics.yaml", no_dynamics));
  for (const std::string& file : files) {
    const RunResult r = run("track " + file + " --no-plot -o " + out("bad/nested"));
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << file << ": " << r.err;
    EXPECT_FALSE(fs::exists(out("bad"))) << file;
  }
  // Issue 17: the kinematic controllers follow the time law too (one MotionReference), so compare runs on it.
  const RunResult c = run("compare " + example("synchronization_circle.yaml") + " --no-plot -o " + out("law_compare"));
  EXPECT_EQ(c.exit_code, 0) << c.err;
  const RunResult f = run("track " + example("default.yaml") + " --controller synchronisation -o " + out("bad"));
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("did you mean 'synchronization'"), std::string::npos) << f.err;
}

TEST_F(TrackSyncTest, WithoutATimeLawThePlannedProfileDrivesTheWheels) {
  // No reference.time_law: the time-optimal profile of the path (under the reference limits) drives the wheels.
  std::string yaml = text(example("synchronization_circle.yaml"));
  const std::size_t a = yaml.find("reference:"), b = yaml.find("tracking:");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos);
  yaml.erase(a, b - a);
  const std::string file = dir_->write("planned.yaml", yaml);
  const RunResult r = run("track " + file + " --no-plot -o " + out("planned"));
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;  // 1: the start transient beyond the limits again
  const nlohmann::json s = nlohmann::json::parse(text(out("planned") + "/summary.json"));
  EXPECT_TRUE(s["synchronization"]["time_law"].is_null());
  EXPECT_NEAR(s["synchronization"]["epsilon0_rad"].get<double>(), 0.0787, 2e-4);
}

TEST_F(TrackSyncTest, TurnsInPlaceRunWithTheAngleCoupling) {
  // A planned path with a turn in place and an arc tighter than the half track (|kappa| R = 1.21): coupling auto
  // takes the angle form; the curvature form (11) is refused with exit 2. Our coupling-weighted beta law: the printed
  // one diverges on the counter-clockwise turn.
  std::string yaml = text(example("synchronization_circle.yaml"));
  const std::size_t form = yaml.find("beta_form: extraction");
  ASSERT_NE(form, std::string::npos);
  yaml.replace(form, 21, "beta_form: coupling_weighted");
  const std::size_t a = yaml.find("path:"), b = yaml.find("tracking:");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos);
  yaml.replace(a, b - a,
               "path:\n  - line: {length: 0.3}\n  - turn: {angle_deg: 90}\n  - line: {length: 0.3}\n"
               "  - arc: {radius: 0.12, angle_deg: -90}\n  - line: {length: 0.3}\n");
  const std::string file = dir_->write("turns.yaml", yaml);
  const RunResult r = run("track " + file + " --no-plot -o " + out("turns"));
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;  // 1: the paper's start transient, as above
  const nlohmann::json s = nlohmann::json::parse(text(out("turns") + "/summary.json"));
  EXPECT_EQ(s["synchronization"]["coupling"], "angle");
  EXPECT_LT(s["synchronization"]["max_abs_e_after_2s_rad"].get<double>(), 0.01);
  const std::size_t g = yaml.find("beta_form: coupling_weighted");
  ASSERT_NE(g, std::string::npos);
  yaml.insert(g, "coupling: curvature\n      ");
  const RunResult refused = run("track " + dir_->write("turns_eq11.yaml", yaml) + " --no-plot -o " + out("bad_eq11"));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("coupling 'curvature'"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out("bad_eq11")));
}

}  // namespace
}  // namespace huygens
