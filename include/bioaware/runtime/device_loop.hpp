// A live device session: a Device (the simulated FYD-2 of ch. 5 by default, the FYD-2 board,
// the simulated FYD of ch. 4) and the finger-press profile, ticked on a thread of its own.
// Commands come in and samples go out through lock-free SPSC rings: the loop never waits for a
// transport (the dashboard's server, a DDS bridge), and holds no lock on its tick.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "bioaware/runtime/device.hpp"
#include "bioaware/runtime/fa_pairing.hpp"
#include "bioaware/runtime/finger_press.hpp"
#include "bioaware/runtime/fyd2_controllers.hpp"
#include "bioaware/runtime/spsc_ring.hpp"
#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::runtime {

enum class LoopState : int { Idle = 0, Running = 1, Fault = 2 };
/// "idle", "running", "fault".
const char* toString(LoopState s);

/// A command for the loop, SI units. Made by a transport from a validated message; whether it
/// is within the device's limits is decided by the loop itself (`refuse`).
struct Command {
  enum class Type : int { Start, Stop, Reset, Configure, Press, Manual } type = Type::Stop;
  std::uint32_t id = 0;        ///< echoed in the reply
  ControlMode mode = ControlMode::Stiffness;  ///< configure: stiffness or fa
  double value_SI = 0.0;       ///< configure: sigma_r [N/m] or xi_r [N/m^4]; press: force [N]; manual: theta_s [rad]
  int count = 1;               ///< press: number of presses
};
/// "start", "stop", "reset", "configure", "press", "manual".
const char* toString(Command::Type t);

/// The loop's answer to one command. `reason` points to a string literal (never freed).
struct CommandReply {
  std::uint32_t id = 0;
  Command::Type type = Command::Type::Stop;
  bool accepted = false;
  const char* reason = "";
  ControlMode mode = ControlMode::Stiffness;  ///< configure: what was asked
  double value_SI = 0.0;
};

/// One control-loop tick (SI units; what the recorder writes and a stream carries).
/// The device's measurements (DeviceReading: force, area, depths, FYD-2 stretch and motor
/// angles or the FYD crown, NaN where the device has none) and the loop's state around them.
struct Sample : DeviceReading {
  std::uint64_t tick = 0;
  double period_s = 0.0;         ///< measured wall-clock period of this tick
  int state = 0, mode = 0, safety = 0, presses = 0;
  double reference_SI = 0.0;     ///< sigma_r [N/m] or xi_r [N/m^4] (manual: theta_s [rad])
  double finger_depth_m = 0.0;   ///< commanded finger position (negative above the fabric)
  bool pair = false;             ///< an F(A) pair was formed: pair_area_m2, pair_force_N
  double pair_area_m2 = 0.0, pair_force_N = 0.0;  ///< force at the frame's exposure
};

/// Options of a session.
struct LoopOptions {
  Fyd2ControllerFamily controller = Fyd2ControllerFamily::Improved;  ///< the simulated FYD-2's
  bool render_frames = false;    ///< render and segment every camera frame inside the loop
  std::uint64_t seed = 1;
  double rate_hz = 1000.0;       ///< wall-clock rate of the loop (the device's tick is its dt_s())
};

class DeviceLoop {
 public:
  static constexpr std::size_t kRecordRing = 1 << 16;  // 65 s at 1 kHz
  static constexpr std::size_t kStreamRing = 1 << 12;
  using RecordRing = SpscRing<Sample, kRecordRing>;
  using StreamRing = SpscRing<Sample, kStreamRing>;

  /// The simulated FYD-2 of `model`.
  DeviceLoop(const softness::Fyd2Model& model, LoopOptions options);
  /// `device` driven by the loop; `model` is the FYD-2 whose finger presses and whose F(A)
  /// force range pairs frames (and which the dashboard's Initialization maps onto).
  DeviceLoop(const softness::Fyd2Model& model, std::unique_ptr<Device> device, LoopOptions options);
  ~DeviceLoop();
  DeviceLoop(const DeviceLoop&) = delete;
  DeviceLoop& operator=(const DeviceLoop&) = delete;

  /// Starts the thread at rate_hz. It ends after the current tick on stopThread() (idempotent)
  /// or within one period of a process-wide stop request (bioaware::stopRequested()); either
  /// way the device is halted (motors stopped) on its way out.
  void startThread();
  void stopThread();

  /// Producer side of the command ring (one thread: the transport's). false when full.
  bool submit(const Command& c) { return commands_.push(c); }
  /// Consumer sides (one thread each).
  bool popReply(CommandReply& r) { return replies_.pop(r); }
  bool popRecord(Sample& s) { return record_.pop(s); }
  bool popStream(Sample& s) { return stream_.pop(s); }

  /// One tick without the thread (tests; also what the thread calls). Never allocates or throws.
  void tickOnce(double measured_period_s);

  // Statistics, readable from any thread.
  double rate_hz() const { return rate_hz_.load(std::memory_order_relaxed); }
  double worstPeriod_s() const { return worst_period_s_.load(std::memory_order_relaxed); }       ///< since start
  double worstPeriodRecent_s() const { return worst_recent_s_.load(std::memory_order_relaxed); } ///< last second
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
  const char* refuse(const Command& c) const;  ///< nullptr when within the limits
  void run();

  softness::Fyd2Model model_;
  LoopOptions options_;
  std::unique_ptr<Device> device_;
  DeviceReading reading_;
  FingerPress finger_;
  FaPairing pairing_;

  LoopState state_ = LoopState::Idle;
  ControlMode mode_ = ControlMode::Stiffness;
  double reference_SI_ = 0.0, manual_stretch_rad_ = 0.0;
  std::uint64_t tick_ = 0;

  SpscRing<Command, 256> commands_;
  SpscRing<CommandReply, 256> replies_;
  std::unique_ptr<RecordRing> recordp_;
  std::unique_ptr<StreamRing> streamp_;
  RecordRing& record_;
  StreamRing& stream_;

  std::atomic<double> rate_hz_{0.0}, worst_period_s_{0.0}, worst_recent_s_{0.0};
  std::atomic<std::uint64_t> ticks_{0}, record_dropped_{0}, stream_dropped_{0};
  std::atomic<bool> stop_{false}, thread_running_{false};
  std::thread thread_;
};

}  // namespace bioaware::runtime
