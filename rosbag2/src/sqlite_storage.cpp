// rosbag2's sqlite3 storage with libsqlite3 (storage.hpp). The DDL is rosbag2_storage_sqlite3's
// SqliteStorage::initialize() of schema version 4 (the version of ../shared/data/rosbag2/sqlite3/cdr_test): tables
// schema, metadata, topics, message_definitions, messages and the index timestamp_idx. Reading needs only `topics`
// (id, name, type, serialization_format, and offered_qos_profiles / type_description_hash where the file has them)
// and `messages` (topic_id, timestamp, data).
#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "storage.hpp"

namespace huygens::rosbag2 {
namespace {

constexpr int kSchemaVersion = 4;

constexpr const char* kCreateTables[] = {
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);",
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,metadata TEXT NOT NULL);",
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,serialization_format TEXT NOT "
    "NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT NULL);",
    "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,encoding TEXT NOT "
    "NULL,encoded_message_definition TEXT NOT NULL,type_description_hash TEXT NOT NULL);",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, data BLOB NOT "
    "NULL);",
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC);",
};

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StatementFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
using Statement = std::unique_ptr<sqlite3_stmt, StatementFinalizer>;

std::string text_column(sqlite3_stmt* s, int column) {
  const unsigned char* t = sqlite3_column_text(s, column);
  return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(s, column)))
           : std::string();
}

class Sqlite {
 public:
  explicit Sqlite(std::string path) : path_(std::move(path)) {}

  Status open(int flags) {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(path_.c_str(), &raw, flags, nullptr);
    db_.reset(raw);
    if (rc != SQLITE_OK) return error("cannot open");
    sqlite3_extended_result_codes(raw, 1);
    return Status::Ok();
  }

  Status error(const std::string& what) const {
    return Status::BadInput(path_ + ": " + what + ": " + (db_ ? sqlite3_errmsg(db_.get()) : "out of memory"));
  }

  Status prepare(const std::string& sql, Statement* out) const {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) return error("SQL '" + sql + "'");
    out->reset(raw);
    return Status::Ok();
  }

  Status execute(const std::string& sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string m = message ? message : sqlite3_errmsg(db_.get());
      sqlite3_free(message);
      return Status::BadInput(path_ + ": SQL '" + sql + "': " + m);
    }
    return Status::Ok();
  }

  /// Steps a statement that returns no rows.
  Status done(sqlite3_stmt* s, const char* what) const {
    const int rc = sqlite3_step(s);
    sqlite3_reset(s);
    return rc == SQLITE_DONE ? Status::Ok() : error(what);
  }

  sqlite3* get() const { return db_.get(); }
  const std::string& path() const { return path_; }

  /// Closes the file (every statement must be finalized), reporting a failure.
  Status close() {
    sqlite3* raw = db_.release();
    if (raw && sqlite3_close(raw) != SQLITE_OK) {
      const std::string message = sqlite3_errmsg(raw);
      sqlite3_close_v2(raw);
      return Status::BadInput(path_ + ": closing: " + message);
    }
    return Status::Ok();
  }

 private:
  std::string path_;
  Db db_;
};

class SqliteReader : public StorageReader {
 public:
  SqliteReader(std::string path, const StorageReadOptions& options, TopicTable* table)
      : db_(std::move(path)), options_(options), table_(table) {}

  Status open() {
    if (!std::filesystem::is_regular_file(db_.path())) return Status::BadInput(db_.path() + ": no such storage file");
    Status s = db_.open(SQLITE_OPEN_READONLY);
    if (!s.ok()) return s;
    std::set<std::string> tables;
    Statement q;
    s = db_.prepare("SELECT name FROM sqlite_master WHERE type = 'table';", &q);
    if (!s.ok()) return s;
    int rc;
    while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) tables.insert(text_column(q.get(), 0));
    if (rc != SQLITE_DONE) return db_.error("reading the list of tables");
    for (const char* required : {"topics", "messages"})
      if (!tables.count(required))
        return Status::BadInput(db_.path() + ": no table '" + required + "' (not a rosbag2 sqlite3 file)");
    s = read_topics();
    if (!s.ok()) return s;
    return prepare_messages();
  }

  Status next(BagMessage* message, bool* has_message) override {
    *has_message = false;
    if (!messages_) return Status::Ok();
    const int rc = sqlite3_step(messages_.get());
    if (rc == SQLITE_DONE) {
      messages_.reset();
      return Status::Ok();
    }
    if (rc != SQLITE_ROW) {
      const Status s = db_.error("reading messages");
      messages_.reset();
      return s;
    }
    sqlite3_stmt* row = messages_.get();
    const std::int64_t id = sqlite3_column_int64(row, 0);
    const auto topic = topics_.find(sqlite3_column_int64(row, 1));
    if (topic == topics_.end())
      return fail_row(id, "topic_id " + std::to_string(sqlite3_column_int64(row, 1)) + " is not in table topics");
    if (sqlite3_column_type(row, 2) != SQLITE_INTEGER) return fail_row(id, "timestamp is not an integer");
    const int type = sqlite3_column_type(row, 3);
    if (type != SQLITE_BLOB && type != SQLITE_TEXT) return fail_row(id, "data is not a blob");
    const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(row, 3));
    if (bytes > options_.max_message_bytes)
      return fail_row(id, "data of " + std::to_string(bytes) + " bytes is larger than the limit of " +
                              std::to_string(options_.max_message_bytes));
    const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(row, 3));
    message->topic = topic->second;
    message->receive_time_ns = sqlite3_column_int64(row, 2);
    message->data.assign(data, data + (data ? bytes : 0));
    if (message->file != db_.path()) message->file = db_.path();
    *has_message = true;
    return Status::Ok();
  }

 private:
  Status fail_row(std::int64_t id, const std::string& what) {
    messages_.reset();
    return Status::BadInput(db_.path() + ": messages row id " + std::to_string(id) + ": " + what);
  }

  Status read_topics() {
    std::set<std::string> columns;
    Statement info;
    Status s = db_.prepare("PRAGMA table_info(topics);", &info);
    if (!s.ok()) return s;
    while (sqlite3_step(info.get()) == SQLITE_ROW) columns.insert(text_column(info.get(), 1));
    for (const char* required : {"id", "name", "type", "serialization_format"})
      if (!columns.count(required))
        return Status::BadInput(db_.path() + ": table topics has no column '" + required + "'");
    const bool qos = columns.count("offered_qos_profiles") > 0, hash = columns.count("type_description_hash") > 0;
    std::string sql = "SELECT id, name, type, serialization_format";
    sql += qos ? ", offered_qos_profiles" : ", ''";
    sql += hash ? ", type_description_hash" : ", ''";
    sql += " FROM topics ORDER BY id;";
    Statement q;
    s = db_.prepare(sql, &q);
    if (!s.ok()) return s;
    int rc;
    while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
      TopicMetadata t{text_column(q.get(), 1), text_column(q.get(), 2), text_column(q.get(), 3),
                      text_column(q.get(), 4), text_column(q.get(), 5)};
      topics_.emplace(sqlite3_column_int64(q.get(), 0), table_->intern(std::move(t)));
    }
    return rc == SQLITE_DONE ? Status::Ok() : db_.error("reading table topics");
  }

  Status prepare_messages() {
    std::string where;
    if (!options_.topics.empty()) {
      for (const auto& [id, topic] : topics_)
        if (options_.selected(topic->name)) where += (where.empty() ? "" : ", ") + std::to_string(id);
      if (where.empty()) return Status::Ok();  // no selected topic in this file: no messages
      where = " WHERE topic_id IN (" + where + ")";
    }
    // rosbag2's own read order: timestamp, then row id (SqliteStorage::prepare_for_reading).
    return db_.prepare("SELECT id, topic_id, timestamp, data FROM messages" + where + " ORDER BY timestamp, id;",
                       &messages_);
  }

  Sqlite db_;
  StorageReadOptions options_;
  TopicTable* table_;
  std::map<std::int64_t, const TopicMetadata*> topics_;  // topics.id -> its entry in *table_
  Statement messages_;
};

class SqliteWriterImpl : public SqliteWriter {
 public:
  explicit SqliteWriterImpl(std::string path) : db_(std::move(path)) {}

  Status create(const std::string& ros_distro) {
    if (std::filesystem::exists(db_.path())) return Status::BadInput(db_.path() + ": already exists");
    Status s = db_.open(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (s.ok()) s = db_.execute("BEGIN TRANSACTION;");  // one transaction, DDL included: one sync, at COMMIT
    for (const char* sql : kCreateTables)
      if (s.ok()) s = db_.execute(sql);
    Statement schema;
    if (s.ok()) s = db_.prepare("INSERT INTO schema (schema_version, ros_distro) VALUES (?, ?);", &schema);
    if (s.ok()) {
      sqlite3_bind_int(schema.get(), 1, kSchemaVersion);
      sqlite3_bind_text(schema.get(), 2, ros_distro.c_str(), -1, SQLITE_TRANSIENT);
      s = db_.done(schema.get(), "writing table schema");
    }
    if (s.ok())
      s = db_.prepare(
          "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles, type_description_hash) "
          "VALUES (?, ?, ?, ?, ?);",
          &insert_topic_);
    if (s.ok()) s = db_.prepare("INSERT INTO messages (timestamp, topic_id, data) VALUES (?, ?, ?);", &insert_message_);
    return s;
  }

  Status add_topic(const TopicMetadata& t, std::int64_t* topic_id) override {
    sqlite3_stmt* q = insert_topic_.get();
    const std::string* values[] = {&t.name, &t.type, &t.serialization_format, &t.offered_qos_profiles,
                                   &t.type_description_hash};
    for (int i = 0; i < 5; ++i) sqlite3_bind_text(q, i + 1, values[i]->c_str(), -1, SQLITE_TRANSIENT);
    const Status s = db_.done(q, "writing table topics");
    *topic_id = sqlite3_last_insert_rowid(db_.get());
    return s;
  }

  Status write(std::int64_t topic_id, std::int64_t receive_time_ns, const std::uint8_t* data,
               std::size_t size) override {
    sqlite3_stmt* q = insert_message_.get();
    sqlite3_bind_int64(q, 1, receive_time_ns);
    sqlite3_bind_int64(q, 2, topic_id);
    if (size == 0) {
      sqlite3_bind_zeroblob(q, 3, 0);  // an empty blob, not NULL (the column is NOT NULL)
    } else {
      sqlite3_bind_blob64(q, 3, data, size, SQLITE_STATIC);
    }
    return db_.done(q, "writing table messages");
  }

  Status finish(const std::string& metadata_yaml) override {
    Statement q;
    Status s = db_.prepare("INSERT INTO metadata (metadata_version, metadata) VALUES (?, ?);", &q);
    if (s.ok()) {
      sqlite3_bind_int(q.get(), 1, kWrittenBagVersion);
      sqlite3_bind_text(q.get(), 2, metadata_yaml.c_str(), -1, SQLITE_TRANSIENT);
      s = db_.done(q.get(), "writing table metadata");
    }
    q.reset();
    insert_topic_.reset();
    insert_message_.reset();
    if (s.ok()) s = db_.execute("COMMIT;");
    const Status closed = db_.close();
    return s.ok() ? closed : s;
  }

 private:
  Sqlite db_;
  Statement insert_topic_, insert_message_;
};

}  // namespace

Status open_sqlite_reader(const std::string& path, const StorageReadOptions& options, TopicTable* topics,
                          std::unique_ptr<StorageReader>* out) {
  auto reader = std::make_unique<SqliteReader>(path, options, topics);
  const Status s = reader->open();
  if (s.ok()) *out = std::move(reader);
  return s;
}

Status create_sqlite_writer(const std::string& path, const std::string& ros_distro,
                            std::unique_ptr<SqliteWriter>* out) {
  auto writer = std::make_unique<SqliteWriterImpl>(path);
  const Status s = writer->create(ros_distro);
  if (s.ok()) *out = std::move(writer);
  return s;
}

}  // namespace huygens::rosbag2
