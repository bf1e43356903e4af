#pragma once
// `huygens node robot ROBOT_SCENARIO`: the plant of `huygens track` (the scenario's tracking.plant: the ideal
// kinematic drive or the DrivePlant with dynamics, model/drive_plant.hpp) as a process of its own (docs/ros2.md
// "node robot"). At every step of the scenario's sample time T_s (50 Hz by default) it publishes, stamped with its
// time t_k:
//   NS/odom          nav_msgs/Odometry, frame odom, child frame base_link: the wheel odometry of its encoders (the
//                    estimator of track, estimation/odometry.hpp) and the drive's twist;
//   NS/joint_states  sensor_msgs/JointState, left_wheel_joint and right_wheel_joint: encoder angle [rad], wheel speed
//                    [rad/s], drive effort [N m or V; 0 for the kinematic plant];
//   /clock           rosgraph_msgs/Clock t_k, only with --time-scale (it owns simulated time);
// then holds the latest NS/cmd_vel (geometry_msgs/Twist; zero before the first, and zero again once the latest is
// older than the command timeout: it brakes) until the wall time of t_{k+1}, clips it to the drives' v_max and
// omega_max as track's loop does, and advances the plant over T_s. Time t_k = k T_s runs K times faster than the
// wall clock with --time-scale K. It stops on SIGINT, SIGTERM or after --duration, and then writes robot.csv.
#include <iosfwd>
#include <string>

#include "run/node_common.hpp"

namespace huygens {

struct RobotNodeOptions {
  std::string scenario;
  NodeFlags node;
  double duration_s = 0.0;     ///< simulated time after which it stops [s], >= 0; 0: until SIGINT or SIGTERM
  double cmd_timeout_s = 0.5;  ///< a cmd_vel older than this (simulated time) is replaced by zero [s], > 0
  std::string out_dir;         ///< where robot.csv goes; empty: no file
};

/// robot.csv: t, x, y, theta, v, omega (the true state at t_k), x_odom, y_odom, theta_odom (what odom said),
/// v_cmd, omega_cmd (the twist applied over [t_k, t_k+1]), cmd_age (simulated seconds since that cmd_vel arrived,
/// NaN before the first), phi_left, phi_right.
int run_robot_node(const RobotNodeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace huygens
