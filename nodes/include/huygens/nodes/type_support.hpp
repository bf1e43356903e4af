#pragma once
// How Publisher<M> and Subscription<M> find the wire type of a message struct M (messages.hpp): one overload of
// detail::type_support per message, chosen by a null M pointer and defined in nodes/src/type_support.cpp, where the
// C types that idlc generated from nodes/idl live. A message without an overload does not compile.
#include "huygens/nodes/messages.hpp"

namespace huygens::nodes::detail {

struct TypeSupport;  // opaque here: nodes/src/type_support.hpp

const TypeSupport& type_support(const msg::Time*);
const TypeSupport& type_support(const msg::Header*);
const TypeSupport& type_support(const msg::Vector3*);
const TypeSupport& type_support(const msg::Point*);
const TypeSupport& type_support(const msg::Quaternion*);
const TypeSupport& type_support(const msg::Pose*);
const TypeSupport& type_support(const msg::PoseStamped*);
const TypeSupport& type_support(const msg::PoseWithCovariance*);
const TypeSupport& type_support(const msg::Twist*);
const TypeSupport& type_support(const msg::TwistStamped*);
const TypeSupport& type_support(const msg::TwistWithCovariance*);
const TypeSupport& type_support(const msg::Odometry*);
const TypeSupport& type_support(const msg::Path*);
const TypeSupport& type_support(const msg::JointState*);
const TypeSupport& type_support(const msg::Clock*);
const TypeSupport& type_support(const msg::PathParameter*);
const TypeSupport& type_support(const msg::RobotStatus*);

template <class M>
const TypeSupport& type_support_of() {
  return type_support(static_cast<const M*>(nullptr));
}

}  // namespace huygens::nodes::detail
