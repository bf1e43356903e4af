#include "huygens/model/input_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace huygens {
namespace {

/// The length of the well-formed UTF-8 sequence of a printable character (not C1 control) at the start of `s`,
/// 0 when there is none (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
std::size_t utf8_length(std::string_view s) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char b0 = byte(0);
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) low = 0xA0;
    if (b0 == 0xED) high = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) low = 0x90;
    if (b0 == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (s.size() < n || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  if (b0 == 0xC2 && byte(1) < 0xA0) return 0;  // U+0080..U+009F: C1 controls
  return n;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::string excerpt(std::string_view text, std::size_t max_chars) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  std::size_t chars = 0, i = 0;
  for (; i < text.size() && chars < max_chars; ++chars) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
      ++i;
    } else if (const std::size_t n = c >= 0x80 ? utf8_length(text.substr(i)) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      out += c == '\n'   ? "\\n"
             : c == '\r' ? "\\r"
             : c == '\t' ? "\\t"
                         : std::string{'\\', 'x', kHex[c >> 4], kHex[c & 15]};
      ++i;
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

Status read_input_file(const std::string& path, std::string* text, std::size_t max_bytes) {
  text->clear();
  errno = 0;
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) return Status::BadInput(path + ": cannot open: " + std::strerror(errno));
  char buffer[1 << 16];
  for (std::size_t n = 0; (n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0;) {
    if (n > max_bytes - text->size())
      return Status::BadInput(path + ": larger than " + std::to_string(max_bytes) + " bytes: not read");
    text->append(buffer, n);
  }
  if (std::ferror(file.get())) return Status::BadInput(path + ": cannot read: " + std::strerror(errno));
  return Status::Ok();
}

}  // namespace huygens
