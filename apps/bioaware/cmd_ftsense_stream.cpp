// `bioaware ftsense stream`: contact points live from an ATI Net F/T (--netft HOST[:PORT]) or,
// without a host, from the simulated Nano17 carrying the fig. 6.20 patch; bounded by
// --samples and --duration so it always ends.
#include <Eigen/Geometry>
#include <chrono>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/devices/netft.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/contact_experiment.hpp"
#include "bioaware/ftsense/json.hpp"
#include "cmd_ftsense.hpp"
#include "args.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

struct StreamOptions {
  std::string netft, surface, nano17 = "ati_nano17";
  int samples = 100;
  double duration_s = 0.0, rate_Hz = 500.0, timeout_s = 0.5, cpf = 1e6, cpt = 1e6, min_force_N = 0.05;
  bool json = false, bias = false, buffered = false;
  unsigned seed = 1;
};

Json readSpec(const std::string& text) {
  if (!text.empty() && text[0] == '@') {
    std::ifstream in(text.substr(1));
    if (!in) throw InputError("--surface", "cannot read " + showValue(text.substr(1)));
    std::stringstream ss;
    ss << in.rdbuf();
    return json::parse(ss.str(), text.substr(1));
  }
  return json::parse(text, "--surface");
}

/// The simulated sensor: the fig. 6.21 points pressed in turn, 8 samples each, 4 released.
class SimulatedNano17 {
 public:
  SimulatedNano17(const ftsense::Nano17Model& m, unsigned seed) : model_(m), rng_(seed) {}
  ftsense::Vector6d next(std::uint32_t k) {
    const auto points = ftsense::fig621Points();
    const std::uint32_t phase = k % 12, point = (k / 12) % static_cast<std::uint32_t>(points.size());
    ftsense::Vector6d w = ftsense::Vector6d::Zero();
    if (phase < 8) {
      const Eigen::Vector3d c(points[point].x(), points[point].y(), model_.patch_height_m);
      const Eigen::Vector3d f(0.3, -0.2, -2.5);
      w.head<3>() = f;
      w.tail<3>() = c.cross(f) + 2e-4 * Eigen::Vector3d::UnitZ();
    }
    return ftsense::nano17Reading(model_, w, rng_);
  }

 private:
  ftsense::Nano17Model model_;
  std::mt19937_64 rng_;
};

}  // namespace

void addFtsenseStream(CLI::App& ft) {
  auto o = std::make_shared<StreamOptions>();
  auto* cmd = ft.add_subcommand("stream", "Contact points live from an ATI Net F/T, or from the simulated Nano17 without --netft");
  cmd->add_option("--netft", o->netft, "Net F/T address HOST[:PORT] (port 49152 by default)");
  cmd->add_option("--surface", o->surface, "Surface SPEC as JSON text or @FILE (default: the simulated patch plane)");
  cmd->add_option("--samples", o->samples, "Stop after this many samples")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Stop after this many seconds (0: no limit)")->capture_default_str();
  cmd->add_option("--rate", o->rate_Hz, "Sample rate of the simulated sensor, Hz")->capture_default_str();
  cmd->add_option("--timeout", o->timeout_s, "Longest wait for a packet, s")->capture_default_str();
  cmd->add_option("--counts-per-force", o->cpf, "Net F/T counts per N (cfgcpf)")->capture_default_str();
  cmd->add_option("--counts-per-torque", o->cpt, "Net F/T counts per N·m (cfgcpt)")->capture_default_str();
  cmd->add_option("--min-force", o->min_force_N, "Contact threshold, N")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Simulated sensor noise seed")->capture_default_str();
  cmd->add_flag("--bias", o->bias, "Send the Net F/T software bias (tare) before streaming");
  cmd->add_flag("--buffered", o->buffered, "Net F/T buffered mode (several records per packet)");
  cmd->add_flag("--json", o->json, "Print one JSON object at the end instead of a line per sample");
  cmd->callback([o] {
    if (o->samples < 1) throw InputError("--samples", "must be >= 1, got " + showValue(o->samples));
    // With --json every sample's result is kept for the one object printed at the end (about
    // 400 bytes each): refused up front beyond what memory holds, not met as bad_alloc.
    constexpr int kMaxJsonSamples = 1000000;
    if (o->json && o->samples > kMaxJsonSamples)
      throw InputError("--samples", std::to_string(o->samples) + " samples kept for --json would need about " +
                                        std::to_string(o->samples / 2500) + " MB; at most " + std::to_string(kMaxJsonSamples) +
                                        " with --json (without it every sample is a line, nothing kept)");
    if (o->duration_s < 0.0) throw InputError("--duration", "must be >= 0, got " + showValue(o->duration_s));
    if (!(o->rate_Hz > 0.0)) throw InputError("--rate", "must be > 0, got " + showValue(o->rate_Hz));
    if (!(o->min_force_N >= 0.0)) throw InputError("--min-force", "must be >= 0, got " + showValue(o->min_force_N));
    const bool simulated = o->netft.empty();
    const ftsense::Nano17Model nano = ftsense::loadNano17Model(modelFile(o->nano17, "--nano17"));
    ftsense::Surface surface;
    if (!o->surface.empty()) {
      surface = ftsense::surfaceFromJson(readSpec(o->surface), "surface");
    } else if (simulated) {
      surface.shape = ftsense::Plane{Eigen::Vector3d::UnitZ(), nano.patch_height_m};
    } else {
      throw InputError("--surface", "required with --netft (the surface the sensor carries)");
    }
    ftsense::ContactOptions copts;
    copts.min_force_N = o->min_force_N;
    const ftsense::ContactSurface compiled(surface);  // the closed form's constants, once

    std::unique_ptr<devices::NetFtClient> client;
    std::unique_ptr<SimulatedNano17> sim;
    if (simulated) {
      sim = std::make_unique<SimulatedNano17>(nano, o->seed);
    } else {
      devices::NetFtConfig cfg;
      devices::parseHostPort(o->netft, "--netft", cfg);
      cfg.counts_per_N = o->cpf;
      cfg.counts_per_N_m = o->cpt;
      cfg.timeout_s = o->timeout_s;
      if (!(o->cpf > 0.0)) throw InputError("--counts-per-force", "must be > 0, got " + showValue(o->cpf));
      if (!(o->cpt > 0.0)) throw InputError("--counts-per-torque", "must be > 0, got " + showValue(o->cpt));
      if (!(o->timeout_s > 0.0)) throw InputError("--timeout", "must be > 0, got " + showValue(o->timeout_s));
      client = std::make_unique<devices::NetFtClient>(cfg);
      if (o->bias) client->setSoftwareBias();
      client->startStreaming(static_cast<std::uint32_t>(o->samples), o->buffered);
    }

    Json results = Json::array();
    int contacts = 0, read = 0;
    std::string ended = "samples";
    const StopListener polling;  // SIGINT/SIGTERM: the stream ends after the current sample
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < o->samples; ++k) {
      if (stopRequested()) {
        ended = "signal";
        break;
      }
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (o->duration_s > 0.0 && t >= o->duration_s) {
        ended = "duration";
        break;
      }
      ftsense::Vector6d w;
      std::uint32_t seq = static_cast<std::uint32_t>(k + 1), status = 0;
      if (sim) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(k / o->rate_Hz));
        w = sim->next(static_cast<std::uint32_t>(k));
      } else {
        devices::NetFtSample s;
        const devices::ReadStatus rs = client->read(s);
        if (rs != devices::ReadStatus::Ok) {
          if (read == 0) {
            throw InputError("--netft", "no data from " + showValue(o->netft) + " within " +
                                            std::to_string(o->timeout_s) + " s");
          }
          ended = rs == devices::ReadStatus::Timeout ? "timeout" : "socket error";
          break;
        }
        w = s.wrench;
        seq = s.ft_sequence;
        status = s.status;
      }
      ++read;
      const ftsense::ContactResult r = ftsense::contact(compiled, {w.head<3>(), w.tail<3>()}, copts);
      contacts += r.contact() ? 1 : 0;
      if (o->json) {
        Json j = ftsense::contactResultToJson(r);
        j["contact_status"] = j["status"];  // "status" is the Net F/T's status word here
        j["t_s"] = t;
        j["ft_sequence"] = seq;
        j["status"] = status;
        j["wrench"] = toJson(w);
        results.push_back(j);
      } else {
        std::cout << seq << " t=" << t << "s ";
        if (r.contact()) {
          std::cout << "contact at (" << 1e3 * r.point_m.x() << ", " << 1e3 * r.point_m.y() << ", "
                    << 1e3 * r.point_m.z() << ") mm, f_n = " << r.normal_force_N << " N, f_t = " << r.tangential_force_N
                    << " N, K = " << r.normal_torque_Nm << " N·m";
        } else {
          std::cout << "no contact: " << ftsense::describe(r.status);
        }
        if (status) std::cout << " [status 0x" << std::hex << status << std::dec << "]";
        std::cout << std::endl;
      }
    }
    if (client && ended != "timeout" && ended != "socket error") client->stopStreaming();
    if (!o->json) {
      if (ended == "signal") std::cerr << "ftsense stream: stopped by signal " << stopSignal() << " after " << read << " samples\n";
      return;
    }
    Json out{{"source", simulated ? std::string("simulated Nano17") : "netft " + o->netft},
             {"surface", ftsense::surfaceToJson(surface)},
             {"samples", read},
             {"contacts", contacts},
             {"ended_by", ended},
             {"signal", ended == "signal" ? stopSignal() : 0},
             {"results", results}};
    if (client) {
      const auto& st = client->stats();
      out["stats"] = Json{{"packets", st.packets},     {"records", st.records},     {"lost", st.lost},
                          {"reordered", st.reordered}, {"malformed", st.malformed}, {"timeouts", st.timeouts},
                          {"status_errors", st.status_errors}};
    }
    emit(out, true);
  });
}

}  // namespace bioaware::cli
