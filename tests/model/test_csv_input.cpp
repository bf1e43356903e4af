// The CSV reader on hostile input (docs/reliability.md): binary bytes and long text in cells and column names are
// quoted as excerpts, so that every error stays one printable line; a directory is not an "empty file". The inputs
// found by fuzz/ (scripts/fuzz fuzz_wheel_log_csv, fuzz_trajectory_csv) are among them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "huygens/model/csv.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

/// The message of parsing `text`, which must be rejected with one printable line.
std::string rejected(const std::string& text) {
  CsvTable table;
  const Status s = parse_csv(text, "f.csv", &table);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  for (const char c : s.message) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << s.message;
  return s.message;
}

TEST(Csv, ControlBytesInACellAreEscaped) {
  // fuzz_wheel_log_csv, first run: a cell "0.079\x01" was echoed raw into the message
  EXPECT_EQ(rejected(std::string("t,ticks_left\n0,0\n0.079\x01,1\n")),
            "f.csv:3:t: cannot read '0.079\\x01' as a number");
  EXPECT_EQ(rejected("t,x\n0,\x1b[2J\r\n"), "f.csv:2:x: cannot read '\\x1b[2J' as a number");
}

TEST(Csv, ColumnNamesAreEscaped) {
  EXPECT_EQ(rejected("t,\x7f"
                     "ELF\x02,x\n0,1,z\n"),
            "f.csv:2:x: cannot read 'z' as a number");
  EXPECT_EQ(rejected("t,\x7f"
                     "ELF\x02\n0,x\n"),
            "f.csv:2:\\x7fELF\\x02: cannot read 'x' as a number");
  EXPECT_EQ(rejected("a\xff,a\xff\n"), "f.csv:1:a\\xff: column name appears twice");
}

TEST(Csv, LongCellsAreCut) {
  const std::string cell(100000, '9');
  EXPECT_EQ(rejected("t\n" + cell + "x\n"), "f.csv:2:t: cannot read '" + std::string(40, '9') + "...' as a number");
  EXPECT_EQ(rejected("t\n1" + std::string(400, '0') + "\n"),
            "f.csv:2:t: '1" + std::string(39, '0') + "...' is beyond the range of double");
}

TEST(Csv, StrayCarriageReturnsAreSpace) {
  // fuzz_wheel_log_csv, first run: "\r\r\r" read as a column named "\r\r", written back as "\r\r\n" and read
  // as "\r": a table that did not read back to itself; a "theta\r" column was not found as theta
  EXPECT_EQ(rejected("\r\r\r"), "f.csv:1: empty file, expected a header line");
  CsvTable table;
  ASSERT_TRUE(parse_csv("t,theta\r\r\n0,1\r\r\n2,3\r\n", "f.csv", &table).ok());
  ASSERT_NE(table.column("theta"), nullptr);
  EXPECT_EQ((*table.column("theta"))[1], 3.0);
  CsvTable back;
  ASSERT_TRUE(parse_csv(write_csv_string(table), "back.csv", &back).ok());
  EXPECT_EQ(back.columns, table.columns);
}

TEST(Csv, AWideHeaderIsRead) {  // its duplicate check is a hash set: bench_readers BM_CsvWideHeader times it
  std::string header;
  for (int i = 0; i < 100000; ++i) header += (i ? ",c" : "c") + std::to_string(i);
  CsvTable table;
  ASSERT_TRUE(parse_csv(header + "\n", "f.csv", &table).ok());
  EXPECT_EQ(table.columns.size(), 100000u);
  EXPECT_EQ(table.column_index("c99999"), 99999);
  EXPECT_EQ(rejected(header + ",c5000\n"), "f.csv:1:c5000: column name appears twice");
}

TEST(Csv, ReservesNoMoreThanTheTextCanHold) {
  // 2000 columns over 100000 one-byte rows: the reader reserved 2000 x 100000 doubles (1.6 GB) before it found row 2
  // short; a row of n cells takes 2 n - 1 bytes, so the text holds at most 50 such rows
  std::string text;
  for (int i = 0; i < 2000; ++i) text += (i ? ",c" : "c") + std::to_string(i);
  text += "\n";
  for (int r = 0; r < 100000; ++r) text += "0\n";
  CsvTable table;
  EXPECT_EQ(parse_csv(text, "f.csv", &table).code, StatusCode::kBadInput);
  std::size_t reserved_bytes = 0;
  for (const std::vector<double>& column : table.data) reserved_bytes += column.capacity() * sizeof(double);
  EXPECT_LE(reserved_bytes, 8 * text.size()) << reserved_bytes << " bytes reserved for " << text.size() << " of text";
}

TEST(Csv, ADirectoryIsNotAnEmptyFile) {
  const testing::TempDir dir("csv_input");
  CsvTable table;
  const Status s = read_csv(dir.path().string(), &table);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(s.message, dir.path().string() + ": cannot read: Is a directory");
}

}  // namespace
}  // namespace huygens
