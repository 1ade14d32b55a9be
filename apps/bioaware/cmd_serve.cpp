// `bioaware serve`: the live dashboard (thesis ch. 4.1.4's FYD GUI in the browser) on the
// device of --config (simulated FYD-2, simulated FYD, FYD-2 board): device loop on its own
// thread, recorder, Beast HTTP/WebSocket, the VSA and F/T sensor pages beside it.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/core/yaml.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd_device.hpp"
#include "bioaware/runtime/recorder.hpp"
#include "bioaware/runtime/vsa_replay.hpp"
#include "bioaware/server/http_server.hpp"
#include "bioaware/server/netft_contact.hpp"
#include "bioaware/server/protocol.hpp"
#include "bioaware/softness/fyd.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "serve_config.hpp"
#ifdef BIOAWARE_HAVE_NETWORK
#include "bioaware/network/dds_contact.hpp"
#endif

namespace bioaware::cli {
namespace {

/// share/bioaware/web: installed, or the build tree's link to its front end build.
std::string defaultWebRoot() {
  return std::filesystem::path(findShareFile("web/index.html", "--web-root")).parent_path().string();
}

/// A --web-root that is no built front end is refused at start, not met as a 404 page.
std::string checkedWebRoot(const std::string& root) {
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) throw InputError("--web-root", "no such directory " + showValue(root));
  if (!std::filesystem::is_regular_file(std::filesystem::path(root) / "index.html", ec))
    throw InputError("--web-root", showValue(root) + " holds no index.html: give the built front end (build/web, from scripts/build-web)");
  return root;
}

std::string stamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::gmtime(&now));
  return buf;
}

/// The encoder angles of theta = 0, rad, from the configuration's counts (multi-turn).
std::array<double, 2> motorZero(const ServeConfig& c) {
  constexpr double turn = 2.0 * 3.14159265358979323846 / devices::kEncoderCounts;
  return {c.motor_zero_counts[0] * turn, c.motor_zero_counts[1] * turn};
}

/// Opens the FYD-2 board of `c.serial` and checks that it answers (InputError naming
/// serial.port otherwise), then brings the fabric to stretch_min (the loop's idle command).
void openBoard(devices::SerialFyd2Board& board, const ServeConfig& c, const softness::Fyd2Model& m) {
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

void addServe(CLI::App& app) {
  struct Opts {
    std::string config, bind = "127.0.0.1:8080", token, web_root, record = "out/sessions";
    double duration = 0.0;
    int max_clients = 8;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("serve", "Live dashboard (HTTP + WebSocket) on the simulated FYD-2 (default), the simulated FYD, or the FYD-2 board over serial");
  cmd->add_option("--config", o->config,
                  "YAML: device (fyd2-sim | fyd-sim | fyd2-board), serial {port, baud, reply_timeout_ms, attempts, "
                  "motor_zero_counts}, rate_hz (board), ft_sensor (sim | netft | dds | none), netft {host, counts_per_force, "
                  "counts_per_torque, timeout_ms, min_force_N, bias, sphere_radius_mm, sphere_centre_mm}, topic and domain "
                  "(ft_sensor dds), vsa (sim | none), "
                  "fyd2_model, fyd_model, vsa_model, controller (improved | thesis), render_frames, seed, max_clients");
  cmd->add_option("--bind", o->bind, "host:port; beyond loopback --token is required")->capture_default_str();
  cmd->add_option("--token", o->token, "Shared secret every control message must carry");
  cmd->add_option("--web-root", o->web_root, "The built front end (default: share/bioaware/web, installed or in the build tree)");
  cmd->add_option("--record", o->record, "Directory of the session recordings (CSV + .mat)")->capture_default_str();
  cmd->add_option("--max-clients", o->max_clients, "WebSocket clients at once")->capture_default_str();
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds (0: until Ctrl-C)");
  cmd->add_flag("--json", o->json, "Print the closing summary as one JSON object");
  cmd->callback([o] {
    const StopListener polling;  // SIGINT/SIGTERM: the loop halts, the server closes, the recording is finished
    ServeConfig c;
    c.fyd2_model = "fyd2";
    c.fyd_model = "fyd";
    c.vsa_model = "awas";
    if (!o->config.empty()) loadServeConfig(o->config, c);
    runtime::LoopOptions lo;
    lo.controller = c.improved ? runtime::Fyd2ControllerFamily::Improved : runtime::Fyd2ControllerFamily::Thesis;
    lo.render_frames = c.render_frames;
    lo.seed = c.seed;
    lo.realtime = c.realtime;
    const int max_clients = c.max_clients >= 0 ? c.max_clients : o->max_clients;
    if (max_clients < 1 || max_clients > 256) throw InputError("--max-clients", "must be in 1..256, got " + showValue(max_clients));
    if (!(o->duration >= 0.0 && o->duration <= 1e8))
      throw InputError("--duration-s", "must be in 0..1e8 s (0: until Ctrl-C), got " + showValue(o->duration));
    server::ServerOptions so;
    asOption("--bind", "bind", [&] { server::parseBind(o->bind, so.address, so.port); });
    if (!server::isLoopbackAddress(so.address) && o->token.empty())
      throw InputError("--token", "required when --bind is not a loopback address (got " + showValue(o->bind) + ")");
    if (!o->token.empty() && o->token.size() < 8) throw InputError("--token", "must have at least 8 characters");
    so.token = o->token;
    so.max_clients = std::size_t(max_clients);
    so.psy_dir = o->record;
    so.web_root = o->web_root.empty() ? defaultWebRoot() : checkedWebRoot(o->web_root);

    const auto fyd2 = softness::loadFyd2Model(modelFile(c.fyd2_model, "fyd2_model"));
    const auto fyd = softness::loadFydModel(modelFile(c.fyd_model, "fyd_model"));
    // Every device is opened before anything is recorded: a device that cannot be opened
    // leaves no empty session behind.
    devices::SerialFyd2Board board;
    std::unique_ptr<runtime::Device> device;
    if (c.device == "fyd-sim") {
      device = std::make_unique<runtime::FydDevice>(fyd, c.seed);
      lo.rate_hz = fyd.rate_hz;
    } else if (c.device == "fyd2-board") {
      openBoard(board, c, fyd2);
      device = runtime::boardFyd2Device(fyd2, board, lo.controller, c.rate_hz, motorZero(c),
                                        c.serial.device + " @ " + std::to_string(c.serial.baud) + " Bd");
      lo.rate_hz = c.rate_hz;
    }
    std::unique_ptr<server::NetFtContact> netft;
    if (c.ft_sensor == "netft") netft = std::make_unique<server::NetFtContact>(c.netft);
#ifdef BIOAWARE_HAVE_NETWORK
    std::unique_ptr<network::DdsContact> dds;
    if (c.ft_sensor == "dds") {
      network::DdsContactOptions d;
      d.topic = c.dds_topic;
      d.domain = c.dds_domain;
      dds = std::make_unique<network::DdsContact>(d);
    }
#else
    if (c.ft_sensor == "dds") throw InputError("ft_sensor", "dds: this bioaware was built without the network module");
#endif
    std::unique_ptr<runtime::VsaReplay> vsa;
    if (c.vsa == "sim") vsa = std::make_unique<runtime::VsaReplay>(modelFile(c.vsa_model, "vsa_model"));
    auto loopp = device ? std::make_unique<runtime::DeviceLoop>(fyd2, std::move(device), lo)
                        : std::make_unique<runtime::DeviceLoop>(fyd2, lo);
    runtime::DeviceLoop& loop = *loopp;
    runtime::Recorder recorder = asOption("--record", "dir", [&] { return runtime::Recorder(loop, o->record, stamp()); });
    server::Server srv = asOption("--bind", "bind", [&] {
      return server::Server(loop, fyd, so, [&recorder] {
        return Json{{"csv", recorder.csvPath()}, {"mat", recorder.matPath()}, {"samples", recorder.samples()}};
      });
    });
    srv.setImpedance(vsa.get());
    if (c.ft_sensor == "none") srv.setContact(nullptr);
    if (netft) srv.setContact(netft.get());
#ifdef BIOAWARE_HAVE_NETWORK
    if (dds) srv.setContact(dds.get());
#endif
    recorder.start();
    loop.startThread();
    if (vsa) vsa->startThread();
    if (netft) netft->startThread();
#ifdef BIOAWARE_HAVE_NETWORK
    if (dds) dds->startThread();
#endif
    std::cerr << "serve: dashboard on http://" << (so.address.find(':') != std::string::npos ? "[" + so.address + "]" : so.address)
              << ":" << srv.port() << "/  (recording to " << recorder.csvPath() << ")" << std::endl;
    std::thread timer;
    if (o->duration > 0.0)
      timer = std::thread([&srv, d = o->duration] {
        // Wakes within 5 ms of a signal, so the join below never waits out --duration-s.
        sleepUnlessStopped(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(d)));
        srv.stop();
      });
    // The server reports the signal it saw; when the duration timer, woken by the same
    // signal, stopped it first, the stop flag still knows which signal it was.
    const int served = srv.run();
    const int sig = served ? served : stopSignal();
    if (timer.joinable()) timer.join();
    if (netft) netft->stopThread();
#ifdef BIOAWARE_HAVE_NETWORK
    if (dds) dds->stopThread();
#endif
    if (vsa) vsa->stopThread();
    loop.stopThread();   // no tick after this
    recorder.finish();   // every sample the loop produced, CSV closed, .mat written
    Json out{{"port", srv.port()}, {"device", server::deviceJson(loop)}, {"signal", sig}, {"ticks", loop.ticks()}, {"recorded_samples", recorder.samples()},
             {"record_dropped", loop.recordDropped()}, {"loop_rate_Hz", loop.rate_hz()},
             {"worst_period_ms", loop.worstPeriod_s() * 1e3}, {"csv", recorder.csvPath()}, {"mat", recorder.matPath()}};
    // The loop's timing: rate, period percentiles, missed deadlines, and what it got of
    // SCHED_FIFO / mlockall (docs/performance.md).
    out["loop"] = loop.periodStats().toJson();
    out["loop"]["realtime"] = loop.realtimeReport().toJson();
    emit(out, o->json);
  });
}

}  // namespace bioaware::cli
