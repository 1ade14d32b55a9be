// The bridge: the session's F/T samples published on a thread of their own as the sensor
// delivers them (each contact detected (6.14)-(6.16)); the VSA, the FYD-2 loop and the hand
// drained and published by the main thread, which also takes the commands and publishes replies.
#include "bioaware/network/bridge.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/network/dds.hpp"
#include "bioaware/network/messages.hpp"
#include "bioaware/runtime/command_language.hpp"
#include "bioaware/runtime/session_json.hpp"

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

runtime::TransportOptions bridgeTransportOptions() {
  runtime::TransportOptions o;
  o.ft_release_s = 0.5;
  o.ft_ring = true;
  return o;
}

namespace {

/// A device's clock [s] mapped onto the system clock for the header stamps: anchored at its
/// first sample, moved forward (never back: stamps keep increasing) when the device has fallen
/// more than 50 ms behind real time (a loaded machine, the VSA replay's restart).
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
  runtime::Session& session;
  BridgeOptions opt;
  runtime::DeviceLoop& loop;
  runtime::FtStream* ft;
  runtime::VsaSource* vsa;
  runtime::SoftHandSource* hand;
  runtime::CommandContext commands;

  std::unique_ptr<Participant> pp;
  std::unique_ptr<Writer<WrenchStampedMsg>> wrench_w;
  std::unique_ptr<Writer<PointStampedMsg>> contact_w;
  std::unique_ptr<Writer<JointStateMsg>> joint_w;
  std::unique_ptr<Writer<Float64MultiArrayMsg>> impedance_w, fyd2_w, hand_w;
  std::unique_ptr<Writer<StringMsg>> reply_w;
  std::unique_ptr<Reader<StringMsg>> command_r;

  BridgeSummary summary;
  std::atomic<bool> stop_ft{false};
  DeviceClock vsa_clock, fyd2_clock;

  Impl(runtime::Session& s, const BridgeOptions& o)
      : session(s), opt(o), loop(s.loop()), ft(s.ft()), vsa(s.vsa()), hand(s.hand()) {
    checkDomain(opt.domain, "domain");
    commands.fyd = &session.fyd();
    // The dashboard's own messages: validated for their type and token, refused here.
    commands.extensions = {"psy_start", "psy_answer"};
    pp = std::make_unique<Participant>(opt.domain);
    if (ft) {
      wrench_w = std::make_unique<Writer<WrenchStampedMsg>>(*pp, kWrenchTopic);
      contact_w = std::make_unique<Writer<PointStampedMsg>>(*pp, kContactTopic);
    }
    if (vsa) {
      joint_w = std::make_unique<Writer<JointStateMsg>>(*pp, kJointStateTopic);
      impedance_w = std::make_unique<Writer<Float64MultiArrayMsg>>(*pp, kImpedanceTopic);
    }
    fyd2_w = std::make_unique<Writer<Float64MultiArrayMsg>>(*pp, kFyd2StateTopic);
    reply_w = std::make_unique<Writer<StringMsg>>(*pp, kFyd2ReplyTopic, Qos::Reliable);
    command_r = std::make_unique<Reader<StringMsg>>(*pp, kFyd2CommandTopic, Qos::Reliable);
    if (hand) hand_w = std::make_unique<Writer<Float64MultiArrayMsg>>(*pp, kHandStateTopic);
    summary.sources = Json::array();
    if (ft) summary.sources.push_back(runtime::ftSourceJson(ft->source().info()));
    if (vsa) summary.sources.push_back(runtime::vsaJson(vsa->info()));
    summary.sources.push_back(runtime::deviceJson(loop));
    if (hand) summary.sources.push_back(runtime::handJson(hand->info()));
  }

  /// The F/T thread: publish each sample as it is measured, and its contact point.
  void ftThread() {
    const runtime::FtSource& source = ft->source();
    WrenchMessage wrench(source.info().frame_id);
    PointMessage point(source.info().frame_id);
    ftsense::ContactOptions copts;
    copts.min_force_N = source.minForce_N();
    const ftsense::ContactSurface patch(source.patch());  // compiled once for the stream
    runtime::FtSample s;
    while (!stop_ft.load(std::memory_order_acquire)) {
      if (!ft->pop(s)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      wrench_w->write(wrench.fill(s.stamp_s, s.wrench));
      const ftsense::ContactResult r = ftsense::contact(patch, {s.wrench.head<3>(), s.wrench.tail<3>()}, copts);
      if (r.contact()) contact_w->write(point.fill(s.stamp_s, r.point_m));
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
      // The estimate once the EKF has warmed up; a real device's truth is unknown: NaN, the
      // only "not known" a Float64MultiArray can say.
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
    while (loop.popStream(s)) {
      const double v[14] = {fyd2_clock.stamp(s.t_s), double(s.state),     double(s.safety),       double(s.mode),
                            s.reference_SI,          s.force_N,           s.area_m2,              s.depth_est_m,
                            s.depth_true_m,          s.stretch_cmd_rad,   s.stretch_measured_rad, s.theta1_rad,
                            s.theta2_rad,            double(s.presses)};
      fyd2_w->write(state.fill(v));
    }
  }

  void publishHand(LabelledArrayMessage& state) {
    runtime::HandPoint p;
    while (hand->pop(p)) {
      // Its steady-clock time onto the system clock (the hand's stamps are one clock's).
      const double stamp = wallClock() - (std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - p.t_s);
      const double v[4] = {stamp, p.closure_percent, p.reference_percent, p.current_A};
      hand_w->write(state.fill(v));
    }
  }

  void reply(const Json& j) {
    const std::string text = j.dump();
    reply_w->write(stringMessage(text));
  }

  void refuse(std::uint32_t id, const std::string& command, const char* reason) {
    ++summary.refused;
    reply(Json{{"type", "reply"}, {"id", id}, {"command", command}, {"accepted", false}, {"reason", reason}});
  }

  /// A command from DDS: the session's command language (runtime::parseCommand), then the
  /// loop's own limits (DeviceLoop::refuse) decide; without --accept-commands only stop goes through.
  void handleCommand(const std::string& text) {
    ++summary.commands;
    runtime::CommandMessage m;
    try {
      m = runtime::parseCommand(text, commands);
    } catch (const InputError& e) {
      ++summary.malformed;
      reply(runtime::errorJson(e.field(), e.what()));
      return;
    }
    using Kind = runtime::CommandMessage::Kind;
    if (m.kind == Kind::Ping) {
      reply(Json{{"type", "pong"}, {"id", m.command.id}});
      return;
    }
    const bool stop = m.kind == Kind::Command && m.command.type == runtime::Command::Type::Stop;
    if (m.kind == Kind::Extension) return refuse(m.command.id, "psy", "the Psychophysics session is the dashboard's (bioaware serve)");
    if (!opt.accept_commands && !stop)
      return refuse(m.command.id, m.kind == Kind::Hand ? "hand" : runtime::toString(m.command.type),
                    "commands are not accepted: start the bridge with --accept-commands (stop always is)");
    if (m.kind == Kind::Hand) {
      const char* why = hand ? hand->setClosure(m.closure_percent) : "no hand in this session (its configuration has no hand: softhand)";
      if (why) return refuse(m.command.id, "hand", why);
      ++summary.accepted;
      reply(Json{{"type", "reply"}, {"id", m.command.id}, {"command", "hand"}, {"accepted", true}, {"reason", ""}});
      return;
    }
    if (!loop.submit(m.command)) refuse(m.command.id, runtime::toString(m.command.type), "command queue full, try again");
  }

  void drainReplies() {
    runtime::CommandReply r;
    while (loop.popReply(r)) {
      ++(r.accepted ? summary.accepted : summary.refused);
      reply(runtime::replyJson(r, loop.limits()));  // a refusal beyond the limits states them
    }
  }

  /// A simulated device with a finger starts pressing SS3 at once (what a subscriber sees of
  /// the FYD(-2) without a subject); a real device waits for commands. Returns the commands sent.
  int startSimulatedSession() {
    const runtime::DeviceInfo& d = loop.device().info();
    if (!d.simulated || !d.finger) return 0;
    int n = 0;
    for (const char* c : {R"({"type":"configure","specimen":"SS3"})", R"({"type":"start"})", R"({"type":"press","count":100})"})
      n += loop.submit(runtime::parseCommand(c, commands).command);
    return n;
  }

  BridgeSummary run() {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    stop_ft.store(false);
    std::uint64_t startup_replies = std::uint64_t(startSimulatedSession());  // the session's own: not counted, not published
    session.start();
    std::thread ft_thread;
    if (ft) ft_thread = std::thread([this] { ftThread(); });
    JointStateMessage joints("vsa", vsaJointNames());
    LabelledArrayMessage impedance(impedanceLabels()), state(fyd2StateLabels()), hand_state(handStateLabels());
    summary.ended_by = "stop";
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
      command_r->take([this](const StringMsg& m, const dds_sample_info_t&) { handleCommand(m.data ? m.data : ""); },
                      std::chrono::milliseconds(2));
      runtime::CommandReply r;
      while (startup_replies > 0 && loop.popReply(r)) --startup_replies;
      drainReplies();
      if (vsa) publishVsa(joints, impedance);
      publishFyd2(state);
      if (hand) publishHand(hand_state);
    }
    stop_ft.store(true);
    if (ft_thread.joinable()) ft_thread.join();
    session.stop();
    publishFyd2(state);
    drainReplies();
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
    add(kHandStateTopic, RosType<Float64MultiArrayMsg>::ros_name, hand_w);
    return summary;
  }
};

Bridge::Bridge(runtime::Session& session, const BridgeOptions& options) : impl_(std::make_unique<Impl>(session, options)) {}
Bridge::~Bridge() = default;
BridgeSummary Bridge::run() { return impl_->run(); }

}  // namespace bioaware::network
