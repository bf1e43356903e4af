// The `huygens` executable end to end: exit codes (0 ok, 1 violation, 2 bad input) and one-line errors.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace {

using huygens::testing::RunResult;

class CliTest : public ::testing::Test {
 protected:
  /// Runs `huygens ARGS` with stdout and stderr captured.
  RunResult huygens(const std::string& args) const { return huygens::testing::run_huygens(dir_, args); }
  /// A straight run at constant speed v [m/s] over 1 s, 11 rows.
  std::string straight_csv(const std::string& name, double v) const {
    std::ostringstream csv;
    csv << "t,x,y,theta,v,omega,a,alpha\n";
    for (int i = 0; i <= 10; ++i) csv << 0.1 * i << "," << v * 0.1 * i << ",0,0," << v << ",0,0,0\n";
    return dir_.write(name, csv.str());
  }

  huygens::testing::TempDir dir_{"test_cli"};
};

constexpr const char* kLimitFlags = " --v-max 0.2 --a-max 0.2 --omega-max 0.7 --alpha-max 0.7";

int lines(const std::string& text) { return huygens::testing::line_count(text); }

TEST_F(CliTest, VersionExitsZero) {
  const RunResult r = huygens("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("huygens"), std::string::npos);
}

TEST_F(CliTest, CheckWithinLimitsExitsZero) {
  const RunResult r = huygens("check " + straight_csv("ok.csv", 0.1) + kLimitFlags);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliTest, CheckViolationExitsOne) {
  const RunResult r = huygens("check " + straight_csv("fast.csv", 0.3) + kLimitFlags);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
}

TEST_F(CliTest, FlagOverridesScenarioLimit) {
  const std::string scenario = std::string(HUYGENS_SOURCE_DIR) + "/examples/default.yaml";  // v_max 0.2
  EXPECT_EQ(huygens("check " + straight_csv("fast.csv", 0.3) + " --scenario " + scenario).exit_code, 1);
  EXPECT_EQ(huygens("check " + straight_csv("fast.csv", 0.3) + " --scenario " + scenario + " --v-max 0.4").exit_code,
            0);
}

TEST_F(CliTest, BadScenarioExitsTwoWithOneLine) {
  const std::string scenario = dir_.write("bad.yaml",
                                          "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n"
                                          "path:\n  - arc: {radius: -0.5, angle: 1}\n");
  const RunResult r = huygens("check " + straight_csv("ok.csv", 0.1) + " --scenario " + scenario);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("radius -0.5 m must be positive"), std::string::npos) << r.err;
}

TEST_F(CliTest, UnknownFlagExitsTwoWithOneLine) {
  const RunResult r = huygens("check " + straight_csv("ok.csv", 0.1) + kLimitFlags + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST_F(CliTest, NonNumericFlagExitsTwo) {
  const RunResult r =
      huygens("check " + straight_csv("ok.csv", 0.1) + " --v-max fast --a-max 1 --omega-max 1 --alpha-max 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST_F(CliTest, MissingLimitFlagsExitTwo) {
  const RunResult r = huygens("check " + straight_csv("ok.csv", 0.1) + " --v-max 0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--alpha-max"), std::string::npos) << r.err;
}

TEST_F(CliTest, MissingTrajectoryFileExitsTwo) {
  const RunResult r = huygens("check " + dir_.file("none.csv") + kLimitFlags);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("none.csv"), std::string::npos) << r.err;
}

TEST_F(CliTest, UnknownCommandExitsTwo) {
  const RunResult r = huygens("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

}  // namespace
