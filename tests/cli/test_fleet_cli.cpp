// `huygens fleet` end to end: the bundled examples run as they are and write every file with its columns; the
// adaptive example recovers theta = 4; a delay beyond the threshold exits 4 with its files written and the summary
// saying "diverged" and no RMS over the window it never reached (null, not 0); bad input exits 2 with one line and
// writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "huygens/model/csv.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(FleetCli, AdaptiveExampleWritesEveryFileAndRecoversTheta) {
  testing::TempDir dir("fleet_adaptive");
  const std::string out = dir.file("out");
  const RunResult r = testing::run_huygens(dir, "fleet " + example("fleet_adaptive.yaml") + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"robot_1.csv", "robot_2.csv", "robot_3.csv", "coordination.csv", "summary.json", "fleet.png", "fleet.svg"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  CsvTable robot;
  ASSERT_TRUE(read_csv(out + "/robot_2.csv", &robot).ok());
  for (const char* c : {"t",     "x",         "y",       "theta", "x_ref", "y_ref",     "theta_ref",
                        "e_x",   "e_y",       "e_theta", "v",     "omega", "tau_left",  "tau_right",
                        "v_cmd", "omega_cmd", "s",       "s_dot", "xi",    "theta_hat", "v_L_hat"}) {
    EXPECT_NE(robot.column(c), nullptr) << c;
  }
  EXPECT_NEAR(robot.column("theta_hat")->back(), 4.0, 1e-3);
  EXPECT_EQ(robot.column("theta_hat")->front(), 0.0);
  CsvTable coordination;
  ASSERT_TRUE(read_csv(out + "/coordination.csv", &coordination).ok());
  EXPECT_NE(coordination.column("s_1-s_2"), nullptr);
  EXPECT_NE(coordination.column("d_2-d_3"), nullptr);
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["diverged"], false);
  EXPECT_EQ(s["robots"].size(), 3u);
  EXPECT_NEAR(s["robots"][2]["final_theta_hat"].get<double>(), 4.0, 1e-3);
  EXPECT_LE(s["robots"][2]["max_abs_tau_Nm"].get<double>(), s["values_used"]["torque_limit_Nm"].get<double>());
}

TEST(FleetCli, EveryExampleRuns) {
  testing::TempDir dir("fleet_examples");
  for (const char* e :
       {"fleet_sinusoid_inline.yaml", "fleet_circles_reconfigure.yaml", "fleet_noise_friction.yaml", "fleet_delay.yaml",
        "fleet_composite.yaml", "fleet_circles_reconfigure_extra_d5.yaml", "fleet_noise_friction_extra_tanh20.yaml"}) {
    const RunResult r =
        testing::run_huygens(dir, std::string("fleet ") + example(e) + " -o " + dir.file(e) + " --no-plot");
    EXPECT_EQ(r.exit_code, 0) << e << ": " << r.err;
    EXPECT_EQ(read_json(dir.file(e) + "/summary.json")["status"], "ok") << e;
  }
}

TEST(FleetCli, DelayBeyondThresholdExits4WithFiles) {
  testing::TempDir dir("fleet_delay");
  const std::string out = dir.file("out");
  const RunResult r =
      testing::run_huygens(dir, "fleet " + example("fleet_delay.yaml") + " -o " + out + " --delay 0.8 --no-plot");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_EQ(s["values_used"]["delay_s"], 0.8);
  // It diverged (at 16.2 s) before the metrics window [metrics_from = 60 s, end] began: no RMS, not a perfect 0.
  ASSERT_LT(s["end_time_s"].get<double>(), s["metrics_from_s"].get<double>());
  for (const nlohmann::json& robot : s["robots"]) {
    EXPECT_TRUE(robot["rms_position_error_m"].is_null()) << robot;
    EXPECT_TRUE(robot["rms_heading_error_rad"].is_null()) << robot;
    EXPECT_TRUE(robot["final_position_error_m"].is_number()) << robot;
  }
  for (const nlohmann::json& edge : s["coordination"]) {
    EXPECT_TRUE(edge["rms_error"].is_null()) << edge;
    EXPECT_TRUE(edge["max_abs_error"].is_null()) << edge;
    EXPECT_TRUE(edge["final_error"].is_number()) << edge;
  }
  // stdout says so in words, not "nan".
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RMS none (no sample in its window) (from 60 s)"), std::string::npos) << r.out;
}

TEST(FleetCli, BadInputExits2AndWritesNothing) {
  testing::TempDir dir("fleet_bad");
  const std::string scenario = dir.file("disconnected.yaml");
  std::ofstream(scenario) << "limits: {v_max: 4, a_max: 2, omega_max: 2, alpha_max: 4}\n"
                             "fleet:\n"
                             "  robots:\n"
                             "    - {path: {line: {}}}\n"
                             "    - {path: {line: {y0: 5}}}\n"
                             "  graph: []\n";
  const std::string out = dir.file("out");
  RunResult r = testing::run_huygens(dir, "fleet " + scenario + " -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("not connected"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = testing::run_huygens(dir, "fleet " + example("default.yaml") + " -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no fleet: block"), std::string::npos) << r.err;
  r = testing::run_huygens(dir, "fleet " + example("fleet_delay.yaml") + " -o " + out + " --delay -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--delay"), std::string::npos) << r.err;
  r = testing::run_huygens(dir, "fleet " + example("fleet_delay.yaml") + " -o " + out + " --duration 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace huygens
