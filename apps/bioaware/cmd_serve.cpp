// `bioaware serve`: the live dashboard (thesis ch. 4.1.4's FYD GUI in the browser) over the
// session of --config (runtime::Session: the device and its loop, the F/T sensor, the VSA, the
// hand, the recorder), served by Beast HTTP/WebSocket; the port is bound before anything is recorded.
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/session.hpp"
#include "bioaware/runtime/session_json.hpp"
#include "bioaware/server/http_server.hpp"
#include "args.hpp"
#include "commands.hpp"
#ifdef BIOAWARE_HAVE_NETWORK
#include "bioaware/network/dds_ft_source.hpp"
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

}  // namespace

void addServe(CLI::App& app) {
  struct Opts {
    std::string config, bind = "127.0.0.1:8080", token, web_root, record = "out/sessions";
    double duration = 0.0, record_max_mb = 0.0;
    int max_clients = 8;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("serve", "Live dashboard (HTTP + WebSocket) on the simulated FYD-2 (default), the simulated FYD, or the FYD-2 board over serial, with the F/T sensor, the VSA (simulated or a qbmove) and a qb SoftHand of --config");
  cmd->add_option("--config", o->config,
                  "YAML: device (fyd2-sim | fyd-sim | fyd2-board), serial {port, baud, reply_timeout_ms, attempts, "
                  "motor_zero_counts [2 counts]}, rate_hz (board), ft_sensor (sim | netft | dds | none), netft {host, "
                  "counts_per_force, counts_per_torque, timeout_ms, min_force_N, bias, sphere_radius_mm, sphere_centre_mm "
                  "[x, y, z]}, topic and domain (ft_sensor dds), vsa (sim | qbmove | none), qbmove {port, baud, id, "
                  "reply_timeout_ms, attempts, excite}, hand (none | softhand), softhand {port, baud, id, reply_timeout_ms, "
                  "attempts}, hand_model, fyd2_model, fyd_model, vsa_model, controller (improved | thesis), render_frames, "
                  "seed, max_clients, realtime {enabled, fifo_priority, lock_memory, spin_us} (docs/dashboard.md)");
  cmd->add_option("--bind", o->bind, "host:port to listen on (port 0: any free one); beyond loopback --token is required")->capture_default_str();
  cmd->add_option("--token", o->token, "Shared secret every control message must carry (at least 8 characters)");
  cmd->add_option("--web-root", o->web_root, "The built front end (default: share/bioaware/web, installed or in the build tree)");
  cmd->add_option("--record", o->record,
                  "Directory of the session recordings (session-<stamp>.csv and .mat, every tick, ~20 MB a minute at 1 kHz), "
                  "or none: no recording (and no Psychophysics page answers)")
      ->capture_default_str();
  cmd->add_option("--record-max-mb", o->record_max_mb,
                  "Cap of the recording, MB (1e6 bytes; at least 0.0655, i.e. 64 KiB): once its CSV and .mat reach it, later "
                  "ticks are not recorded and the summary says record_capped (0: no cap)")
      ->capture_default_str();
  cmd->add_option("--max-clients", o->max_clients, "WebSocket clients at once, 1..256")->capture_default_str();
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds, 0..1e8 (0: until Ctrl-C)");
  cmd->add_flag("--json", o->json, "Print the closing summary as one JSON object");
  cmd->callback([o] {
    const StopListener polling;  // SIGINT/SIGTERM: the loop halts, the server closes, the recording is finished
    runtime::SessionConfig c;
    if (!o->config.empty()) runtime::loadSessionConfig(o->config, c);
    const int max_clients = c.max_clients >= 0 ? c.max_clients : o->max_clients;
    if (max_clients < 1 || max_clients > 256) throw InputError("--max-clients", "must be in 1..256, got " + showValue(max_clients));
    if (!(o->duration >= 0.0 && o->duration <= 1e8))
      throw InputError("--duration-s", "must be in 0..1e8 s (0: until Ctrl-C), got " + showValue(o->duration));
    const bool recording = o->record != "none";
    if (o->record.empty()) throw InputError("--record", "must be a directory or none, got ''");
    if (!(o->record_max_mb == 0.0 || (o->record_max_mb >= 0.065536 && o->record_max_mb <= 1e6)))
      throw InputError("--record-max-mb", "must be 0 (no cap) or in 0.065536..1e6 MB, got " + showValue(o->record_max_mb));
    if (!recording && o->record_max_mb > 0.0) throw InputError("--record-max-mb", "only with --record DIR (recording is off)");
    server::ServerOptions so;
    asOption("--bind", "bind", [&] { server::parseBind(o->bind, so.address, so.port); });
    if (!server::isLoopbackAddress(so.address) && o->token.empty())
      throw InputError("--token", "required when --bind is not a loopback address (got " + showValue(o->bind) + ")");
    if (!o->token.empty() && o->token.size() < 8) throw InputError("--token", "must have at least 8 characters");
    so.token = o->token;
    so.max_clients = std::size_t(max_clients);
    so.psy_dir = recording ? o->record : "";
    so.web_root = o->web_root.empty() ? defaultWebRoot() : checkedWebRoot(o->web_root);

    runtime::TransportOptions options;  // the simulated F/T sensor always pressed, the latest sample kept
#ifdef BIOAWARE_HAVE_NETWORK
    options.ft_factory = network::ddsFtSource;
#endif
    // Every device opened and every model loaded, then the port bound, then the recording
    // started: a device that cannot be opened or a port in use leaves no file behind.
    runtime::Session session(c, options);
    server::Server srv = asOption("--bind", "bind", [&] { return server::Server(session, so); });
    if (recording) asOption("--record", "dir", [&] { session.record(o->record, stamp(), o->record_max_mb * 1e6); });
    session.start();
    std::cerr << "serve: dashboard on http://" << (so.address.find(':') != std::string::npos ? "[" + so.address + "]" : so.address)
              << ":" << srv.port() << "/  ("
              << (recording ? "recording to " + session.recorder()->csvPath() : std::string("not recording")) << ")" << std::endl;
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
    session.stop();  // no tick after this; every sample the loop produced recorded, CSV closed, .mat written
    const runtime::DeviceLoop& loop = session.loop();
    Json out{{"port", srv.port()}, {"device", runtime::deviceJson(loop)}, {"devices", session.devicesJson()},
             {"signal", sig}, {"ticks", loop.ticks()}, {"record_dropped", loop.recordDropped()},
             {"loop_rate_Hz", loop.rate_hz()}, {"worst_period_ms", loop.worstPeriod_s() * 1e3}};
    out.update(session.recordingJson());  // csv, mat, recorded_samples, record_capped, record_max_mb
    // The loop's timing: rate, period percentiles, missed deadlines, and what it got of
    // SCHED_FIFO / mlockall (docs/performance.md).
    out["loop"] = loop.periodStats().toJson();
    out["loop"]["realtime"] = loop.realtimeReport().toJson();
    emit(out, o->json);
  });
}

}  // namespace bioaware::cli
