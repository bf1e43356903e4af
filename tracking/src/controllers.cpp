#include "huygens/tracking/controllers.hpp"

#include <algorithm>

namespace huygens {
namespace {

template <typename Gains>
void describe(const GainFields<Gains>& fields, const Gains& g, GainVector* out) {
  for (const auto& f : fields) {
    if (!f.tunable) continue;
    out->names.push_back(f.name);
    out->values.push_back(std::clamp(g.*(f.field), f.lower, f.upper));
    out->lower.push_back(f.lower);
    out->upper.push_back(f.upper);
  }
}

template <typename Gains>
void assign(const GainFields<Gains>& fields, const std::vector<double>& values, Gains* g) {
  std::size_t i = 0;
  for (const auto& f : fields) {
    if (f.tunable && i < values.size()) g->*(f.field) = values[i++];
  }
}

}  // namespace

const GainFields<LinearGains>& linear_gain_fields() {
  static const GainFields<LinearGains> fields = {{"k_x", &LinearGains::k_x_per_s, true, 0.1, 10.0},
                                                 {"k_y", &LinearGains::k_y_per_ms, true, 0.1, 50.0},
                                                 {"k_phi", &LinearGains::k_phi_per_s, true, 0.1, 10.0}};
  return fields;
}

const GainFields<PurePursuitGains>& pure_pursuit_gain_fields() {
  static const GainFields<PurePursuitGains> fields = {
      {"lookahead_time", &PurePursuitGains::lookahead_time_s, true, 0.2, 4.0},
      {"lookahead_min", &PurePursuitGains::lookahead_min_m},
      {"lookahead_max", &PurePursuitGains::lookahead_max_m, true, 0.1, 2.0},
      {"regulation_radius", &PurePursuitGains::regulation_radius_m, true, 0.02, 2.0},
      {"k_progress", &PurePursuitGains::k_progress_per_s, true, 0.0, 5.0},
      {"rotate_threshold", &PurePursuitGains::rotate_threshold_rad},
      {"rotate_release", &PurePursuitGains::rotate_release_rad},
      {"k_rotate", &PurePursuitGains::k_rotate_per_s}};
  return fields;
}

const GainFields<BangBangGains>& bang_bang_gain_fields() {
  static const GainFields<BangBangGains> fields = {
      {"cx_fraction", &BangBangGains::cx_fraction, true, 0.02, 1.0},
      {"cx_min_fraction", &BangBangGains::cx_min_fraction},
      {"v_floor", &BangBangGains::v_floor_mps},
      {"v_rest", &BangBangGains::v_rest_mps},
      {"settle_samples", &BangBangGains::settle_samples, true, 1.0, 10.0},
      {"landing_layer", &BangBangGains::landing_layer_m, true, 0.0005, 0.05},
      {"park_enter", &BangBangGains::park_enter_m},
      {"park_leave", &BangBangGains::park_leave_m},
      {"park_drive_bearing", &BangBangGains::park_drive_bearing_rad},
      {"park_reach", &BangBangGains::park_reach_m}};
  return fields;
}

std::unique_ptr<KinematicController> make_controller(const std::string& name, const ControllerGains& g) {
  if (name == "linear") return std::make_unique<LinearTracker>(g.linear);
  if (name == "pure_pursuit") return std::make_unique<PurePursuit>(g.pure_pursuit);
  if (name == "bang_bang") return std::make_unique<BangBangTracker>(g.bang_bang);
  return nullptr;
}

GainVector tunable_gains(const std::string& controller, const ControllerGains& g) {
  GainVector v;
  if (controller == "linear") describe(linear_gain_fields(), g.linear, &v);
  if (controller == "pure_pursuit") describe(pure_pursuit_gain_fields(), g.pure_pursuit, &v);
  if (controller == "bang_bang") describe(bang_bang_gain_fields(), g.bang_bang, &v);
  return v;
}

ControllerGains with_tuned_values(const std::string& controller, ControllerGains g, const std::vector<double>& values) {
  if (controller == "linear") assign(linear_gain_fields(), values, &g.linear);
  if (controller == "pure_pursuit") {
    assign(pure_pursuit_gain_fields(), values, &g.pure_pursuit);
    g.pure_pursuit.lookahead_min_m = std::min(g.pure_pursuit.lookahead_min_m, g.pure_pursuit.lookahead_max_m);
  }
  if (controller == "bang_bang") {
    assign(bang_bang_gain_fields(), values, &g.bang_bang);
    g.bang_bang.cx_min_fraction = std::min(g.bang_bang.cx_min_fraction, g.bang_bang.cx_fraction);
  }
  return g;
}

}  // namespace huygens
