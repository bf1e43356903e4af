// The QoS profiles of ROS 2 Humble (rmw/include/rmw/qos_profiles.h, rclcpp/src/rclcpp/qos.cpp) and DDS's
// request-offered compatibility for the policies a Qos holds.
#include "huygens/nodes/qos.hpp"

#include <cmath>

namespace huygens::nodes {
namespace {

bool positive_or_infinite(double d) { return d > 0.0 && !std::isnan(d); }

bool fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

}  // namespace

bool Qos::IsValid(std::string* error) const {
  auto fail_with = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (depth < 1) return fail_with("QoS depth " + std::to_string(depth) + " must be >= 1");
  if (!positive_or_infinite(deadline_s))
    return fail_with("QoS deadline " + std::to_string(deadline_s) + " s must be > 0");
  if (!positive_or_infinite(lifespan_s))
    return fail_with("QoS lifespan " + std::to_string(lifespan_s) + " s must be > 0");
  if (!positive_or_infinite(liveliness_lease_s)) {
    return fail_with("QoS liveliness lease " + std::to_string(liveliness_lease_s) + " s must be > 0");
  }
  return true;
}

Qos Qos::Default() { return Qos{}; }

Qos Qos::SensorData() {
  Qos q;
  q.depth = 5;
  q.reliability = Reliability::kBestEffort;
  return q;
}

Qos Qos::Clock() {
  Qos q = SensorData();
  q.depth = 1;
  return q;
}

Qos Qos::with_liveliness_lease(double lease_s) const {
  Qos q = *this;
  q.liveliness_lease_s = lease_s;
  return q;
}

bool qos_compatible(const Qos& writer, const Qos& reader, std::string* why) {
  if (reader.reliability == Reliability::kReliable && writer.reliability == Reliability::kBestEffort) {
    return fail(why, "reliability: a reliable reader does not match a best-effort writer");
  }
  if (reader.durability == Durability::kTransientLocal && writer.durability == Durability::kVolatile) {
    return fail(why, "durability: a transient-local reader does not match a volatile writer");
  }
  if (reader.deadline_s < writer.deadline_s) {
    return fail(why, "deadline: the reader's " + std::to_string(reader.deadline_s) +
                         " s is shorter than the writer's " + std::to_string(writer.deadline_s) + " s");
  }
  if (reader.liveliness_lease_s < writer.liveliness_lease_s) {
    return fail(why, "liveliness: the reader's lease " + std::to_string(reader.liveliness_lease_s) +
                         " s is shorter than the writer's " + std::to_string(writer.liveliness_lease_s) + " s");
  }
  return true;
}

}  // namespace huygens::nodes
