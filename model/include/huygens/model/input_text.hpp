#pragma once
// Input files as bytes, and those bytes in messages (docs/reliability.md): every reader of a file (CSV, scenario,
// robot and gains YAML, SysId JSON) takes it with read_input_file, and quotes what it rejects with excerpt(), so that
// a directory, an endless device, a binary or a huge file still gives one printable line of bounded length.
#include <cstddef>
#include <string>
#include <string_view>

#include "huygens/model/status.hpp"

namespace huygens {

/// The most characters of the input an excerpt shows; a longer text is cut there and ends in "...".
inline constexpr std::size_t kExcerptChars = 40;
/// The most characters shown of a parser library's own message (yaml-cpp's): its words and the input they quote.
inline constexpr std::size_t kExcerptMessageChars = 120;
/// The largest input file a reader takes [bytes] (1 GiB): a larger one, or a device without end, is an error.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 30;

/// `text` fit for a one-line message: printable ASCII and well-formed UTF-8 characters as they are, "\n", "\r",
/// "\t" for those, "\xHH" for every other byte (control, DEL, or not UTF-8); at most `max_chars` characters of
/// `text`, then "..." when it is longer.
std::string excerpt(std::string_view text, std::size_t max_chars = kExcerptChars);

/// The whole file at `path` into *text (replaced). kBadInput "PATH: cannot open: REASON", "PATH: cannot read:
/// REASON" (a directory: "Is a directory") or "PATH: larger than MAX bytes"; *text is then unspecified.
Status read_input_file(const std::string& path, std::string* text, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace huygens
