// The bytes on the wire are what ROS 2 Humble's rmw_cyclonedds writes and reads: CDR (XCDR1, little endian, the
// encapsulation header 00 01 00 00) of the fields in .msg order, with CDR's alignment (an n-byte value at a multiple
// of n from the start of the payload) and strings as a 32-bit length counting the terminating NUL. A raw Cyclone reader
// takes the serialised samples that huygens' Publisher wrote (dds_takecdr), and they are compared with an encoding
// built here by hand, independently of idlc and Cyclone.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/Twist.h"
#include "huygens/nodes/publisher.hpp"
#include "huygens_msgs/msg/PathParameter.h"
#include "huygens_msgs/msg/RobotStatus.h"
#include "nav_msgs/msg/Odometry.h"
#include "nodes/dds_test_support.hpp"
#include "nodes/sample_messages.hpp"
#include "sensor_msgs/msg/JointState.h"

namespace {

using namespace huygens;
using namespace huygens::nodes;
using huygens::testing::kDdsTimeout_s;

/// A hand-written XCDR1 little-endian encoder: the reference.
class Cdr {
 public:
  Cdr() : bytes_{0x00, 0x01, 0x00, 0x00} {}  // CDR_LE, options 0
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void i32(std::int32_t v) { raw(&v, 4); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) bytes_.push_back(static_cast<std::uint8_t>(c));
    bytes_.push_back(0);
  }
  void header(const msg::Header& h) {
    i32(h.stamp.sec);
    u32(h.stamp.nanosec);
    str(h.frame_id);
  }
  void doubles(const std::vector<double>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (double d : v) f64(d);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) {  // little endian host (x86-64, arm64)
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<std::uint8_t> bytes_;
};

class WireFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
    ASSERT_TRUE(participant_.Open(huygens::testing::test_participant_options()).ok());
    raw_ = dds_create_participant(static_cast<dds_domainid_t>(participant_.domain_id()), nullptr, nullptr);
    ASSERT_GT(raw_, 0);
  }
  void TearDown() override { dds_delete(raw_); }

  /// Publishes `m` on `topic` with huygens and returns the serialised sample a raw reader received.
  template <class M>
  std::vector<std::uint8_t> on_the_wire(const M& m, const dds_topic_descriptor_t* descriptor,
                                        const std::string& topic) {
    Publisher<M> pub;
    EXPECT_TRUE(pub.Open(participant_, topic).ok());
    const dds_entity_t t = dds_create_topic(raw_, descriptor, ("rt" + topic).c_str(), nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
    const dds_data_representation_id_t both[] = {DDS_DATA_REPRESENTATION_XCDR1, DDS_DATA_REPRESENTATION_XCDR2};
    dds_qset_data_representation(qos, 2, both);  // accepts either: the bytes, not a mismatch, must tell
    const dds_entity_t reader = dds_create_reader(raw_, t, qos, nullptr);
    dds_delete_qos(qos);
    EXPECT_GT(reader, 0);
    EXPECT_TRUE(pub.WaitForSubscriptions(1, Deadline::after(kDdsTimeout_s)));
    EXPECT_TRUE(pub.Publish(m).ok());
    std::vector<std::uint8_t> out;
    const Deadline deadline = Deadline::after(kDdsTimeout_s);
    while (out.empty() && !deadline.expired()) {
      struct ddsi_serdata* sd = nullptr;
      dds_sample_info_t si;
      if (dds_takecdr(reader, &sd, 1, &si, DDS_ANY_STATE) == 1) {
        out.resize(ddsi_serdata_size(sd));
        ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
        ddsi_serdata_unref(sd);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    dds_delete(reader);
    dds_delete(t);
    return out;
  }

  Participant participant_;
  dds_entity_t raw_ = 0;
};

/// Cyclone pads a sample to a multiple of 4 and counts the padding in the options' last two bits (DDSI-RTPS 9.4.5):
/// `wire` must be `expected` so padded.
void expect_bytes(const std::vector<std::uint8_t>& wire, std::vector<std::uint8_t> expected) {
  const std::size_t pad = (4 - (expected.size() - 4) % 4) % 4;
  expected.insert(expected.end(), pad, 0);
  expected[3] = static_cast<std::uint8_t>(pad);
  ASSERT_EQ(wire.size(), expected.size());
  for (std::size_t i = 0; i < wire.size(); ++i) EXPECT_EQ(int(wire[i]), int(expected[i])) << "byte " << i;
}

TEST_F(WireFormat, TwistIsSixDoubles) {
  const msg::Twist m = huygens::testing::sample<msg::Twist>(1);
  Cdr c;
  for (double d : {m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z}) c.f64(d);
  expect_bytes(on_the_wire(m, &geometry_msgs_msg_dds__Twist__desc, "/wire/cmd_vel"), c.bytes());
}

TEST_F(WireFormat, OdometryAlignsAfterItsStrings) {
  msg::Odometry m = huygens::testing::sample<msg::Odometry>(1);
  m.child_frame_id = "base";  // 4 + 5 bytes: the pose's doubles then need padding
  Cdr c;
  c.header(m.header);
  c.str(m.child_frame_id);
  const msg::Pose& p = m.pose.pose;
  for (double d :
       {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}) {
    c.f64(d);
  }
  for (double d : m.pose.covariance) c.f64(d);
  const msg::Twist& t = m.twist.twist;
  for (double d : {t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z}) c.f64(d);
  for (double d : m.twist.covariance) c.f64(d);
  expect_bytes(on_the_wire(m, &nav_msgs_msg_dds__Odometry__desc, "/wire/odom"), c.bytes());
}

TEST_F(WireFormat, JointStateSequences) {
  const msg::JointState m = huygens::testing::sample<msg::JointState>(2);
  Cdr c;
  c.header(m.header);
  c.u32(static_cast<std::uint32_t>(m.name.size()));
  for (const std::string& n : m.name) c.str(n);
  c.doubles(m.position);
  c.doubles(m.velocity);
  c.doubles(m.effort);  // empty: a zero length
  expect_bytes(on_the_wire(m, &sensor_msgs_msg_dds__JointState__desc, "/wire/joint_states"), c.bytes());
}

TEST_F(WireFormat, HuygensMessages) {
  const msg::PathParameter s = huygens::testing::sample<msg::PathParameter>(3);
  Cdr a;
  a.header(s.header);
  a.u32(s.robot_id);
  a.f64(s.s);
  a.f64(s.s_dot);
  a.u8(s.has_s_dot ? 1 : 0);
  expect_bytes(on_the_wire(s, &huygens_msgs_msg_dds__PathParameter__desc, "/wire/path_parameter"), a.bytes());

  const msg::RobotStatus r = huygens::testing::sample<msg::RobotStatus>(3);
  Cdr b;
  b.header(r.header);
  b.u32(r.robot_id);
  b.u8(r.state);
  b.f64(r.s);
  b.f64(r.tracking_error);
  b.str(r.detail);
  expect_bytes(on_the_wire(r, &huygens_msgs_msg_dds__RobotStatus__desc, "/wire/status"), b.bytes());
}

}  // namespace
