#pragma once
// What a Participant holds; shared with its publishers and subscriptions, so that the DDS participant lives until
// the last of them is closed.
#include <dds/dds.h>

#include <string>

#include "huygens/nodes/participant.hpp"

namespace huygens::nodes::detail {

struct ParticipantImpl {
  dds_entity_t participant = 0;
  int domain_id = 0;
  ConfigSource source = ConfigSource::kShipped;

  ParticipantImpl() = default;
  ParticipantImpl(const ParticipantImpl&) = delete;
  ParticipantImpl& operator=(const ParticipantImpl&) = delete;
  ~ParticipantImpl();  // deletes the participant and releases the domain (participant.cpp)
};

/// Cyclone's text for a return code, e.g. "Precondition Not Met".
std::string dds_error(dds_return_t rc);

}  // namespace huygens::nodes::detail
