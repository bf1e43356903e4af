#include "huygens/tracking/controller.hpp"

#include <algorithm>

namespace huygens {
namespace {

// A command is shaped a hair inside its limits so that round-off never makes the simulator clip it.
constexpr double kInside = 1.0 - 1e-12;

double shape(double desired, double previous, double max_value, double max_rate, double dt) {
  const double step = max_rate * dt * kInside;
  const double lo = std::max(-max_value * kInside, previous - step);
  const double hi = std::min(max_value * kInside, previous + step);
  return lo <= hi ? std::clamp(desired, lo, hi) : std::clamp(previous, -max_value, max_value);
}

}  // namespace

Twist shape_command(const Twist& desired, const Twist& previous, const Limits& l, double dt_s) {
  return {shape(desired.v_mps, previous.v_mps, l.v_max_mps, l.a_max_mps2, dt_s),
          shape(desired.omega_radps, previous.omega_radps, l.omega_max_radps, l.alpha_max_radps2, dt_s)};
}

}  // namespace huygens
