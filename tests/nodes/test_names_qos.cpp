// ROS 2's names (rmw's topic rules, the rt/ prefix, pkg::msg::dds_::Name_) and QoS: the profiles carry ROS 2
// Humble's values, and which writer/reader pairs match is what DDS itself decides (checked on Cyclone below).
#include <gtest/gtest.h>

#include <cmath>

#include "huygens/nodes/names.hpp"
#include "huygens/nodes/publisher.hpp"
#include "huygens/nodes/qos.hpp"
#include "huygens/nodes/subscription.hpp"
#include "nodes/dds_test_support.hpp"

namespace {

using namespace huygens;
using namespace huygens::nodes;

TEST(Names, TopicNamesFollowRmwsRules) {
  for (const char* good : {"/cmd_vel", "/robot1/cmd_vel", "/a/b_c/D9", "/_private"}) {
    EXPECT_TRUE(validate_topic_name(good).ok()) << good;
  }
  for (const char* bad : {"", "cmd_vel", "/", "/robot1/", "/robot1//cmd_vel", "/robot1/9cmd", "/cmd-vel", "/cmd vel",
                          "/~/x", "/{node}/x"}) {
    const Status s = validate_topic_name(bad);
    EXPECT_EQ(s.code, StatusCode::kBadInput) << bad;
    EXPECT_NE(s.message.find(std::string("'") + bad + "'"), std::string::npos) << s.message;  // names the topic
  }
  EXPECT_TRUE(validate_topic_name("/" + std::string(kMaxTopicNameLength - 1, 'a')).ok());
  EXPECT_FALSE(validate_topic_name("/" + std::string(kMaxTopicNameLength, 'a')).ok());
}

TEST(Names, RelativeNamesResolveInTheNamespace) {
  std::string r;
  ASSERT_TRUE(resolve_topic_name("/robot1", "cmd_vel", &r).ok());
  EXPECT_EQ(r, "/robot1/cmd_vel");
  ASSERT_TRUE(resolve_topic_name("/fleet/robot2", "odom", &r).ok());
  EXPECT_EQ(r, "/fleet/robot2/odom");
  ASSERT_TRUE(resolve_topic_name("", "clock", &r).ok());
  EXPECT_EQ(r, "/clock");
  ASSERT_TRUE(resolve_topic_name("/", "clock", &r).ok());
  EXPECT_EQ(r, "/clock");
  ASSERT_TRUE(resolve_topic_name("/robot1", "/clock", &r).ok());  // absolute: as it is
  EXPECT_EQ(r, "/clock");
  EXPECT_FALSE(resolve_topic_name("robot1", "cmd_vel", &r).ok());  // a relative namespace
  EXPECT_FALSE(resolve_topic_name("/robot1", "~/cmd_vel", &r).ok());
  EXPECT_FALSE(resolve_topic_name("/robot1", "", &r).ok());
  EXPECT_FALSE(resolve_topic_name("/robot1", "cmd//vel", &r).ok());
}

TEST(Names, DdsNamesAreRos2s) {
  EXPECT_EQ(dds_topic_name("/robot1/cmd_vel"), "rt/robot1/cmd_vel");
  EXPECT_EQ(dds_topic_name("/clock"), "rt/clock");
  EXPECT_EQ(dds_type_name("geometry_msgs/msg/Twist"), "geometry_msgs::msg::dds_::Twist_");
  EXPECT_EQ(dds_type_name("huygens_msgs/msg/PathParameter"), "huygens_msgs::msg::dds_::PathParameter_");
  for (const char* bad :
       {"", "Twist", "geometry_msgs/Twist", "/msg/Twist", "geometry_msgs//Twist", "geometry_msgs/msg/", "a/b/c/d"}) {
    EXPECT_EQ(dds_type_name(bad), "") << bad;
  }
}

TEST(Qos, ProfilesHaveRos2HumblesValues) {
  const Qos d = Qos::Default(), s = Qos::SensorData(), c = Qos::Clock();
  EXPECT_EQ(d.depth, 10);
  EXPECT_EQ(d.reliability, Reliability::kReliable);
  EXPECT_EQ(d.durability, Durability::kVolatile);
  EXPECT_EQ(s.depth, 5);
  EXPECT_EQ(s.reliability, Reliability::kBestEffort);
  EXPECT_EQ(s.durability, Durability::kVolatile);
  EXPECT_EQ(c.depth, 1);
  EXPECT_EQ(c.reliability, Reliability::kBestEffort);
  EXPECT_EQ(c.durability, Durability::kVolatile);
  for (const Qos& q : {d, s, c}) {
    EXPECT_TRUE(std::isinf(q.deadline_s) && std::isinf(q.lifespan_s) && std::isinf(q.liveliness_lease_s));
  }
  const Qos l = d.with_liveliness_lease(0.5);
  EXPECT_EQ(l.liveliness_lease_s, 0.5);
  EXPECT_EQ(l.depth, 10);
}

TEST(Qos, InvalidValuesAreNamed) {
  std::string error;
  Qos q;
  q.depth = 0;
  EXPECT_FALSE(q.IsValid(&error));
  EXPECT_NE(error.find("depth 0"), std::string::npos) << error;
  q = Qos{};
  q.deadline_s = 0.0;
  EXPECT_FALSE(q.IsValid(&error));
  q = Qos{};
  q.lifespan_s = std::nan("");
  EXPECT_FALSE(q.IsValid(&error));
  EXPECT_FALSE(Qos::Default().with_liveliness_lease(-1.0).IsValid(&error));
  EXPECT_NE(error.find("lease"), std::string::npos) << error;
  EXPECT_TRUE(Qos::SensorData().with_liveliness_lease(0.1).IsValid(&error));
}

struct Pair {
  const char* what;
  Qos writer, reader;
};

std::vector<Pair> qos_pairs() {
  const Qos rel = Qos::Default(), be = Qos::SensorData();
  Qos tl = rel;
  tl.durability = Durability::kTransientLocal;
  Qos dl_short = rel, dl_long = rel;
  dl_short.deadline_s = 0.05;
  dl_long.deadline_s = 0.5;
  return {{"reliable -> reliable", rel, rel},
          {"reliable -> best effort", rel, be},
          {"best effort -> reliable", be, rel},
          {"best effort -> best effort", be, be},
          {"volatile -> transient local", rel, tl},
          {"transient local -> volatile", tl, rel},
          {"deadline 0.05 s -> 0.5 s", dl_short, dl_long},
          {"deadline 0.5 s -> 0.05 s", dl_long, dl_short},
          {"lease 0.1 s -> 1 s", rel.with_liveliness_lease(0.1), rel.with_liveliness_lease(1.0)},
          {"lease 1 s -> 0.1 s", rel.with_liveliness_lease(1.0), rel.with_liveliness_lease(0.1)},
          {"clock -> sensor data", Qos::Clock(), be}};
}

TEST(Qos, CompatibilityAsRos2StatesIt) {
  std::string why;
  EXPECT_TRUE(qos_compatible(Qos::Default(), Qos::SensorData()));
  EXPECT_FALSE(qos_compatible(Qos::SensorData(), Qos::Default(), &why));
  EXPECT_NE(why.find("reliab"), std::string::npos) << why;
  int incompatible = 0;
  for (const Pair& p : qos_pairs()) incompatible += qos_compatible(p.writer, p.reader) ? 0 : 1;
  EXPECT_EQ(incompatible, 4);
}

// Cyclone's matching of every pair is what qos_compatible says (endpoints of two participants in one process, whose
// matching is immediate; a match that does not come within kDdsTimeout_s counts as none).
TEST(Qos, DdsMatchesExactlyTheCompatiblePairs) {
  ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
  Participant a, b;
  ASSERT_TRUE(a.Open(huygens::testing::test_participant_options()).ok());
  ASSERT_TRUE(b.Open(huygens::testing::test_participant_options()).ok());
  int i = 0;
  for (const Pair& p : qos_pairs()) {
    SCOPED_TRACE(p.what);
    const std::string topic = "/qos/pair" + std::to_string(i++);
    Publisher<msg::Twist> pub;
    Subscription<msg::Twist> sub;
    ASSERT_TRUE(pub.Open(a, topic, p.writer).ok());
    ASSERT_TRUE(sub.Open(b, topic, p.reader).ok());
    if (qos_compatible(p.writer, p.reader)) {
      EXPECT_TRUE(sub.WaitForPublications(1, Deadline::after(huygens::testing::kDdsTimeout_s)));
      ASSERT_TRUE(pub.Publish(msg::Twist{}).ok());
      EXPECT_TRUE(sub.Wait(Deadline::after(huygens::testing::kDdsTimeout_s)));
    } else {
      EXPECT_FALSE(sub.WaitForPublications(1, Deadline::after(0.2)));
      EXPECT_EQ(pub.matched_subscriptions(), 0);
    }
  }
}

}  // namespace
