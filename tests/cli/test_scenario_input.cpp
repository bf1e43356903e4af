// The scenario schema on hostile input (docs/reliability.md): quoted numbers, binary bytes and long values in
// keys and values, directories in place of files. Every error is kBadInput with one printable line that quotes the
// input as an excerpt; the regression inputs of fuzz/ (scripts/fuzz fuzz_scenario) are among them.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "huygens/scenario/gains_file.hpp"
#include "huygens/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

const std::string kLimits = "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n";
const std::string kPath = "path:\n  - line: {length: 1}\n";

/// True when `message` is one line of printable characters (no control byte, no DEL).
bool printable_line(const std::string& message) {
  for (const char c : message) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return false;
  }
  return !message.empty();
}

void expect_bad(const std::string& yaml, std::initializer_list<std::string> parts) {
  const ScenarioResult r = parse_scenario(yaml, "bad.yaml");
  ASSERT_EQ(r.status.code, StatusCode::kBadInput) << yaml;
  EXPECT_TRUE(printable_line(r.status.message)) << r.status.message;
  for (const std::string& part : parts) EXPECT_NE(r.status.message.find(part), std::string::npos) << r.status.message;
}

TEST(ScenarioInput, QuotedNumbersAreStrings) {
  expect_bad("limits: {v_max: '2', a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n" + kPath,
             {"bad.yaml:1:17:", "limits: v_max '2' is quoted: write a number without quotes"});
  expect_bad(kLimits + "path:\n  - line: {length: \"1\"}\n", {"bad.yaml:3:20:", "length '1' is quoted"});
  expect_bad(kLimits + "goal: {x: 1, y: 0, theta: 0}\nmap: {bounds: [0, 0, '5', 5]}\n",
             {"bad.yaml:3:22:", "map.bounds: x_max must be a number, got '5'"});
  expect_bad(kLimits + kPath + "reference: {time_law: {coefficients: [0, '0.1']}}\n",
             {"reference.time_law.coefficients[1] '0.1' is not a finite number"});
}

TEST(ScenarioInput, PlainNumbersStillRead) {  // the same documents without quotes are fine
  const ScenarioResult r =
      parse_scenario("limits: {v_max: 2, a_max: 0.2, omega_max: 0.7, alpha_max: 0.7}\n" + kPath, "good.yaml");
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.scenario.limits.v_max_mps, 2.0);
}

TEST(ScenarioInput, BinaryAndLongTextIsQuotedAsAnExcerpt) {
  expect_bad(kLimits + kPath + "\"\\x01\\nbad\\tkey\": 1\n", {"bad.yaml:4:1:", "unknown key '\\x01\\nbad\\tkey'"});
  expect_bad("robot: \"\\x01\\n\"\n" + kLimits + kPath, {"bad.yaml:1:1: robot must be a map", "got '\\x01\\n'"});
  const std::string long_word(5000, 'z');
  expect_bad("transitions: " + long_word + "\n" + kLimits + kPath,
             {"transitions '" + std::string(40, 'z') + "...' must be 'clothoid' or 'stop'"});
  const std::string long_key(1000, 'z');  // a plain key, at most 1024 characters in YAML
  expect_bad(kLimits + "path:\n  - " + long_key + ": {length: 1}\n", {"unknown segment type 'zzzz", "...'"});
  const ScenarioResult r = parse_scenario(kLimits + "path:\n  - " + long_key + ": {length: 1}\n", "bad.yaml");
  EXPECT_LT(r.status.message.size(), 200u) << r.status.message;
}

TEST(ScenarioInput, YamlErrorsQuoteTheInputAsAnExcerpt) {
  // fuzz_scenario, first run: yaml-cpp's "unknown escape character: " ended in the NUL byte of the input
  const std::string found = "linear: {k_x: 1.5}\nbang" + std::string(68, '\0') + "_bang: {cx_fractoin: 0.5}\n";
  expect_bad(found, {"bad.yaml:2:7: invalid YAML: unknown escape character: \\x00"});
  ControllerGains gains;
  const Status s = parse_gains_file(found, "g.yaml", &gains);
  EXPECT_EQ(s.message, "g.yaml:2:7: invalid YAML: unknown escape character: \\x00");
}

TEST(ScenarioInput, DirectoriesAreNotEmptyFiles) {
  const testing::TempDir dir("scenario_input");
  const ScenarioResult scenario = load_scenario_file(dir.path().string());
  EXPECT_EQ(scenario.status.message, dir.path().string() + ": cannot read: Is a directory");
  const RobotFileResult robot = load_robot_file(dir.path().string());
  EXPECT_EQ(robot.status.message, dir.path().string() + ": cannot read: Is a directory");
  ControllerGains gains;
  EXPECT_EQ(load_gains_file(dir.path().string(), &gains).message,
            dir.path().string() + ": cannot read: Is a directory");
}

TEST(ScenarioInput, GainsFilesParseFromText) {
  ControllerGains gains;
  ASSERT_TRUE(parse_gains_file("linear: {k_x: 2.5}\n", "g.yaml", &gains).ok());
  EXPECT_EQ(gains.linear.k_x_per_s, 2.5);
  const Status quoted = parse_gains_file("linear: {k_x: '2.5'}\n", "g.yaml", &gains);
  EXPECT_EQ(quoted.code, StatusCode::kBadInput);
  EXPECT_NE(quoted.message.find("g.yaml:1:15: gains.linear: k_x '2.5' is quoted"), std::string::npos) << quoted.message;
  EXPECT_EQ(gains.linear.k_x_per_s, 2.5);  // left as it was
}

}  // namespace
}  // namespace huygens
