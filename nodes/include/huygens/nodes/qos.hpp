#pragma once
// Quality of service as ROS 2 states it (rmw_qos_profile_t) and the profiles huygens' streams use, with ROS 2
// Humble's values (rmw/qos_profiles.h, rclcpp/qos.cpp). nodes/src/dds_qos.cpp maps a Qos to DDS exactly as
// rmw_cyclonedds' create_readwrite_qos does (docs/ros2.md has the table):
//   history KEEP_LAST depth, reliability (RELIABLE with an infinite max blocking time | BEST_EFFORT), durability,
//   deadline and lifespan when finite, liveliness AUTOMATIC with the lease duration, auto-dispose off;
//   and the data representation XCDR1, the one ROS 2 Humble's rmw_cyclonedds writes and reads.
// KEEP_ALL history and MANUAL_BY_TOPIC liveliness are not offered (no huygens stream needs them).
#include <limits>
#include <string>

namespace huygens::nodes {

enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };

struct Qos {
  static constexpr double kInfinite = std::numeric_limits<double>::infinity();

  int depth = 10;  ///< history KEEP_LAST depth, >= 1
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  double deadline_s = kInfinite;          ///< > 0; infinite: no deadline
  double lifespan_s = kInfinite;          ///< > 0; infinite: samples never expire
  double liveliness_lease_s = kInfinite;  ///< > 0; AUTOMATIC liveliness with this lease duration

  bool IsValid(std::string* error) const;

  /// rmw_qos_profile_default (rclcpp's default): keep-last 10, reliable, volatile. Commands (cmd_vel), paths.
  static Qos Default();
  /// rmw_qos_profile_sensor_data (rclcpp::SensorDataQoS): keep-last 5, best effort, volatile. Odometry, joints.
  static Qos SensorData();
  /// rclcpp::ClockQoS: the sensor-data profile with keep-last 1. /clock.
  static Qos Clock();
  /// This profile with AUTOMATIC liveliness of lease `lease_s`: a reader learns within about `lease_s` that a writer
  /// is gone (its process died or hangs), as a fleet member needs of its neighbours.
  Qos with_liveliness_lease(double lease_s) const;
};

/// Whether a writer with `writer` and a reader with `reader` match, by DDS's request-offered rules for the policies a
/// Qos holds (as rmw_qos_profile_check_compatible): a reliable reader needs a reliable writer, a transient-local
/// reader a transient-local writer, the reader's deadline and lease must be no shorter than the writer's. When they
/// do not match, `why` (optional) names the first policy that fails.
bool qos_compatible(const Qos& writer, const Qos& reader, std::string* why = nullptr);

}  // namespace huygens::nodes
