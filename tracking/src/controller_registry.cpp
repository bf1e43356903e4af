#include "huygens/tracking/controller_registry.hpp"

#include <algorithm>

namespace huygens {
namespace {

template <typename Gains>
std::vector<GainSlot> slots(const GainFields<Gains>& fields, Gains* g) {
  std::vector<GainSlot> out;
  out.reserve(fields.size());
  for (const auto& f : fields) out.push_back({f.name, &(g->*(f.field)), f.tunable, f.lower, f.upper});
  return out;
}

std::vector<ControllerRow> make_rows() {
  return {
      {"linear",
       ControllerLevel::kKinematic,
       "Method B of the planned-trajectories paper (linear feedback, eq. (11))",
       {0, 114, 178},  // Okabe-Ito blue
       [](const ControllerGains& g) -> std::unique_ptr<KinematicController> {
         return std::make_unique<LinearTracker>(g.linear);
       },
       [](ControllerGains& g) { return slots(linear_gain_fields(), &g.linear); },
       [](const ControllerGains& g, std::string* e) { return g.linear.IsValid(e); },
       nullptr},
      {"pure_pursuit",
       ControllerLevel::kKinematic,
       "pure pursuit with a speed-scaled look-ahead",
       {230, 159, 0},  // orange
       [](const ControllerGains& g) -> std::unique_ptr<KinematicController> {
         return std::make_unique<PurePursuit>(g.pure_pursuit);
       },
       [](ControllerGains& g) { return slots(pure_pursuit_gain_fields(), &g.pure_pursuit); },
       [](const ControllerGains& g, std::string* e) { return g.pure_pursuit.IsValid(e); },
       [](ControllerGains* g) {
         g->pure_pursuit.lookahead_min_m = std::min(g->pure_pursuit.lookahead_min_m, g->pure_pursuit.lookahead_max_m);
       }},
      {"bang_bang",
       ControllerLevel::kKinematic,
       "Method A of the planned-trajectories paper (bang-bang landing curve)",
       {0, 158, 115},  // green
       [](const ControllerGains& g) -> std::unique_ptr<KinematicController> {
         return std::make_unique<BangBangTracker>(g.bang_bang);
       },
       [](ControllerGains& g) { return slots(bang_bang_gain_fields(), &g.bang_bang); },
       [](const ControllerGains& g, std::string* e) { return g.bang_bang.IsValid(e); },
       [](ControllerGains* g) {
         g->bang_bang.cx_min_fraction = std::min(g->bang_bang.cx_min_fraction, g->bang_bang.cx_fraction);
       }},
      {kSynchronizationController,
       ControllerLevel::kTorque,
       "the torque-level wheel synchronization controller (docs/synchronization.md)",
       {204, 121, 167},  // reddish purple
       nullptr,
       nullptr,
       nullptr,
       nullptr},
  };
}

}  // namespace

const char* to_string(ControllerLevel level) { return level == ControllerLevel::kKinematic ? "kinematic" : "torque"; }

const std::vector<ControllerRow>& controller_registry() {
  static const std::vector<ControllerRow> rows = make_rows();  // built on first use: safe from any static initialiser
  return rows;
}

const ControllerRow* find_controller(const std::string& name) {
  for (const ControllerRow& row : controller_registry())
    if (name == row.name) return &row;
  return nullptr;
}

const std::vector<std::string>& controller_names(ControllerLevel level) {
  static const auto names = [](ControllerLevel l) {
    std::vector<std::string> out;
    for (const ControllerRow& row : controller_registry())
      if (row.level == l) out.emplace_back(row.name);
    return out;
  };
  static const std::vector<std::string> kinematic = names(ControllerLevel::kKinematic);
  static const std::vector<std::string> torque = names(ControllerLevel::kTorque);
  return level == ControllerLevel::kKinematic ? kinematic : torque;
}

std::string controller_names_text(bool torque_too) {
  std::vector<std::string> names = controller_names(ControllerLevel::kKinematic);
  if (torque_too) {
    const auto& t = controller_names(ControllerLevel::kTorque);
    names.insert(names.end(), t.begin(), t.end());
  }
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

}  // namespace huygens
