// The dashboard's device session: a Device (the simulated FYD-2 of ch. 5 by default, the FYD-2
// board, the simulated FYD of ch. 4) and a simulated finger, run on its own thread. Commands come
// in and samples go out through lock-free SPSC rings: the loop never waits for the network.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>

#include "bioaware/server/device.hpp"
#include "bioaware/server/fyd2_device.hpp"
#include "bioaware/server/spsc_ring.hpp"
#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::server {

enum class LoopState : int { idle = 0, running = 1, fault = 2 };
const char* toString(LoopState s);
const char* toString(ControlMode m);

/// A command for the loop, SI units. Made by the protocol layer from a validated message;
/// whether it is within the device's limits is decided by the loop itself (`refuse`).
struct Command {
  enum class Type : int { start, stop, reset, configure, press, manual } type = Type::stop;
  std::uint32_t id = 0;        ///< echoed in the reply
  ControlMode mode = ControlMode::stiffness;  ///< configure: stiffness or fa
  double value = 0.0;          ///< configure: sigma_r [N/m] or xi_r [N/m^4]; press: force [N]; manual: theta_s [rad]
  int count = 1;               ///< press: number of presses
};

/// The loop's answer to one command. `reason` points to a string literal (never freed).
struct CommandReply {
  std::uint32_t id = 0;
  Command::Type type = Command::Type::stop;
  bool accepted = false;
  const char* reason = "";
  ControlMode mode = ControlMode::stiffness;  ///< configure: what was asked
  double value = 0.0;
};

/// One control-loop tick (SI units; what the recorder writes and the stream carries).
/// The device's measurements (DeviceReading: force, area, depths, FYD-2 stretch and motor
/// angles or the FYD crown, NaN where the device has none) and the loop's state around them.
struct Sample : DeviceReading {
  std::uint64_t tick = 0;
  double period = 0.0;           ///< measured wall-clock period of this tick, s
  int state = 0, mode = 0, safety = 0, presses = 0;
  double reference = 0.0;        ///< sigma_r [N/m] or xi_r [N/m^4] (manual: theta_s [rad])
  double finger_depth = 0.0;     ///< commanded finger position (negative above the fabric), m
  bool pair = false;             ///< an F(A) pair was formed: pair_area, pair_force
  double pair_area = 0.0, pair_force = 0.0;  ///< m^2, N (force at the frame's exposure)
};

/// Options of a session.
struct LoopOptions {
  bool improved = true;          ///< the improved 1 kHz controllers (else the thesis's 100 Hz PI)
  bool render_frames = false;    ///< render and segment every camera frame inside the loop
  std::uint64_t seed = 1;
  double rate_hz = 1000.0;       ///< wall-clock rate of the loop (the device's tick is its dt())
};

class DeviceLoop {
 public:
  static constexpr std::size_t kRecordRing = 1 << 16;  // 65 s at 1 kHz
  static constexpr std::size_t kStreamRing = 1 << 12;
  using RecordRing = SpscRing<Sample, kRecordRing>;
  using StreamRing = SpscRing<Sample, kStreamRing>;

  /// The simulated FYD-2 of `model`.
  DeviceLoop(const softness::Fyd2Model& model, LoopOptions options);
  /// `device` driven by the loop; `model` is the FYD-2 the pages' Initialization maps onto.
  DeviceLoop(const softness::Fyd2Model& model, std::unique_ptr<Device> device, LoopOptions options);
  ~DeviceLoop();
  DeviceLoop(const DeviceLoop&) = delete;
  DeviceLoop& operator=(const DeviceLoop&) = delete;

  /// Starts the 1 kHz thread. stop() ends it after the current tick (idempotent). A stop
  /// request (SIGINT/SIGTERM, core/stop.hpp) halts the device at the next tick, as a stop
  /// command would.
  void startThread();
  void stopThread();

  /// Producer side of the command ring (one thread: the server's). false when full.
  bool submit(const Command& c) { return commands_.push(c); }
  /// Consumer sides (one thread each).
  bool popReply(CommandReply& r) { return replies_.pop(r); }
  bool popRecord(Sample& s) { return record_.pop(s); }
  bool popStream(Sample& s) { return stream_.pop(s); }

  /// One tick without the thread (tests; also what the thread calls). Never allocates or throws.
  void tickOnce(double measured_period_s);

  // Statistics, readable from any thread.
  double rateHz() const { return rate_hz_.load(std::memory_order_relaxed); }
  double worstPeriod() const { return worst_period_.load(std::memory_order_relaxed); }       ///< s, since start
  double worstPeriodRecent() const { return worst_recent_.load(std::memory_order_relaxed); } ///< s, last second
  std::uint64_t ticks() const { return ticks_.load(std::memory_order_acquire); }
  std::uint64_t recordDropped() const { return record_dropped_.load(std::memory_order_relaxed); }
  std::uint64_t streamDropped() const { return stream_dropped_.load(std::memory_order_relaxed); }
  bool running() const { return thread_running_.load(std::memory_order_acquire); }

  const softness::Fyd2Model& model() const { return model_; }
  const DeviceLimits& limits() const { return device_->limits(); }
  const LoopOptions& options() const { return options_; }
  const Device& device() const { return *device_; }
  Device& device() { return *device_; }
  /// The name of a Sample's safety code on this device.
  const char* safetyName(int code) const { return device_->safetyName(code); }

 private:
  void apply(const Command& c);
  void halt();  ///< what a stop command does: idle, no press pending, the finger lifted
  const char* refuse(const Command& c) const;  ///< nullptr when within the limits
  void run();

  softness::Fyd2Model model_;
  LoopOptions options_;
  std::unique_ptr<Device> device_;
  DeviceReading reading_;

  // Finger: press at finger_speed to the force target, hold, release to 2 mm above, pause.
  enum class FingerPhase { rest, press, hold, release, pause } finger_phase_ = FingerPhase::rest;
  double finger_depth_ = -2e-3, finger_timer_ = 0.0, press_force_ = 0.0;
  int presses_left_ = 0, presses_done_ = 0;
  void fingerStep(double force, double dt);

  LoopState state_ = LoopState::idle;
  ControlMode mode_ = ControlMode::stiffness;
  double reference_ = 0.0, manual_stretch_ = 0.0;
  std::uint64_t tick_ = 0;
  std::array<double, 512> force_hist_{};  // force per tick, for pairing frames with their exposure

  SpscRing<Command, 256> commands_;
  SpscRing<CommandReply, 256> replies_;
  std::unique_ptr<RecordRing> recordp_;
  std::unique_ptr<StreamRing> streamp_;
  RecordRing& record_;
  StreamRing& stream_;

  std::atomic<double> rate_hz_{0.0}, worst_period_{0.0}, worst_recent_{0.0};
  std::atomic<std::uint64_t> ticks_{0}, record_dropped_{0}, stream_dropped_{0};
  std::atomic<bool> stop_{false}, thread_running_{false};
  std::thread thread_;
};

}  // namespace bioaware::server
