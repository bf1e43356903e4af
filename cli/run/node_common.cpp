// What the node commands share (node_common.hpp).
#include "huygens/config.hpp"
#if HUYGENS_HAS_DDS
#include "run/node_common.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "huygens/model/csv.hpp"
#include "huygens/nodes/names.hpp"

namespace huygens {

void add_node_flags(CLI::App* sub, NodeFlags* flags) {
  sub->add_option("--namespace", flags->ns, "the robot's ROS 2 namespace (its topics are NS/cmd_vel, NS/odom, ...)")
      ->capture_default_str();
  sub->add_option_function<int>(
      "--domain-id", [flags](const int& id) { flags->domain_id = id; },
      "DDS domain id, 0..232 (default: ROS_DOMAIN_ID when set, else 0)");
  sub->add_option_function<double>(
      "--time-scale", [flags](const double& k) { flags->time_scale = k; },
      "run K times faster than real time on simulated time, /clock published by the robot node (default: the wall "
      "clock)");
}

Status check_node_flags(const std::string& command, const NodeFlags& flags) {
  if (const Status s = nodes::validate_namespace(flags.ns); !s.ok())
    return {s.code, command + ": --namespace: " + s.message};
  if (const auto& k = flags.time_scale; k && !(std::isfinite(*k) && *k > 0.0))
    return Status::BadInput(command + ": --time-scale " + format_csv_number(*k) + " must be positive");
  int id = 0;
  return node_domain_id(command, flags, &id);
}

std::string node_topic(const NodeFlags& flags, const std::string& name) {
  std::string resolved;
  nodes::resolve_topic_name(flags.ns, name, &resolved);  // the namespace is checked by check_node_flags
  return resolved;
}

Status node_domain_id(const std::string& command, const NodeFlags& flags, int* domain_id) {
  const Status s = nodes::resolve_domain_id(flags.domain_id, std::getenv("ROS_DOMAIN_ID"), domain_id);
  return s.ok() ? s : Status{s.code, command + ": " + s.message};
}

Status open_node_participant(const std::string& command, const NodeFlags& flags, nodes::Participant* participant) {
  nodes::ParticipantOptions options;
  options.domain_id = flags.domain_id;
  const Status s = participant->Open(options);
  return s.ok() ? s : Status{s.code, command + ": " + s.message};
}

Status refuse_second_writer(const std::string& command, const nodes::Participant& participant,
                            const std::string& ros_topic, double wait_s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  const std::string dds_topic = nodes::dds_topic_name(ros_topic);
  for (const nodes::DiscoveredPublication& p : participant.discovered_publications()) {
    if (!p.local && p.dds_topic == dds_topic) {
      return Status::BadInput(command + ": " + ros_topic + " already has a publisher on domain " +
                              std::to_string(participant.domain_id()) +
                              " (another node or launch on this namespace); use another --namespace or domain id");
    }
  }
  return Status::Ok();
}

double epoch_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace huygens
#endif  // HUYGENS_HAS_DDS
