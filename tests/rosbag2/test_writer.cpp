// BagWriter: what it writes reads back bit for bit, and has ROS 2's layout: the same tables, columns and DDL as
// ROS 2's cdr_test .db3, the same metadata.yaml keys as its metadata.yaml (compared programmatically with SQLite and
// yaml-cpp); no half-written bag is left behind.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <random>
#include <set>

#include "huygens/rosbag2/bag_writer.hpp"
#include "rosbag2/rosbag2_testing.hpp"
#include "support/random_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens::rosbag2 {
namespace {

namespace fs = std::filesystem;
using Rows = std::vector<std::vector<std::string>>;

/// The rows of `query` on the database at `path`, every column as text.
Rows sql(const std::string& path, const std::string& query) {
  sqlite3* db = nullptr;
  Rows rows;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << path;
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, query.c_str(), -1, &s, nullptr), SQLITE_OK) << query;
  while (s && sqlite3_step(s) == SQLITE_ROW) {
    rows.emplace_back();
    for (int c = 0; c < sqlite3_column_count(s); ++c) {
      const unsigned char* t = sqlite3_column_text(s, c);
      rows.back().push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
    }
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

/// Every key path of a YAML document ("a.b", sequences as "a[]"), with the kind of value it holds.
void key_paths(const YAML::Node& node, const std::string& path, std::set<std::string>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node) key_paths(kv.second, path + (path.empty() ? "" : ".") + kv.first.Scalar(), out);
  } else if (node.IsSequence()) {
    for (const auto& item : node) key_paths(item, path + "[]", out);
    if (node.size() == 0) out->insert(path + "[] (empty)");
  } else {
    out->insert(path + (node.IsNull() ? " (null)" : ""));
  }
}

std::set<std::string> key_paths(const std::string& yaml_text) {
  std::set<std::string> out;
  key_paths(YAML::Load(yaml_text), "", &out);
  return out;
}

/// A small bag of two topics written by BagWriter; returns its folder.
std::string write_example(const testing::TempDir& tmp, const std::string& name = "example") {
  const std::string dir = tmp.file(name);
  BagWriter w;
  EXPECT_TRUE(w.open(dir, {"jazzy"}).ok());
  EXPECT_TRUE(w.add_topic({"/chatter", msg::String::kTypeName, "cdr", "", ""}).ok());
  EXPECT_TRUE(w.add_topic({"/cmd_vel", msg::Twist::kTypeName, "cdr", "", ""}).ok());
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(w.write_message("/chatter", 1000 + 10 * i, msg::String{"hello " + std::to_string(i)}).ok());
    msg::Twist t;
    t.linear.x = 0.1 * i;
    EXPECT_TRUE(w.write_message("/cmd_vel", 1005 + 10 * i, t).ok());
  }
  const Status s = w.close();
  EXPECT_TRUE(s.ok()) << s.message;
  return dir;
}

TEST(BagWriter, Db3HasRos2sTablesColumnsAndDdl) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_layout");
  const std::string ours = write_example(tmp) + "/example_0.db3";
  const std::string ros = testing::shared_bags() + "/sqlite3/cdr_test/cdr_test_0.db3";
  const std::string schema = "SELECT type, name, tbl_name, sql FROM sqlite_master ORDER BY type, name;";
  const Rows ros_schema = sql(ros, schema);
  ASSERT_EQ(ros_schema.size(), 6u);  // 5 tables and the index timestamp_idx
  EXPECT_EQ(sql(ours, schema), ros_schema);
  for (const Rows::value_type& table : ros_schema) {
    if (table[0] != "table") continue;
    const std::string info = "PRAGMA table_info(" + table[1] + ");";  // cid, name, type, notnull, default, pk
    EXPECT_EQ(sql(ours, info), sql(ros, info)) << table[1];
  }
  EXPECT_EQ(sql(ours, "SELECT schema_version, ros_distro FROM schema;"), (Rows{{"4", "jazzy"}}));
  EXPECT_EQ(sql(ours, "SELECT id, name, type, serialization_format, type_description_hash FROM topics;"),
            (Rows{{"1", "/chatter", "std_msgs/msg/String", "cdr", ""},
                  {"2", "/cmd_vel", "geometry_msgs/msg/Twist", "cdr", ""}}));
  const Rows meta = sql(ours, "SELECT metadata_version, metadata FROM metadata;");
  ASSERT_EQ(meta.size(), 1u);
  EXPECT_EQ(meta[0][0], "7");
  // The metadata table holds the map without its root key; ROS 2's last row has the same keys as ours.
  const Rows ros_meta = sql(ros, "SELECT metadata FROM metadata ORDER BY id;");
  ASSERT_FALSE(ros_meta.empty());
  EXPECT_EQ(key_paths(meta[0][1]), key_paths(ros_meta.back()[0]));
}

TEST(BagWriter, MetadataYamlHasRos2sKeysAndValues) {
  HUYGENS_REQUIRE_SHARED_BAGS();
  testing::TempDir tmp("rosbag2_keys");
  const std::string dir = write_example(tmp);
  for (const char* storage : {"sqlite3", "mcap"}) {
    const std::string ros = testing::shared_bags() + "/" + storage + "/cdr_test";
    EXPECT_EQ(key_paths(tmp.read("example/metadata.yaml")), key_paths(testing::file_text(metadata_path(ros))))
        << storage;
  }
  BagMetadata m;
  ASSERT_TRUE(read_metadata(dir, &m).ok());
  EXPECT_EQ(m.version, 7);
  EXPECT_EQ(m.storage_identifier, "sqlite3");
  EXPECT_EQ(m.message_count, 6u);
  EXPECT_EQ(m.starting_time_ns, 1000);
  EXPECT_EQ(m.duration_ns, 25);
  EXPECT_EQ(m.relative_file_paths, std::vector<std::string>{"example_0.db3"});
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].path, "example_0.db3");
  EXPECT_EQ(m.files[0].message_count, 6u);
  ASSERT_EQ(m.topics_with_message_count.size(), 2u);
  EXPECT_EQ(m.topics_with_message_count[1].topic_metadata.offered_qos_profiles, kDefaultOfferedQos);
  EXPECT_EQ(m.topics_with_message_count[1].message_count, 3u);
}

TEST(BagWriter, WhatItWritesReadsBackBitForBitInTimestampOrder) {
  testing::TempDir tmp("rosbag2_readback");
  const std::string dir = tmp.file("random");
  std::mt19937_64 rng(30);
  std::uniform_int_distribution<int> topic(0, 2), size(0, 300), byte(0, 255);
  std::uniform_int_distribution<std::int64_t> time(-5, 1000);  // repeated and decreasing receive times too
  const std::string topics[] = {"/a", "/b", "/c"};
  std::vector<testing::ReadMessage> written;
  BagWriter w;
  ASSERT_TRUE(w.open(dir).ok());
  for (const std::string& t : topics) ASSERT_TRUE(w.add_topic({t, "pkg/msg/Blob", "cdr", "qos of " + t, ""}).ok());
  const int n = testing::random_case_count(500);
  for (int i = 0; i < n; ++i) {
    testing::ReadMessage m{topics[topic(rng)], "pkg/msg/Blob", 1700000000000000000 + time(rng), {}};
    for (int k = size(rng); k > 0; --k) m.data.push_back(static_cast<std::uint8_t>(byte(rng)));
    ASSERT_TRUE(w.write(m.topic, m.receive_time_ns, m.data).ok());
    written.push_back(m);
  }
  ASSERT_TRUE(w.close().ok());
  // rosbag2's read order: by timestamp, then by row (insertion) id.
  std::stable_sort(written.begin(), written.end(),
                   [](const auto& a, const auto& b) { return a.receive_time_ns < b.receive_time_ns; });
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(dir, &read).ok());
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].topic, written[i].topic) << i;
    EXPECT_EQ(read[i].type, written[i].type) << i;
    EXPECT_EQ(read[i].receive_time_ns, written[i].receive_time_ns) << i;
    EXPECT_EQ(read[i].data, written[i].data) << i;
  }
  BagReader reader;
  ASSERT_TRUE(reader.open(dir).ok());
  BagMessage m;
  bool has = false;
  ASSERT_TRUE(reader.next(&m, &has).ok() && has);
  EXPECT_EQ(m.topic->offered_qos_profiles, "qos of " + m.topic->name);
  EXPECT_EQ(reader.metadata().message_count, static_cast<std::uint64_t>(n));
}

TEST(BagWriter, LeavesNoHalfWrittenBagAndRefusesMisuse) {
  testing::TempDir tmp("rosbag2_partial");
  const std::string dir = tmp.file("abandoned");
  {
    BagWriter w;
    ASSERT_TRUE(w.open(dir).ok());
    ASSERT_TRUE(w.add_topic({"/a", msg::String::kTypeName, "cdr", "", ""}).ok());
    ASSERT_TRUE(w.write_message("/a", 1, msg::String{"x"}).ok());
    EXPECT_FALSE(fs::exists(dir));  // written in a partial folder until close()
    EXPECT_NE(w.add_topic({"/a", msg::String::kTypeName, "cdr", "", ""}).message.find("declared twice"),
              std::string::npos);
    EXPECT_NE(w.write_message("/b", 2, msg::String{}).message.find("'/b', which add_topic did not declare"),
              std::string::npos);
    EXPECT_FALSE(w.add_topic({"/c", "", "cdr", "", ""}).ok());
  }  // destroyed without close()
  EXPECT_TRUE(fs::is_empty(tmp.path())) << "the partial folder must be removed";
  const std::string existing = write_example(tmp);
  BagWriter again;
  EXPECT_NE(again.open(existing).message.find("already exists"), std::string::npos);
  BagWriter closed;
  EXPECT_FALSE(closed.close().ok());
}

TEST(BagWriter, AnEmptyBagHasRos2sEmptyTimes) {
  testing::TempDir tmp("rosbag2_empty");
  BagWriter w;
  ASSERT_TRUE(w.open(tmp.file("empty")).ok());
  ASSERT_TRUE(w.add_topic({"/a", msg::String::kTypeName, "cdr", "", ""}).ok());
  ASSERT_TRUE(w.close().ok());
  BagMetadata m;
  ASSERT_TRUE(read_metadata(tmp.file("empty"), &m).ok());
  EXPECT_EQ(m.starting_time_ns, std::numeric_limits<std::int64_t>::max());  // as ROS 2 writes it (cdr_test's
  EXPECT_EQ(m.duration_ns, 0);                                              // first metadata row)
  std::vector<testing::ReadMessage> read;
  ASSERT_TRUE(testing::read_bag(tmp.file("empty"), &read).ok());
  EXPECT_TRUE(read.empty());
}

}  // namespace
}  // namespace huygens::rosbag2
