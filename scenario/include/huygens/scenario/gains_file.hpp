#pragma once
// gains.yaml: a gains block at the top level, {linear: {...}, pure_pursuit: {...}, bang_bang: {...}}
// (every part optional; the keys of docs/scenario.md `tracking.gains`). `huygens tune` writes one with the
// tuned controller's block; `track`, `compare` and `tune` read one with `--gains FILE`.
#include <string>

#include "huygens/model/status.hpp"
#include "huygens/tracking/controllers.hpp"

namespace huygens {

/// Reads the gains file at `path` over `*gains`: each gain it gives replaces the one there, the others are
/// kept. kBadInput "FILE:LINE:COL: MESSAGE" (one line) on a file that cannot be read, invalid YAML, an
/// unknown key or a bad value; `*gains` is then left as it was.
Status load_gains_file(const std::string& path, ControllerGains* gains);
/// The same from YAML text; `source_name` stands for the file name in messages.
Status parse_gains_file(const std::string& yaml_text, const std::string& source_name, ControllerGains* gains);

/// The text of a gains file holding `controller`'s block only, every gain of it (not only the tunable ones)
/// at full precision (shortest round trip), after the comment lines `header` (each written "# LINE").
std::string gains_file_text(const std::string& controller, const ControllerGains& gains, const std::string& header);

}  // namespace huygens
