#pragma once
// What a Publisher or Subscription holds (endpoint.cpp); WaitSet (wait_set.cpp) attaches a subscription's read
// condition.
#include <dds/dds.h>

#include <memory>
#include <string>

#include "participant_impl.hpp"
#include "type_support.hpp"

namespace huygens::nodes::detail {

struct EndpointImpl {
  std::shared_ptr<ParticipantImpl> participant;
  const TypeSupport* type = nullptr;
  std::string topic_name;
  dds_entity_t topic = 0;
  dds_entity_t endpoint = 0;       ///< the writer or the reader
  dds_entity_t waitset = 0;        ///< subscriptions: waits on `readcondition`
  dds_entity_t readcondition = 0;  ///< subscriptions: any sample in the reader

  EndpointImpl() = default;
  EndpointImpl(const EndpointImpl&) = delete;
  EndpointImpl& operator=(const EndpointImpl&) = delete;
  ~EndpointImpl() {
    if (waitset > 0) dds_delete(waitset);
    if (endpoint > 0) dds_delete(endpoint);  // and its read condition
    if (topic > 0) dds_delete(topic);
  }
};

}  // namespace huygens::nodes::detail
