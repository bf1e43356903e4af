// Input files as bytes and their excerpts in messages (model/input_text.hpp): what every reader relies on for
// one-line, printable, bounded errors (docs/reliability.md).
#include <gtest/gtest.h>

#include <string>

#include "huygens/model/input_text.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

TEST(InputText, ExcerptKeepsPrintableTextAndUtf8) {
  EXPECT_EQ(excerpt("v_max: 0.5"), "v_max: 0.5");
  EXPECT_EQ(excerpt("l\xc3\xa4nge \xe2\x82\xac \xf0\x9f\x98\x80"), "l\xc3\xa4nge \xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(excerpt(""), "");
}

TEST(InputText, ExcerptEscapesControlBytesAndBrokenUtf8) {
  EXPECT_EQ(excerpt("a\nb\r\tc"), "a\\nb\\r\\tc");
  EXPECT_EQ(excerpt(std::string("\x7f"
                                "ELF\x02\x00",
                                6)),
            "\\x7fELF\\x02\\x00");
  EXPECT_EQ(excerpt("\xc3"), "\\xc3");                             // a lead byte without its continuation
  EXPECT_EQ(excerpt("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(excerpt("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a UTF-16 surrogate
  EXPECT_EQ(excerpt("\xc2\x85"), "\\xc2\\x85");                    // U+0085, a C1 control (NEL: a line break to some)
  EXPECT_EQ(excerpt("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // beyond U+10FFFF
}

TEST(InputText, ExcerptCutsLongTextAfterMaxCharacters) {
  const std::string long_text(1000, 'x');
  EXPECT_EQ(excerpt(long_text), std::string(kExcerptChars, 'x') + "...");
  EXPECT_EQ(excerpt(std::string(kExcerptChars, 'x')), std::string(kExcerptChars, 'x'));  // no cut: no dots
  EXPECT_EQ(excerpt(std::string(100, '\0'), 3), "\\x00\\x00\\x00...");                   // characters, not bytes
  EXPECT_EQ(excerpt("\xc3\xa4\xc3\xa4\xc3\xa4", 2), "\xc3\xa4\xc3\xa4...");
}

TEST(InputText, ReadsWholeFiles) {
  const testing::TempDir dir("input_text");
  const std::string bytes("a\0b\r\n\xff", 6);
  std::string text = "old";
  ASSERT_TRUE(read_input_file(dir.write("f.bin", bytes), &text).ok());
  EXPECT_EQ(text, bytes);
  ASSERT_TRUE(read_input_file(dir.write("empty", ""), &text).ok());
  EXPECT_EQ(text, "");
}

TEST(InputText, NamesWhyAFileCannotBeRead) {
  const testing::TempDir dir("input_text_errors");
  std::string text;
  const Status missing = read_input_file(dir.file("absent.csv"), &text);
  EXPECT_EQ(missing.code, StatusCode::kBadInput);
  EXPECT_EQ(missing.message, dir.file("absent.csv") + ": cannot open: No such file or directory");
  const Status directory = read_input_file(dir.path().string(), &text);
  EXPECT_EQ(directory.code, StatusCode::kBadInput);
  EXPECT_EQ(directory.message, dir.path().string() + ": cannot read: Is a directory");
}

TEST(InputText, StopsAtTheSizeLimit) {
  const testing::TempDir dir("input_text_limit");
  std::string text;
  EXPECT_TRUE(read_input_file(dir.write("f", std::string(100, 'x')), &text, 100).ok());
  const Status big = read_input_file(dir.write("g", std::string(101, 'x')), &text, 100);
  EXPECT_EQ(big.code, StatusCode::kBadInput);
  EXPECT_EQ(big.message, dir.file("g") + ": larger than 100 bytes: not read");
  const Status endless = read_input_file("/dev/zero", &text, 1 << 20);  // a device without end
  EXPECT_EQ(endless.code, StatusCode::kBadInput);
  EXPECT_NE(endless.message.find("larger than 1048576 bytes"), std::string::npos) << endless.message;
}

}  // namespace
}  // namespace huygens
