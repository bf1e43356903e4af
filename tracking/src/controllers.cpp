#include "huygens/tracking/controllers.hpp"

#include <algorithm>

namespace huygens {
namespace {

// One tunable gain: its scenario key, where it lives, and its search box.
template <typename Gains>
struct Knob {
  const char* name;
  double Gains::*field;
  double lower, upper;
};

const Knob<LinearGains> kLinear[] = {
    {"k_x", &LinearGains::k_x_per_s, 0.1, 10.0},
    {"k_y", &LinearGains::k_y_per_ms, 0.1, 50.0},
    {"k_phi", &LinearGains::k_phi_per_s, 0.1, 10.0},
};
const Knob<PurePursuitGains> kPurePursuit[] = {
    {"lookahead_time", &PurePursuitGains::lookahead_time_s, 0.2, 4.0},
    {"lookahead_max", &PurePursuitGains::lookahead_max_m, 0.1, 2.0},
    {"regulation_radius", &PurePursuitGains::regulation_radius_m, 0.02, 2.0},
    {"k_progress", &PurePursuitGains::k_progress_per_s, 0.0, 5.0},
};
const Knob<BangBangGains> kBangBang[] = {
    {"cx_fraction", &BangBangGains::cx_fraction, 0.02, 1.0},
    {"settle_samples", &BangBangGains::settle_samples, 1.0, 10.0},
    {"landing_layer", &BangBangGains::landing_layer_m, 0.0005, 0.05},
};

template <typename Gains, std::size_t N>
void describe(const Knob<Gains> (&knobs)[N], const Gains& g, GainVector* out) {
  for (const auto& k : knobs) {
    out->names.push_back(k.name);
    out->values.push_back(std::clamp(g.*(k.field), k.lower, k.upper));
    out->lower.push_back(k.lower);
    out->upper.push_back(k.upper);
  }
}

template <typename Gains, std::size_t N>
void assign(const Knob<Gains> (&knobs)[N], const std::vector<double>& values, Gains* g) {
  for (std::size_t i = 0; i < N && i < values.size(); ++i) g->*(knobs[i].field) = values[i];
}

}  // namespace

std::unique_ptr<KinematicController> make_controller(const std::string& name, const ControllerGains& g) {
  if (name == "linear") return std::make_unique<LinearTracker>(g.linear);
  if (name == "pure_pursuit") return std::make_unique<PurePursuit>(g.pure_pursuit);
  if (name == "bang_bang") return std::make_unique<BangBangTracker>(g.bang_bang);
  return nullptr;
}

GainVector tunable_gains(const std::string& controller, const ControllerGains& g) {
  GainVector v;
  if (controller == "linear") describe(kLinear, g.linear, &v);
  if (controller == "pure_pursuit") describe(kPurePursuit, g.pure_pursuit, &v);
  if (controller == "bang_bang") describe(kBangBang, g.bang_bang, &v);
  return v;
}

ControllerGains with_tuned_values(const std::string& controller, ControllerGains g, const std::vector<double>& values) {
  if (controller == "linear") assign(kLinear, values, &g.linear);
  if (controller == "pure_pursuit") {
    assign(kPurePursuit, values, &g.pure_pursuit);
    g.pure_pursuit.lookahead_min_m = std::min(g.pure_pursuit.lookahead_min_m, g.pure_pursuit.lookahead_max_m);
  }
  if (controller == "bang_bang") {
    assign(kBangBang, values, &g.bang_bang);
    g.bang_bang.cx_min_fraction = std::min(g.bang_bang.cx_min_fraction, g.bang_bang.cx_fraction);
  }
  return g;
}

}  // namespace huygens
