// `huygens identify FILE.json` (issue 10): a SysId log writes robot.yaml (model: voltage) that simulate-log drives,
// report.json with the held-out tests and the reference, and the figure; bad files and flags exit 2 with one line
// and write nothing. The real logs are read from ../shared/data/real and the test skips when they are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "huygens/scenario/scenario.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;

const std::string kReal = std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/real/";
const std::string kReference = std::string(HUYGENS_SOURCE_DIR) + "/docs/data/sysid_reference/";

TEST(IdentifySysIdCli, BadFilesAndFlagsExitTwoWithOneLine) {
  testing::TempDir dir("test_identify_sysid_bad");
  const std::string bad =
      dir.write("bad.json", "{\"sysid\": true, \"test\": \"Drivetrain\", \"unitsPerRotation\": 0.5}");
  RunResult r = testing::run_huygens(dir, "identify " + bad + " -o " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(bad + ": test 'slow-forward' is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("out")));
  const std::string wheels = std::string(HUYGENS_SOURCE_DIR) + "/data/sync_wheels.robot.yaml";
  const auto rejects = [&](const std::string& args, const std::string& message) {
    const RunResult bad_run = testing::run_huygens(dir, "identify " + args + " -o " + dir.file("out"));
    EXPECT_EQ(bad_run.exit_code, 2) << args;
    EXPECT_NE(bad_run.err.find(message), std::string::npos) << args << ": " << bad_run.err;
  };
  rejects(bad + " --reference " + wheels, "--reference needs robot.dynamics with model: voltage");
  for (const char* model : {"unicycle", "wheels"})  // wheels is the CSV default, not silently dropped here
    rejects(bad + " --model " + model, "a SysId log identifies the voltage model");
  rejects(bad + " --input-delay -0.01", "--input-delay -0.01 s must be in [0, 1)");
  rejects("log.csv --robot " + wheels + " --input-delay 0.05", "--input-delay is for SysId .json logs only");
  rejects(bad + " --skip-onset 1", "--skip-onset 1 s must be in [0, 1)");
  rejects("log.csv --robot " + wheels + " --skip-onset 0.1", "--skip-onset is for SysId .json logs only");
  rejects("log.csv", "--robot ROBOT.yaml is required for a CSV log");
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(IdentifySysIdCli, VoltageModelRoundTripOnACsvLog) {
  // simulate-log of a voltage robot (SysId's 7028 gains; inputs in V) -> identify --model voltage: every gain
  // within 2 % (the sgn() smoothing of 20 mm/s biases them by about 1 %: docs/real_logs.md).
  testing::TempDir dir("test_identify_voltage_csv");
  const std::string robot = kReference + "frc7028-195249.robot.yaml";
  RunResult r = testing::run_huygens(
      dir, "simulate-log " + robot + " --amplitude 6 --duration 30 --torque-noise 0.05 -o " + dir.file("v.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = testing::run_huygens(dir, "identify " + dir.file("v.csv") + " --robot " + robot +
                                    " --model voltage --counts-per-rev 4096 --no-plot -o " + dir.file("id"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(dir.read("id/report.json"));
  const std::pair<const char*, double> truth[] = {{"kA", 0.29679}, {"kV", 2.4834}, {"kS", 0.70888}};
  for (const char* side : {"_left", "_right"})
    for (const auto& [key, value] : truth) {
      const nlohmann::json& p = j["parameters"][std::string(key) + side];
      EXPECT_NEAR(p["estimate"].get<double>(), value, 0.02 * value) << key << side;
      EXPECT_TRUE(p["identifiable"].get<bool>()) << key << side;
    }
}

TEST(IdentifySysIdCli, RealLinearLogWritesAVoltageRobotTheSimulatorDrives) {
  const std::string log = kReal + "frc8744-2023-tank/sysid_data20231029-134230.json";
  if (!fs::exists(log)) GTEST_SKIP() << "real SysId logs not found at " << log << " (../shared/data/real is absent)";
  testing::TempDir dir("test_identify_sysid");
  const std::string out = dir.file("id");
  const RunResult r = testing::run_huygens(
      dir, "identify " + log + " --reference " + kReference + "frc8744-134230.robot.yaml -o " + out +
               " --time-budget 600");  // the fit, not the default budget: under ASan and load it took 32 s
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* name : {"robot.yaml", "report.json", "identify.png", "identify.svg"})
    EXPECT_TRUE(fs::exists(out + "/" + name)) << name;
  const nlohmann::json j = nlohmann::json::parse(dir.read("id/report.json"));
  EXPECT_EQ(j["model"], "voltage");
  EXPECT_EQ(j["held_out_tests"].size(), 4u);
  EXPECT_TRUE(j["held_out_tests"][2].contains("nrmse_position_reference"));
  EXPECT_DOUBLE_EQ(j["reference"]["parameters"]["kV_left"].get<double>(), 2.2496);
  // SysId's own regression re-run on the file (sysid_pipeline.hpp): on this log it does not give back the published
  // kA 0.346, but 0.2733 (docs/real_logs.md item 6); kS 0.1207, kV 2.2540.
  EXPECT_NEAR(j["sysid_pipeline"]["kA_Vs2pm"].get<double>(), 0.2733, 1e-4);
  EXPECT_NEAR(j["sysid_pipeline"]["kV_Vspm"].get<double>(), 2.2540, 1e-4);
  EXPECT_NE(r.out.find("identify: SysId's pipeline on this log (both sides): kS 0.12"), std::string::npos) << r.out;
  const RobotFileResult robot = load_robot_file(out + "/robot.yaml");
  ASSERT_TRUE(robot.status.ok()) << robot.status.message;
  ASSERT_EQ(model_of(*robot.robot.dynamics), DynamicsModel::kVoltage);
  EXPECT_EQ(std::get<VoltageDynamics>(*robot.robot.dynamics).left.kV_Vspm,
            j["parameters"]["kV_left"]["estimate"].get<double>());
  EXPECT_NEAR(robot.robot.wheel_radius_m, 0.4787 / (2 * M_PI), 1e-12);  // from unitsPerRotation
  const RunResult sim = testing::run_huygens(
      dir, "simulate-log " + out + "/robot.yaml --duration 2 --amplitude 6 -o " + dir.file("sim.csv"));
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
}

}  // namespace
}  // namespace huygens
