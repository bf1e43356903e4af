// The SysId JSON reader on hostile input (docs/reliability.md): invalid JSON is named with its line and column, a
// key of the wrong type is not reported missing, binary text is quoted as an excerpt, a directory is not "not JSON".
#include <gtest/gtest.h>

#include <string>

#include "huygens/estimation/sysid_log.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

std::string rejected(const std::string& text) {
  SysIdLog log;
  const Status s = parse_sysid_log(text, "f.json", &log);
  EXPECT_EQ(s.code, StatusCode::kBadInput) << text;
  for (const char c : s.message) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << s.message;
  return s.message;
}

TEST(SysIdInput, InvalidJsonNamesLineAndColumn) {
  // the position is the byte where the parser stopped (the end of the token it could not take)
  EXPECT_EQ(
      rejected("{\"sysid\": true,\n \"test\": tru}"),
      "f.json:2:13: invalid JSON: syntax error while parsing value - invalid literal; last read: '\"test\": tru}'");
  EXPECT_EQ(rejected("{\"sysid\": true,\n\n  \"test\" \"x\"}"),
            "f.json:3:12: invalid JSON: syntax error while parsing object separator - unexpected string literal; "
            "expected ':'");
  EXPECT_EQ(rejected("").rfind("f.json:1:1: invalid JSON: ", 0), 0u);
  EXPECT_EQ(rejected("{\"sysid\": true, \"" + std::string(100, 'k') + "\x01\": 1}"),
            "f.json:1:118: invalid JSON: syntax error while parsing object key - invalid string: control character "
            "U+0001 (SOH) must be escaped to \\u0001; last read: '\"" +
                std::string(39, 'k') + "...'; expected string literal");
  EXPECT_EQ(rejected("{\"sysid\": 1e999}"), "f.json: invalid JSON: number overflow parsing '1e999'");
}

TEST(SysIdInput, BinaryTextIsQuotedAsAnExcerpt) {
  const std::string message = rejected(std::string("{\"sysid\": true, \"test\": \"\x01\n\x7f", 28) + "\"}");
  EXPECT_NE(message.find("f.json:1:"), std::string::npos) << message;
  EXPECT_NE(message.find("invalid JSON"), std::string::npos) << message;
  const std::string long_name(3000, 'D');
  const std::string unknown = rejected("{\"sysid\": true, \"test\": \"" + long_name + "\"}");
  EXPECT_EQ(unknown, "f.json: test '" + std::string(40, 'D') +
                         "...' is not a drivetrain test ('Drivetrain' or 'Drivetrain (Angular)')");
}

TEST(SysIdInput, WrongTypesAreNotMissingKeys) {
  EXPECT_EQ(rejected("{\"sysid\": true, \"test\": 5}"), "f.json: key 'test' must be a string, got number");
  EXPECT_EQ(rejected("{\"sysid\": true}"), "f.json: key 'test' is missing");
  EXPECT_EQ(rejected("{\"sysid\": true, \"test\": \"Drivetrain\", \"unitsPerRotation\": \"0.5\"}"),
            "f.json: key 'unitsPerRotation' must be a number, got string");
  EXPECT_EQ(rejected("[1, 2]"), "f.json: not a JSON object (a SysId log is one), got array");
}

TEST(SysIdInput, DirectoriesAreNotJson) {
  const testing::TempDir dir("sysid_input");
  SysIdLog log;
  EXPECT_EQ(read_sysid_log(dir.path().string(), &log).message, dir.path().string() + ": cannot read: Is a directory");
}

}  // namespace
}  // namespace huygens
