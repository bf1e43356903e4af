// `huygens simulate-log`, `excite` and `identify` end to end: a 20 s synthetic log of the synchronization paper's
// wheel robot identified through the CLI recovers the inertias within 2 % and writes robot.yaml, report.json and
// the figure; that robot.yaml drives simulate-log again; the unicycle's redundant b1 is flagged; bad logs exit 2
// with one line naming the row and the column and write nothing; a fit stopped early exits 4 with its report.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "huygens/model/csv.hpp"
#include "huygens/scenario/scenario.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;

constexpr double kInertiaTolerance = 0.02;  // relative, on a 20 s log (the 60 s campaign: docs/identification.md)

std::string data(const std::string& name) { return std::string(HUYGENS_SOURCE_DIR) + "/data/" + name; }

class IdentifyCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = std::make_unique<testing::TempDir>("test_identify"); }
  static void TearDownTestSuite() { dir_.reset(); }

  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string file(const std::string& name) { return dir_->file(name); }

  /// A 20 s log of `robot` (seed 7) the first time it is asked for.
  static std::string log_of(const std::string& robot, const std::string& name) {
    if (!fs::exists(file(name))) {
      const RunResult r = run("simulate-log " + robot + " --duration 20 --seed 7 -o " + file(name));
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
    return file(name);
  }
  static std::string wheels_log() { return log_of(data("sync_wheels.robot.yaml"), "wheels.csv"); }

  /// OUTDIR of `identify LOG --robot ROBOT --model MODEL` the first time it is asked for; expects exit 0.
  static std::string identified(const std::string& log, const std::string& robot, const std::string& model) {
    const std::string out = file("id_" + model);
    if (!fs::exists(out)) {
      const RunResult r = run("identify " + log + " --robot " + robot + " --model " + model + " -o " + out);
      EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
      EXPECT_TRUE(r.err.empty()) << r.err;  // progress only on a terminal
    }
    return out;
  }
  /// report.json of identified(..., model).
  static nlohmann::json report(const std::string& model) {
    return nlohmann::json::parse(dir_->read("id_" + model + "/report.json"));
  }

  /// Writes `text` as a log, identifies it, and expects exit 2, one line containing `where`, and no OUTDIR.
  static void expect_bad_log(const std::string& name, const std::string& text, const std::string& where) {
    const std::string log = dir_->write(name, text);
    const std::string out = file("out_" + name);
    const RunResult r = run("identify " + log + " --robot " + data("sync_wheels.robot.yaml") + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(log + ":" + where), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }

  /// Line `n` of the wheels log (1-based: the header is line 1), without its newline.
  static std::string wheels_line(std::size_t n) {
    const std::string text = dir_->read("wheels.csv");
    std::size_t begin = 0;
    for (std::size_t k = 1; k < n; ++k) begin = text.find('\n', begin) + 1;
    return text.substr(begin, text.find('\n', begin) - begin);
  }
  /// The header and the first `rows` data lines of the wheels log, line `line` replaced by `replacement` if given.
  static std::string wheels_lines(std::size_t rows, std::size_t line = 0, const std::string& replacement = "") {
    std::string out;
    for (std::size_t n = 1; n <= rows + 1; ++n) out += (n == line ? replacement : wheels_line(n)) + "\n";
    return out;
  }

  static std::unique_ptr<testing::TempDir> dir_;
};

std::unique_ptr<testing::TempDir> IdentifyCli::dir_;

TEST_F(IdentifyCli, WheelsRoundTripRecoversTheInertiasAndWritesEveryOutput) {
  const std::string out = identified(wheels_log(), data("sync_wheels.robot.yaml"), "wheels");
  for (const char* name : {"robot.yaml", "report.json", "identify.png", "identify.svg"}) {
    EXPECT_TRUE(fs::exists(out + "/" + name)) << name;
  }
  const nlohmann::json j = report("wheels");
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["parameters"]["H_left"]["estimate"].get<double>(), 0.50, kInertiaTolerance * 0.50);
  EXPECT_NEAR(j["parameters"]["H_right"]["estimate"].get<double>(), 0.52, kInertiaTolerance * 0.52);
  EXPECT_TRUE(j["parameters"]["H_left"]["identifiable"].get<bool>());
  EXPECT_GT(j["parameters"]["H_left"]["std"].get<double>(), 0.0);
  EXPECT_TRUE(j["parameters"]["coulomb_right"].contains("equation_error"));
  EXPECT_LT(j["held_out"]["nrmse_speed_left"].get<double>(), 0.1);
  EXPECT_GT(j["solver"]["iterations"].get<int>(), 0);
  EXPECT_EQ(j["solver"]["termination"], "CONVERGENCE");
  EXPECT_TRUE(j["not_identifiable"].empty());

  const RobotFileResult written = load_robot_file(out + "/robot.yaml");  // the estimate, at full precision
  ASSERT_TRUE(written.status.ok()) << written.status.message;
  EXPECT_EQ(std::get<WheelDynamics>(*written.robot.dynamics).left.inertia_kgm2,
            j["parameters"]["H_left"]["estimate"].get<double>());
}

// One encoder (issue 17): simulate-log --robot-out records the encoder the log was read through, and identify
// models that encoder (its resolution in report.json) unless --counts-per-rev overrides it. 20 s: in 5 s the left
// wheel only turns forward, a log identify refuses before fitting (identify_checks.hpp).
TEST_F(IdentifyCli, SimulateLogRecordsTheEncoderThatIdentifyModels) {
  const std::string robot = file("logged.robot.yaml"), log = file("logged.csv");
  const RunResult sim = run("simulate-log " + data("sync_wheels.robot.yaml") +
                            " --duration 20 --counts-per-rev 1024 --robot-out " + robot + " -o " + log);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const RobotFileResult written = load_robot_file(robot);
  ASSERT_TRUE(written.status.ok()) << written.status.message;
  ASSERT_TRUE(written.robot.encoder.has_value());
  EXPECT_EQ(written.robot.encoder->counts_per_rev, 1024.0);
  ASSERT_TRUE(written.robot.dynamics.has_value());  // the rest of the robot file comes along
  for (const auto& [flags, counts] : {std::pair<std::string, double>{"", 1024.0}, {" --counts-per-rev 4096", 4096.0}}) {
    const std::string out = file("logged_id" + std::to_string(static_cast<int>(counts)));
    const RunResult id =
        run("identify " + log + " --robot " + robot + flags + " --no-plot --max-iterations 3 -o " + out);
    ASSERT_TRUE(id.exit_code == 0 || id.exit_code == 4) << id.err;
    const nlohmann::json j = nlohmann::json::parse(dir_->read(fs::path(out).filename().string() + "/report.json"));
    EXPECT_EQ(j["used"]["counts_per_rev"].get<double>(), counts) << flags;
    EXPECT_NEAR(j["used"]["angle_resolution_rad"].get<double>(), 2.0 * M_PI / counts, 1e-15) << flags;
  }
  const RunResult bad = run("simulate-log " + data("sync_wheels.robot.yaml") + " --counts-per-rev 1.5 -o " + log);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("counts_per_rev 1.5 must be a whole number"), std::string::npos) << bad.err;
}

TEST_F(IdentifyCli, TheWrittenRobotFileDrivesSimulateLog) {
  const std::string out = identified(wheels_log(), data("sync_wheels.robot.yaml"), "wheels");
  const RunResult r = run("simulate-log " + out + "/robot.yaml --duration 2 --ticks -o " + file("again.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CsvTable t;
  ASSERT_TRUE(read_csv(file("again.csv"), &t).ok());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"t", "ticks_left", "ticks_right", "tau_left", "tau_right"}));
  EXPECT_EQ(t.rows(), 201u);
}

TEST_F(IdentifyCli, FullRoundTripGivesConsistentParameters) {
  // simulate-log (truth) -> identify -> robot.yaml -> simulate-log with the estimate (another seed) -> identify:
  // each parameter of the second fit is within 3 combined standard deviations of the first (both reported stds
  // are cluster-robust; docs/identification.md), and every parameter stays identifiable.
  const std::string first = identified(wheels_log(), data("sync_wheels.robot.yaml"), "wheels");
  const RunResult sim = run("simulate-log " + first + "/robot.yaml --duration 20 --seed 8 -o " + file("again20.csv"));
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string second = file("id_again");
  const RunResult id =
      run("identify " + file("again20.csv") + " --robot " + first + "/robot.yaml --no-plot -o " + second);
  ASSERT_EQ(id.exit_code, 0) << id.err;
  const nlohmann::json a = report("wheels");
  const nlohmann::json b = nlohmann::json::parse(dir_->read("id_again/report.json"));
  for (const char* key : {"H_left", "viscous_left", "coulomb_left", "H_right", "viscous_right", "coulomb_right"}) {
    const double va = a["parameters"][key]["estimate"], vb = b["parameters"][key]["estimate"];
    const double sa = a["parameters"][key]["std"], sb = b["parameters"][key]["std"];
    EXPECT_LE(std::abs(va - vb), 3.0 * std::hypot(sa, sb))
        << key << ": " << va << " +- " << sa << " then " << vb << " +- " << sb;
    EXPECT_TRUE(b["parameters"][key]["identifiable"].get<bool>()) << key;
  }
}

TEST_F(IdentifyCli, UnicycleFlagsTheRedundantViscousTerm) {
  const std::string robot = data("table1_unicycle.robot.yaml");
  const std::string out = identified(log_of(robot, "unicycle.csv"), robot, "unicycle");
  const nlohmann::json j = report("unicycle");
  EXPECT_EQ(j["not_identifiable"], nlohmann::json::array({"b1"}));
  EXPECT_NEAR(j["parameters"]["m11"]["estimate"].get<double>(), 0.37955, 0.02 * 0.37955);
  EXPECT_NE(dir_->read("id_unicycle/robot.yaml").find("# not identifiable from this log"), std::string::npos);
}

TEST_F(IdentifyCli, TheInputLimitIsCarriedOnlyInItsOwnUnit) {
  // --robot's torque_limit [N m] goes into a wheels (or unicycle) robot.yaml, not into a voltage one as volts.
  const std::string robot = dir_->write("limited.yaml",
                                        "robot:\n  wheel_radius: 0.05\n  track_width: 0.4\n"
                                        "  dynamics: {model: wheels, H_left: 0.5, H_right: 0.52,\n"
                                        "    viscous_left: 0.05, viscous_right: 0.06, coulomb_left: 0.1,\n"
                                        "    coulomb_right: 0.12, torque_limit: 2.5}\n");
  for (const char* model : {"wheels", "voltage"}) {
    const std::string out = file(std::string("limited_") + model);
    const RunResult r =
        run("identify " + wheels_log() + " --robot " + robot + " --model " + model + " --no-plot -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const RobotFileResult written = load_robot_file(out + "/robot.yaml");
    ASSERT_TRUE(written.status.ok()) << written.status.message;
    EXPECT_EQ(input_limit(*written.robot.dynamics), std::string(model) == "wheels" ? 2.5 : HUGE_VAL) << model;
  }
}

TEST_F(IdentifyCli, BadLogsExitTwoNamingRowAndColumn) {
  wheels_log();
  expect_bad_log("repeated.csv", wheels_lines(40, 5, wheels_line(4)), "5:t:");  // line 4 twice
  expect_bad_log("nan.csv", wheels_lines(40, 7, "0.06,nan,0,0.1,0.1"), "7:phi_left:");
  expect_bad_log("missing.csv", "t,phi_left,phi_right,tau_left\n0,0,0,0\n0.01,0,0,0\n", "1:tau_right:");
  expect_bad_log("short.csv", wheels_lines(3), "");  // fewer rows than the 6 parameters
}

TEST_F(IdentifyCli, AFitThatDoesNotConvergeExitsFourWithItsReport) {
  const std::string out = file("not_converged");
  const RunResult r = run("identify " + wheels_log() + " --robot " + data("sync_wheels.robot.yaml") +
                          " --max-iterations 1 --no-plot -o " + out);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(out + "/robot.yaml"));
  const nlohmann::json j = nlohmann::json::parse(dir_->read("not_converged/report.json"));
  EXPECT_EQ(j["status"], "not_converged");
  EXPECT_EQ(j["solver"]["termination"], "NO_CONVERGENCE");
  EXPECT_TRUE(j["parameters"]["H_left"]["estimate"].is_number());  // what the solver returned
}

TEST_F(IdentifyCli, BadFlagsAndRobotsExitTwo) {
  const RunResult model = run("identify " + wheels_log() + " --robot " + data("sync_wheels.robot.yaml") +
                              " --model bicycle -o " + file("bad_model"));
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_NE(model.err.find("--model 'bicycle'"), std::string::npos) << model.err;
  const RunResult segment = run("identify " + wheels_log() + " --robot " + data("sync_wheels.robot.yaml") +
                                " --segment-length -1 -o " + file("bad_segment"));
  EXPECT_EQ(segment.exit_code, 2);
  EXPECT_NE(segment.err.find("--segment-length -1 s must be >= 0 (0: automatic)"), std::string::npos) << segment.err;
  EXPECT_FALSE(fs::exists(file("bad_segment")));
  const std::string geometry_only = dir_->write("geometry.yaml", "robot: {wheel_radius: 0.05, track_width: 0.4}\n");
  const RunResult no_dynamics = run("simulate-log " + geometry_only + " -o " + file("none.csv"));
  EXPECT_EQ(no_dynamics.exit_code, 2);
  EXPECT_NE(no_dynamics.err.find("needs robot.dynamics"), std::string::npos) << no_dynamics.err;
  EXPECT_FALSE(fs::exists(file("none.csv")));
  const RunResult jitter = run("simulate-log " + data("sync_wheels.robot.yaml") + " --jitter 0.01 -o " + file("j.csv"));
  EXPECT_EQ(jitter.exit_code, 2);
  EXPECT_NE(jitter.err.find("--jitter 0.01 s must be"), std::string::npos) << jitter.err;
}

TEST_F(IdentifyCli, ExciteWritesTheTorqueSequence) {
  const RunResult r = run("excite --excitation steps --duration 3 --rate 50 --seed 4 -o " + file("excite.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CsvTable t;
  ASSERT_TRUE(read_csv(file("excite.csv"), &t).ok());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"t", "tau_left", "tau_right"}));
  EXPECT_EQ(t.rows(), 151u);
  EXPECT_EQ(run("excite --rate -1 -o " + file("bad_excite.csv")).exit_code, 2);
  EXPECT_FALSE(fs::exists(file("bad_excite.csv")));
}

}  // namespace
}  // namespace huygens
