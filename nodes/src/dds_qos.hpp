#pragma once
// Qos -> dds_qos_t, as rmw_cyclonedds (Humble) maps rmw_qos_profile_t in create_readwrite_qos (rmw_node.cpp).
#include <dds/dds.h>

#include <memory>

#include "huygens/nodes/qos.hpp"

namespace huygens::nodes::detail {

struct DdsQosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using DdsQos = std::unique_ptr<dds_qos_t, DdsQosDeleter>;

/// The reader or writer QoS of `qos` (valid: Qos::IsValid).
DdsQos to_dds_qos(const Qos& qos);
/// Seconds -> DDS duration; infinity -> DDS_INFINITY.
dds_duration_t to_dds_duration(double s);

}  // namespace huygens::nodes::detail
