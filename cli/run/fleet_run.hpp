#pragma once
// `huygens fleet` internals (private to cli/): the files of a fleet run and its figure.
#include <string>

#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/fleet.hpp"
#include "huygens/plot/plot.hpp"
#include "report/summary_json.hpp"

namespace huygens {

/// robot_<id>.csv of robot i (0-based): t, pose, target (x_ref, y_ref, theta_ref as in tracking.csv), errors (4),
/// speeds, torques, commands, s, s_dot, xi, theta_hat, v_L_hat, d.
std::string fleet_robot_csv(const FleetResult& result, int i);
/// coordination.csv: t, then for each edge i-j "s_i-s_j" and the desired "d_i-d_j".
std::string fleet_coordination_csv(const FleetOptions& options, const FleetResult& result);
/// summary.json: status, diverged, final and RMS errors per robot and per edge, theta_hat, the values used.
summary::Json fleet_summary(const std::string& scenario_file, const FleetOptions& options, const FleetResult& result);
/// fleet.png / .svg: paths with the robots to scale, coordination errors, path-following errors, speeds, theta_hat.
plot::Figure fleet_figure(const std::string& scenario_file, const FleetOptions& options, const FleetResult& result);

}  // namespace huygens
