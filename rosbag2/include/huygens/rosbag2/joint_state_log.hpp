#pragma once
// sensor_msgs/JointState bags <-> wheel logs (estimation/wheel_log.hpp; docs/rosbag2.md, "Wheel logs").
//
// Reading: the messages of one topic in the bag's order; per message, the left and right joints' position [rad]
// -> phi_left/right_rad and effort -> tau_left/right_Nm (effort as torque [N m], or as current [A] times the motor
// constant); velocity is not used. Time: t = (stamp - origin) / 1e9 [s] with stamp the header stamp (default) or
// the receive time, origin the first message's stamp unless given (so t starts at 0 and keeps full double
// precision). Joints: by name; without names, a message must have exactly two joints, taken as left and right by
// their names when one says "left" and the other "right" (case-insensitive), else in the order [left, right] (the
// order TurtleBot3's driver publishes: wheel_left_joint, wheel_right_joint). Rejected with one line "BAG:
// TOPIC[INDEX].FIELD: message" (INDEX counts the topic's messages from 0): a missing joint, position or effort arrays
// shorter than `name`, a velocity array neither empty nor as long, NaN or infinite values, a stamp not after the
// previous one, a nanosec >= 1e9, a payload that does not decode; the topic missing or of another type, fewer messages
// than min_rows.
//
// Writing: one JointState per log row, stamp = time_origin + round(t 1e9) ns (receive time = stamp), names
// [left, right], position = phi, effort = tau, velocity empty (the log holds no measured speed, and a finite
// difference would be presented as a measurement); optionally a second topic of geometry_msgs/Twist samples.
// A log whose times are whole nanoseconds (t = n / 1e9) reads back bit for bit; otherwise t moves by <= 0.5 ns.
// JointState has no field for WheelLog::angle_resolution_rad or run_starts: they are not written (counts_per_rev
// sets the resolution on reading).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "huygens/estimation/wheel_log.hpp"
#include "huygens/model/status.hpp"
#include "huygens/rosbag2/bag_writer.hpp"
#include "huygens/rosbag2/messages.hpp"

namespace huygens::rosbag2 {

enum class StampSource { kHeaderStamp, kReceiveTime };
enum class EffortUnit { kTorque, kCurrent };

struct JointStateReadOptions {
  std::string topic = "/joint_states";
  std::string left_joint, right_joint;  ///< both or neither (neither: see "Joints" above)
  StampSource time_source = StampSource::kHeaderStamp;
  EffortUnit effort = EffortUnit::kTorque;
  double motor_constant_Nm_per_A = 0.0;        ///< k_t, required for kCurrent: tau = k_t i
  double counts_per_rev = 0.0;                 ///< > 0 sets WheelLog::angle_resolution_rad = 2 pi / counts_per_rev
  std::optional<std::int64_t> time_origin_ns;  ///< t = 0 there; unset: the first message's stamp
  std::size_t min_rows = 2;                    ///< e.g. the number of parameters to identify

  bool IsValid(std::string* error) const;
};

/// What read_joint_state_log used.
struct JointStateLogInfo {
  std::string left_joint, right_joint;
  std::int64_t time_origin_ns = 0;
  std::size_t messages = 0;
};

Status read_joint_state_log(const std::string& bag_dir, const JointStateReadOptions& options, WheelLog* out,
                            JointStateLogInfo* info = nullptr);

struct JointStateWriteOptions {
  std::string topic = "/joint_states";
  std::string left_joint = "left_wheel_joint", right_joint = "right_wheel_joint";
  std::string frame_id;             ///< header.frame_id
  std::int64_t time_origin_ns = 0;  ///< the stamp of t = 0 [ns since the epoch]; 0: t is the stamp (sim time)
  BagWriterOptions writer;

  bool IsValid(std::string* error) const;
};

/// geometry_msgs/Twist samples for a second topic (e.g. the commands of the run), at times t_s [s] on the log's
/// clock (stamped as the log is).
struct TwistSeries {
  std::string topic = "/cmd_vel";
  std::vector<double> t_s;
  std::vector<msg::Twist> twist;
};

/// The stamp [ns] of log time `t_s`: time_origin_ns + round(t_s 1e9); kBadInput when not finite or out of range.
Status stamp_of(double t_s, std::int64_t time_origin_ns, std::int64_t* stamp_ns);

/// The JointState of row `row` of `log`.
Status joint_state_at(const WheelLog& log, std::size_t row, const JointStateWriteOptions& options,
                      msg::JointState* out);

/// Writes `log` (validated as validate_wheel_log does, min_rows 1) as a JointState bag at `bag_dir` (BagWriter: it
/// must not exist), with `twists` on their own topic when given.
Status write_joint_state_bag(const std::string& bag_dir, const WheelLog& log, const JointStateWriteOptions& options,
                             const TwistSeries* twists = nullptr);

}  // namespace huygens::rosbag2
