#include "huygens/cli/number_flags.hpp"

#include <CLI/CLI.hpp>

#include <regex>
#include <string>

#include "huygens/model/input_text.hpp"

namespace huygens {
namespace {

/// The check of one kind of number: `pattern` the text must match, `what` the message names.
CLI::Validator decimal(const char* pattern, const std::string& what) {
  const std::regex re(pattern, std::regex::icase);
  return CLI::Validator(
      [re, what](std::string& text) {
        return std::regex_match(text, re) ? std::string() : "'" + excerpt(text) + "' is not " + what;
      },
      "", "decimal");
}

void add_checks(CLI::App* app) {
  static const CLI::Validator real =
      decimal(R"([+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?|[+-]?(inf|infinity|nan))", "a decimal number");
  static const CLI::Validator whole = decimal(R"([+-]?(0|[1-9]\d*))", "a decimal whole number");
  static const CLI::Validator natural = decimal(R"(\+?(0|[1-9]\d*))", "a decimal whole number >= 0");
  for (CLI::Option* option : app->get_options()) {
    const std::string type = option->get_type_name();
    if (type == "FLOAT") option->check(real);
    if (type == "INT") option->check(whole);
    if (type == "UINT") option->check(natural);
  }
  for (CLI::App* sub : app->get_subcommands({})) add_checks(sub);
}

}  // namespace

void require_decimal_numbers(CLI::App* app) { add_checks(app); }

}  // namespace huygens
