// A session from its configuration: models, devices opened in order, the threads, the recorder.
#include "bioaware/runtime/session.hpp"

#include <cmath>
#include <numbers>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd_device.hpp"
#include "bioaware/runtime/qbmove_vsa.hpp"
#include "bioaware/runtime/session_json.hpp"
#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::runtime {

namespace {

std::string sessionModel(const std::string& name_or_path, const std::string& field) { return findModel(name_or_path, field).string(); }

/// The encoder angles of theta = 0, rad, from the configuration's counts (multi-turn).
std::array<double, 2> motorZero(const SessionConfig& c) {
  constexpr double turn = 2.0 * std::numbers::pi / devices::kEncoderCounts;
  return {c.motor_zero_counts[0] * turn, c.motor_zero_counts[1] * turn};
}

/// Opens the FYD-2 board of `c.serial` and checks that it answers (InputError naming
/// serial.port otherwise), then brings the fabric to stretch_min (the loop's idle command).
void openBoard(devices::SerialFyd2Board& board, const SessionConfig& c, const softness::Fyd2Model& m) {
  const std::string where = showValue(c.serial.device);
  if (board.open(c.serial) != devices::BoardStatus::Ok)
    throw InputError("serial.port", "cannot open " + where + ": " + board.lastError());
  std::uint8_t protocol = 0, firmware = 0;
  const devices::BoardStatus s = board.ping(protocol, firmware);
  if (s != devices::BoardStatus::Ok)
    throw InputError("serial.port", "no FYD-2 board answers on " + where + " (" + devices::toString(s) + ")");
  const auto zero = motorZero(c);
  board.setMotorPositions({zero[0] + m.stretch_min_rad, zero[1] - m.stretch_min_rad});
}

}  // namespace

Session::Session(const SessionConfig& config, TransportOptions options)
    : config_(config), options_(std::move(options)),
      fyd_(softness::loadFydModel(sessionModel(config.fyd_model, "fyd_model"))) {
  const SessionConfig& c = config_;
  const softness::Fyd2Model fyd2 = softness::loadFyd2Model(sessionModel(c.fyd2_model, "fyd2_model"));
  LoopOptions lo;
  lo.controller = c.improved ? Fyd2ControllerFamily::Improved : Fyd2ControllerFamily::Thesis;
  lo.render_frames = c.render_frames;
  lo.seed = c.seed;
  lo.realtime = c.realtime;
  // Every device is opened before anything runs or is recorded: one that cannot be opened
  // leaves no empty session behind.
  std::unique_ptr<Device> device;
  if (c.device == "fyd-sim") {
    device = std::make_unique<FydDevice>(fyd_, c.seed);
    lo.rate_hz = fyd_.rate_hz;
  } else if (c.device == "fyd2-board") {
    openBoard(board_, c, fyd2);
    device = boardFyd2Device(fyd2, board_, lo.controller, c.rate_hz, motorZero(c),
                             c.serial.device + " @ " + std::to_string(c.serial.baud) + " Bd");
    lo.rate_hz = c.rate_hz;
  } else if (c.device != "fyd2-sim") {
    throw InputError("device", "must be fyd2-sim | fyd-sim | fyd2-board, got " + showValue(c.device));
  }
  loop_ = device ? std::make_unique<DeviceLoop>(fyd2, std::move(device), lo) : std::make_unique<DeviceLoop>(fyd2, lo);
  if (c.ft_sensor == "sim") {
    ft_ = std::make_unique<SimulatedFtSource>(options_.ft_rate_hz, c.seed, 2.0, options_.ft_release_s);
  } else if (c.ft_sensor == "netft") {
    ft_ = std::make_unique<NetFtSource>(c.netft);
  } else if (c.ft_sensor != "none") {
    if (options_.ft_factory) ft_ = options_.ft_factory(c);
    if (!ft_) throw InputError("ft_sensor", c.ft_sensor + ": this bioaware was built without the network module");
  }
  if (ft_) ft_stream_ = std::make_unique<FtStream>(*ft_, options_.ft_ring);
  if (c.vsa == "sim") {
    vsa_ = std::make_unique<VsaReplay>(sessionModel(c.vsaModel(), "vsa_model"));
  } else if (c.vsa == "qbmove") {
    vsa_ = std::make_unique<QbmoveVsa>(loadQbmoveDeviceModel(sessionModel(c.vsaModel(), "vsa_model")), c.qbmove, c.qbmove_excite);
  }
  if (c.hand == "softhand") hand_ = std::make_unique<SoftHandSource>(c.softhand);
}

Session::~Session() { stop(); }

void Session::record(const std::string& dir, const std::string& stamp, double max_bytes) {
  if (!(max_bytes == 0.0 || (std::isfinite(max_bytes) && max_bytes >= 65536.0)))
    throw InputError("max_bytes", "must be 0 (no cap) or at least 65536 bytes, got " + showValue(max_bytes));
  recorder_ = std::make_unique<Recorder>(*loop_, dir, stamp, 60000, max_bytes);
}

void Session::start() {
  if (started_) return;
  started_ = true;
  if (recorder_) recorder_->start();
  loop_->startThread();
  if (vsa_) vsa_->startThread();
  if (ft_stream_) ft_stream_->startThread();
  if (hand_) hand_->startThread();
}

void Session::stop() {
  if (stopped_) return;
  stopped_ = true;
  if (hand_) hand_->stopThread();
  if (ft_stream_) ft_stream_->stopThread();
  if (vsa_) vsa_->stopThread();
  loop_->stopThread();               // no tick after this
  if (recorder_) recorder_->finish();  // every sample the loop produced, CSV closed, .mat written
}

Json Session::devicesJson() const {
  Json d = Json::array({deviceJson(*loop_)});
  if (vsa_) d.push_back(vsaJson(vsa_->info()));
  if (ft_) d.push_back(ftSourceJson(ft_->info()));
  if (hand_) d.push_back(handJson(hand_->info()));
  return d;
}

Json Session::recordingJson() const {
  if (!recorder_)
    return Json{{"csv", nullptr}, {"mat", nullptr}, {"recorded_samples", 0}, {"record_capped", false}, {"record_max_mb", nullptr}};
  return Json{{"csv", recorder_->csvPath()},
              {"mat", recorder_->matPath()},
              {"recorded_samples", recorder_->samples()},
              {"record_capped", recorder_->capped()},
              {"record_max_mb", recorder_->maxBytes() > 0.0 ? Json(recorder_->maxBytes() / 1e6) : Json(nullptr)}};
}

}  // namespace bioaware::runtime
