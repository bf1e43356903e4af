// JointState bags <-> WheelLog (joint_state_log.hpp).
#include "huygens/rosbag2/joint_state_log.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "huygens/model/csv.hpp"
#include "huygens/model/input_text.hpp"
#include "huygens/model/pose.hpp"
#include "huygens/rosbag2/bag_reader.hpp"
#include "huygens/rosbag2/cdr.hpp"

namespace huygens::rosbag2 {
namespace {

constexpr double kNsPerS = 1e9;
constexpr std::uint32_t kNanosecPerSec = 1000000000u;

bool says(const std::string& name, const char* side) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find(side) != std::string::npos;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + excerpt(n) + "'";
  return s.empty() ? "none" : s;
}

/// Reads one topic's JointStates into a WheelLog.
class JointStateLogReader {
 public:
  JointStateLogReader(const std::string& bag, const JointStateReadOptions& o) : bag_(bag), o_(o) {}

  Status read(WheelLog* out, JointStateLogInfo* info) {
    BagReaderOptions ro;
    ro.topics = {o_.topic};
    BagReader reader;
    Status s = reader.open(bag_, ro);
    if (!s.ok()) return s;
    s = check_topic(reader.metadata());
    if (!s.ok()) return s;
    *out = WheelLog{};
    if (o_.counts_per_rev > 0.0) out->angle_resolution_rad = kTwoPi / o_.counts_per_rev;
    BagMessage m;
    bool has = false;
    for (index_ = 0;; ++index_) {
      s = reader.next(&m, &has);
      if (!s.ok() || !has) break;
      s = add(m, out);
      if (!s.ok()) return s;
    }
    if (!s.ok()) return s;
    if (out->size() < o_.min_rows)
      return Status::BadInput(bag_ + ": " + o_.topic + ": " + std::to_string(out->size()) +
                              " messages, fewer than the " + std::to_string(o_.min_rows) +
                              " the log needs (parameters to identify)");
    if (info) *info = JointStateLogInfo{left_, right_, origin_ns_, index_};
    return Status::Ok();
  }

 private:
  Status fail(const std::string& field, const std::string& what) const {
    return Status::BadInput(bag_ + ": " + o_.topic + "[" + std::to_string(index_) + "]" +
                            (field.empty() ? "" : "." + field) + ": " + what);
  }

  Status check_topic(const BagMetadata& metadata) const {
    const TopicInformation* t = metadata.topic(o_.topic);
    if (!t) {
      std::vector<std::string> names;
      for (const TopicInformation& i : metadata.topics_with_message_count) names.push_back(i.topic_metadata.name);
      return Status::BadInput(bag_ + ": no topic '" + o_.topic + "' (topics: " + join(names) + ")");
    }
    return check_type(t->topic_metadata);
  }

  Status check_type(const TopicMetadata& t) const {
    if (t.type != msg::JointState::kTypeName)
      return Status::BadInput(bag_ + ": topic '" + o_.topic + "' has type '" + excerpt(t.type) + "', not " +
                              msg::JointState::kTypeName);
    if (t.serialization_format != "cdr")
      return Status::BadInput(bag_ + ": topic '" + o_.topic + "' has serialization format '" +
                              excerpt(t.serialization_format) + "', not cdr");
    return Status::Ok();
  }

  /// The joints' indices in js.name (chosen on the first message, then looked up by name).
  Status pick_joints(std::size_t* left, std::size_t* right) {
    const std::vector<std::string>& names = js_.name;
    if (left_.empty()) {
      if (!o_.left_joint.empty()) {
        left_ = o_.left_joint, right_ = o_.right_joint;
      } else if (names.size() == 2) {
        const bool swapped =
            says(names[0], "right") && !says(names[0], "left") && says(names[1], "left") && !says(names[1], "right");
        left_ = names[swapped ? 1 : 0], right_ = names[swapped ? 0 : 1];
      } else {
        return fail("name", "joints " + join(names) +
                                ": give the left and right joint names (without them the message must have exactly "
                                "two joints)");
      }
    }
    const auto l = std::find(names.begin(), names.end(), left_), r = std::find(names.begin(), names.end(), right_);
    if (l == names.end() || r == names.end())
      return fail("name", "joint '" + (l == names.end() ? left_ : right_) + "' missing (joints: " + join(names) + ")");
    *left = static_cast<std::size_t>(l - names.begin());
    *right = static_cast<std::size_t>(r - names.begin());
    return Status::Ok();
  }

  Status value(const std::vector<double>& v, const char* field, std::size_t k, double* out) const {
    if (!std::isfinite(v[k]))
      return fail(std::string(field) + "[" + std::to_string(k) + "]",
                  "value is not finite (" + format_csv_number(v[k]) + ")");
    *out = v[k];
    return Status::Ok();
  }

  Status add(const BagMessage& m, WheelLog* out) {
    Status s = check_type(*m.topic);
    if (!s.ok()) return s;
    s = decode_cdr(m.data, &js_);
    if (!s.ok()) return fail("", s.message);
    const std::size_t n = js_.name.size();
    if (js_.position.size() != n)
      return fail("position", std::to_string(js_.position.size()) + " values for " + std::to_string(n) + " joints");
    if (js_.effort.size() != n)
      return fail("effort", std::to_string(js_.effort.size()) + " values for " + std::to_string(n) + " joints");
    if (!js_.velocity.empty() && js_.velocity.size() != n)
      return fail("velocity", std::to_string(js_.velocity.size()) + " values for " + std::to_string(n) +
                                  " joints (empty or one per joint)");
    if (js_.header.stamp.nanosec >= kNanosecPerSec)
      return fail("header.stamp.nanosec", std::to_string(js_.header.stamp.nanosec) + " is not below 1e9");
    std::size_t l = 0, r = 0;
    s = pick_joints(&l, &r);
    if (!s.ok()) return s;
    const std::int64_t stamp =
        o_.time_source == StampSource::kHeaderStamp ? msg::to_nanoseconds(js_.header.stamp) : m.receive_time_ns;
    const char* stamp_field = o_.time_source == StampSource::kHeaderStamp ? "header.stamp" : "receive_time";
    if (out->size() == 0) {
      origin_ns_ = o_.time_origin_ns ? *o_.time_origin_ns : stamp;
    } else if (stamp <= previous_ns_) {
      return fail(stamp_field, std::to_string(stamp) + " ns is not after the previous message's " +
                                   std::to_string(previous_ns_) + " ns: stamps must be strictly increasing");
    }
    previous_ns_ = stamp;
    std::int64_t since_origin = 0;
    if (__builtin_sub_overflow(stamp, origin_ns_, &since_origin))
      return fail(stamp_field,
                  std::to_string(stamp) + " ns minus the origin " + std::to_string(origin_ns_) + " ns leaves int64");
    double phi_l = 0, phi_r = 0, e_l = 0, e_r = 0;
    s = value(js_.position, "position", l, &phi_l);
    if (s.ok()) s = value(js_.position, "position", r, &phi_r);
    if (s.ok()) s = value(js_.effort, "effort", l, &e_l);
    if (s.ok()) s = value(js_.effort, "effort", r, &e_r);
    if (!s.ok()) return s;
    out->t_s.push_back(static_cast<double>(since_origin) / kNsPerS);
    out->phi_left_rad.push_back(phi_l);
    out->phi_right_rad.push_back(phi_r);
    if (o_.effort == EffortUnit::kCurrent) e_l *= o_.motor_constant_Nm_per_A, e_r *= o_.motor_constant_Nm_per_A;
    out->tau_left_Nm.push_back(e_l);
    out->tau_right_Nm.push_back(e_r);
    return Status::Ok();
  }

  std::string bag_;
  JointStateReadOptions o_;
  msg::JointState js_;  // reused: its vectors keep their capacity
  std::string left_, right_;
  std::int64_t origin_ns_ = 0, previous_ns_ = 0;
  std::size_t index_ = 0;
};

}  // namespace

bool JointStateReadOptions::IsValid(std::string* error) const {
  if (topic.empty()) return *error = "topic must not be empty", false;
  if (left_joint.empty() != right_joint.empty())
    return *error = "left_joint '" + left_joint + "' and right_joint '" + right_joint + "': give both or neither",
           false;
  if (!left_joint.empty() && left_joint == right_joint)
    return *error = "left_joint and right_joint are both '" + left_joint + "'", false;
  if (effort == EffortUnit::kCurrent && !(motor_constant_Nm_per_A > 0.0 && std::isfinite(motor_constant_Nm_per_A)))
    return *error = "effort as current needs motor_constant_Nm_per_A > 0 (got " +
                    format_csv_number(motor_constant_Nm_per_A) + ")",
           false;
  if (!(counts_per_rev >= 0.0 && std::isfinite(counts_per_rev)))
    return *error = "counts_per_rev " + format_csv_number(counts_per_rev) + " must be >= 0", false;
  return true;
}

Status read_joint_state_log(const std::string& bag_dir, const JointStateReadOptions& options, WheelLog* out,
                            JointStateLogInfo* info) {
  std::string error;
  if (!options.IsValid(&error)) return Status::BadInput("JointStateReadOptions: " + error);
  return JointStateLogReader(bag_dir, options).read(out, info);
}

bool JointStateWriteOptions::IsValid(std::string* error) const {
  if (topic.empty()) return *error = "topic must not be empty", false;
  if (left_joint.empty() || right_joint.empty() || left_joint == right_joint)
    return *error = "left_joint '" + left_joint + "' and right_joint '" + right_joint + "' must be two names", false;
  return true;
}

Status stamp_of(double t_s, std::int64_t time_origin_ns, std::int64_t* stamp_ns) {
  const double ns = std::round(t_s * kNsPerS);
  // 9.2e18 ns: the int64 range, with room for the origin (checked below)
  if (!(std::abs(ns) < 9.2e18))
    return Status::BadInput("time " + format_csv_number(t_s) + " s is not a finite time in int64 nanoseconds");
  const auto offset = static_cast<std::int64_t>(ns);
  if ((offset > 0 && time_origin_ns > INT64_MAX - offset) || (offset < 0 && time_origin_ns < INT64_MIN - offset))
    return Status::BadInput("time " + format_csv_number(t_s) + " s after the origin " + std::to_string(time_origin_ns) +
                            " ns leaves int64 nanoseconds");
  *stamp_ns = time_origin_ns + offset;
  return Status::Ok();
}

Status joint_state_at(const WheelLog& log, std::size_t row, const JointStateWriteOptions& options,
                      msg::JointState* out) {
  std::int64_t stamp = 0;
  Status s = stamp_of(log.t_s[row], options.time_origin_ns, &stamp);
  if (s.ok()) s = msg::time_from_nanoseconds(stamp, &out->header.stamp);
  if (!s.ok()) return Status::BadInput("row " + std::to_string(row) + ": " + s.message);
  out->header.frame_id = options.frame_id;
  out->name = {options.left_joint, options.right_joint};
  out->position = {log.phi_left_rad[row], log.phi_right_rad[row]};
  out->velocity.clear();
  out->effort = {log.tau_left_Nm[row], log.tau_right_Nm[row]};
  return Status::Ok();
}

Status write_joint_state_bag(const std::string& bag_dir, const WheelLog& log, const JointStateWriteOptions& options,
                             const TwistSeries* twists) {
  std::string error;
  if (!options.IsValid(&error)) return Status::BadInput("JointStateWriteOptions: " + error);
  Status s = validate_wheel_log(log, bag_dir + " (log to write)", 1);
  if (!s.ok()) return s;
  if (twists && (twists->t_s.size() != twists->twist.size() || twists->topic == options.topic))
    return Status::BadInput(bag_dir + ": twist series: " + std::to_string(twists->t_s.size()) + " times, " +
                            std::to_string(twists->twist.size()) + " twists, topic '" + twists->topic +
                            "' (sizes must match, topic differ from the joint states')");
  BagWriter writer;
  s = writer.open(bag_dir, options.writer);
  if (s.ok()) s = writer.add_topic({options.topic, msg::JointState::kTypeName, "cdr", "", ""});
  if (s.ok() && twists) s = writer.add_topic({twists->topic, msg::Twist::kTypeName, "cdr", "", ""});
  msg::JointState js;
  std::size_t k = 0, j = 0;
  const std::size_t nj = twists ? twists->t_s.size() : 0;
  while (s.ok() && (k < log.size() || j < nj)) {  // merged in time order (sqlite3 reads by timestamp anyway)
    std::int64_t joint_ns = INT64_MAX, twist_ns = INT64_MAX;
    if (k < log.size()) s = stamp_of(log.t_s[k], options.time_origin_ns, &joint_ns);
    if (s.ok() && j < nj) s = stamp_of(twists->t_s[j], options.time_origin_ns, &twist_ns);
    if (!s.ok()) break;
    if (k < log.size() && joint_ns <= twist_ns) {
      s = joint_state_at(log, k++, options, &js);
      if (s.ok()) s = writer.write_message(options.topic, joint_ns, js);
    } else {
      s = writer.write_message(twists->topic, twist_ns, twists->twist[j++]);
    }
  }
  if (s.ok()) s = writer.close();
  return s;
}

}  // namespace huygens::rosbag2
