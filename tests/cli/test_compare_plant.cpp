// `compare` and `track` on the dynamic plant (tracking.plant, issue 18): the plant's line and the drive columns of
// comparison.md, summary.json's plant and servo, and a servo that saturates most of the time reported with exit 4
// (a 3.1 V battery holds 0.97 m/s, the reference cruises at 1 m/s).
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

using testing::example;
using testing::RunResult;

std::string text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ComparePlant, TheWorkedExamplePrintsThePlantAndTheDriveColumns) {
  const testing::TempDir dir("test_compare_plant");
  const RunResult r =
      testing::run_huygens(dir, "compare " + example("frc7028_plant.yaml") + " --no-plot -o " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = text(dir.file("out") + "/comparison.md");
  for (const char* part : {"estimator odometry", "Plant: dynamics, model voltage from", "frc7028_robot.yaml",
                           "input limit 12 V", "servo 1000 Hz", "radius error 0.5 % left, 0.5 % right",
                           "track width error 1 %", "latency 40 ms", "| peak drive [V] | saturated [%] |"})
    EXPECT_NE(md.find(part), std::string::npos) << part << "\n" << md;
  EXPECT_NE(text(dir.file("out") + "/comparison.csv").find(",peak_drive_input,saturated_fraction\n"),
            std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(text(dir.file("out") + "/linear/summary.json"));
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["used"]["estimator"], "odometry");
  EXPECT_EQ(s["used"]["plant"]["model"], "dynamics");
  EXPECT_EQ(s["used"]["plant"]["imperfections"]["latency_s"], 0.04);
  EXPECT_GT(s["servo"]["peak_input"].get<double>(), 0.0);
  EXPECT_LE(s["servo"]["peak_input"].get<double>(), 12.0);
}

// A weak battery: at 3.1 V (0.97 m/s at most, the reference cruises at 1 m/s) the run saturates 87 % of its ticks and
// then diverges, and the divergence says so; at 3.6 V it saturates 41 %: ok under the default 50 %, `saturated` under
// saturated_fraction_max 0.3. Both exit 4 from `track`, and never apply more than the battery.
TEST(ComparePlant, AServoSaturatedMostOfTheTimeIsReportedAndExits4) {
  const testing::TempDir dir("test_compare_plant_weak");
  const auto track = [&](const std::string& volts, const std::string& extra, const std::string& out) {
    std::string robot = text(example("frc7028_robot.yaml"));
    dir.write("weak_robot.yaml", robot.replace(robot.find("voltage_limit: 12"), 17, "voltage_limit: " + volts));
    std::string scenario = text(example("frc7028_plant.yaml"));
    scenario.replace(scenario.find("robot_file: frc7028_robot.yaml"), 30, "robot_file: weak_robot.yaml" + extra);
    const RunResult r =
        testing::run_huygens(dir, "track " + dir.write("weak.yaml", scenario) + " --no-plot -o " + dir.file(out));
    EXPECT_EQ(r.exit_code, 4) << volts << ": " << r.out << r.err;
    const nlohmann::json s = nlohmann::json::parse(text(dir.file(out) + "/summary.json"));
    EXPECT_NE(s["message"].get<std::string>().find("the servo saturated in"), std::string::npos) << s["message"];
    EXPECT_LE(s["servo"]["peak_input"].get<double>(), std::stod(volts));
    return s["status"].get<std::string>();
  };
  EXPECT_EQ(track("3.1", "", "diverged"), "diverged");
  EXPECT_EQ(track("3.6", "\n    saturated_fraction_max: 0.3", "saturated"), "saturated");
}

}  // namespace
}  // namespace huygens
