// The `huygens` executable on hostile input (docs/reliability.md): numbers on the command line are decimal, a
// directory or a binary file in place of an input gives one printable line and exit 2, a SysId log is found by its
// extension in any case. Nothing is written in any of these cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::RunResult;

constexpr const char* kLimitFlags = " --v-max 0.2 --a-max 0.2 --omega-max 0.7 --alpha-max 0.7";

class CliInput : public ::testing::Test {
 protected:
  RunResult huygens(const std::string& args) const { return testing::run_huygens(dir_, args); }
  /// Exit 2, one printable line on stderr holding `part`, nothing on stdout, no `out` written.
  void expect_rejected(const std::string& args, const std::string& part) const {
    const RunResult r = huygens(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
    for (std::size_t i = 0; i + 1 < r.err.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(r.err[i]);
      EXPECT_TRUE(c >= 0x20 && c != 0x7f) << "byte " << int(c) << " at " << i << " of: " << r.err;
    }
    EXPECT_NE(r.err.find(part), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(fs::exists(dir_.file("out"))) << args;
  }

  testing::TempDir dir_{"test_cli_input"};
};

TEST_F(CliInput, NumbersAreDecimal) {
  const std::string out = " -o " + dir_.file("out");
  expect_rejected("excite --seed -1 --duration 1" + out, "--seed: '-1' is not a decimal whole number >= 0");
  expect_rejected("excite --seed 010 --duration 1" + out, "--seed: '010' is not a decimal whole number >= 0");
  expect_rejected("excite --seed 0x10 --duration 1" + out, "'0x10' is not a decimal whole number >= 0");
  expect_rejected("plan " + testing::example("default.yaml") + " --dt 0x10 --no-plot" + out,
                  "--dt: '0x10' is not a decimal number");
  expect_rejected("plan " + testing::example("default.yaml") + " --dt 1e --no-plot" + out, "'1e' is not a decimal");
  expect_rejected("tune " + testing::example("default.yaml") + " --controller linear --evaluations 0x3" + out,
                  "--evaluations: '0x3' is not a decimal whole number");
}

TEST_F(CliInput, DecimalNumbersStillRead) {
  const RunResult r = huygens("excite --seed 12 --duration 0.5e0 --rate +20 -o " + dir_.file("e.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("seed 12"), std::string::npos) << r.out;
  // inf and nan pass the syntax check and meet the command's own message
  expect_rejected("excite --duration inf -o " + dir_.file("out"), "--duration inf s must be positive");
}

TEST_F(CliInput, DirectoriesAreNotEmptyFiles) {
  const std::string d = dir_.file("a_directory");
  fs::create_directories(d);
  expect_rejected("check " + d + kLimitFlags, d + ": cannot read: Is a directory");
  expect_rejected("plan " + d + " -o " + dir_.file("out"), d + ": cannot read: Is a directory");
  expect_rejected("identify " + d + ".json -o " + dir_.file("out"), "cannot open");
}

TEST_F(CliInput, BinaryFilesGiveOnePrintableLine) {
  const char head[] =
      "\x7f"
      "ELF\x02\x01\x01\x00\x00\x00\n\n\r\x1b[31m,\xff\xfe\n";
  std::string elf(head, sizeof head - 1);
  for (int i = 0; i < 64; ++i) elf += std::string("\x00\x01\n\x02,", 5);
  const std::string bin = dir_.write("prog.bin", elf);
  expect_rejected("check " + bin + kLimitFlags, bin + ":");
  expect_rejected("plan " + bin + " -o " + dir_.file("out"), bin + ":");
  expect_rejected("identify " + bin + " --robot " + std::string(HUYGENS_SOURCE_DIR) +
                      "/data/sync_wheels.robot.yaml -o " + dir_.file("out"),
                  bin + ":");
  expect_rejected("identify " + dir_.write("prog.json", elf) + " -o " + dir_.file("out"), "invalid JSON");
}

TEST_F(CliInput, SysIdLogsAreFoundByExtensionInAnyCase) {
  const std::string log = dir_.write("LOG.JSON", "{\"sysid\": true, \"test\": 5}");
  expect_rejected("identify " + log + " -o " + dir_.file("out"), log + ": key 'test' must be a string, got number");
}

}  // namespace
}  // namespace huygens
