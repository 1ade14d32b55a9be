// The one configuration file of a session (`bioaware serve --config`, `bioaware bridge
// --config`): its devices, sensors and options, read and checked (every unknown key, device,
// port or host is an InputError naming the field and its value).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "bioaware/core/realtime.hpp"
#include "bioaware/devices/fyd2_board.hpp"
#include "bioaware/runtime/ft_source.hpp"
#include "bioaware/runtime/qb_link.hpp"

namespace bioaware::runtime {

struct SessionConfig {
  std::string device = "fyd2-sim";  ///< fyd2-sim | fyd-sim | fyd2-board
  /// Model files, as paths or model names (found through the model search path).
  std::string fyd2_model = "fyd2", fyd_model = "fyd";
  std::string vsa_model;            ///< "" = the default of `vsa`: awas (sim), qbmove (qbmove)
  bool improved = true;             ///< controller: improved | thesis (FYD-2)
  bool render_frames = false;
  std::uint64_t seed = 1;
  int max_clients = -1;             ///< -1: the transport's own default (serve's --max-clients)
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
  NetFtOptions netft;
  // ft_sensor: dds (a WrenchStamped topic on DDS, e.g. another PC's `bioaware bridge`)
  std::string dds_topic = "/bioaware/ft/wrench";  ///< `topic`: ROS 2 topic name
  int dds_domain = 0;                              ///< `domain`: DDS domain id, 0..232
  std::string vsa = "sim";          ///< sim | qbmove | none
  /// `qbmove: {port, baud, id, reply_timeout_ms, attempts, excite}` (vsa: qbmove).
  QbLinkConfig qbmove;
  bool qbmove_excite = false;       ///< the model's excitation drives the motors
  std::string hand = "none";        ///< none | softhand
  /// `softhand: {port, baud, id, reply_timeout_ms, attempts}` (hand: softhand), and the hand's
  /// model (`hand_model`: its synergy and motor, models/hands/pisa_iit_softhand.yaml).
  QbLinkConfig softhand;
  std::string hand_model = "pisa_iit_softhand";
  /// `realtime: {enabled, fifo_priority, lock_memory, spin_us}`: the device loop thread's set-up
  /// (docs/runtime.md, "The real-time loop"); spin_us must stay below the loop's period.
  rt::RealtimeOptions realtime;

  /// The VSA model in use: vsa_model, or the default of `vsa`.
  std::string vsaModel() const { return !vsa_model.empty() ? vsa_model : (vsa == "qbmove" ? "qbmove" : "awas"); }
};

/// Reads `path` into `cfg` (keys absent keep their value). Throws InputError naming the
/// field (file: key.subkey) and the value.
void loadSessionConfig(const std::string& path, SessionConfig& cfg);
/// The same from YAML text; `source` names it in messages (tests, the fuzz target).
void parseSessionConfig(const std::string& yaml_text, const std::string& source, SessionConfig& cfg);

}  // namespace bioaware::runtime
