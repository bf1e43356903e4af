#pragma once
// The topics and QoS that the peer helper (peer_main.cpp) and the tests that start it agree on (header-only).
#include "huygens/nodes/qos.hpp"

namespace huygens::testing {

inline constexpr const char* kMirrorIn = "/mirror/in/";    ///< + short type name ("Twist")
inline constexpr const char* kMirrorOut = "/mirror/out/";  ///< + short type name
inline constexpr const char* kAliveTopic = "/fleet/robot2/path_parameter";
/// The liveliness lease of the `alive` peer's writer [s].
inline constexpr double kPeerLease_s = 0.2;
inline huygens::nodes::Qos alive_qos() { return huygens::nodes::Qos::Default().with_liveliness_lease(kPeerLease_s); }

}  // namespace huygens::testing
