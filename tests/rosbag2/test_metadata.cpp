// metadata.yaml by version: each version's keys are required, later keys ignored; version 9's QoS list is kept as
// YAML text; what metadata_yaml writes parses back to the same values.
#include <gtest/gtest.h>

#include "huygens/rosbag2/metadata.hpp"

namespace huygens::rosbag2 {
namespace {

std::string version_text(int version, const std::string& qos, const std::string& extra) {
  return "rosbag2_bagfile_information:\n  version: " + std::to_string(version) +
         "\n  storage_identifier: sqlite3\n  duration:\n    nanoseconds: 5\n  starting_time:\n"
         "    nanoseconds_since_epoch: 7\n  message_count: 1\n  topics_with_message_count:\n    - topic_metadata:\n"
         "        name: /a\n        type: std_msgs/msg/String\n        serialization_format: cdr\n" +
         qos + "      message_count: 1\n  relative_file_paths:\n    - a_0.db3\n" + extra;
}

TEST(Metadata, EachVersionNeedsItsKeysAndNoMore) {
  BagMetadata m;
  // Versions 1-2: no compression, QoS, files, custom data.
  Status s = parse_metadata(version_text(2, "", ""), "v2.yaml", &m);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(m.starting_time_ns, 7);
  EXPECT_EQ(m.topics_with_message_count[0].topic_metadata.offered_qos_profiles, "");
  EXPECT_NE(parse_metadata(version_text(3, "", ""), "v3.yaml", &m).message.find("compression_format"),
            std::string::npos);
  const std::string compression = "  compression_format: \"\"\n  compression_mode: \"\"\n";
  EXPECT_NE(parse_metadata(version_text(4, "", compression), "v4.yaml", &m).message.find("offered_qos_profiles"),
            std::string::npos);
  const std::string qos_string = "        offered_qos_profiles: \"- history: 3\"\n";
  ASSERT_TRUE(parse_metadata(version_text(4, qos_string, compression), "v4.yaml", &m).ok());
  EXPECT_EQ(m.topics_with_message_count[0].topic_metadata.offered_qos_profiles, "- history: 3");
  EXPECT_NE(parse_metadata(version_text(5, qos_string, compression), "v5.yaml", &m)
                .message.find("'rosbag2_bagfile_information.files'"),
            std::string::npos);
  const std::string files =
      "  files:\n    - path: a_0.db3\n      starting_time:\n        nanoseconds_since_epoch: 7\n"
      "      duration:\n        nanoseconds: 5\n      message_count: 1\n";
  ASSERT_TRUE(parse_metadata(version_text(5, qos_string, compression + files), "v5.yaml", &m).ok());
  const std::string custom = "  custom_data:\n    robot: r1\n    run: \"3\"\n";
  ASSERT_TRUE(parse_metadata(version_text(6, qos_string, compression + files + custom), "v6.yaml", &m).ok());
  EXPECT_EQ(m.custom_data, (std::vector<std::pair<std::string, std::string>>{{"robot", "r1"}, {"run", "3"}}));
  EXPECT_NE(parse_metadata(version_text(7, qos_string, compression + files + custom), "v7.yaml", &m)
                .message.find("type_description_hash"),
            std::string::npos);
  const std::string hashed = qos_string + "        type_description_hash: RIHS01_ab\n";
  EXPECT_NE(
      parse_metadata(version_text(8, hashed, compression + files + custom), "v8.yaml", &m).message.find("ros_distro"),
      std::string::npos);
  ASSERT_TRUE(
      parse_metadata(version_text(8, hashed, compression + files + custom + "  ros_distro: jazzy\n"), "v8.yaml", &m)
          .ok());
  EXPECT_EQ(m.ros_distro, "jazzy");
  EXPECT_EQ(m.topics_with_message_count[0].topic_metadata.type_description_hash, "RIHS01_ab");
  // Version 9: the QoS profiles are a YAML list, kept as its YAML text.
  const std::string qos_list =
      "        offered_qos_profiles:\n          - history: keep_last\n            depth: 10\n"
      "        type_description_hash: \"\"\n";
  s = parse_metadata(version_text(9, qos_list, compression + files + custom + "  ros_distro: rolling\n"), "v9.yaml",
                     &m);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(m.topics_with_message_count[0].topic_metadata.offered_qos_profiles, "- history: keep_last\n  depth: 10");
}

TEST(Metadata, WhatIsWrittenParsesBackToTheSameValues) {
  BagMetadata m;
  m.storage_identifier = "sqlite3";
  m.duration_ns = 123456789012;
  m.starting_time_ns = 1700000000000000001;
  m.message_count = 3;
  m.topics_with_message_count = {
      {{"/joint_states", "sensor_msgs/msg/JointState", "cdr", "- history: 3\n  depth: 0", ""}, 2},
      {{"/cmd_vel", "geometry_msgs/msg/Twist", "cdr", "q: \"quoted\"", "RIHS01_x"}, 1}};
  m.relative_file_paths = {"b_0.db3"};
  m.files = {{"b_0.db3", m.starting_time_ns, m.duration_ns, 3}};
  m.custom_data = {{"z", "last"}, {"a", "first"}};
  BagMetadata back;
  const Status s = parse_metadata(metadata_yaml(m), "m.yaml", &back);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(back.version, kWrittenBagVersion);
  EXPECT_EQ(metadata_yaml(back), metadata_yaml(m));
  EXPECT_EQ(back.topics_with_message_count[1].topic_metadata.offered_qos_profiles, "q: \"quoted\"");
  EXPECT_EQ(back.custom_data, m.custom_data);  // file order kept
  EXPECT_EQ(back.files[0].starting_time_ns, 1700000000000000001);
}

}  // namespace
}  // namespace huygens::rosbag2
