// `bioaware devices`: the qbrobotics devices over their serial protocol. `simulate` answers as a
// qbmove's or a qb SoftHand's firmware on a pty until SIGINT/SIGTERM; `probe` lists what answers
// on a port (id, kind, info text, measurements).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <set>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/devices/qb_device.hpp"
#include "bioaware/devices/qb_firmware_sim.hpp"
#include "bioaware/grasp/softhand.hpp"
#include "bioaware/runtime/qbmove_plant.hpp"
#include "bioaware/runtime/softhand_plant.hpp"
#include "args.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

int checkedId(int id) {
  if (id < 1 || id > 255) throw InputError("--id", "must be a device id 1..255, got " + showValue(id));
  return id;
}

void addSimulate(CLI::App& devices) {
  struct Opts {
    std::string kind, link, truth, model;
    int id = 1;
    double duration = 0.0;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = devices.add_subcommand(
      "simulate", "Answer as a qbmove's or a qb SoftHand's firmware on a pseudo-terminal (PATH symlinked to it) until Ctrl-C / SIGTERM, then remove PATH and print frames served and rejected");
  cmd->add_option("kind", o->kind, "qbmove | softhand")->required();
  cmd->add_option("--link", o->link, "Path of the symlink to the pty's slave, for a driver to open as its serial port (an existing symlink is replaced, another file refused)")->required();
  cmd->add_option("--id", o->id, "The device id it answers, 1..255 (frames for other ids are ignored)")->capture_default_str();
  cmd->add_option("--truth", o->truth,
                  "qbmove: CSV of the truth every 1 ms of simulated time, columns t_s (steady clock, s: the clock the "
                  "driver stamps its samples with), stiffness_Nm_per_rad (dSigma/dq), damping_Nms_per_rad, inertia_kgm2, "
                  "as `impedance simulate --truth` writes them");
  cmd->add_option("--model", o->model,
                  "The device's model file or name (qbmove: models/vsa/qbmove.yaml; softhand: models/hands/pisa_iit_softhand.yaml)");
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds, 0..1e8 (0: until Ctrl-C / SIGTERM)");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->callback([o] {
    const StopListener polling;
    if (o->kind != "qbmove" && o->kind != "softhand") throw InputError("kind", "must be qbmove | softhand, got " + showValue(o->kind));
    const int id = checkedId(o->id);
    if (!(o->duration >= 0.0 && o->duration <= 1e8))
      throw InputError("--duration-s", "must be in 0..1e8 s (0: until Ctrl-C), got " + showValue(o->duration));
    if (!o->truth.empty() && o->kind != "qbmove")
      throw InputError("--truth", "only for a qbmove (the SoftHand has no shaft impedance to be true to)");
    std::unique_ptr<devices::QbPlant> plant;
    runtime::QbmovePlant* qbmove = nullptr;
    if (o->kind == "qbmove") {
      auto p = std::make_unique<runtime::QbmovePlant>(
          runtime::loadQbmoveDeviceModel(modelFile(o->model.empty() ? "qbmove" : o->model, "--model")));
      qbmove = p.get();
      plant = std::move(p);
    } else {
      plant = std::make_unique<runtime::SoftHandPlant>(
          grasp::loadSoftHand(modelFile(o->model.empty() ? "pisa_iit_softhand" : o->model, "--model")));
    }
    devices::QbFirmwareSim sim(std::move(plant), id);
    asOption("--link", "link", [&] { sim.linkAs(o->link); });  // before any file is written
    std::unique_ptr<CsvWriter> truth;
    std::uint64_t truth_rows = 0;
    if (qbmove && !o->truth.empty()) {
      truth = asOption("--truth", o->truth, [&] {
        return std::make_unique<CsvWriter>(o->truth, std::vector<std::string>{"t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"}, 1000);
      });
      // Every 1 ms of simulated time (the plant's steps are shorter).
      const auto every = std::max<std::uint64_t>(1, std::llround(1e-3 / qbmove->step_s()));
      std::vector<double> row(4);
      sim.setStepHook([&, every, row, n = std::uint64_t(0)](double t_s) mutable {
        if (n++ % every != 0) return;
        row = {t_s, qbmove->stiffness_Nm_per_rad(), qbmove->damping_Nms_per_rad(), qbmove->inertia_kgm2()};
        truth->row(row);
        ++truth_rows;
      });
    }
    std::cerr << "devices: " << o->kind << " id " << id << " answering on " << sim.devicePath() << " (" << o->link
              << "), until Ctrl-C" << std::endl;
    sim.startThread();
    const auto t0 = std::chrono::steady_clock::now();
    const auto limit = std::chrono::duration<double>(o->duration > 0.0 ? o->duration : 1e9);
    while (!stopRequested() && std::chrono::steady_clock::now() - t0 < limit) sleepUnlessStopped(std::chrono::milliseconds(20));
    sim.stopThread();
    sim.unlink();
    if (truth) truth->flush();
    const devices::QbSimCounters c = sim.counters();
    Json out{{"device", o->kind},
             {"id", id},
             {"link", o->link},
             {"pty", sim.devicePath()},
             {"frames_served", c.served},
             {"frames_rejected", c.rejected()},
             {"rejected", {{"bad_checksum", c.bad_checksums}, {"other_id", c.other_ids}, {"unknown_or_bad_length", c.unknown}}},
             {"garbage_bytes", c.garbage_bytes},
             {"simulated_s", sim.simulated_s()},
             {"signal", stopSignal()},
             {"truth", truth ? Json(o->truth) : Json(nullptr)},
             {"truth_rows", truth_rows}};
    emit(out, o->json);
  });
}

void addProbe(CLI::App& devices) {
  struct Opts {
    std::string port;
    int id = 0, baud = 460800, timeout_ms = 10;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = devices.add_subcommand("probe", "List the qb devices that answer on a serial port: id, kind, info text, measurements");
  cmd->add_option("--port", o->port, "The serial port (e.g. /dev/ttyUSB0, or a `devices simulate` link)")->required();
  cmd->add_option("--id", o->id, "Ask this id only, 1..255 (default: ping every id 1..254, --timeout-ms each)");
  cmd->add_option("--baud", o->baud, "Baud rate: 9600 | 19200 | 38400 | 57600 | 115200 | 230400 | 460800 | 921600")->capture_default_str();
  cmd->add_option("--timeout-ms", o->timeout_ms, "Reply timeout per ping, 1..1000 ms")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the devices as one JSON object");
  cmd->callback([o] {
    static const std::set<int> rates = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
    if (!rates.count(o->baud)) throw InputError("--baud", "must be one of 9600 .. 921600 (standard rates), got " + showValue(o->baud));
    if (o->timeout_ms < 1 || o->timeout_ms > 1000) throw InputError("--timeout-ms", "must be in 1..1000, got " + showValue(o->timeout_ms));
    const bool one = o->id != 0;
    if (one) checkedId(o->id);
    devices::QbSerialConfig cfg;
    cfg.port = o->port;
    cfg.baud = o->baud;
    cfg.id = one ? o->id : 1;
    cfg.reply_timeout = std::chrono::milliseconds(o->timeout_ms);
    devices::QbDevice dev;
    if (dev.open(cfg) != devices::QbStatus::Ok) throw InputError("--port", "cannot open " + showValue(o->port) + ": " + dev.lastError());
    Json found = Json::array();
    const int lo = one ? o->id : 1, hi = one ? o->id : 254;
    for (int id = lo; id <= hi && !stopRequested(); ++id) {
      dev.setId(id);
      dev.setAttempts(one ? 3 : 1);
      const devices::QbStatus ping = dev.ping();
      if (ping == devices::QbStatus::Disconnected) throw InputError("--port", showValue(o->port) + " hung up (the device went away)");
      if (ping != devices::QbStatus::Ok) continue;
      dev.setAttempts(3);  // it answers: ask the rest patiently
      std::string info;
      dev.getInfo(info);
      Json dev_j{{"id", id}, {"kind", devices::qbKindFromInfo(info)}, {"info", info}};
      std::array<std::int16_t, 2> mA{};
      devices::QbPositions pos;
      if (dev.getCurrentsAndMeasurements(mA, pos) == devices::QbStatus::Ok) {
        Json ticks = Json::array(), rad = Json::array();
        for (int i = 0; i < pos.count; ++i) {
          ticks.push_back(pos.ticks[std::size_t(i)]);
          rad.push_back(dev.ticksToRad(pos.ticks[std::size_t(i)]));
        }
        dev_j["measurements_ticks"] = ticks;
        dev_j["measurements_rad"] = rad;
        dev_j["currents_mA"] = Json::array({mA[0], mA[1]});
      } else {
        dev_j["measurements_ticks"] = dev_j["measurements_rad"] = dev_j["currents_mA"] = nullptr;
      }
      std::uint8_t act = 0;
      dev_j["activation"] = dev.getActivation(act) == devices::QbStatus::Ok ? Json(act) : Json(nullptr);
      found.push_back(dev_j);
    }
    if (found.empty())
      throw InputError(one ? "--id" : "--port", one ? "no device answers id " + std::to_string(o->id) + " on " + showValue(o->port) +
                                                          " (3 pings of " + std::to_string(o->timeout_ms) + " ms)"
                                                    : "no qb device answers on " + showValue(o->port) + " (ids 1..254 pinged, " +
                                                          std::to_string(o->timeout_ms) + " ms each)");
    emit(Json{{"port", o->port}, {"ids_asked", hi - lo + 1}, {"devices", found}}, o->json);
  });
}

}  // namespace

void addDevices(CLI::App& app) {
  auto* devices = app.add_subcommand("devices", "The qbrobotics devices (qbmove VSA, qb SoftHand) over their serial protocol: simulate, probe");
  devices->require_subcommand(1);
  addSimulate(*devices);
  addProbe(*devices);
}

}  // namespace bioaware::cli
