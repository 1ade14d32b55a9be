// The FYD-2 as a dashboard Device (thesis ch. 5): its stiffness / F(A) controllers behind the
// safety supervisor, on either plant — the simulator, or the real motor board over serial.
#pragma once

#include <memory>
#include <optional>

#include "bioaware/devices/fyd2_board.hpp"
#include "bioaware/server/device.hpp"
#include "bioaware/softness/fyd2_control.hpp"
#include "bioaware/softness/fyd2_device.hpp"

namespace bioaware::server {

DeviceLimits deviceLimits(const softness::Fyd2Model& m);

/// What the FYD-2's controllers drive: a stretch command in, the sensors' reading out.
/// Never allocates, never throws, returns within the link's timeouts.
class Fyd2Plant {
 public:
  virtual ~Fyd2Plant() = default;
  virtual double dt() const = 0;
  virtual void setFingerDepth(double /*depth_m*/) {}
  /// theta_s: motor 1 at +theta_s, motor 2 at -theta_s (ch. 5.1).
  virtual void commandStretch(double theta_s) = 0;
  /// One tick: the readings after the command.
  virtual const softness::Fyd2Reading& tick() = 0;
  /// The simulator's truth; false for a real device (the fields are then NaN).
  virtual bool truth(softness::Fyd2Truth& out) const = 0;
  /// A link failure (0: none): latched, devices::BoardStatus as int.
  virtual int linkFault() const { return 0; }
  virtual void resetLinkFault() {}
};

/// softness::Fyd2Simulator as a plant.
class SimulatedFyd2Plant final : public Fyd2Plant {
 public:
  SimulatedFyd2Plant(const softness::Fyd2Model& m, std::uint64_t seed, bool render_frames) : sim_(m, seed, render_frames) {}
  double dt() const override { return sim_.dt(); }
  void setFingerDepth(double d) override { sim_.setFingerDepth(d); }
  void commandStretch(double th) override { sim_.commandStretch(th); }
  const softness::Fyd2Reading& tick() override { return sim_.tick(); }
  bool truth(softness::Fyd2Truth& out) const override { out = sim_.truth(); return true; }
  softness::Fyd2Simulator& simulator() { return sim_; }

 private:
  softness::Fyd2Simulator sim_;
};

/// The real motor board (devices::Fyd2Board, e.g. SerialFyd2Board) as a plant at `rate_hz`:
/// each tick one SET_POSITIONS (motor 1 at zero_1 + theta_s, motor 2 at zero_2 - theta_s), one
/// READ_ENCODERS, one READ_LOAD_CELL. The first failed transaction latches a link fault: the
/// motors are sent STOP once and the board is left alone until resetLinkFault(). No camera:
/// no frames, area 0.
class BoardFyd2Plant final : public Fyd2Plant {
 public:
  BoardFyd2Plant(devices::Fyd2Board& board, double rate_hz, std::array<double, 2> zero_rad = {0.0, 0.0});
  double dt() const override { return dt_; }
  void commandStretch(double th) override;
  const softness::Fyd2Reading& tick() override;
  bool truth(softness::Fyd2Truth& out) const override;
  int linkFault() const override { return int(fault_); }
  void resetLinkFault() override { fault_ = devices::BoardStatus::Ok; }
  /// The two motor angles relative to their zeros from the last encoder reading, rad.
  const std::array<double, 2>& motorAngles() const { return angle_; }

 private:
  void fail(devices::BoardStatus s);
  devices::Fyd2Board& board_;
  double dt_;
  std::array<double, 2> zero_;
  std::array<double, 2> angle_{};
  softness::Fyd2Reading reading_;
  devices::BoardStatus fault_ = devices::BoardStatus::Ok;
  long ticks_ = 0;
};

/// Safety codes of the FYD-2 device: softness::SafetyStatus (0..5), and kLinkFault + the
/// board's status for a link failure.
inline constexpr int kLinkFault = 100;

class Fyd2Device final : public Device {
 public:
  /// `plant` must use `model` (the device keeps its own copy for the controllers).
  Fyd2Device(const softness::Fyd2Model& model, std::unique_ptr<Fyd2Plant> plant, bool improved, DeviceInfo info);
  const DeviceInfo& info() const override { return info_; }
  const DeviceLimits& limits() const override { return limits_; }
  double dt() const override { return plant_->dt(); }
  double initialReference() const override { return model_.sigma_ref; }
  const char* refuseMode(ControlMode mode) const override;
  void configure(ControlMode mode, double reference) override;
  void restart() override { configure(mode_, mode_ == ControlMode::manual ? manual_ : reference_); }
  void tick(bool running, double finger_depth, DeviceReading& out) override;
  int safety() const override;
  void resetSafety() override;
  const char* safetyName(int code) const override;
  Fyd2Plant& plant() { return *plant_; }

 private:
  double controllerStep(const softness::Fyd2Reading& r);
  softness::Fyd2Model model_;
  std::unique_ptr<Fyd2Plant> plant_;
  bool improved_;
  DeviceInfo info_;
  DeviceLimits limits_;
  softness::SafetySupervisor safety_;
  std::optional<softness::ImprovedStiffnessController> improved_stiffness_;
  std::optional<softness::ImprovedFaController> improved_fa_;
  std::optional<softness::ThesisStiffnessController> thesis_stiffness_;
  std::optional<softness::ThesisFaController> thesis_fa_;
  softness::Fyd2Reading reading_;
  ControlMode mode_ = ControlMode::stiffness;
  double reference_ = 0.0, manual_ = 0.0, request_ = 0.0, cmd_ = 0.0;
  int ctl_every_ = 1;
  std::uint64_t tick_ = 0;
};

}  // namespace bioaware::server
