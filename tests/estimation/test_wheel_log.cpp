// Wheel logs: columns by name, ticks and currents, every rejected case with its row and column; synthetic logs.
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/estimation/synthetic_log.hpp"

namespace huygens {
namespace {

Status parse(const std::string& text, WheelLog* log, WheelLogReadOptions o = {}) {
  CsvTable table;
  Status s = parse_csv(text, "log.csv", &table);
  if (!s.ok()) return s;
  return wheel_log_from_csv(table, "log.csv", o, log);
}

void expect_rejected(const std::string& text, const std::string& where, WheelLogReadOptions o = {}) {
  WheelLog log;
  const Status s = parse(text, &log, o);
  EXPECT_EQ(s.code, StatusCode::kBadInput) << text;
  EXPECT_EQ(s.message.rfind(where, 0), 0u) << s.message;
  EXPECT_EQ(s.message.find('\n'), std::string::npos);
}

TEST(WheelLog, MatchesColumnsByNameInAnyOrder) {
  WheelLog log;
  ASSERT_TRUE(
      parse("tau_right,t,extra,phi_right,tau_left,phi_left\n1,0,9,0.5,2,0.25\n3,0.01,9,0.6,4,0.3\n", &log).ok());
  EXPECT_EQ(log.size(), 2u);
  EXPECT_DOUBLE_EQ(log.tau_right_Nm[1], 3.0);
  EXPECT_DOUBLE_EQ(log.phi_left_rad[1], 0.3);
  EXPECT_DOUBLE_EQ(log.angle_resolution_rad, 0.0);
}

TEST(WheelLog, TicksAndCurrentsNeedTheirConstants) {
  WheelLog log;
  const std::string text = "t,ticks_left,ticks_right,current_left,current_right\n0,0,4096,1,2\n0.01,1024,0,1,2\n";
  WheelLogReadOptions o;
  o.counts_per_rev = 4096;
  o.motor_constant_Nm_per_A = 0.5;
  ASSERT_TRUE(parse(text, &log, o).ok());
  EXPECT_NEAR(log.phi_right_rad[0], 2.0 * M_PI, 1e-15);
  EXPECT_NEAR(log.phi_left_rad[1], 0.5 * M_PI, 1e-15);
  EXPECT_DOUBLE_EQ(log.tau_right_Nm[0], 1.0);
  EXPECT_NEAR(log.angle_resolution_rad, 2.0 * M_PI / 4096, 1e-18);
  WheelLog bad;
  const Status no_counts = parse(text, &bad, {0.0, 0.5, 2, {}});
  EXPECT_NE(no_counts.message.find("--counts-per-rev"), std::string::npos) << no_counts.message;
  const Status no_kt = parse(text, &bad, {4096, 0.0, 2, {}});
  EXPECT_NE(no_kt.message.find("--motor-constant"), std::string::npos) << no_kt.message;
  // A motor constant with torque columns would be ignored: refused, naming both.
  const Status unused_kt = parse("t,phi_left,phi_right,tau_left,tau_right\n0,0,0,1,2\n0.01,0,0,1,2\n", &bad, o);
  EXPECT_EQ(unused_kt.code, StatusCode::kBadInput);
  EXPECT_EQ(unused_kt.message,
            "log.csv:1:tau_left: --motor-constant 0.5 N m/A is given, but the log has torque "
            "columns: it converts current_left, current_right only");
}

TEST(WheelLog, RejectsEveryBadLogNamingRowAndColumn) {
  const std::string h = "t,phi_left,phi_right,tau_left,tau_right\n";
  expect_rejected("phi_left,phi_right,tau_left,tau_right\n0,0,0,0\n", "log.csv:1:t:");
  expect_rejected("t,phi_left,tau_left,tau_right\n0,0,0,0\n", "log.csv:1:phi_right:");
  expect_rejected("t,phi_left,phi_right\n0,0,0\n", "log.csv:1:tau_left:");
  expect_rejected(h + "0,0,0,0,0\n0.01,0,0,0,0\n0.01,0,0,0,0\n", "log.csv:4:t:");  // repeated
  expect_rejected(h + "0,0,0,0,0\n0.02,0,0,0,0\n0.01,0,0,0,0\n", "log.csv:4:t:");  // goes back
  expect_rejected(h + "0,0,0,0,0\n0.01,0,nan,0,0\n", "log.csv:3:phi_right:");      // NaN
  expect_rejected(h + "0,0,0,0,0\n0.01,0,0,0,inf\n", "log.csv:3:tau_right:");      // infinite
  WheelLogReadOptions need;
  need.min_rows = 6;
  expect_rejected(h + "0,0,0,0,0\n0.01,0,0,0,0\n", "log.csv:3:t:", need);  // fewer rows than parameters
}

TEST(WheelLog, CsvRoundTripKeepsEveryBit) {
  const RobotDynamics d = synchronization_wheels();
  SimulateLogOptions o;
  o.excitation.duration_s = 2.0;
  WheelLog log, back;
  ASSERT_TRUE(simulate_log(d, o, &log).ok());
  ASSERT_TRUE(parse(write_csv_string(wheel_log_to_csv(log)), &back).ok());
  EXPECT_EQ(back.t_s, log.t_s);
  EXPECT_EQ(back.phi_left_rad, log.phi_left_rad);
  EXPECT_EQ(back.tau_right_Nm, log.tau_right_Nm);
  WheelLogReadOptions ticks;
  ticks.counts_per_rev = 4096;
  ASSERT_TRUE(parse(write_csv_string(wheel_log_to_csv(log, true)), &back, ticks).ok());
  for (std::size_t k = 0; k < log.size(); ++k) EXPECT_NEAR(back.phi_right_rad[k], log.phi_right_rad[k], 1e-12);
}

TEST(SyntheticLog, JitterQuantisationNoiseAndZeroCrossings) {
  const RobotDynamics d = synchronization_wheels();
  SimulateLogOptions o;
  WheelLog log;
  ASSERT_TRUE(simulate_log(d, o, &log).ok());
  ASSERT_EQ(log.size(), 6001u);
  const double q = 2.0 * M_PI / 4096;
  int crossings_left = 0, crossings_right = 0;
  const Excitation e = make_excitation_at(o.excitation, log.t_s);
  double noise2 = 0.0;
  for (std::size_t k = 0; k < log.size(); ++k) {
    EXPECT_LE(std::abs(log.t_s[k] - 0.01 * static_cast<double>(k)), 1e-3 + 1e-12);
    EXPECT_NEAR(log.phi_left_rad[k] / q, std::round(log.phi_left_rad[k] / q), 1e-6);
    noise2 += std::pow(log.tau_left_Nm[k] - e.tau_left_Nm[k], 2);
    if (k > 0) {
      crossings_left += (log.phi_left_rad[k] - log.phi_left_rad[k - 1]) * (k > 1 ? 1 : 0) < 0;
      crossings_right += log.phi_right_rad[k] < log.phi_right_rad[k - 1];
    }
  }
  EXPECT_NEAR(std::sqrt(noise2 / static_cast<double>(log.size())), 0.01, 0.001);
  EXPECT_GT(crossings_left, 100);  // the wheels turn both ways
  EXPECT_GT(crossings_right, 100);
  WheelLog same;
  ASSERT_TRUE(simulate_log(d, o, &same).ok());
  EXPECT_EQ(same.phi_right_rad, log.phi_right_rad);  // seeded
  SimulateLogOptions bad = o;
  bad.jitter_s = 0.006;
  EXPECT_EQ(simulate_log(d, bad, &same).code, StatusCode::kBadInput);
}

}  // namespace
}  // namespace huygens
