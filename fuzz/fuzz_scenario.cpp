// libFuzzer target: the scenario schema (scenario/): the input as a scenario file (every block: robot, limits,
// start, transitions, path, goal/map/planner, reference, tracking, fleet), as a robot file and as a gains file.
// Asserts: one-line errors; a robot file that reads back from robot_yaml() to the same values.
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "fuzz_checks.hpp"
#include "huygens/model/dynamics_params.hpp"
#include "huygens/model/plant.hpp"
#include "huygens/scenario/gains_file.hpp"
#include "huygens/scenario/scenario.hpp"

namespace {

using huygens::fuzz::broken;
using huygens::fuzz::same;

void expect_same_robot(const huygens::RobotSpec& a, const huygens::RobotSpec& b) {
  bool equal = same(a.wheel_radius_m, b.wheel_radius_m) && same(a.track_width_m, b.track_width_m) &&
               a.footprint_radius_m.has_value() == b.footprint_radius_m.has_value() &&
               a.dynamics.has_value() == b.dynamics.has_value();
  if (equal && a.footprint_radius_m) equal = same(*a.footprint_radius_m, *b.footprint_radius_m);
  if (equal && a.dynamics) {
    const huygens::RobotDynamics &da = *a.dynamics, &db = *b.dynamics;
    equal = da.index() == db.index() && same(huygens::input_limit(da), huygens::input_limit(db));
    if (equal) {
      std::visit(
          [&](const auto& ma) {
            const auto& mb = std::get<std::decay_t<decltype(ma)>>(db);
            for (const auto& p : huygens::param_table(ma).params) equal = equal && same(p.get(ma), p.get(mb));
          },
          da);
    }
  }
  if (!equal) broken("robot_yaml round trip", huygens::robot_yaml(a));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  const huygens::ScenarioResult scenario = huygens::parse_scenario(text, "fuzz.yaml");
  huygens::fuzz::expect_one_line_error(scenario.status, "parse_scenario");

  const huygens::RobotFileResult robot = huygens::parse_robot_file(text, "fuzz.robot.yaml");
  huygens::fuzz::expect_one_line_error(robot.status, "parse_robot_file");
  if (robot.status.ok()) {
    const huygens::RobotFileResult back = huygens::parse_robot_file(huygens::robot_yaml(robot.robot), "back.yaml");
    if (!back.status.ok()) broken("robot_yaml reads back", back.status.message);
    expect_same_robot(robot.robot, back.robot);
  }

  huygens::ControllerGains gains;
  huygens::fuzz::expect_one_line_error(huygens::parse_gains_file(text, "fuzz.gains.yaml", &gains), "parse_gains_file");
  return 0;
}
