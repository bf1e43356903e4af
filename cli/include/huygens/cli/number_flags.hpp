#pragma once
// Numbers on the command line are decimal (docs/cli.md): CLI11 2.1 converts integers with strtoll(.., 0) and
// doubles with strtold, so on its own it reads `--seed -1` as 2^64 - 1, `--seed 010` as 8 and `--dt 0x10` as 16.
namespace CLI {
class App;
}

namespace huygens {

/// Gives every numeric option of `app` and of its subcommands a check on the text as written: a decimal number
/// ("-1.5", "2e-3", "inf" and "nan" too, which the commands reject by name), a whole number without a leading zero
/// for an integer, and no minus sign for an unsigned one. Call it once every option is declared.
void require_decimal_numbers(CLI::App* app);

}  // namespace huygens
