// `bioaware bridge`: every device stream of a session published as ROS 2 wire-compatible DDS
// topics (F/T wrench and contact, VSA joint state and impedance, FYD-2 state), and the FYD-2's
// commands subscribed, with the dashboard's validation and limits (docs/network.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bioaware/core/json.hpp"
#include "bioaware/server/netft_contact.hpp"

namespace bioaware::network {

// The ROS 2 topics (DDS: "rt" + name).
inline constexpr const char* kWrenchTopic = "/bioaware/ft/wrench";          ///< geometry_msgs/WrenchStamped
inline constexpr const char* kContactTopic = "/bioaware/ft/contact";        ///< geometry_msgs/PointStamped
inline constexpr const char* kJointStateTopic = "/bioaware/vsa/joint_state";  ///< sensor_msgs/JointState
inline constexpr const char* kImpedanceTopic = "/bioaware/vsa/impedance";   ///< std_msgs/Float64MultiArray
inline constexpr const char* kFyd2StateTopic = "/bioaware/fyd2/state";      ///< std_msgs/Float64MultiArray
inline constexpr const char* kFyd2CommandTopic = "/bioaware/fyd2/command";  ///< std_msgs/String (JSON)
inline constexpr const char* kFyd2ReplyTopic = "/bioaware/fyd2/reply";      ///< std_msgs/String (JSON)

/// The VSA's joints (JointState names): the link q, the motors theta1, theta2 (3.10); the
/// efforts are the spring torque on the link and the two motor torques.
inline const std::vector<std::string>& vsaJointNames() {
  static const std::vector<std::string> n = {"vsa_link", "vsa_motor1", "vsa_motor2"};
  return n;
}
/// The impedance array's labels, in data order.
inline const std::vector<std::string>& impedanceLabels() {
  static const std::vector<std::string> l = {"stamp_s",
                                             "stiffness_est_Nm_per_rad", "damping_est_Nms_per_rad", "inertia_est_kgm2",
                                             "stiffness_true_Nm_per_rad", "damping_true_Nms_per_rad", "inertia_true_kgm2"};
  return l;
}
/// The FYD-2 state array's labels, in data order (SI; NaN where the device has no such value).
inline const std::vector<std::string>& fyd2StateLabels() {
  static const std::vector<std::string> l = {"stamp_s",      "state",        "safety",         "mode",
                                             "reference_SI", "force_N",      "area_m2",        "indentation_m",
                                             "indentation_true_m", "stretch_cmd_rad", "stretch_rad", "motor1_rad",
                                             "motor2_rad",   "presses"};
  return l;
}

struct BridgeOptions {
  std::string source = "sim";        ///< the F/T sensor: sim | netft
  int domain = 0;                    ///< DDS domain id (0..232)
  double duration_s = 0.0;           ///< stop after this long (0: until SIGINT/SIGTERM or requestStop())
  bool accept_commands = false;      ///< take /bioaware/fyd2/command (a stop is honoured without it)
  double ft_rate_hz = 500.0;         ///< the simulated F/T sensor's rate
  server::NetFtContactOptions netft; ///< source netft: the sensor, its threshold and patch
  std::string vsa_model;             ///< models/vsa/*.yaml (empty: no VSA topics)
  std::string fyd2_model, fyd_model; ///< the simulated FYD-2 (empty fyd2_model: no FYD-2 topics)
  bool improved = true;              ///< FYD-2 controllers
  std::uint64_t seed = 1;
};

/// What `bridge --json` prints at exit.
struct BridgeSummary {
  struct Topic {
    std::string name, type;      ///< ROS 2 topic and type
    std::uint64_t samples = 0;   ///< written
    std::uint64_t failed = 0;    ///< refused by DDS
  };
  std::vector<Topic> topics;
  std::uint64_t commands = 0, accepted = 0, refused = 0, malformed = 0;
  double duration_s = 0.0;
  int signal = 0;                ///< SIGINT/SIGTERM that stopped it, 0 otherwise
  std::string ended_by;          ///< "duration" | "signal" | "stop"
  Json sources;                  ///< the devices bridged (name, kind, simulated, link)
  Json toJson() const;
};

class Bridge {
 public:
  /// Opens every device and loads every model (InputError naming the field) before it joins
  /// the DDS domain; nothing is published until run().
  explicit Bridge(const BridgeOptions& options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;
  /// Publishes until the duration, a signal or requestStop() (bioaware/core/stop.hpp).
  BridgeSummary run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bioaware::network
