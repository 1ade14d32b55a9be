// The ROS 2 message types the bridge speaks, as idlc generated them from idl/ros2 (C structs
// named after rmw_cyclonedds's DDS types), with their topic descriptors and ROS 2 names.
#pragma once

#include <dds/dds.h>

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/PointStamped.h"
#include "geometry_msgs/msg/WrenchStamped.h"
#include "sensor_msgs/msg/JointState.h"
#include "std_msgs/msg/Float64MultiArray.h"
#include "std_msgs/msg/Header.h"
#include "std_msgs/msg/String.h"

namespace bioaware::network {

using TimeMsg = builtin_interfaces_msg_dds__Time_;
using HeaderMsg = std_msgs_msg_dds__Header_;
using WrenchStampedMsg = geometry_msgs_msg_dds__WrenchStamped_;
using PointStampedMsg = geometry_msgs_msg_dds__PointStamped_;
using JointStateMsg = sensor_msgs_msg_dds__JointState_;
using Float64MultiArrayMsg = std_msgs_msg_dds__Float64MultiArray_;
using MultiArrayDimensionMsg = std_msgs_msg_dds__MultiArrayDimension_;
using StringMsg = std_msgs_msg_dds__String_;

/// descriptor(): the idlc topic descriptor (its m_typename is the DDS type name, e.g.
/// "geometry_msgs::msg::dds_::WrenchStamped_"); ros_name: the ROS 2 type ("geometry_msgs/msg/WrenchStamped").
template <class T>
struct RosType;

#define BIOAWARE_ROS_TYPE(T, NAME)                                               \
  template <>                                                                    \
  struct RosType<T> {                                                            \
    static const dds_topic_descriptor_t* descriptor() { return &T##_desc; }      \
    static constexpr const char* ros_name = NAME;                                \
  }

BIOAWARE_ROS_TYPE(geometry_msgs_msg_dds__WrenchStamped_, "geometry_msgs/msg/WrenchStamped");
BIOAWARE_ROS_TYPE(geometry_msgs_msg_dds__PointStamped_, "geometry_msgs/msg/PointStamped");
BIOAWARE_ROS_TYPE(sensor_msgs_msg_dds__JointState_, "sensor_msgs/msg/JointState");
BIOAWARE_ROS_TYPE(std_msgs_msg_dds__Float64MultiArray_, "std_msgs/msg/Float64MultiArray");
BIOAWARE_ROS_TYPE(std_msgs_msg_dds__String_, "std_msgs/msg/String");

#undef BIOAWARE_ROS_TYPE

}  // namespace bioaware::network
