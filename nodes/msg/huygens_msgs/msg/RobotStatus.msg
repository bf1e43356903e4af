# The state of one robot as its nodes report it. The wire type is nodes/idl/huygens_msgs/msg/RobotStatus.idl; this
# file lets a ROS 2 user generate the same type with rosidl (a package huygens_msgs holding msg/RobotStatus.msg).

uint8 STATE_IDLE=0      # waiting for a reference or for the start
uint8 STATE_RUNNING=1   # following its reference
uint8 STATE_FINISHED=2  # reached the end of its reference and stopped
uint8 STATE_FAULT=3     # stopped on an error: see detail

std_msgs/Header header  # stamp: when the state was sampled; frame_id: the frame of the reference
uint32 robot_id         # 1-based
uint8 state             # one of STATE_*
float64 s               # progress along the reference (arc length [m] on a composite path)
float64 tracking_error  # distance from the reference point [m]
string detail           # one line; empty unless state is STATE_FAULT
