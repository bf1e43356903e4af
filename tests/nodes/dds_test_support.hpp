#pragma once
// What the DDS tests share (header-only): a domain id of their own, the bounds of their waits, and the peer helper.
//
// Domain ids: each test runs in its own process (gtest_discover_tests), which takes the domain
// kTestDomainFirst + pid mod kTestDomainCount, so tests that CTest runs in parallel are kept apart (their pids
// differ by less than kTestDomainCount) and none of them uses ROS 2's default domain 0. The peer processes a test
// starts are given its domain id on their command line.
#include <unistd.h>

#include <string>

#include "huygens/nodes/participant.hpp"

namespace huygens::testing {

inline constexpr int kTestDomainFirst = 100;
inline constexpr int kTestDomainCount = huygens::nodes::kMaxDomainId - kTestDomainFirst + 1;  // 100..232
/// Bound of every wait for discovery or a sample in the tests [s]: far above what loopback needs (milliseconds), so
/// that a loaded machine does not fail a test, and finite, so that a broken transport fails it.
inline constexpr double kDdsTimeout_s = 10.0;

inline int test_domain_id() { return kTestDomainFirst + static_cast<int>(::getpid() % kTestDomainCount); }

inline huygens::nodes::ParticipantOptions test_participant_options() {
  huygens::nodes::ParticipantOptions o;
  o.domain_id = test_domain_id();
  return o;
}

#ifdef HUYGENS_NODES_PEER
/// The peer helper (tests/nodes/peer_main.cpp): PEER MODE DOMAIN_ID LIFETIME_S.
inline std::string peer_executable() { return HUYGENS_NODES_PEER; }
#endif

}  // namespace huygens::testing
