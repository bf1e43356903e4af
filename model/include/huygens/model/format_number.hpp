#pragma once
// Numbers for people (messages, stdout, figure labels): one policy. Files keep full precision with
// format_csv_number (model/csv.hpp), the shortest text that reads back to the same double.
#include <string>

namespace huygens {

/// `value` with at most `significant_digits` significant digits (printf's %g: "0.8541", "1e-06", "1.5e+04"), or the
/// shortest round-trip text when that is shorter ("0.1", never "0.10000000000000001"); "nan", "inf", "-inf".
std::string format_number(double value, int significant_digits);

/// `value` with exactly `decimals` decimals (printf's %.Nf: tables, "12.50"), never "-0.00" (a negative number that
/// rounds to zero is written as zero); "nan", "inf", "-inf".
std::string format_fixed(double value, int decimals);

}  // namespace huygens
