#pragma once
// What every fuzz target asserts beyond "no crash, no sanitizer report, no hang": the promises of
// docs/reliability.md that a reader's result can show. A broken promise prints what and aborts, which libFuzzer
// records as a crash (its input lands in build-fuzz/crashes/).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "huygens/model/csv.hpp"
#include "huygens/model/status.hpp"

namespace huygens::fuzz {

/// The longest error message a reader may return [bytes]: the location, the key and an excerpt of the value.
inline constexpr std::size_t kMaxMessageBytes = 1000;

[[noreturn]] inline void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz: broken promise: %s: %s\n", what, detail.c_str());
  std::abort();
}

/// A failed read is kBadInput with one printable line of at most kMaxMessageBytes: no line break, no control
/// character (a tab neither), nothing of the input echoed raw.
inline void expect_one_line_error(const Status& status, const char* what) {
  if (status.ok()) return;
  if (status.code != StatusCode::kBadInput) broken(what, "code " + std::to_string(static_cast<int>(status.code)));
  const std::string& m = status.message;
  if (m.empty()) broken(what, "empty message");
  if (m.size() > kMaxMessageBytes) broken(what, std::to_string(m.size()) + " bytes: " + m.substr(0, 200));
  for (const char c : m) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) broken(what, "control byte " + std::to_string(u) + " in: " + m.substr(0, 200));
  }
}

/// Bitwise equality of doubles, NaN equal to NaN (a round trip must give back what it was given).
inline bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

inline bool same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

/// The fuzzer's bytes as a CSV table "fuzz.csv" in *table: true when parse_csv accepted them; a rejection must be a
/// one-line error (the CSV targets' common first step).
inline bool parse_fuzz_csv(const std::uint8_t* data, std::size_t size, CsvTable* table) {
  const Status parsed = parse_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv", table);
  expect_one_line_error(parsed, "parse_csv");
  return parsed.ok();
}

}  // namespace huygens::fuzz
