#include "dds_qos.hpp"

#include <cmath>

namespace huygens::nodes::detail {

dds_duration_t to_dds_duration(double s) {
  if (std::isinf(s) || s * 1e9 >= static_cast<double>(DDS_INFINITY)) return DDS_INFINITY;
  return static_cast<dds_duration_t>(std::llround(s * 1e9));
}

DdsQos to_dds_qos(const Qos& qos) {
  DdsQos q(dds_create_qos());
  dds_qset_writer_data_lifecycle(q.get(), false);  // rmw_cyclonedds: "disable autodispose"
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, qos.depth);
  if (qos.reliability == Reliability::kReliable) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
  } else {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  if (qos.durability == Durability::kTransientLocal) {
    // As rmw_cyclonedds: the durability service keeps what the history keeps.
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_durability_service(q.get(), 0, DDS_HISTORY_KEEP_LAST, qos.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  }
  if (!std::isinf(qos.lifespan_s)) dds_qset_lifespan(q.get(), to_dds_duration(qos.lifespan_s));
  if (!std::isinf(qos.deadline_s)) dds_qset_deadline(q.get(), to_dds_duration(qos.deadline_s));
  dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, to_dds_duration(qos.liveliness_lease_s));
  // ROS 2 Humble's rmw_cyclonedds writes and reads XCDR1 only (its sertype allows nothing else).
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q.get(), 1, &xcdr1);
  return q;
}

}  // namespace huygens::nodes::detail
