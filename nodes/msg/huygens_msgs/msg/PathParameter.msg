# The path parameter of one robot of a fleet, as its neighbours receive it: the coordination paper's robots exchange
# their path parameter s_j (Section 3.2) and here optionally its rate s_j' (tracking/fleet_comm.hpp, FleetMessage).
# The wire type is nodes/idl/huygens_msgs/msg/PathParameter.idl; this file lets a ROS 2 user generate the same type
# with rosidl (a package huygens_msgs holding msg/PathParameter.msg).

std_msgs/Header header  # stamp: the sender's clock when it sent the message; frame_id: unused (empty)
uint32 robot_id         # the sender, 1-based (robot 1 is the leader)
float64 s               # path parameter s_j (arc length [m] on a composite path)
float64 s_dot           # its rate s_j' [1/s]; meaningful only when has_s_dot is true
bool has_s_dot
