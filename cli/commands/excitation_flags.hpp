#pragma once
// The excitation flags of `simulate-log` and `excite`: --excitation, --duration, --rate, --amplitude, --seed.
#include <string>

#include "huygens/cli/identify_commands.hpp"
#include "huygens/estimation/synthetic_log.hpp"
#include "huygens/model/status.hpp"

namespace huygens {

/// Declares the flags on `sub`, writing into `*flags` (which must outlive the parse).
void add_excitation_flags(CLI::App* sub, ExcitationFlags* flags);

/// The library's options with the flags applied. kBadInput naming the flag and its value ("excite: --rate 0 Hz
/// must be positive"), or a length of more than kMaxExcitationRows samples.
Status excitation_options(const ExcitationFlags& flags, const std::string& command, ExcitationOptions* out);

/// Most samples an excitation or a synthetic log may have (a day at 100 Hz is 8.6e6).
inline constexpr double kMaxExcitationRows = 1e7;

}  // namespace huygens
