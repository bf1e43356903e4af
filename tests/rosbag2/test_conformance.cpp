// ROS 2's own recordings (../shared/data/rosbag2, README.md there): every message of the four bags decoded
// exactly, sqlite3 and mcap identical, our encoder giving back ROS 2's bytes, metadata.yaml read and re-emitted.
#include <gtest/gtest.h>

#include "huygens/rosbag2/cdr.hpp"
#include "rosbag2/rosbag2_testing.hpp"

namespace huygens::rosbag2 {
namespace {

namespace tm = msg::test_msgs;
using testing::ReadMessage;

const char* const kStorages[] = {"sqlite3", "mcap"};

std::string bag(const char* storage, const char* name) { return testing::shared_bags() + "/" + storage + "/" + name; }

std::vector<ReadMessage> read_all(const std::string& dir, std::vector<std::string> topics = {}) {
  std::vector<ReadMessage> out;
  const Status s = testing::read_bag(dir, &out, std::move(topics));
  EXPECT_TRUE(s.ok()) << s.message;
  return out;
}

std::vector<ReadMessage> of_topic(const std::vector<ReadMessage>& all, const std::string& topic) {
  std::vector<ReadMessage> out;
  for (const ReadMessage& m : all)
    if (m.topic == topic) out.push_back(m);
  return out;
}

template <class M>
M decoded(const ReadMessage& m) {
  M out;
  const Status s = decode_cdr(m.data, &out);
  EXPECT_TRUE(s.ok()) << m.topic << ": " << s.message;
  return out;
}

/// Decodes a message by its type name and encodes it again ("" when the type is not one we decode).
std::vector<std::uint8_t> reencoded(const ReadMessage& m) {
  if (m.type == msg::String::kTypeName) return encode_cdr(decoded<msg::String>(m));
  if (m.type == msg::Log::kTypeName) return encode_cdr(decoded<msg::Log>(m));
  if (m.type == tm::BasicTypes::kTypeName) return encode_cdr(decoded<tm::BasicTypes>(m));
  if (m.type == tm::Arrays::kTypeName) return encode_cdr(decoded<tm::Arrays>(m));
  ADD_FAILURE() << "no decoder for " << m.type;
  return {};
}

TEST(SharedBags, TalkerHoldsTheTenHelloWorldStringsAtTheirTimestamps) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  const std::int64_t expected_ns[] = {1585866235112609068, 1585866235612975047, 1585866236113032123,
                                      1585866236613084249, 1585866237113144533, 1585866237613243815,
                                      1585866238112976087, 1585866238613186119, 1585866239113147889,
                                      1585866239643508139};  // sqlite3 messages.timestamp, as dumped with sqlite3
  for (const char* storage : kStorages) {
    SCOPED_TRACE(storage);
    const std::vector<ReadMessage> all = read_all(bag(storage, "talker"));
    ASSERT_EQ(all.size(), 20u);
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LE(all[i - 1].receive_time_ns, all[i].receive_time_ns);
    const std::vector<ReadMessage> topic = of_topic(all, "/topic"), rosout = of_topic(all, "/rosout");
    ASSERT_EQ(topic.size(), 10u);
    ASSERT_EQ(rosout.size(), 10u);
    for (int i = 0; i < 10; ++i) {
      EXPECT_EQ(topic[i].type, "std_msgs/msg/String");
      EXPECT_EQ(decoded<msg::String>(topic[i]).data, "Hello, world! " + std::to_string(i));
      EXPECT_EQ(topic[i].receive_time_ns, expected_ns[i]);
      const msg::Log log = decoded<msg::Log>(rosout[i]);
      EXPECT_EQ(log.msg, "Publishing: 'Hello, world! " + std::to_string(i) + "'");
      EXPECT_EQ(log.name, "minimal_publisher");
      EXPECT_EQ(log.level, 20);  // INFO
      EXPECT_EQ(log.file, "/opt/ros2_ws/eloquent/src/ros2/examples/rclcpp/minimal_publisher/lambda.cpp");
      EXPECT_EQ(log.function, "operator()");
      EXPECT_EQ(log.line, 38u);
      // The log line is stamped when published, a fraction of a millisecond before /rosout's receive time.
      const std::int64_t lag = rosout[i].receive_time_ns - msg::to_nanoseconds(log.stamp);
      EXPECT_GT(lag, 0);
      EXPECT_LT(lag, 1000000);
    }
  }
}

/// What ROS 2's cdr_test recording holds on /array_topic. It is not get_messages_arrays()[0] of
/// message_fixtures.hpp: rosbag2's record test (published_messages_from_multiple_topics_are_recorded) took a
/// default-valued message of an older test_msgs and set bool_values and string_values. Against the fixture, it
/// differs in exactly these fields.
tm::Arrays recorded_arrays() {
  tm::Arrays m = testing::fixture_arrays();
  m.bool_values = {true, false, true};                                       // fixture: false, true, false
  m.string_values = {"Complex Hello1", "Complex Hello2", "Complex Hello3"};  // fixture: "", "max value", "min value"
  // The fixture's minimum and maximum values: 0 in the recording.
  m.byte_values = {}, m.char_values = {}, m.float32_values = {}, m.float64_values = {}, m.int8_values = {};
  m.uint8_values = {}, m.int16_values = {}, m.uint16_values = {}, m.int32_values = {}, m.uint32_values = {};
  m.int64_values = {}, m.uint64_values = {};
  m.basic_types_values = {};  // fixture: get_messages_basic_types()[0..2]; recorded: three all-zero BasicTypes
  return m;  // constants_values, defaults_values, the *_default fields and alignment_check are the fixture's
}

TEST(SharedBags, CdrTestHoldsBasicTypesAndArraysAsRos2RecordedThem) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  const std::int64_t basic_ns[] = {1586406456763032325, 1586406456812989925, 1586406456863382628};
  const std::int64_t arrays_ns[] = {1586406456782683500, 1586406456814049600, 1586406456866330524, 1586406456914169506};
  // BasicTypes: get_messages_basic_types()[0] (every field 0) with int32_value 123, what rosbag2's test records.
  tm::BasicTypes basic = testing::fixture_basic_types()[0];
  basic.int32_value = 123;
  for (const char* storage : kStorages) {
    SCOPED_TRACE(storage);
    const std::vector<ReadMessage> all = read_all(bag(storage, "cdr_test"));
    ASSERT_EQ(all.size(), 7u);
    const std::vector<ReadMessage> b = of_topic(all, "/test_topic"), a = of_topic(all, "/array_topic");
    ASSERT_EQ(b.size(), 3u);
    ASSERT_EQ(a.size(), 4u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(b[i].type, "test_msgs/msg/BasicTypes");
      EXPECT_EQ(b[i].receive_time_ns, basic_ns[i]);
      EXPECT_EQ(b[i].data.size(), 52u);  // 4 + the README's 48 bytes
      EXPECT_EQ(testing::field_differences(basic, decoded<tm::BasicTypes>(b[i])), "");
    }
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(a[i].type, "test_msgs/msg/Arrays");
      EXPECT_EQ(a[i].receive_time_ns, arrays_ns[i]);
      EXPECT_EQ(testing::field_differences(recorded_arrays(), decoded<tm::Arrays>(a[i])), "");
    }
  }
}

TEST(SharedBags, Sqlite3AndMcapGiveIdenticalMessages) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  for (const char* name : {"talker", "cdr_test"}) {
    SCOPED_TRACE(name);
    const std::vector<ReadMessage> s = read_all(bag("sqlite3", name)), m = read_all(bag("mcap", name));
    ASSERT_EQ(s.size(), m.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(s[i].topic, m[i].topic) << i;
      EXPECT_EQ(s[i].type, m[i].type) << i;
      EXPECT_EQ(s[i].receive_time_ns, m[i].receive_time_ns) << i;
      EXPECT_EQ(s[i].data, m[i].data) << i;
    }
  }
}

TEST(SharedBags, OurEncoderGivesBackRos2sBytesForEveryMessage) {
  // Byte for byte, padding included, except in the first two /rosout messages of talker: there ROS 2's Fast CDR
  // left the one padding byte between `function` and `line` (the 5th byte from the end) unwritten, 0x73 and 0x2F;
  // CDR does not specify padding values, we write 0 (as ROS 2 did in the eight other /rosout messages).
  HUYGENS_REQUIRE_SHARED_BAGS();
  int messages = 0;
  for (const char* storage : kStorages)
    for (const char* name : {"talker", "cdr_test"}) {
      int rosout = 0;
      for (const ReadMessage& m : read_all(bag(storage, name))) {
        SCOPED_TRACE(std::string(storage) + "/" + name + " " + m.topic + " at " + std::to_string(m.receive_time_ns));
        std::vector<std::uint8_t> theirs = m.data;
        if (m.topic == "/rosout" && rosout++ < 2) {
          const std::uint8_t unwritten = rosout == 1 ? 0x73 : 0x2F;
          ASSERT_EQ(theirs[theirs.size() - 5], unwritten);
          theirs[theirs.size() - 5] = 0;
        }
        EXPECT_EQ(reencoded(m), theirs);
        ++messages;
      }
    }
  EXPECT_EQ(messages, 2 * (20 + 7));
}

TEST(SharedBags, TopicFilterAndMetadataCountsAgree) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  for (const char* storage : kStorages)
    for (const char* name : {"talker", "cdr_test"}) {
      SCOPED_TRACE(std::string(storage) + "/" + name);
      BagMetadata meta;
      ASSERT_TRUE(read_metadata(bag(storage, name), &meta).ok());
      EXPECT_EQ(meta.storage_identifier, storage);
      std::uint64_t total = 0;
      for (const TopicInformation& t : meta.topics_with_message_count) {
        EXPECT_EQ(read_all(bag(storage, name), {t.topic_metadata.name}).size(), t.message_count)
            << t.topic_metadata.name;
        total += t.message_count;
      }
      EXPECT_EQ(total, meta.message_count);
      const std::vector<ReadMessage> all = read_all(bag(storage, name));
      EXPECT_EQ(all.front().receive_time_ns, meta.starting_time_ns);
      EXPECT_EQ(all.back().receive_time_ns - all.front().receive_time_ns, meta.duration_ns);
    }
}

TEST(SharedBags, MetadataOfEveryVersionIsReadAndVersion7IsReemittedByteForByte) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  BagMetadata talker;
  ASSERT_TRUE(read_metadata(bag("sqlite3", "talker"), &talker).ok());
  EXPECT_EQ(talker.version, 4);
  EXPECT_EQ(talker.message_count, 20u);
  EXPECT_EQ(talker.starting_time_ns, 1585866235112411371);
  EXPECT_EQ(talker.duration_ns, 4531096768);
  ASSERT_EQ(talker.topics_with_message_count.size(), 3u);
  EXPECT_EQ(talker.topics_with_message_count[2].topic_metadata.name, "/parameter_events");
  EXPECT_EQ(talker.topics_with_message_count[2].message_count, 0u);
  EXPECT_EQ(talker.topics_with_message_count[0].topic_metadata.offered_qos_profiles.rfind("- history: 3\n", 0), 0u);
  EXPECT_TRUE(talker.files.empty());  // version 4 has no `files`
  BagMetadata mcap_talker;            // written by Python's yaml (keys sorted, long strings folded): the same values
  ASSERT_TRUE(read_metadata(bag("mcap", "talker"), &mcap_talker).ok());
  EXPECT_EQ(mcap_talker.storage_identifier, "mcap");
  EXPECT_EQ(mcap_talker.relative_file_paths, std::vector<std::string>{"talker.mcap"});
  mcap_talker.storage_identifier = talker.storage_identifier;
  mcap_talker.relative_file_paths = talker.relative_file_paths;
  EXPECT_EQ(metadata_yaml(mcap_talker), metadata_yaml(talker));
  for (const char* storage : kStorages) {
    SCOPED_TRACE(storage);
    const std::string dir = bag(storage, "cdr_test");
    BagMetadata m;
    ASSERT_TRUE(read_metadata(dir, &m).ok());
    EXPECT_EQ(m.version, 7);
    ASSERT_EQ(m.files.size(), 1u);
    EXPECT_EQ(m.files[0].message_count, 7u);
    EXPECT_EQ(m.files[0].duration_ns, 151137181);
    EXPECT_TRUE(m.custom_data.empty());  // custom_data: ~
    EXPECT_EQ(metadata_yaml(m), testing::file_text(metadata_path(dir)));
  }
}

}  // namespace
}  // namespace huygens::rosbag2
