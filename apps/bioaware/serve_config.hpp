// `bioaware serve --config FILE`: the session's devices and options, read and checked (every
// unknown key, device, port or host is an InputError naming the field and its value).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "bioaware/core/realtime.hpp"
#include "bioaware/core/yaml.hpp"
#include "bioaware/devices/fyd2_board.hpp"
#include "bioaware/server/netft_contact.hpp"

namespace bioaware::cli {

struct ServeConfig {
  std::string device = "fyd2-sim";  ///< fyd2-sim | fyd-sim | fyd2-board
  std::string fyd2_model, fyd_model, vsa_model;  ///< paths (defaults: models/ of the source tree)
  bool improved = true;             ///< controller: improved | thesis (FYD-2)
  bool render_frames = false;
  std::uint64_t seed = 1;
  int max_clients = -1;             ///< -1: --max-clients
  // fyd2-board
  /// 100 Hz: a tick is SET_POSITIONS (13 B + 5 B reply), READ_ENCODERS (5 + 9 B) and
  /// READ_LOAD_CELL (5 + 8 B) = 45 B = 450 bit times = 3.9 ms at 115200 Bd, plus three
  /// request/reply turnarounds (~1 ms each through a USB adapter): ~7 ms of a 10 ms period.
  /// 200 Hz (5 ms) would not fit; it is also the thesis's 100 Hz control rate.
  double rate_hz = 100.0;
  devices::Fyd2SerialConfig serial;
  std::array<int, 2> motor_zero_counts{0, 0};  ///< encoder counts of theta = 0 (multi-turn)
  // sensors beside the FYD(-2)
  std::string ft_sensor = "sim";    ///< sim | netft | dds | none
  server::NetFtContactOptions netft;
  // ft_sensor: dds (a WrenchStamped topic on DDS, e.g. another PC's `bioaware bridge`)
  std::string dds_topic = "/bioaware/ft/wrench";  ///< `topic`: ROS 2 topic name
  int dds_domain = 0;                              ///< `domain`: DDS domain id, 0..232
  std::string vsa = "sim";          ///< sim | none
  /// `realtime: {enabled, fifo_priority, lock_memory, spin_us}`: the device loop thread's set-up
  /// (docs/runtime.md, "The real-time loop"); spin_us must stay below the loop's period.
  rt::RealtimeOptions realtime;
};

/// Reads `path` into `cfg` (keys absent keep their value). Throws InputError naming the
/// field (file: key.subkey) and the value.
void loadServeConfig(const std::string& path, ServeConfig& cfg);
/// The same from a parsed file (the fuzz target fuzz/fuzz_serve_config.cpp).
void parseServeConfig(const yaml::Field& root, ServeConfig& cfg);

}  // namespace bioaware::cli
