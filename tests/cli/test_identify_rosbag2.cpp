// `huygens identify BAG_DIR` (issue 20): a rosbag2 JointState bag written by `simulate-log --bag` identifies to the
// parameters of the CSV of the same run; a bag's effort defaults to foh, which the input-shift check flags on these
// held torques; the bag flags, --input-hold and the refusals (exit 2 before fitting, exit 4 after, no robot.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;

constexpr double kSameParameters = 1e-6;  // relative: the bag's stamps are the CSV's times rounded to 1 ns

std::string data(const std::string& name) { return std::string(HUYGENS_SOURCE_DIR) + "/data/" + name; }

class IdentifyBagCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>("test_identify_rosbag2");
    const RunResult r = run("simulate-log " + data("sync_wheels.robot.yaml") + " --duration 20 --seed 7 -o " +
                            file("w.csv") + " --bag " + file("w.bag"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string file(const std::string& name) { return dir_->file(name); }
  static nlohmann::json report(const std::string& out) {
    return nlohmann::json::parse(dir_->read(out + "/report.json"));
  }
  static RunResult identify(const std::string& log, const std::string& out, const std::string& flags = "") {
    return run("identify " + log + " --robot " + data("sync_wheels.robot.yaml") + " --no-plot -o " + file(out) + flags);
  }
  static std::unique_ptr<testing::TempDir> dir_;
};

std::unique_ptr<testing::TempDir> IdentifyBagCli::dir_;

TEST_F(IdentifyBagCli, ABagIdentifiesToTheParametersOfTheCsvOfTheSameRun) {
  ASSERT_TRUE(fs::exists(file("w.bag") + "/metadata.yaml"));
  const RunResult csv = identify(file("w.csv"), "csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const RunResult bag = identify(file("w.bag"), "bag",
                                 " --input-hold zoh --left-joint left_wheel_joint "
                                 "--right-joint right_wheel_joint");
  ASSERT_EQ(bag.exit_code, 0) << bag.err;
  const nlohmann::json c = report("csv"), b = report("bag");
  EXPECT_EQ(c["used"]["input_hold"], "zoh");  // tau_* columns: held torques
  EXPECT_EQ(b["used"]["input_hold"], "zoh");
  EXPECT_EQ(b["used"]["joint_states"], "/joint_states");
  EXPECT_EQ(b["used"]["time_source"], "header_stamp");
  EXPECT_EQ(b["log"]["rows"], c["log"]["rows"]);
  for (const auto& [key, p] : c["parameters"].items()) {
    const double v = p["estimate"].get<double>();
    EXPECT_NEAR(b["parameters"][key]["estimate"].get<double>(), v, kSameParameters * std::abs(v)) << key;
  }
  EXPECT_TRUE(fs::exists(file("bag/robot.yaml")));
}

TEST_F(IdentifyBagCli, ABagsEffortDefaultsToFohAndTheHeldTorquesAreFlagged) {
  const RunResult r = identify(file("w.bag"), "bag_default", " --receive-time");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = report("bag_default");
  EXPECT_EQ(j["used"]["input_hold"], "foh");
  EXPECT_EQ(j["used"]["time_source"], "receive_time");
  EXPECT_TRUE(j["checks"]["inter_sample_mismatch"].get<bool>());
  EXPECT_NEAR(j["checks"]["left"]["input_shift_samples"].get<double>(), 0.5, 0.15);
  EXPECT_NE(r.out.find("try --input-hold zoh"), std::string::npos) << r.out;
}

TEST_F(IdentifyBagCli, BadBagFlagsExitTwoWithOneLine) {
  for (const std::string& flags : {std::string(" --left-joint nope --right-joint right_wheel_joint"),
                                   std::string(" --left-joint left_wheel_joint"), std::string(" --joint-states /x"),
                                   std::string(" --input-hold cubic")}) {
    SCOPED_TRACE(flags);
    const RunResult r = identify(file("w.bag"), "bad", flags);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(file("bad")));
  }
  const RunResult sysid = identify(file("x.json"), "bad", " --input-hold foh");  // checked before reading
  EXPECT_EQ(sysid.exit_code, 2);
  EXPECT_NE(sysid.err.find("SysId"), std::string::npos) << sysid.err;
}

TEST_F(IdentifyBagCli, TheEncoderResolutionIsDetectedWhenNotGiven) {
  // w.csv: phi_* columns of a 4096-count encoder; the robot file has no robot.encoder.
  const RunResult found = identify(file("w.csv"), "csv_found");
  ASSERT_EQ(found.exit_code, 0) << found.err;
  EXPECT_NE(found.out.find("encoder 4096 counts/rev detected in the angles"), std::string::npos) << found.out;
  const nlohmann::json j = report("csv_found");
  ASSERT_TRUE(j["used"].contains("angle_lattice"));
  EXPECT_TRUE(j["used"]["angle_lattice"]["found"].get<bool>());
  EXPECT_EQ(j["used"]["angle_lattice"]["counts_per_rev"].get<double>(), 4096.0);
  EXPECT_DOUBLE_EQ(j["used"]["angle_resolution_rad"].get<double>(), 2.0 * M_PI / 4096.0);
  const RunResult given = identify(file("w.csv"), "csv_given", " --counts-per-rev 4096");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_FALSE(report("csv_given")["used"].contains("angle_lattice"));  // given: not searched
  EXPECT_EQ(given.out.find("detected"), std::string::npos) << given.out;
}

TEST_F(IdentifyBagCli, RefusalsWriteNoRobotFile) {
  // A robot that never moves: refused before fitting, exit 2, nothing written.
  std::ostringstream still;
  still << "t,phi_left,phi_right,tau_left,tau_right\n";
  for (int k = 0; k < 400; ++k) still << k * 0.01 << ",0.5,0.25,0,0\n";
  const RunResult r = identify(dir_->write("still.csv", still.str()), "still");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does not excite"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("still")));
  // The right encoder wired backwards: refused after the equation-error fit, exit 4, report.json only.
  std::istringstream in(dir_->read("w.csv"));
  std::ostringstream flipped;
  std::string line;
  std::getline(in, line);
  flipped << line << "\n";
  const std::size_t col = std::count(line.begin(), line.begin() + line.find("phi_right"), ',');
  while (std::getline(in, line)) {
    std::size_t begin = 0;
    for (std::size_t c = 0; c < col; ++c) begin = line.find(',', begin) + 1;
    const bool negative = line[begin] == '-';
    flipped << line.substr(0, begin) << (negative ? "" : "-") << line.substr(begin + (negative ? 1 : 0)) << "\n";
  }
  const RunResult back = identify(dir_->write("flipped.csv", flipped.str()), "flipped");
  EXPECT_EQ(back.exit_code, 4) << back.err;
  EXPECT_NE(back.err.find("opposite signs"), std::string::npos) << back.err;
  EXPECT_FALSE(fs::exists(file("flipped/robot.yaml")));
  EXPECT_EQ(report("flipped")["checks"]["refusal"], "sign_inverted");
}

}  // namespace
}  // namespace huygens
