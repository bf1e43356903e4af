// `huygens identify --time-budget S`: one wall-clock deadline from the command's start through reading, the
// equation-error guess, the fit and the covariance (docs/cli.md). On a large log generated here (600 s at 100 Hz,
// 60,001 rows: about 0.5 s to read, 0.2 s of equation error and 9 s to identify in full on this machine), a budget
// that expires while reading exits 4 with one line and writes nothing; one that expires after the equation-error
// guess exits 4 with report.json saying "deadline" and what it holds, and no robot.yaml. No timed assertions: the
// second budget is three times the read and the guess measured in this process just before (the whole run takes
// about 13 times them), and each assertion holds wherever the budget expires after the guess.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "huygens/estimation/identify.hpp"
#include "huygens/scenario/scenario.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;

const std::string kRobot = std::string(HUYGENS_SOURCE_DIR) + "/data/sync_wheels.robot.yaml";

class IdentifyDeadlineCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>("test_identify_deadline");
    const RunResult r = testing::run_huygens(*dir_, "simulate-log " + kRobot + " --duration 600 -o " + log());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string log() { return dir_->file("large.csv"); }
  /// Seconds this process takes to read the log and compute the equation-error guess (what precedes the fit).
  static double read_and_guess_s() {
    const auto start = std::chrono::steady_clock::now();
    WheelLog wheels;
    EXPECT_TRUE(read_wheel_log(log(), {}, &wheels).ok());
    const RobotFileResult robot = load_robot_file(kRobot);
    IdentifyOptions o;
    o.geometry = robot.robot;
    o.output_error = false;
    EXPECT_TRUE(huygens::identify(wheels, o).status.ok());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  static RunResult identify(double budget_s, const std::string& out) {
    return testing::run_huygens(*dir_, "identify " + log() + " --robot " + kRobot + " --no-plot --time-budget " +
                                           std::to_string(budget_s) + " -o " + dir_->file(out));
  }
  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> IdentifyDeadlineCli::dir_;

TEST_F(IdentifyDeadlineCli, ABudgetSpentWhileReadingExitsFourAndWritesNothing) {
  const RunResult r = identify(0.001, "read");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("large.csv: the deadline expired after reading"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 60001 rows"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_->file("read")));
}

TEST_F(IdentifyDeadlineCli, ABudgetSpentAfterTheReadExitsFourWithTheReportOfWhatWasReached) {
  const double budget_s = 3.0 * read_and_guess_s();
  const RunResult r = identify(budget_s, "fit");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("identify: the deadline expired"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(report.json written, no robot.yaml)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_->file("fit/robot.yaml")));
  const nlohmann::json j = nlohmann::json::parse(dir_->read("fit/report.json"));
  EXPECT_EQ(j["status"], "not_converged");
  EXPECT_EQ(j["solver"]["outcome"], "deadline");
  EXPECT_EQ(j["solver"]["hit_deadline"], true);
  EXPECT_NE(j["solver"]["termination"], "CONVERGENCE");  // the fit itself was stopped (or never started)
  EXPECT_EQ(j["solver"]["converged"], false);
  EXPECT_EQ(j["solver"]["covariance_computed"], false);
  EXPECT_EQ(j["held_out"]["rows"], 0);
  EXPECT_TRUE(j["held_out"]["nrmse_speed_left"].is_null());
  EXPECT_NEAR(j["used"]["time_budget_s"].get<double>(), budget_s, 1e-6);  // as std::to_string wrote it
  EXPECT_EQ(j["log"]["rows"], 60001);
  for (const char* key : {"H_left", "viscous_left", "coulomb_left", "H_right", "viscous_right", "coulomb_right"}) {
    ASSERT_TRUE(j["parameters"].contains(key)) << key;  // the guess or the last iterate, without std
    EXPECT_TRUE(j["parameters"][key]["estimate"].is_number()) << key;
    EXPECT_TRUE(j["parameters"][key]["std"].is_null()) << key;
  }
}

}  // namespace
}  // namespace huygens
