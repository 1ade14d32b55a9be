// `bioaware bridge`: the session's device streams as ROS 2 wire-compatible DDS topics on Cyclone
// DDS (network::Bridge), configured by serve's YAML; stops at once on SIGINT/SIGTERM.
#include <iostream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "serve_config.hpp"
#ifdef BIOAWARE_HAVE_NETWORK
#include "bioaware/network/bridge.hpp"
#include "bioaware/network/dds.hpp"
#endif

namespace bioaware::cli {

void addBridge(CLI::App& app) {
  struct Opts {
    std::string source, config;
    double duration = 0.0;
    int domain = 0;
    bool accept_commands = false, json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = app.add_subcommand(
      "bridge", "Publish the F/T sensor, the VSA and the FYD-2 as ROS 2 topics on Cyclone DDS (/bioaware/...)");
  cmd->add_option("--source", o->source, "The F/T sensor: sim (default) | netft (the netft: block of --config)");
  cmd->add_option("--config", o->config,
                  "serve's YAML: ft_sensor and netft {host, ...}, vsa (sim | none), vsa_model, device (fyd2-sim), "
                  "fyd2_model, fyd_model, controller, seed");
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds (0: until Ctrl-C / SIGTERM)");
  cmd->add_option("--domain", o->domain, "DDS domain id, 0..232")->capture_default_str();
  cmd->add_flag("--accept-commands", o->accept_commands,
                "Take FYD-2 commands from /bioaware/fyd2/command (a stop is always honoured)");
  cmd->add_flag("--json", o->json, "Print the exit summary (samples per topic) as one JSON object");
  cmd->callback([o] {
#ifdef BIOAWARE_HAVE_NETWORK
    // SIGINT/SIGTERM from here on: the bridge stops publishing at once (within 2 ms of its
    // loop) and prints its summary; a second signal ends the process.
    const StopListener polling;
    if (!(o->duration >= 0.0)) throw InputError("--duration-s", "must be >= 0, got " + showValue(o->duration));
    network::checkDomain(o->domain, "--domain");
    ServeConfig c;
    c.fyd2_model = "fyd2";
    c.fyd_model = "fyd";
    c.vsa_model = "awas";
    if (!o->config.empty()) loadServeConfig(o->config, c);
    if (c.device != "fyd2-sim")
      throw InputError("device", "the bridge drives the simulated FYD-2 (fyd2-sim), got " + showValue(c.device));
    network::BridgeOptions b;
    if (!o->source.empty()) {
      b.source = o->source;  // checked by the bridge first of all (its field `source`: --source below)
    } else if (c.ft_sensor == "netft" || c.ft_sensor == "sim") {
      b.source = c.ft_sensor;
    } else {
      throw InputError("ft_sensor", "the bridge publishes a sim or netft sensor, got " + showValue(c.ft_sensor));
    }
    if (b.source == "netft" && c.ft_sensor != "netft")
      throw InputError("netft.host", "missing: --source netft needs --config with ft_sensor: netft and netft: {host: HOST[:PORT]}");
    b.netft = c.netft;
    b.domain = o->domain;
    b.duration_s = o->duration;
    b.accept_commands = o->accept_commands;
    if (c.vsa == "sim") b.vsa_model = modelFile(c.vsa_model, "vsa_model");
    b.fyd2_model = modelFile(c.fyd2_model, "fyd2_model");
    b.fyd_model = modelFile(c.fyd_model, "fyd_model");
    b.improved = c.improved;
    b.seed = c.seed;
    // Devices open, models loaded, domain joined; the library's own field is the CLI's option.
    network::Bridge bridge = asOption("--source", "source", [&] { return network::Bridge(b); });
    std::cerr << "bridge: publishing on DDS domain " << b.domain << " (ROS 2 topics /bioaware/...)"
              << (b.accept_commands ? ", taking FYD-2 commands" : "") << std::endl;
    const network::BridgeSummary summary = bridge.run();
    emit(summary.toJson(), o->json);
#else
    throw InputError("bridge", "this bioaware was built without the network module (BIOAWARE_NETWORK=OFF)");
#endif
  });
}

}  // namespace bioaware::cli
