// `bioaware serve`: the live dashboard (thesis ch. 4.1.4's FYD GUI in the browser) on the
// simulated FYD-2: device loop at 1 kHz on its own thread, recorder, Beast HTTP/WebSocket.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "bioaware/server/device_loop.hpp"
#include "bioaware/server/http_server.hpp"
#include "bioaware/server/recorder.hpp"
#include "bioaware/server/vsa_replay.hpp"
#include "bioaware/softness/fyd.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

std::string defaultWebRoot() {
  // build/bin/bioaware -> build/web; else the source tree's build/web.
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto web = exe.parent_path().parent_path() / "web";
    if (std::filesystem::is_regular_file(web / "index.html", ec)) return web.string();
  }
  return std::string(BIOAWARE_SOURCE_DIR) + "/build/web";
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
    double duration = 0.0;
    int max_clients = 8;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand("serve", "Live dashboard on the simulated FYD-2 (HTTP + WebSocket)");
  cmd->add_option("--config", o->config, "YAML: fyd2_model, fyd_model, vsa_model, controller (improved|thesis), render_frames, seed, max_clients");
  cmd->add_option("--bind", o->bind, "host:port; beyond loopback --token is required")->capture_default_str();
  cmd->add_option("--token", o->token, "Shared secret every control message must carry");
  cmd->add_option("--web-root", o->web_root, "The built front end (default: build/web)");
  cmd->add_option("--record", o->record, "Directory of the session recordings (CSV + .mat)")->capture_default_str();
  cmd->add_option("--max-clients", o->max_clients, "WebSocket clients at once")->capture_default_str();
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds (0: until Ctrl-C)");
  cmd->add_flag("--json", o->json, "Print the closing summary as one JSON object");
  cmd->callback([o] {
    std::string fyd2_path = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd2.yaml";
    std::string fyd_path = std::string(BIOAWARE_SOURCE_DIR) + "/models/softness/fyd.yaml";
    std::string vsa_path = std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml";
    server::LoopOptions lo;
    int max_clients = o->max_clients;
    if (!o->config.empty()) {
      const yaml::Field cfg = yaml::loadFile(o->config);
      if (cfg.has("device") && cfg["device"].asString() != "fyd2-sim")
        throw InputError(cfg["device"].path, "only 'fyd2-sim' is served so far, got " + showValue(cfg["device"].asString()));
      if (cfg.has("fyd2_model")) fyd2_path = cfg["fyd2_model"].asString();
      if (cfg.has("fyd_model")) fyd_path = cfg["fyd_model"].asString();
      if (cfg.has("vsa_model")) vsa_path = cfg["vsa_model"].asString();
      if (cfg.has("controller")) {
        const std::string c = cfg["controller"].asString();
        if (c != "improved" && c != "thesis") throw InputError(cfg["controller"].path, "must be improved or thesis, got " + showValue(c));
        lo.improved = c == "improved";
      }
      if (cfg.has("render_frames")) lo.render_frames = cfg["render_frames"].asBool();
      if (cfg.has("seed")) lo.seed = std::uint64_t(cfg["seed"].asInt());
      if (cfg.has("max_clients")) max_clients = cfg["max_clients"].asInt();
    }
    if (max_clients < 1 || max_clients > 256) throw InputError("--max-clients", "must be in 1..256, got " + showValue(max_clients));
    if (!(o->duration >= 0.0)) throw InputError("--duration-s", "must be >= 0, got " + showValue(o->duration));
    server::ServerOptions so;
    server::parseBind(o->bind, so.address, so.port);
    if (!server::isLoopbackAddress(so.address) && o->token.empty())
      throw InputError("--token", "required when --bind is not a loopback address (got " + showValue(o->bind) + ")");
    if (!o->token.empty() && o->token.size() < 8) throw InputError("--token", "must have at least 8 characters");
    so.token = o->token;
    so.max_clients = std::size_t(max_clients);
    so.psy_dir = o->record;
    so.web_root = o->web_root.empty() ? defaultWebRoot() : o->web_root;

    const auto fyd2 = softness::loadFyd2Model(fyd2_path);
    const auto fyd = softness::loadFydModel(fyd_path);
    auto loopp = std::make_unique<server::DeviceLoop>(fyd2, lo);
    server::DeviceLoop& loop = *loopp;
    server::Recorder recorder(loop, o->record, stamp());
    server::Server srv(loop, fyd, so, [&recorder] {
      return Json{{"csv", recorder.csvPath()}, {"mat", recorder.matPath()}, {"samples", recorder.samples()}};
    });
    server::VsaReplay vsa(vsa_path);
    srv.setImpedance(&vsa);
    recorder.start();
    loop.startThread();
    vsa.startThread();
    std::cerr << "serve: dashboard on http://" << (so.address.find(':') != std::string::npos ? "[" + so.address + "]" : so.address)
              << ":" << srv.port() << "/  (recording to " << recorder.csvPath() << ")" << std::endl;
    std::thread timer;
    if (o->duration > 0.0)
      timer = std::thread([&srv, d = o->duration] {
        std::this_thread::sleep_for(std::chrono::duration<double>(d));
        srv.stop();
      });
    const int sig = srv.run();
    if (timer.joinable()) timer.join();
    vsa.stopThread();
    loop.stopThread();   // no tick after this
    recorder.finish();   // every sample the loop produced, CSV closed, .mat written
    Json out{{"port", srv.port()}, {"signal", sig}, {"ticks", loop.ticks()}, {"recorded_samples", recorder.samples()},
             {"record_dropped", loop.recordDropped()}, {"loop_rate_Hz", loop.rateHz()},
             {"worst_period_ms", loop.worstPeriod() * 1e3}, {"csv", recorder.csvPath()}, {"mat", recorder.matPath()}};
    emit(out, o->json);
  });
}

}  // namespace bioaware::cli
