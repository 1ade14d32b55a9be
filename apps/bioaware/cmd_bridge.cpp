// `bioaware bridge`: the session of --config (runtime::Session, the same file as serve's) as
// ROS 2 wire-compatible DDS topics on Cyclone DDS (network::Bridge); stops at once on SIGINT/SIGTERM.
#include <iostream>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/session_config.hpp"
#include "args.hpp"
#include "commands.hpp"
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
      "bridge", "Publish the session's F/T sensor, VSA, FYD(-2) and SoftHand as ROS 2 topics on Cyclone DDS (/bioaware/...)");
  cmd->add_option("--source", o->source, "The F/T sensor, in place of the config's ft_sensor: sim (default) | netft (the netft: block of --config)");
  cmd->add_option("--config", o->config,
                  "serve's YAML (bioaware serve --help): device (fyd2-sim | fyd-sim | fyd2-board) and serial, ft_sensor "
                  "(sim | netft | none) and netft, vsa (sim | qbmove | none), vsa_model and qbmove, hand (none | softhand) "
                  "and softhand, fyd2_model, fyd_model, controller, seed");
  cmd->add_option("--duration-s", o->duration, "Stop after this many seconds, 0..1e8 (0: until Ctrl-C / SIGTERM)");
  cmd->add_option("--domain", o->domain, "DDS domain id, 0..232")->capture_default_str();
  cmd->add_flag("--accept-commands", o->accept_commands,
                "Take commands from /bioaware/fyd2/command (the device's, and the SoftHand's closure; a stop is always honoured)");
  cmd->add_flag("--json", o->json, "Print the exit summary (samples per topic) as one JSON object");
  cmd->callback([o] {
#ifdef BIOAWARE_HAVE_NETWORK
    // SIGINT/SIGTERM from here on: the bridge stops publishing at once (within 2 ms of its
    // loop) and prints its summary; a second signal ends the process.
    const StopListener polling;
    if (!(o->duration >= 0.0 && o->duration <= 1e8))
      throw InputError("--duration-s", "must be in 0..1e8 s (0: until Ctrl-C), got " + showValue(o->duration));
    network::checkDomain(o->domain, "--domain");
    runtime::SessionConfig c;
    if (!o->config.empty()) runtime::loadSessionConfig(o->config, c);
    if (!o->source.empty()) {
      if (o->source != "sim" && o->source != "netft") throw InputError("--source", "must be sim | netft, got " + showValue(o->source));
      if (o->source == "netft" && c.ft_sensor != "netft")
        throw InputError("netft.host", "missing: --source netft needs --config with ft_sensor: netft and netft: {host: HOST[:PORT]}");
      c.ft_sensor = o->source;
    } else if (c.ft_sensor == "dds") {
      // The bridge publishes the sensor on DDS: one read from DDS would be published back.
      throw InputError("ft_sensor", "the bridge publishes a sim or netft sensor (or none), got " + showValue(c.ft_sensor));
    }
    network::BridgeOptions b;
    b.domain = o->domain;
    b.duration_s = o->duration;
    b.accept_commands = o->accept_commands;
    // Devices open, models loaded, domain joined.
    runtime::Session session(c, network::bridgeTransportOptions());
    network::Bridge bridge = asOption("--domain", "domain", [&] { return network::Bridge(session, b); });
    std::cerr << "bridge: publishing on DDS domain " << b.domain << " (ROS 2 topics /bioaware/...)"
              << (b.accept_commands ? ", taking commands" : "") << std::endl;
    const network::BridgeSummary summary = bridge.run();
    emit(summary.toJson(), o->json);
#else
    throw InputError("bridge", "this bioaware was built without the network module (BIOAWARE_NETWORK=OFF)");
#endif
  });
}

}  // namespace bioaware::cli
