#pragma once
// The field lists of messages.hpp, written once: fields(io, m) calls io(name, member) for every member of m in .msg
// order. The CDR decoder and encoder walk them (src/cdr.cpp; the encoder walks a const message, reading only), and
// so can any code that visits every field by name (tests compare messages field by field this way).
#include "huygens/rosbag2/messages.hpp"

namespace huygens::rosbag2::msg {

template <class Io>
void fields(Io& io, Time& m) {
  io("sec", m.sec);
  io("nanosec", m.nanosec);
}

template <class Io>
void fields(Io& io, Header& m) {
  io("stamp", m.stamp);
  io("frame_id", m.frame_id);
}

template <class Io>
void fields(Io& io, JointState& m) {
  io("header", m.header);
  io("name", m.name);
  io("position", m.position);
  io("velocity", m.velocity);
  io("effort", m.effort);
}

// Vector3 and Point have the same members x, y, z.
template <class Io, class M>
void xyz_fields(Io& io, M& m) {
  io("x", m.x);
  io("y", m.y);
  io("z", m.z);
}

template <class Io>
void fields(Io& io, Vector3& m) {
  xyz_fields(io, m);
}

template <class Io>
void fields(Io& io, Twist& m) {
  io("linear", m.linear);
  io("angular", m.angular);
}

template <class Io>
void fields(Io& io, Point& m) {
  xyz_fields(io, m);
}

template <class Io>
void fields(Io& io, Quaternion& m) {
  io("x", m.x);
  io("y", m.y);
  io("z", m.z);
  io("w", m.w);
}

template <class Io>
void fields(Io& io, Pose& m) {
  io("position", m.position);
  io("orientation", m.orientation);
}

template <class Io>
void fields(Io& io, PoseWithCovariance& m) {
  io("pose", m.pose);
  io("covariance", m.covariance);
}

template <class Io>
void fields(Io& io, TwistWithCovariance& m) {
  io("twist", m.twist);
  io("covariance", m.covariance);
}

template <class Io>
void fields(Io& io, Odometry& m) {
  io("header", m.header);
  io("child_frame_id", m.child_frame_id);
  io("pose", m.pose);
  io("twist", m.twist);
}

template <class Io>
void fields(Io& io, String& m) {
  io("data", m.data);
}

template <class Io>
void fields(Io& io, Log& m) {
  io("stamp", m.stamp);
  io("level", m.level);
  io("name", m.name);
  io("msg", m.msg);
  io("file", m.file);
  io("function", m.function);
  io("line", m.line);
}

namespace test_msgs {

// BasicTypes and Defaults have the same members (Defaults only adds default values).
template <class Io, class M>
void basic_fields(Io& io, M& m) {
  io("bool_value", m.bool_value);
  io("byte_value", m.byte_value);
  io("char_value", m.char_value);
  io("float32_value", m.float32_value);
  io("float64_value", m.float64_value);
  io("int8_value", m.int8_value);
  io("uint8_value", m.uint8_value);
  io("int16_value", m.int16_value);
  io("uint16_value", m.uint16_value);
  io("int32_value", m.int32_value);
  io("uint32_value", m.uint32_value);
  io("int64_value", m.int64_value);
  io("uint64_value", m.uint64_value);
}

template <class Io>
void fields(Io& io, BasicTypes& m) {
  basic_fields(io, m);
}

template <class Io>
void fields(Io& io, Defaults& m) {
  basic_fields(io, m);
}

template <class Io>
void fields(Io& io, Constants& m) {
  io("structure_needs_at_least_one_member", m.structure_needs_at_least_one_member);
}

template <class Io>
void fields(Io& io, Arrays& m) {
  io("bool_values", m.bool_values);
  io("byte_values", m.byte_values);
  io("char_values", m.char_values);
  io("float32_values", m.float32_values);
  io("float64_values", m.float64_values);
  io("int8_values", m.int8_values);
  io("uint8_values", m.uint8_values);
  io("int16_values", m.int16_values);
  io("uint16_values", m.uint16_values);
  io("int32_values", m.int32_values);
  io("uint32_values", m.uint32_values);
  io("int64_values", m.int64_values);
  io("uint64_values", m.uint64_values);
  io("string_values", m.string_values);
  io("basic_types_values", m.basic_types_values);
  io("constants_values", m.constants_values);
  io("defaults_values", m.defaults_values);
  io("bool_values_default", m.bool_values_default);
  io("byte_values_default", m.byte_values_default);
  io("char_values_default", m.char_values_default);
  io("float32_values_default", m.float32_values_default);
  io("float64_values_default", m.float64_values_default);
  io("int8_values_default", m.int8_values_default);
  io("uint8_values_default", m.uint8_values_default);
  io("int16_values_default", m.int16_values_default);
  io("uint16_values_default", m.uint16_values_default);
  io("int32_values_default", m.int32_values_default);
  io("uint32_values_default", m.uint32_values_default);
  io("int64_values_default", m.int64_values_default);
  io("uint64_values_default", m.uint64_values_default);
  io("string_values_default", m.string_values_default);
  io("alignment_check", m.alignment_check);
}

}  // namespace test_msgs
}  // namespace huygens::rosbag2::msg
