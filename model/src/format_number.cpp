#include "huygens/model/format_number.hpp"

#include <cmath>
#include <cstdio>

#include "huygens/model/csv.hpp"

namespace huygens {

std::string format_number(double value, int significant_digits) {
  const std::string shortest = format_csv_number(value);  // also "nan", "inf", "-inf"
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof buffer) return shortest;
  const std::string rounded(buffer, static_cast<std::size_t>(n));
  return shortest.size() <= rounded.size() ? shortest : rounded;
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) return format_csv_number(value);
  char buffer[512];  // %.Nf of the largest double has 309 digits before the point
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof buffer) return format_csv_number(value);
  std::string text(buffer, static_cast<std::size_t>(n));
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);  // "-0.00": 0.00
  return text;
}

}  // namespace huygens
