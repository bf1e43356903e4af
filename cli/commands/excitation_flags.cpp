#include "commands/excitation_flags.hpp"

#include <CLI/CLI.hpp>
#include <cmath>

#include "huygens/model/csv.hpp"

namespace huygens {

void add_excitation_flags(CLI::App* sub, ExcitationFlags* f) {
  sub->add_option("--excitation", f->kind, "multisine (with slow ramps through zero speed) or steps")
      ->capture_default_str();
  sub->add_option("--duration", f->duration_s, "length [s], > 0")->capture_default_str();
  sub->add_option("--rate", f->rate_hz, "sample rate [Hz], > 0")->capture_default_str();
  sub->add_option("--amplitude", f->amplitude_Nm, "torque amplitude A [N m], >= 0")->capture_default_str();
  sub->add_option("--seed", f->seed, "random seed (a whole number >= 0)")->capture_default_str();
}

Status excitation_options(const ExcitationFlags& f, const std::string& command, ExcitationOptions* out) {
  const auto bad = [&](const std::string& flag, double x, const std::string& what) {
    return Status::BadInput(command + ": " + flag + " " + format_csv_number(x) + " " + what);
  };
  ExcitationOptions o;
  if (!parse_excitation_kind(f.kind, &o.kind)) {
    return Status::BadInput(command + ": --excitation '" + f.kind + "' must be 'multisine' or 'steps'");
  }
  if (!(f.duration_s > 0.0 && std::isfinite(f.duration_s)))
    return bad("--duration", f.duration_s, "s must be positive");
  if (!(f.rate_hz > 0.0 && std::isfinite(f.rate_hz))) return bad("--rate", f.rate_hz, "Hz must be positive");
  if (!(f.amplitude_Nm >= 0.0 && std::isfinite(f.amplitude_Nm))) {
    return bad("--amplitude", f.amplitude_Nm, "N m must be >= 0");
  }
  if (f.duration_s * f.rate_hz > kMaxExcitationRows) {
    return bad("--duration", f.duration_s,
               "s at --rate " + format_csv_number(f.rate_hz) + " Hz gives more than " +
                   format_csv_number(kMaxExcitationRows) + " samples");
  }
  o.duration_s = f.duration_s;
  o.rate_hz = f.rate_hz;
  o.amplitude_Nm = f.amplitude_Nm;
  o.seed = f.seed;
  std::string why;
  if (!o.IsValid(&why)) return Status::BadInput(command + ": " + why);
  *out = o;
  return Status::Ok();
}

}  // namespace huygens
