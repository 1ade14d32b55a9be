// The bridge: the F/T sensor on its own thread (each sample published as it is measured, its
// contact detected (6.14)-(6.16)); the VSA replay and the FYD-2 loop on theirs, drained and
// published by the main thread, which also takes the FYD-2 commands and publishes the replies.
#include "bioaware/network/bridge.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/network/dds.hpp"
#include "bioaware/network/ft_source.hpp"
#include "bioaware/network/messages.hpp"
#include "bioaware/runtime/device_loop.hpp"
#include "bioaware/runtime/vsa_replay.hpp"
#include "bioaware/server/protocol.hpp"
#include "bioaware/softness/fyd.hpp"

namespace bioaware::network {

Json BridgeSummary::toJson() const {
  Json samples = Json::object(), types = Json::object(), failures = Json::object();
  for (const auto& t : topics) {
    samples[t.name] = t.samples;
    types[t.name] = t.type;
    failures[t.name] = t.failed;
  }
  return Json{{"samples", samples},
              {"types", types},
              {"write_failures", failures},
              {"commands", {{"received", commands}, {"accepted", accepted}, {"refused", refused}, {"malformed", malformed}}},
              {"duration_s", duration_s},
              {"signal", signal},
              {"ended_by", ended_by},
              {"sources", sources}};
}

namespace {

/// A simulated device's clock [s] mapped onto the system clock for the header stamps: anchored
/// at its first sample, moved forward (never back: stamps keep increasing) when the device has
/// fallen more than 50 ms behind real time (a loaded machine, the VSA replay's restart).
class DeviceClock {
 public:
  double stamp(double device_t) noexcept {
    const double now = wallClock();
    if (!anchored_ || now - (offset_ + device_t) > 0.05) offset_ = now - device_t;
    anchored_ = true;
    return offset_ + device_t;
  }

 private:
  bool anchored_ = false;
  double offset_ = 0.0;
};

}  // namespace

struct Bridge::Impl {
  BridgeOptions opt;
  std::unique_ptr<FtSource> ft;
  std::unique_ptr<runtime::VsaReplay> vsa;
  std::unique_ptr<softness::FydModel> fyd;
  std::unique_ptr<runtime::DeviceLoop> loop;
  server::ProtocolContext protocol;

  std::unique_ptr<Participant> pp;
  std::unique_ptr<Writer<WrenchStampedMsg>> wrench_w;
  std::unique_ptr<Writer<PointStampedMsg>> contact_w;
  std::unique_ptr<Writer<JointStateMsg>> joint_w;
  std::unique_ptr<Writer<Float64MultiArrayMsg>> impedance_w, fyd2_w;
  std::unique_ptr<Writer<StringMsg>> reply_w;
  std::unique_ptr<Reader<StringMsg>> command_r;

  BridgeSummary summary;
  std::atomic<bool> stop_ft{false};
  DeviceClock vsa_clock, fyd2_clock;

  explicit Impl(const BridgeOptions& o) : opt(o) {
    if (opt.source == "sim") {
      ft = std::make_unique<SimulatedFtSource>(opt.ft_rate_hz, opt.seed);
    } else if (opt.source == "netft") {
      ft = std::make_unique<NetFtSource>(opt.netft);
    } else {
      throw InputError("source", "must be sim | netft, got " + showValue(opt.source));
    }
    if (!opt.vsa_model.empty()) vsa = std::make_unique<runtime::VsaReplay>(opt.vsa_model);
    if (!opt.fyd2_model.empty()) {
      fyd = std::make_unique<softness::FydModel>(softness::loadFydModel(opt.fyd_model));
      runtime::LoopOptions lo;
      lo.controller = opt.improved ? runtime::Fyd2ControllerFamily::Improved : runtime::Fyd2ControllerFamily::Thesis;
      lo.seed = opt.seed;
      loop = std::make_unique<runtime::DeviceLoop>(softness::loadFyd2Model(opt.fyd2_model), lo);
      protocol.fyd = fyd.get();
    }
    // Every device is open: now the network.
    pp = std::make_unique<Participant>(opt.domain);
    wrench_w = std::make_unique<Writer<WrenchStampedMsg>>(*pp, kWrenchTopic);
    contact_w = std::make_unique<Writer<PointStampedMsg>>(*pp, kContactTopic);
    if (vsa) {
      joint_w = std::make_unique<Writer<JointStateMsg>>(*pp, kJointStateTopic);
      impedance_w = std::make_unique<Writer<Float64MultiArrayMsg>>(*pp, kImpedanceTopic);
    }
    if (loop) {
      fyd2_w = std::make_unique<Writer<Float64MultiArrayMsg>>(*pp, kFyd2StateTopic);
      reply_w = std::make_unique<Writer<StringMsg>>(*pp, kFyd2ReplyTopic, Qos::Reliable);
      command_r = std::make_unique<Reader<StringMsg>>(*pp, kFyd2CommandTopic, Qos::Reliable);
    }
    summary.sources = Json::array({ft->describe()});
    if (vsa) summary.sources.push_back(Json{{"name", "VSA " + vsa->modelName()}, {"kind", "vsa"}, {"simulated", true}});
    if (loop) summary.sources.push_back(server::deviceJson(*loop));
  }

  /// The F/T thread: publish each sample as it is measured, and its contact point.
  void ftThread() {
    WrenchMessage wrench(ft->frameId());
    PointMessage point(ft->frameId());
    ftsense::ContactOptions copts;
    copts.min_force_N = ft->minForce();
    const ftsense::ContactSurface patch(ft->patch());  // compiled once for the stream
    FtSample s;
    while (!stop_ft.load(std::memory_order_acquire)) {
      if (ft->next(s) != FtRead::Ok) continue;
      wrench_w->write(wrench.fill(s.stamp, s.wrench));
      const ftsense::ContactResult r = ftsense::contact(patch, {s.wrench.head<3>(), s.wrench.tail<3>()}, copts);
      if (r.contact()) contact_w->write(point.fill(s.stamp, r.point_m));
    }
  }

  void publishVsa(JointStateMessage& joints, LabelledArrayMessage& impedance) {
    runtime::ImpedancePoint p;
    while (vsa->pop(p)) {
      const double position[3] = {p.q_rad, p.theta1_rad, p.theta2_rad};
      const double effort[3] = {p.tau_spring_Nm, p.tau1_Nm, p.tau2_Nm};
      // The estimate describes a sample `lag` back: both on the replay's clock.
      const double stamp = vsa_clock.stamp(p.sample_t_s), estimate_stamp = stamp - (p.sample_t_s - p.t_s);
      joint_w->write(joints.fill(stamp, position, effort));
      // The estimate once the EKF has warmed up: no NaN on the wire.
      if (std::isfinite(p.stiffness_est_Nm_per_rad) && std::isfinite(p.damping_est_Nms_per_rad) && std::isfinite(p.inertia_est_kgm2)) {
        const double v[7] = {estimate_stamp,
                             p.stiffness_est_Nm_per_rad,  p.damping_est_Nms_per_rad,  p.inertia_est_kgm2,
                             p.stiffness_true_Nm_per_rad, p.damping_true_Nms_per_rad, p.inertia_true_kgm2};
        impedance_w->write(impedance.fill(v));
      }
    }
  }

  void publishFyd2(LabelledArrayMessage& state) {
    runtime::Sample s;
    while (loop->popStream(s)) {
      const double v[14] = {fyd2_clock.stamp(s.t_s), double(s.state),     double(s.safety),       double(s.mode),
                            s.reference_SI,          s.force_N,           s.area_m2,              s.depth_est_m,
                            s.depth_true_m,          s.stretch_cmd_rad,   s.stretch_measured_rad, s.theta1_rad,
                            s.theta2_rad,            double(s.presses)};
      fyd2_w->write(state.fill(v));
    }
  }

  void reply(const Json& j) {
    const std::string text = j.dump();
    reply_w->write(stringMessage(text));
  }

  /// A command from DDS: the dashboard's validation (server::parseMessage), then the loop's
  /// own limits (DeviceLoop::refuse) decide; without --accept-commands only stop goes through.
  void handleCommand(const std::string& text) {
    ++summary.commands;
    server::Message m;
    try {
      m = server::parseMessage(text, protocol);
    } catch (const InputError& e) {
      ++summary.malformed;
      reply(server::errorJson(e.field(), e.what()));
      return;
    }
    if (m.kind == server::Message::Kind::Ping) {
      reply(Json{{"type", "pong"}, {"id", m.command.id}});
      return;
    }
    const bool stop = m.kind == server::Message::Kind::Command && m.command.type == runtime::Command::Type::Stop;
    const char* reason = nullptr;
    if (m.kind == server::Message::Kind::Psy) reason = "the Psychophysics session is the dashboard's (bioaware serve)";
    else if (!opt.accept_commands && !stop) reason = "commands are not accepted: start the bridge with --accept-commands (stop always is)";
    else if (!loop->submit(m.command)) reason = "command queue full, try again";
    if (reason) {
      ++summary.refused;
      reply(Json{{"type", "reply"}, {"id", m.command.id}, {"command", m.kind == server::Message::Kind::Psy ? "psy" : runtime::toString(m.command.type)},
                 {"accepted", false}, {"reason", reason}});
    }
  }

  void drainReplies() {
    runtime::CommandReply r;
    while (loop->popReply(r)) {
      ++(r.accepted ? summary.accepted : summary.refused);
      reply(server::replyJson(r, loop->limits()));  // a refusal beyond the limits states them
    }
  }

  /// The simulated session the bridge starts with: SS3 rendered, the simulated finger pressing.
  void startSimulatedSession() {
    for (const char* c : {R"({"type":"configure","specimen":"SS3"})", R"({"type":"start"})", R"({"type":"press","count":100})"})
      loop->submit(server::parseMessage(c, protocol).command);
  }

  BridgeSummary run() {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    stop_ft.store(false);
    std::thread ft_thread([this] { ftThread(); });
    if (vsa) vsa->startThread();
    if (loop) {
      startSimulatedSession();
      loop->startThread();
    }
    JointStateMessage joints("vsa", vsaJointNames());
    LabelledArrayMessage impedance(impedanceLabels()), state(fyd2StateLabels());
    summary.ended_by = "stop";
    std::uint64_t startup_replies = loop ? 3 : 0;  // the session's own commands: not counted, not published
    for (;;) {
      const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
      if (stopRequested()) {
        summary.ended_by = stopSignal() ? "signal" : "stop";
        break;
      }
      if (opt.duration_s > 0.0 && elapsed >= opt.duration_s) {
        summary.ended_by = "duration";
        break;
      }
      if (command_r) {
        command_r->take([this](const StringMsg& m, const dds_sample_info_t&) { handleCommand(m.data ? m.data : ""); },
                        std::chrono::milliseconds(2));
        runtime::CommandReply r;
        while (startup_replies > 0 && loop->popReply(r)) --startup_replies;
        drainReplies();
      } else {
        sleepUnlessStopped(std::chrono::milliseconds(2));
      }
      if (vsa) publishVsa(joints, impedance);
      if (loop) publishFyd2(state);
    }
    stop_ft.store(true);
    ft_thread.join();
    if (vsa) vsa->stopThread();
    if (loop) {
      loop->stopThread();
      publishFyd2(state);
      drainReplies();
    }
    summary.duration_s = std::chrono::duration<double>(clock::now() - start).count();
    summary.signal = stopSignal();
    auto add = [this](const char* topic, const char* type, auto& w) {
      if (w) summary.topics.push_back({topic, type, w->written(), w->failed()});
    };
    add(kWrenchTopic, RosType<WrenchStampedMsg>::ros_name, wrench_w);
    add(kContactTopic, RosType<PointStampedMsg>::ros_name, contact_w);
    add(kJointStateTopic, RosType<JointStateMsg>::ros_name, joint_w);
    add(kImpedanceTopic, RosType<Float64MultiArrayMsg>::ros_name, impedance_w);
    add(kFyd2StateTopic, RosType<Float64MultiArrayMsg>::ros_name, fyd2_w);
    add(kFyd2ReplyTopic, RosType<StringMsg>::ros_name, reply_w);
    return summary;
  }
};

Bridge::Bridge(const BridgeOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Bridge::~Bridge() = default;
BridgeSummary Bridge::run() { return impl_->run(); }

}  // namespace bioaware::network
