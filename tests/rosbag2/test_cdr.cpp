// CDR with Fast CDR: bytes spelled out by hand (alignment from the end of the header, strings with their NUL,
// big-endian payloads), ROS 2's fixture values round trip field by field, and every malformed payload is a Status.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "huygens/rosbag2/cdr.hpp"
#include "rosbag2/rosbag2_testing.hpp"
#include "support/random_cases.hpp"

namespace huygens::rosbag2 {
namespace {

using Bytes = std::vector<std::uint8_t>;
namespace tm = msg::test_msgs;

template <class M>
void expect_round_trip(const M& m) {
  const Bytes bytes = encode_cdr(m);
  M back;
  const Status s = decode_cdr(bytes, &back);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(testing::field_differences(m, back), "");
  EXPECT_EQ(encode_cdr(back), bytes);
}

template <class M>
Status decode(const Bytes& bytes) {
  M m;
  return decode_cdr(bytes, &m);
}

TEST(Cdr, BasicTypesBytesAreAlignedFromTheEndOfTheHeader) {
  // bool, byte, char at 0..2, float32 at 4, float64 at 8, int8 16, uint8 17, int16 18, uint16 20, int32 24,
  // uint32 28, int64 32, uint64 40: 48 bytes after the header, offsets counted from the end of the header (from
  // the start of the buffer, float64 would sit at 16). The bytes of ROS 2's cdr_test bag (int32_value 123).
  tm::BasicTypes m;
  m.int32_value = 123;
  Bytes expected(52, 0);
  expected[1] = 0x01;       // CDR little endian
  expected[4 + 24] = 0x7B;  // int32_value
  EXPECT_EQ(encode_cdr(m), expected);
  m = testing::fixture_basic_types()[1];
  const Bytes b = encode_cdr(m);
  ASSERT_EQ(b.size(), 52u);
  EXPECT_EQ(b[4 + 0], 1);                                                                   // bool
  EXPECT_EQ(b[4 + 3], 0);                                                                   // padding before float32
  EXPECT_EQ(Bytes(b.begin() + 4 + 4, b.begin() + 4 + 8), (Bytes{0x00, 0x00, 0x90, 0x3F}));  // 1.125f
  EXPECT_EQ(Bytes(b.begin() + 4 + 8, b.begin() + 4 + 16), (Bytes{0, 0, 0, 0, 0, 0, 0xF2, 0x3F}));  // 1.125
  EXPECT_EQ(b[4 + 16], 0x7F);                                                                      // int8 max
  EXPECT_EQ(Bytes(b.begin() + 4 + 18, b.begin() + 4 + 20), (Bytes{0xFF, 0x7F}));                   // int16 max
  EXPECT_EQ(Bytes(b.begin() + 4 + 24, b.begin() + 4 + 28), (Bytes{0xFF, 0xFF, 0xFF, 0x7F}));       // int32 max
  EXPECT_EQ(Bytes(b.begin() + 4 + 40, b.end()), Bytes(8, 0xFF));                                   // uint64 max
}

TEST(Cdr, JointStateBytesSpelledOut) {
  msg::JointState js;
  js.header.stamp = {7, 9};
  js.header.frame_id = "";
  js.name = {"l"};
  js.position = {0.5};
  const Bytes expected = {
      0x00, 0x01, 0x00, 0x00,                                  // header
      0x07, 0,    0,    0,    0x09, 0, 0,    0,                // stamp
      0x01, 0,    0,    0,    0x00,                            // frame_id "": length 1, NUL
      0,    0,    0,                                           // pad to 4
      0x01, 0,    0,    0,    0x02, 0, 0,    0,    'l', 0x00,  // name: 1 string "l"
      0,    0,                                                 // pad to 4
      0x01, 0,    0,    0,                                     // position: 1 value (at body offset 28)
      0,    0,    0,    0,    0,    0, 0xE0, 0x3F,             // 0.5 at body offset 32, a multiple of 8
      0,    0,    0,    0,                                     // velocity: empty
      0,    0,    0,    0,                                     // effort: empty
  };
  EXPECT_EQ(encode_cdr(js), expected);
  msg::JointState back;
  ASSERT_TRUE(decode_cdr(expected, &back).ok());
  EXPECT_EQ(testing::field_differences(js, back), "");
}

TEST(Cdr, BigEndianPayloadsDecode) {
  const Bytes time = {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x02};
  msg::Time t;
  ASSERT_TRUE(decode_cdr(time, &t).ok());
  EXPECT_EQ(t.sec, 1);
  EXPECT_EQ(t.nanosec, 258u);
  const Bytes text = {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 'h', 'i', 0x00};
  msg::String s;
  ASSERT_TRUE(decode_cdr(text, &s).ok());
  EXPECT_EQ(s.data, "hi");
  const Bytes twist = {0x00, 0x00, 0x00, 0x00, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0};  // 1.0, then nothing: too short
  EXPECT_FALSE(decode<msg::Twist>(twist).ok());
}

TEST(Cdr, FixtureValuesRoundTripFieldByField) {
  for (const tm::BasicTypes& m : testing::fixture_basic_types()) expect_round_trip(m);
  expect_round_trip(testing::fixture_arrays());
  tm::Defaults defaults;
  expect_round_trip(defaults);
  msg::Odometry odom;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.position = {1.5, -2.25, 0.0};
  odom.pose.pose.orientation = {0.0, 0.0, std::sin(0.3), std::cos(0.3)};
  for (int i = 0; i < 36; ++i) odom.pose.covariance[i] = 0.01 * i, odom.twist.covariance[i] = -0.02 * i;
  odom.twist.twist.linear.x = 0.4;
  odom.twist.twist.angular.z = -0.7;
  expect_round_trip(odom);
  msg::Log log;
  log.stamp = {1585866235, 112130688};
  log.level = 20;
  log.name = "minimal_publisher";
  log.msg = "Publishing: 'Hello, world! 0'";
  log.line = 38;
  expect_round_trip(log);
}

TEST(Cdr, EveryTruncatedPayloadIsAnErrorNamingTypeFieldAndByte) {
  msg::JointState js;
  js.header.frame_id = "base";
  js.name = {"left_wheel_joint", "right_wheel_joint"};
  js.position = {1.0, -2.0};
  js.velocity = {0.5, 0.25};
  js.effort = {0.1, 0.2};
  const std::vector<Bytes> payloads = {encode_cdr(js), encode_cdr(testing::fixture_arrays()),
                                       encode_cdr(msg::Odometry{})};
  for (const Bytes& full : payloads) {
    for (std::size_t n = 0; n < full.size(); ++n) {
      const Bytes cut(full.begin(), full.begin() + n);
      const Status s = &full == &payloads[0]   ? decode<msg::JointState>(cut)
                       : &full == &payloads[1] ? decode<tm::Arrays>(cut)
                                               : decode<msg::Odometry>(cut);
      ASSERT_EQ(s.code, StatusCode::kBadInput) << "prefix of " << n << " of " << full.size() << " bytes";
      EXPECT_EQ(s.message.find('\n'), std::string::npos);
      if (n >= 4) {
        EXPECT_NE(s.message.find("byte"), std::string::npos) << s.message;
      }
    }
  }
  const Status s = decode<msg::JointState>(Bytes(payloads[0].begin(), payloads[0].end() - 1));
  EXPECT_NE(s.message.find("sensor_msgs/msg/JointState: field effort"), std::string::npos) << s.message;
}

TEST(Cdr, CountsLargerThanTheRemainingBytesAreRejectedBeforeAllocating) {
  msg::JointState js;
  js.name = {"a"};
  Bytes b = encode_cdr(js);
  // The name count sits at body offset 16 (stamp 8 bytes, frame_id "" 5 bytes, padded to 16).
  for (const std::uint32_t count : {0xFFFFFFFFu, 0x10000000u, 3u}) {
    Bytes bad = b;
    for (int i = 0; i < 4; ++i) bad[4 + 16 + i] = static_cast<std::uint8_t>(count >> (8 * i));
    const Status s = decode<msg::JointState>(bad);
    ASSERT_FALSE(s.ok());
    if (count != 3u) {  // 3 strings fit the remaining bytes (the counts that follow read as empty strings)
      EXPECT_NE(s.message.find("field name at byte 24: string sequence count " + std::to_string(count)),
                std::string::npos)
          << s.message;
    }
  }
  // A float64 sequence whose count fits the remaining bytes once but not eight times.
  js.name.clear();
  js.position = {1.0, 2.0};
  b = encode_cdr(js);
  b[4 + 20] = 0xFF;  // position count at body offset 20 (name count 16): 255 doubles, 24 bytes remain
  const Status s = decode<msg::JointState>(b);
  EXPECT_NE(s.message.find("field position at byte 28: sequence count 255 needs at least 2040 bytes, 24 remain"),
            std::string::npos)
      << s.message;
  // A string length beyond the payload.
  Bytes text = encode_cdr(msg::String{"hello"});
  text[4] = 0xF0;
  EXPECT_NE(decode<msg::String>(text).message.find("string length count 240"), std::string::npos);
}

TEST(Cdr, BadBoolHeaderNulAndTrailingBytesAreErrors) {
  Bytes b = encode_cdr(tm::BasicTypes{});
  b[4] = 2;
  EXPECT_NE(decode<tm::BasicTypes>(b).message.find("field bool_value"), std::string::npos);
  b = encode_cdr(tm::BasicTypes{});
  for (const int kind : {0x02, 0x03, 0x06, 0x07}) {  // PL_CDR, XCDR2: not plain CDR
    b[1] = static_cast<std::uint8_t>(kind);
    EXPECT_NE(decode<tm::BasicTypes>(b).message.find("encapsulation"), std::string::npos);
  }
  Bytes text = encode_cdr(msg::String{"ab"});
  text.back() = 'c';  // no NUL
  EXPECT_NE(decode<msg::String>(text).message.find("does not end with NUL"), std::string::npos);
  b = encode_cdr(tm::BasicTypes{});
  b.insert(b.end(), {0, 0, 0});  // padding to a multiple of 4 is accepted
  EXPECT_TRUE(decode<tm::BasicTypes>(b).ok());
  b.push_back(0);
  EXPECT_NE(decode<tm::BasicTypes>(b).message.find("4 bytes after the last field"), std::string::npos);
  EXPECT_FALSE(decode<tm::BasicTypes>(Bytes{0x00, 0x01}).ok());
  // An empty string written with length 0 (not Fast DDS's way, but valid) reads as "".
  msg::String s;
  ASSERT_TRUE(decode_cdr(Bytes{0x00, 0x01, 0x00, 0x00, 0, 0, 0, 0}, &s).ok());
  EXPECT_EQ(s.data, "");
}

TEST(Cdr, RandomJointStatesRoundTripBitForBit) {
  std::mt19937_64 rng(20);
  std::uniform_int_distribution<int> count(0, 12), length(0, 40), byte(0, 255);
  std::uniform_int_distribution<std::uint64_t> bits;
  const int n = testing::random_case_count(200);
  for (int c = 0; c < n; ++c) {
    msg::JointState js;
    js.header.stamp = {static_cast<std::int32_t>(bits(rng)), static_cast<std::uint32_t>(bits(rng) % 1000000000)};
    js.header.frame_id.assign(static_cast<std::size_t>(length(rng)), 'f');
    const std::size_t joints = static_cast<std::size_t>(count(rng));
    for (std::size_t j = 0; j < joints; ++j) {
      std::string name;
      for (int k = length(rng); k > 0; --k) name.push_back(static_cast<char>(1 + byte(rng) % 255));  // no NUL
      js.name.push_back(name);
      auto value = [&] {
        const std::uint64_t b = bits(rng);
        double v;
        std::memcpy(&v, &b, sizeof v);  // any bit pattern: NaNs, infinities, subnormals
        return v;
      };
      js.position.push_back(value());
      if (c % 2) js.velocity.push_back(value());
      js.effort.push_back(value());
    }
    expect_round_trip(js);
  }
}

TEST(Cdr, RandomBytesGiveAStatusNeverACrash) {
  // Robustness only (a crash or a sanitizer report is the failure): random payloads after a valid header.
  std::mt19937_64 rng(21);
  std::uniform_int_distribution<int> size(0, 200), byte(0, 255);
  const int n = testing::random_case_count(2000);
  int decoded = 0;
  for (int c = 0; c < n; ++c) {
    Bytes b = {0x00, static_cast<std::uint8_t>(c % 2), 0x00, 0x00};
    for (int k = size(rng); k > 0; --k) b.push_back(static_cast<std::uint8_t>(byte(rng) % (c % 3 ? 256 : 4)));
    decoded += decode<msg::JointState>(b).ok() + decode<tm::Arrays>(b).ok() + decode<msg::Odometry>(b).ok() +
               decode<msg::Log>(b).ok();
  }
  EXPECT_LT(decoded, 4 * n);
}

TEST(Cdr, TimeFromNanosecondsFloorsAndChecksTheRange) {
  msg::Time t;
  ASSERT_TRUE(msg::time_from_nanoseconds(1585866235112411371, &t).ok());
  EXPECT_EQ(t.sec, 1585866235);
  EXPECT_EQ(t.nanosec, 112411371u);
  EXPECT_EQ(msg::to_nanoseconds(t), 1585866235112411371);
  ASSERT_TRUE(msg::time_from_nanoseconds(-1, &t).ok());
  EXPECT_EQ(t.sec, -1);
  EXPECT_EQ(t.nanosec, 999999999u);
  EXPECT_EQ(msg::to_nanoseconds(t), -1);
  EXPECT_FALSE(msg::time_from_nanoseconds(std::int64_t{1} << 62, &t).ok());
}

}  // namespace
}  // namespace huygens::rosbag2
