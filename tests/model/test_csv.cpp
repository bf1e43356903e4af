// CSV tables and trajectory.csv (csv.hpp): bit-exact round trips, columns matched by name, and errors that
// name the file, the row and the column.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// Parses `text` as "f.csv" and expects kBadInput whose message starts with `where`.
void expect_error(const std::string& text, const std::string& where, const std::string& also = "") {
  CsvTable table;
  const Status status = parse_csv(text, "f.csv", &table);
  EXPECT_EQ(status.code, StatusCode::kBadInput) << text;
  EXPECT_EQ(status.message.rfind(where, 0), 0u) << status.message;
  EXPECT_NE(status.message.find(also), std::string::npos) << status.message;
}

TEST(Csv, DoublesRoundTripBitExact) {
  std::vector<double> values = {0.0,
                                -0.0,
                                0.1,
                                1.0 / 3.0,
                                -2.5e-300,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(42);
  while (values.size() < 3000) {
    const std::uint64_t b = rng();
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isnan(x)) values.push_back(x);
  }
  CsvTable table;
  table.add_column("a", std::vector<double>(values.begin(), values.begin() + 1000));
  table.add_column("b", std::vector<double>(values.begin() + 1000, values.begin() + 2000));
  table.add_column("c", std::vector<double>(values.begin() + 2000, values.end()));
  CsvTable back;
  ASSERT_TRUE(parse_csv(write_csv_string(table), "mem", &back).ok());
  ASSERT_EQ(back.columns, table.columns);
  ASSERT_EQ(back.rows(), 1000u);
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t r = 0; r < 1000; ++r) ASSERT_EQ(bits(back.data[c][r]), bits(table.data[c][r])) << c << "," << r;
  EXPECT_EQ(format_csv_number(0.1), "0.1");
  EXPECT_EQ(format_csv_number(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(Csv, TrajectoryRoundTripsThroughText) {
  Trajectory trajectory;
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  for (int i = 0; i < 50; ++i) {
    trajectory.samples.push_back({0.01 * i, n(rng), n(rng), n(rng), n(rng), n(rng), n(rng), n(rng), n(rng), n(rng)});
    trajectory.phi_left_rad.push_back(n(rng));
    trajectory.phi_right_rad.push_back(n(rng));
  }
  const std::string text = write_csv_string(trajectory_to_csv(trajectory));
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,s,x,y,theta,kappa,v,a,omega,alpha,phi_left,phi_right");
  CsvTable table;
  ASSERT_TRUE(parse_csv(text, "mem", &table).ok());
  Trajectory back;
  TrajectoryCsvColumns present;
  ASSERT_TRUE(trajectory_from_csv(table, &back, "mem", &present).ok());
  EXPECT_TRUE(present.has_s && present.has_kappa && present.has_wheels);
  ASSERT_EQ(back.samples.size(), 50u);
  EXPECT_EQ(write_csv_string(trajectory_to_csv(back)), text);
  EXPECT_EQ(bits(back.samples[17].alpha_radps2), bits(trajectory.samples[17].alpha_radps2));
  EXPECT_EQ(bits(back.phi_right_rad[49]), bits(trajectory.phi_right_rad[49]));
}

TEST(Csv, ColumnsAreMatchedByName) {
  const std::string text =
      " alpha , omega,a ,v,theta,y,x,t,extra\r\n"
      "8,7,6,5,4,3,2,1,99\r\n"
      "18,17,16,15,14,13,12,11,99\r\n"
      "\r\n\n";
  CsvTable table;
  ASSERT_TRUE(parse_csv(text, "f.csv", &table).ok());
  Trajectory trajectory;
  TrajectoryCsvColumns present;
  ASSERT_TRUE(trajectory_from_csv(table, &trajectory, "f.csv", &present).ok());
  EXPECT_FALSE(present.has_s || present.has_kappa || present.has_wheels);
  ASSERT_EQ(trajectory.samples.size(), 2u);
  const TrajectorySample& p = trajectory.samples[1];
  EXPECT_EQ(p.t_s, 11);
  EXPECT_EQ(p.x_m, 12);
  EXPECT_EQ(p.y_m, 13);
  EXPECT_EQ(p.theta_rad, 14);
  EXPECT_EQ(p.v_mps, 15);
  EXPECT_EQ(p.a_mps2, 16);
  EXPECT_EQ(p.omega_radps, 17);
  EXPECT_EQ(p.alpha_radps2, 18);
  EXPECT_EQ(p.s_m, 0);
  EXPECT_EQ(table.column_index("extra"), 8);
  EXPECT_EQ(table.column("missing"), nullptr);
}

TEST(Csv, TrajectoryColumnErrorsNameTheColumn) {
  CsvTable table;
  ASSERT_TRUE(parse_csv("t,x,y,v,omega,a,alpha\n0,0,0,0,0,0,0\n", "f.csv", &table).ok());
  Trajectory trajectory;
  Status status = trajectory_from_csv(table, &trajectory, "f.csv");
  EXPECT_EQ(status.code, StatusCode::kBadInput);
  EXPECT_NE(status.message.find("f.csv: missing required column 'theta'"), std::string::npos) << status.message;
  ASSERT_TRUE(parse_csv("t,x,y,theta,v,omega,a,alpha,phi_left\n0,0,0,0,0,0,0,0,0\n", "f.csv", &table).ok());
  status = trajectory_from_csv(table, &trajectory, "f.csv");
  EXPECT_NE(status.message.find("phi_left"), std::string::npos) << status.message;
  ASSERT_TRUE(parse_csv("t,x,y,theta,v,omega,a,alpha\n", "f.csv", &table).ok());
  EXPECT_NE(trajectory_from_csv(table, &trajectory, "f.csv").message.find("no data rows"), std::string::npos);
}

TEST(Csv, CellErrorsNameFileRowAndColumn) {
  const std::string header = "t,x,theta\n";
  expect_error(header + "0,0,0\n1,2,1.0x\n", "f.csv:3:theta: ", "'1.0x'");
  expect_error(header + "0,,0\n", "f.csv:2:x: ", "empty");
  expect_error(header + "0,\"1\",0\n", "f.csv:2:x: ");
  expect_error(header + "0,1e400,0\n", "f.csv:2:x: ", "range");
  expect_error(header + "0,0\n", "f.csv:2:theta: ", "2 cells");
  expect_error(header + "0,0,0\n0,0,0,0\n", "f.csv:3: ", "4 cells");
  expect_error(header + "0,0,0\n\n0,0,0\n", "f.csv:3: ", "blank line");
  expect_error("t,x,t\n", "f.csv:1:t: ", "twice");
  expect_error("t,,x\n", "f.csv:1: ", "column 2");
  expect_error("\n\n", "f.csv:1: ", "empty file");
}

TEST(Csv, NonFiniteCellsAreReadAsValues) {
  CsvTable table;
  ASSERT_TRUE(parse_csv("a,b,c,d\nnan,inf,-inf,1e-320\n", "f.csv", &table).ok());
  EXPECT_TRUE(std::isnan(table.data[0][0]));
  EXPECT_EQ(table.data[1][0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(table.data[2][0], -std::numeric_limits<double>::infinity());
  EXPECT_GT(table.data[3][0], 0.0);  // subnormal, not an error
}

TEST(Csv, ReadsFiles) {
  const std::string path = ::testing::TempDir() + "huygens_test_csv.csv";
  std::ofstream(path) << "t,v\n0,1\n0.5,2\n";
  CsvTable table;
  ASSERT_TRUE(read_csv(path, &table).ok());
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_EQ((*table.column("v"))[1], 2.0);
  const Status missing = read_csv(path + ".absent", &table);
  EXPECT_EQ(missing.code, StatusCode::kBadInput);
  EXPECT_NE(missing.message.find(path + ".absent: cannot open"), std::string::npos) << missing.message;
}

}  // namespace
}  // namespace huygens
