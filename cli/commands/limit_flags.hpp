#pragma once
// The limit flags shared by every command that reads limits: --v-max, --a-max, --omega-max, --alpha-max.
// Each given flag overrides the scenario's limit of the same meaning (docs/design.md: flags override scenario
// values; summary.json records the values actually used).
#include <string>

#include "huygens/cli/commands.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"

namespace huygens {

/// Declares the four flags on `sub`, writing into `*flags` (which must outlive the parse).
void add_limit_flags(CLI::App* sub, LimitFlags* flags);

/// Copies every given flag over `*limits`. Errors (kBadInput, one line naming the flag and value): a
/// flag that is not positive and finite ("COMMAND: --v-max 0 m/s must be positive and finite"); with
/// `require_all`, any flag not given ("COMMAND: without --scenario give all four limits; missing
/// --a-max, ..."); then any limit of the result that is not valid.
Status apply_limit_flags(const LimitFlags& flags, bool require_all, const std::string& command, Limits* limits);

}  // namespace huygens
