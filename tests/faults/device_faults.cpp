// Net F/T, FYD-2 serial and qbrobotics serial links under injected faults.
#include "device_faults.hpp"

#include <chrono>
#include <memory>
#include <sstream>
#include <thread>

#include "bioaware/devices/fyd2_board.hpp"
#include "bioaware/devices/fyd2_board_sim.hpp"
#include "bioaware/devices/netft.hpp"
#include "bioaware/devices/netft_fake_server.hpp"
#include "bioaware/devices/qb_device.hpp"
#include "bioaware/devices/qb_firmware_sim.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/runtime/qbmove_plant.hpp"

namespace bioaware::faults {

using namespace devices;
using Clock = std::chrono::steady_clock;
using Vector6d = Eigen::Matrix<double, 6, 1>;

namespace {

Vector6d ramp(std::uint32_t k) {
  Vector6d w;
  w << 0.001 * k, -2.0, 5.5, 0.01, -0.02, 0.0001 * k;
  return w;
}

void note(LinkRun& run, const std::string& s) {
  if (run.statuses.empty() || run.statuses.back() != s) run.statuses.push_back(s);
}

/// One driver call, its duration kept as the run's longest and its status noted.
template <class Call>
auto timedCall(LinkRun& run, Call& fn) {
  const auto t0 = Clock::now();
  const auto st = fn();
  run.longest_call_s = std::max(run.longest_call_s, std::chrono::duration<double>(Clock::now() - t0).count());
  note(run, toString(st));
  return st;
}

const char* name(ReadStatus s) {
  switch (s) {
    case ReadStatus::Ok: return "ok";
    case ReadStatus::Timeout: return "timeout";
    case ReadStatus::SocketError: return "socket_error";
  }
  return "unknown";
}

}  // namespace

LinkRun runNetFtUnderFault(FaultKind kind) {
  FakeNetFtFaults f;
  switch (kind) {
    case FaultKind::Drop: f.drop_every = 3; break;
    case FaultKind::Freeze: f.duplicate_at = 10; break;
    case FaultKind::Spike: f.garbage_every = 5; break;
    case FaultKind::NaN: f.malformed_at = 10; break;
    case FaultKind::Delay: f.stall_at = 20, f.stall_s = 0.3; break;
    case FaultKind::Disconnect: break;  // below: the server goes away
    case FaultKind::ClockJump: f.sequence_jump_at = 20, f.sequence_jump = -5000; break;
  }
  auto server = std::make_unique<FakeNetFtServer>(ramp, 1e6, 1e6, f, 4, 0.0005, 20.0);
  const std::uint16_t port = server->port();
  NetFtConfig c;
  c.host = "127.0.0.1";
  c.port = port;
  c.timeout_s = 0.1;
  NetFtClient client(c);
  LinkRun run;
  run.call_bound_s = c.timeout_s;
  const auto read = [&](NetFtSample& s) {
    const auto t0 = Clock::now();
    const ReadStatus st = client.read(s);
    run.longest_call_s = std::max(run.longest_call_s, std::chrono::duration<double>(Clock::now() - t0).count());
    note(run, name(st));
    if (st == ReadStatus::Ok && !((s.wrench - ramp(s.ft_sequence)).cwiseAbs().maxCoeff() <= 1e-6)) run.data_correct = false;
    return st;
  };
  client.startStreaming();
  NetFtSample s;
  int ok = 0, ok_after = 0, calls = 0;
  // 200 good records, or the fault's own course; at most 400 calls (each bounded by the timeout).
  if (kind == FaultKind::Disconnect) {
    while (ok < 20 && calls++ < 400) ok += read(s) == ReadStatus::Ok;
    server.reset();  // the device goes away mid-stream
    for (int k = 0; k < 3; ++k) read(s);
    server = std::make_unique<FakeNetFtServer>(ramp, 1e6, 1e6, FakeNetFtFaults{}, 4, 0.0005, 20.0, port);
    client.startStreaming();  // reconnect: ask again
    while (ok_after < 50 && calls++ < 400) ok_after += read(s) == ReadStatus::Ok;
  } else {
    std::uint32_t last_seq = 0;
    while (ok_after < 200 && calls++ < 400) {
      if (read(s) != ReadStatus::Ok) continue;
      if (ok > 0 && s.rdt_sequence < last_seq && kind != FaultKind::ClockJump) run.data_correct = false;
      last_seq = s.rdt_sequence;
      ++ok;
      if (ok > 40) ++ok_after;
    }
  }
  client.stopStreaming();
  run.recovered = kind == FaultKind::Disconnect ? ok_after >= 50 : ok_after >= 200;
  const auto& st = client.stats();
  std::ostringstream d;
  d << "records " << st.records << ", lost " << st.lost << ", reordered " << st.reordered << ", malformed "
    << st.malformed << ", implausible " << st.implausible << ", resyncs " << st.resyncs << ", timeouts " << st.timeouts;
  run.counters = d.str();
  return run;
}

LinkRun runSerialUnderFault(FaultKind kind) {
  LinkRun run;
  auto sim = std::make_unique<SimulatedFyd2Board>();
  SerialFyd2Board board;
  Fyd2SerialConfig config;
  config.device = sim->devicePath();
  config.reply_timeout = std::chrono::milliseconds(300);  // generous: the machine may be loaded
  run.call_bound_s = 0.3;
  if (board.open(config) != BoardStatus::Ok) {
    note(run, "open_failed: " + board.lastError());
    return run;
  }
  sim->setLoad_g(120.0);
  const auto call = [&](auto&& fn) { return timedCall(run, fn); };
  LoadCellReading load;
  const auto readLoad = [&] { return call([&] { return board.readLoadCell(load); }); };
  const auto command = [&] { return call([&] { return board.setMotorPositions({0.5, -0.5}); }); };
  for (int k = 0; k < 3; ++k) readLoad(), command();
  switch (kind) {
    case FaultKind::Drop: sim->setFaults({.silent = true, .faulty_replies = 3}); break;
    case FaultKind::Freeze: sim->setFaults({.stale_reply_first = true, .faulty_replies = 3}); break;
    case FaultKind::Spike: sim->setFaults({.garbage_before = 40, .faulty_replies = 3}); break;
    case FaultKind::NaN: sim->setFaults({.corrupt_checksum = true, .faulty_replies = 2}); break;
    case FaultKind::Delay: sim->setFaults({.reply_delay_ms = 600, .faulty_replies = 1}); break;
    case FaultKind::Disconnect: sim->disconnect(); break;
    case FaultKind::ClockJump: note(run, "not_applicable"); return run;
  }
  for (int k = 0; k < 4; ++k) readLoad();
  if (kind == FaultKind::Delay) std::this_thread::sleep_for(std::chrono::milliseconds(400));
  if (kind == FaultKind::Disconnect) {
    // Reconnect: the adapter is back (a new pty here); close and open again.
    board.close();
    sim = std::make_unique<SimulatedFyd2Board>();
    sim->setLoad_g(120.0);
    config.device = sim->devicePath();
    note(run, board.open(config) == BoardStatus::Ok ? "reopened" : "reopen_failed");
  }
  int ok = 0;
  for (int k = 0; k < 5; ++k) ok += (readLoad() == BoardStatus::Ok && std::abs(load.load_g - 120.0) < 1.0) + (command() == BoardStatus::Ok);
  run.recovered = ok == 10;
  const auto& c = board.counters();
  std::ostringstream d;
  d << "transactions " << c.transactions << ", ok " << c.ok << ", timeouts " << c.timeouts << ", bad checksums "
    << c.bad_checksums << ", stale frames " << c.stale_frames << ", drained bytes " << c.drained_bytes;
  run.counters = d.str();
  return run;
}

LinkRun runQbUnderFault(FaultKind kind) {
  LinkRun run;
  const runtime::QbmoveDeviceModel model = runtime::loadQbmoveDeviceModel(findModel("qbmove").string());
  auto sim = std::make_unique<QbFirmwareSim>(std::make_unique<runtime::QbmovePlant>(model), 1);
  sim->startThread();
  QbDevice dev;
  QbSerialConfig config;
  config.port = sim->devicePath();
  config.reply_timeout = std::chrono::milliseconds(300);  // generous: the machine may be loaded
  config.attempts = 1;  // every fault reaches the caller: the statuses show it
  run.call_bound_s = 0.3;
  if (dev.open(config) != QbStatus::Ok) {
    note(run, "open_failed: " + dev.lastError());
    return run;
  }
  std::array<std::int16_t, 2> mA{};
  QbPositions pos;
  const auto call = [&](auto&& fn) { return timedCall(run, fn); };
  const auto read = [&] { return call([&] { return dev.getCurrentsAndMeasurements(mA, pos); }); };
  const auto command = [&] {
    return call([&] {
      const QbStatus s = dev.setInputs(1000, -1000);
      std::array<std::int16_t, 2> in{};
      return s != QbStatus::Ok ? s : dev.getInputs(in) == QbStatus::Ok && in[0] == 1000 ? QbStatus::Ok : QbStatus::ProtocolError;
    });
  };
  call([&] { return dev.activate(true); });
  for (int k = 0; k < 3; ++k) read(), command();
  switch (kind) {
    case FaultKind::Drop: sim->setFaults({.drop_requests = true, .count = 2}); break;
    case FaultKind::Spike: sim->setFaults({.garbage_before = 40, .count = 3}); break;
    case FaultKind::NaN: sim->setFaults({.corrupt_replies = true, .count = 2}); break;
    case FaultKind::Delay: sim->setFaults({.silent = true, .count = 3}); break;
    case FaultKind::Disconnect: sim->hangup(); break;
    case FaultKind::Freeze:
    case FaultKind::ClockJump: note(run, "not_applicable"); return run;
  }
  for (int k = 0; k < 4; ++k) read();
  if (kind == FaultKind::Disconnect) {
    // Reconnect: the adapter is back (a new pty here); close and open again.
    dev.close();
    sim = std::make_unique<QbFirmwareSim>(std::make_unique<runtime::QbmovePlant>(model), 1);
    sim->startThread();
    config.port = sim->devicePath();
    note(run, dev.open(config) == QbStatus::Ok ? "reopened" : "reopen_failed");
    call([&] { return dev.activate(true); });
  }
  int ok = 0;
  for (int k = 0; k < 5; ++k) ok += (read() == QbStatus::Ok && pos.count == 3) + (command() == QbStatus::Ok);
  run.recovered = ok == 10;
  const auto& c = dev.counters();
  const auto sc = sim->counters();
  std::ostringstream d;
  d << "transactions " << c.transactions << ", ok " << c.ok << ", timeouts " << c.timeouts << ", bad checksums "
    << c.bad_checksums << ", garbage bytes " << c.parser.garbage_bytes << "; device: served " << sc.served << ", faulted "
    << sc.faulted;
  run.counters = d.str();
  return run;
}

std::vector<FaultOutcome> deviceFaultMatrix() {
  std::vector<FaultOutcome> rows;
  for (int link = 0; link < 3; ++link) {
    for (FaultKind kind : allFaultKinds()) {
      if (link >= 1 && kind == FaultKind::ClockJump) continue;  // no time stamps on the serial links
      if (link == 2 && kind == FaultKind::Freeze) continue;      // nor replies to other commands on the qb link
      const LinkRun r = link == 0 ? runNetFtUnderFault(kind) : link == 1 ? runSerialUnderFault(kind) : runQbUnderFault(kind);
      FaultOutcome o;
      o.component = link == 0 ? "Net F/T client" : link == 1 ? "FYD-2 serial driver" : "qb serial driver";
      o.fault = kind;
      std::string seq;
      for (const auto& s : r.statuses) seq += (seq.empty() ? "" : " > ") + s;
      o.status = seq;
      // A call may overrun its timeout by scheduling only: allow 1 s before calling it a hang.
      o.survived = r.recovered && r.data_correct && r.longest_call_s <= r.call_bound_s * 2 + 1.0;
      std::ostringstream d;
      d.precision(3);
      d << seq << "; longest call " << r.longest_call_s * 1e3 << " ms; " << r.counters;
      o.detail = d.str();
      rows.push_back(o);
    }
  }
  return rows;
}

}  // namespace bioaware::faults
