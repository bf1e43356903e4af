#include "commands/limit_flags.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

/// One flag: its name, help text, where it is stored and which limit it overrides.
struct LimitFlag {
  const char* name;
  const char* unit;
  const char* help;
  std::optional<double> LimitFlags::*value;
  double Limits::*target;
};

const std::vector<LimitFlag>& limit_flags() {
  static const std::vector<LimitFlag> flags = {
      {"--v-max", "m/s", "linear speed limit [m/s] (overrides the scenario)", &LimitFlags::v_max_mps,
       &Limits::v_max_mps},
      {"--a-max", "m/s^2", "linear acceleration limit [m/s^2]", &LimitFlags::a_max_mps2, &Limits::a_max_mps2},
      {"--omega-max", "rad/s", "angular velocity limit [rad/s]", &LimitFlags::omega_max_radps,
       &Limits::omega_max_radps},
      {"--alpha-max", "rad/s^2", "angular acceleration limit [rad/s^2]", &LimitFlags::alpha_max_radps2,
       &Limits::alpha_max_radps2}};
  return flags;
}

}  // namespace

void add_limit_flags(CLI::App* sub, LimitFlags* flags) {
  for (const LimitFlag& f : limit_flags()) {
    const auto field = f.value;
    sub->add_option_function<double>(
        f.name, [flags, field](const double& x) { flags->*field = x; }, f.help);
  }
}

Status apply_limit_flags(const LimitFlags& flags, bool require_all, const std::string& command, Limits* limits) {
  std::string missing;
  for (const LimitFlag& f : limit_flags()) {
    const std::optional<double>& given = flags.*f.value;
    if (given.has_value()) {
      if (!std::isfinite(*given) || *given <= 0.0) {
        return Status::BadInput(command + ": " + f.name + " " + format_csv_number(*given) + " " + f.unit +
                                " must be positive and finite");
      }
      limits->*f.target = *given;
    } else if (require_all) {
      missing += std::string(missing.empty() ? "" : ", ") + f.name;
    }
  }
  if (!missing.empty()) {
    return Status::BadInput(command + ": without --scenario give all four limits; missing " + missing);
  }
  std::string error;
  if (!limits->IsValid(&error)) return Status::BadInput(command + ": limit " + error);
  return Status::Ok();
}

}  // namespace huygens
