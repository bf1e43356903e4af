// Writers of the wrong types for tests/nodes/test_malformed.cpp:
//   nodes_test_wrong_writer DOMAIN_ID LIFETIME_S
// On DOMAIN_ID, with the shipped configuration (nodes/config/cyclonedds.xml, HUYGENS_NODES_CONFIG), it writes every
// 20 ms, until SIGTERM or LIFETIME_S, one sample of each type of idl/wrong_types.idl: a short "Twist_" and a
// "NotTwist_" on rt/robot1/cmd_vel, a "JointState_" with an impossible string length on rt/robot1/joint_states.
// Raw Cyclone, without huygens::nodes: its C types carry the names of huygens' own (geometry_msgs_msg_dds__Twist_),
// which must not meet in one program. Exits 0, 2 on bad arguments, 3 when DDS refuses an entity.
#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "wrong_types.h"  // generated from tests/nodes/idl/wrong_types.idl

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DOMAIN_ID LIFETIME_S\n", argv[0]);
    return 2;
  }
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::atof(argv[2]));
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  const dds_entity_t domain_entity = dds_create_domain(domain, "file://" HUYGENS_NODES_CONFIG);
  const dds_entity_t pp = dds_create_participant(domain, nullptr, nullptr);
  if (domain_entity < 0 || pp < 0) {
    std::fprintf(stderr, "wrong writer: no participant: %s\n", dds_strretcode(pp < 0 ? pp : domain_entity));
    return 3;
  }
  const dds_entity_t t_short =
      dds_create_topic(pp, &geometry_msgs_msg_dds__Twist__desc, "rt/robot1/cmd_vel", nullptr, nullptr);
  const dds_entity_t t_other =
      dds_create_topic(pp, &huygens_test_msg_dds__NotTwist__desc, "rt/robot1/cmd_vel", nullptr, nullptr);
  const dds_entity_t t_joints =
      dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, "rt/robot1/joint_states", nullptr, nullptr);
  if (t_short < 0 || t_other < 0 || t_joints < 0) {
    std::fprintf(stderr, "wrong writer: topics: %s, %s, %s\n", dds_strretcode(t_short), dds_strretcode(t_other),
                 dds_strretcode(t_joints));
    return 3;
  }
  // As huygens' default QoS, so that only the type can keep reader and writer apart.
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t w_short = dds_create_writer(pp, t_short, qos, nullptr);
  const dds_entity_t w_other = dds_create_writer(pp, t_other, qos, nullptr);
  const dds_entity_t w_joints = dds_create_writer(pp, t_joints, qos, nullptr);
  dds_delete_qos(qos);
  if (w_short < 0 || w_other < 0 || w_joints < 0) {
    std::fprintf(stderr, "wrong writer: writers: %s, %s, %s\n", dds_strretcode(w_short), dds_strretcode(w_other),
                 dds_strretcode(w_joints));
    return 3;
  }
  geometry_msgs_msg_dds__Twist_ short_twist{1.5};
  char text[] = "not a twist";
  huygens_test_msg_dds__NotTwist_ other{text, {1, 2, 3, 4, 5, 6}};
  sensor_msgs_msg_dds__JointState_ joints{1, 2, 0xfffffff0u, 3.0};
  while (!g_stop.load() && std::chrono::steady_clock::now() < end) {
    dds_write(w_short, &short_twist);
    dds_write(w_other, &other);
    dds_write(w_joints, &joints);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  dds_delete(domain_entity);
  return 0;
}
