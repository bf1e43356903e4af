// The domain id (ROS_DOMAIN_ID) and the Cyclone configuration a participant runs with: the shipped loopback one by
// default, the user's CYCLONEDDS_URI when set, an explicit one when given; what Cyclone applied is read back from its
// own trace (Tracing/Verbosity "config" lists every setting, and {1} marks those that came from the configuration).
#include <gtest/gtest.h>

#include <cstdlib>

#include "huygens/nodes/participant.hpp"
#include "nodes/dds_test_support.hpp"
#include "nodes/interface_files.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;

std::string tracing_fragment(const std::string& file) {
  return "<CycloneDDS><Domain><Tracing><Verbosity>config</Verbosity><OutputFile>" + file +
         "</OutputFile></Tracing></Domain></CycloneDDS>";
}

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

class Config : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
    ASSERT_EQ(unsetenv("ROS_DOMAIN_ID"), 0);
  }
};

TEST_F(Config, DomainIdIsTheOptionElseRosDomainIdElseZero) {
  int id = -1;
  ASSERT_TRUE(resolve_domain_id(std::nullopt, nullptr, &id).ok());
  EXPECT_EQ(id, 0);
  ASSERT_TRUE(resolve_domain_id(std::nullopt, "", &id).ok());  // set but empty: unset, as in ROS 2
  EXPECT_EQ(id, 0);
  ASSERT_TRUE(resolve_domain_id(std::nullopt, "42", &id).ok());
  EXPECT_EQ(id, 42);
  ASSERT_TRUE(resolve_domain_id(7, "42", &id).ok());
  EXPECT_EQ(id, 7);
  ASSERT_TRUE(resolve_domain_id(std::nullopt, "232", &id).ok());
  EXPECT_EQ(id, 232);
  for (const char* bad : {"abc", "12x", "-1", "233", " 5", "0x10", "99999999999"}) {
    const Status s = resolve_domain_id(std::nullopt, bad, &id);
    EXPECT_EQ(s.code, StatusCode::kBadInput) << bad;
    EXPECT_NE(s.message.find("ROS_DOMAIN_ID"), std::string::npos) << s.message;
  }
  EXPECT_EQ(resolve_domain_id(233, nullptr, &id).code, StatusCode::kBadInput);
}

TEST_F(Config, ParticipantTakesRosDomainIdFromTheEnvironment) {
  const int domain = huygens::testing::test_domain_id();
  ASSERT_EQ(setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1), 0);
  Participant p;
  const Status s = p.Open();
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(p.domain_id(), domain);
  EXPECT_EQ(p.config_source(), ConfigSource::kShipped);
  ASSERT_EQ(setenv("ROS_DOMAIN_ID", "not-a-number", 1), 0);
  Participant q;
  EXPECT_EQ(q.Open().code, StatusCode::kBadInput);
}

// The shipped file as Cyclone reads it: the loopback interface only, no multicast, unicast peers on 127.0.0.1.
TEST_F(Config, ShippedConfigurationIsLoopbackUnicast) {
  const huygens::testing::TempDir dir("dds_shipped");
  ParticipantOptions o = huygens::testing::test_participant_options();
  o.cyclone_config = shipped_cyclone_config() + "," + tracing_fragment(dir.file("trace.log"));
  Participant p;
  ASSERT_TRUE(p.Open(o).ok());
  EXPECT_EQ(p.config_source(), ConfigSource::kExplicit);
  p.Close();
  const std::string trace = dir.read("trace.log");
  EXPECT_TRUE(contains(trace, "Domain/General/AllowMulticast/#text: false {1}")) << trace.substr(0, 2000);
  EXPECT_TRUE(contains(trace, "Domain/General/Interfaces/NetworkInterface[@address]: 127.0.0.1 {1}"));
  EXPECT_TRUE(contains(trace, "selected interfaces: lo "));
  EXPECT_TRUE(contains(trace, "Domain/Discovery/Peers/Peer[@Address]: 127.0.0.1 {1}"));
  EXPECT_TRUE(contains(trace, "Domain/Discovery/ParticipantIndex/#text: auto {1}"));
  EXPECT_TRUE(contains(trace, "add_peer_addresses: add udp/127.0.0.1:"));
  // The embedded text is the file in the source tree.
  EXPECT_EQ(shipped_cyclone_config(),
            huygens::testing::read_text(std::string(HUYGENS_SOURCE_DIR) + "/nodes/config/cyclonedds.xml"));
}

TEST_F(Config, WithoutCycloneddsUriTheShippedConfigurationIsUsed) {
  Participant p;
  ASSERT_TRUE(p.Open(huygens::testing::test_participant_options()).ok());
  EXPECT_EQ(p.config_source(), ConfigSource::kShipped);
}

// A user's CYCLONEDDS_URI is what Cyclone runs with, not the shipped file (here: its MaxAutoParticipantIndex of 7).
TEST_F(Config, UserCycloneddsUriWins) {
  const huygens::testing::TempDir dir("dds_user_uri");
  const std::string user =
      "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
      "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>7</MaxAutoParticipantIndex></Discovery></Domain></CycloneDDS>," +
      tracing_fragment(dir.file("trace.log"));
  ASSERT_EQ(setenv("CYCLONEDDS_URI", user.c_str(), 1), 0);
  Participant p;
  const Status s = p.Open(huygens::testing::test_participant_options());
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(p.config_source(), ConfigSource::kEnvironment);
  p.Close();
  const std::string trace = dir.read("trace.log");
  EXPECT_TRUE(contains(trace, "Domain/Discovery/MaxAutoParticipantIndex/#text: 7 {")) << trace.substr(0, 2000);
  EXPECT_FALSE(contains(trace, "Peer[@Address]: 127.0.0.1"));  // the shipped peers are not there
}

TEST_F(Config, UnreadableCycloneddsUriIsBadInput) {
  ASSERT_EQ(setenv("CYCLONEDDS_URI", "file:///nonexistent/huygens/cyclonedds.xml", 1), 0);
  Participant p;
  const Status s = p.Open(huygens::testing::test_participant_options());
  EXPECT_EQ(s.code, StatusCode::kBadInput) << s.message;
  EXPECT_NE(s.message.find("CYCLONEDDS_URI"), std::string::npos) << s.message;
  EXPECT_FALSE(p.is_open());
}

TEST_F(Config, MalformedExplicitConfigurationIsBadInput) {
  ParticipantOptions o = huygens::testing::test_participant_options();
  o.cyclone_config =
      "<CycloneDDS><Domain><General><AllowMulticast>sometimes</AllowMulticast></General></Domain></CycloneDDS>";
  Participant p;
  EXPECT_EQ(p.Open(o).code, StatusCode::kBadInput);
}

// Cyclone configures a domain once per process: a second configuration for it is refused, the same one is shared.
TEST_F(Config, OneConfigurationPerDomainAndProcess) {
  Participant a, b, c;
  ASSERT_TRUE(a.Open(huygens::testing::test_participant_options()).ok());
  ASSERT_TRUE(b.Open(huygens::testing::test_participant_options()).ok());
  ParticipantOptions other = huygens::testing::test_participant_options();
  other.cyclone_config = shipped_cyclone_config() +
                         ",<CycloneDDS><Domain><Discovery><MaxAutoParticipantIndex>5"
                         "</MaxAutoParticipantIndex></Discovery></Domain></CycloneDDS>";
  const Status s = c.Open(other);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_NE(s.message.find("already open"), std::string::npos) << s.message;
  a.Close();
  b.Close();
  EXPECT_TRUE(c.Open(other).ok());  // the domain was released with its last participant
}

TEST_F(Config, InvalidOptionsAreBadInput) {
  ParticipantOptions o;
  o.domain_id = kMaxDomainId + 1;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("233"), std::string::npos);
  Participant p;
  EXPECT_EQ(p.Open(o).code, StatusCode::kBadInput);
  o = huygens::testing::test_participant_options();
  o.enclave = "";
  EXPECT_EQ(p.Open(o).code, StatusCode::kBadInput);
}

}  // namespace
