// bioaware.runtime: the device runtime the CLI, the dashboard and the fault matrix drive — the
// simulated FYD-2 and FYD as devices with one tick, the finger-press profile, the controller
// factory from the model file, the FYD-2 tracking session (ch. 5.3), and the live Session that
// serve and bridge are transports of (its streams drained as NumPy arrays).
#include "bioaware/core/fault_plan.hpp"
#include "bioaware/runtime/finger_press.hpp"
#include "bioaware/runtime/fyd2_controllers.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd2_session.hpp"
#include "bioaware/runtime/fyd_device.hpp"
#include "bioaware/runtime/command_language.hpp"
#include "bioaware/runtime/session.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::runtime;
using softness::Fyd2Model;
using softness::FydModel;

namespace {

ControlMode parseMode(const std::string& s, bool manual_allowed) {
  if (s == "stiffness") return ControlMode::Stiffness;
  if (s == "fa") return ControlMode::Fa;
  if (s == "manual" && manual_allowed) return ControlMode::Manual;
  throw InputError("mode", std::string("expected 'stiffness', 'fa'") + (manual_allowed ? " or 'manual'" : "") +
                               ", got " + showValue(s));
}

Fyd2ControllerFamily parseController(const std::string& s) {
  if (s == "thesis") return Fyd2ControllerFamily::Thesis;
  if (s == "improved") return Fyd2ControllerFamily::Improved;
  throw InputError("controller", "expected 'thesis' or 'improved', got " + showValue(s));
}

py::dict limitsDict(const DeviceLimits& l) {
  py::dict d;
  d["sigma_min_N_per_m"] = l.sigma_min_N_per_m;
  d["sigma_max_N_per_m"] = l.sigma_max_N_per_m;
  d["xi_min_N_per_m4"] = l.xi_min_N_per_m4;
  d["xi_max_N_per_m4"] = l.xi_max_N_per_m4;
  d["stretch_min_rad"] = l.stretch_min_rad;
  d["stretch_max_rad"] = l.stretch_max_rad;
  d["force_max_N"] = l.force_max_N;
  d["reference_depth_m"] = l.reference_depth_m;
  d["finger_max_depth_m"] = l.finger_max_depth_m;
  return d;
}

py::dict infoDict(const DeviceInfo& i) {
  py::dict d;
  d["name"] = i.name;
  d["kind"] = i.kind;
  d["simulated"] = i.simulated;
  d["controller"] = i.controller;
  d["link"] = i.link;
  d["finger"] = i.finger;
  d["camera"] = i.camera;
  d["cone_top_radius_m"] = i.cone_top_radius_m;
  return d;
}

py::object pyJson(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// One quantity of every element of `batch` as a NumPy column.
template <class T, class Get>
py::array_t<double> column(const std::vector<T>& batch, Get get) {
  py::array_t<double> a(static_cast<py::ssize_t>(batch.size()));
  auto v = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < batch.size(); ++i) v(static_cast<py::ssize_t>(i)) = get(batch[i]);
  return a;
}

/// The session's stream samples since the last call, as NumPy columns (SI; NaN where the
/// device has none).
py::dict drainSamples(Session& s) {
  std::vector<Sample> batch;
  {
    py::gil_scoped_release release;
    Sample x;
    while (s.loop().popStream(x)) batch.push_back(x);
  }
  py::dict d;
  d["tick"] = column(batch, [](const Sample& x) { return double(x.tick); });
  d["t_s"] = column(batch, [](const Sample& x) { return x.t_s; });
  d["state"] = column(batch, [](const Sample& x) { return double(x.state); });
  d["safety"] = column(batch, [](const Sample& x) { return double(x.safety); });
  d["reference_SI"] = column(batch, [](const Sample& x) { return x.reference_SI; });
  d["force_N"] = column(batch, [](const Sample& x) { return x.force_N; });
  d["area_m2"] = column(batch, [](const Sample& x) { return x.area_m2; });
  d["depth_est_m"] = column(batch, [](const Sample& x) { return x.depth_est_m; });
  d["depth_true_m"] = column(batch, [](const Sample& x) { return x.depth_true_m; });
  d["stretch_cmd_rad"] = column(batch, [](const Sample& x) { return x.stretch_cmd_rad; });
  d["stretch_measured_rad"] = column(batch, [](const Sample& x) { return x.stretch_measured_rad; });
  d["theta1_rad"] = column(batch, [](const Sample& x) { return x.theta1_rad; });
  d["theta2_rad"] = column(batch, [](const Sample& x) { return x.theta2_rad; });
  d["crown_m"] = column(batch, [](const Sample& x) { return x.crown_m; });
  d["presses"] = column(batch, [](const Sample& x) { return double(x.presses); });
  return d;
}

py::dict drainImpedance(Session& s) {
  std::vector<ImpedancePoint> batch;
  if (VsaSource* v = s.vsa()) {
    py::gil_scoped_release release;
    ImpedancePoint p;
    while (v->pop(p)) batch.push_back(p);
  }
  const auto of = [&](double ImpedancePoint::*f) { return column(batch, [f](const ImpedancePoint& p) { return p.*f; }); };
  py::dict d;
  d["t_s"] = of(&ImpedancePoint::t_s);
  d["stiffness_est_Nm_per_rad"] = of(&ImpedancePoint::stiffness_est_Nm_per_rad);
  d["stiffness_true_Nm_per_rad"] = of(&ImpedancePoint::stiffness_true_Nm_per_rad);
  d["damping_est_Nms_per_rad"] = of(&ImpedancePoint::damping_est_Nms_per_rad);
  d["damping_true_Nms_per_rad"] = of(&ImpedancePoint::damping_true_Nms_per_rad);
  d["inertia_est_kgm2"] = of(&ImpedancePoint::inertia_est_kgm2);
  d["inertia_true_kgm2"] = of(&ImpedancePoint::inertia_true_kgm2);
  d["q_rad"] = of(&ImpedancePoint::q_rad);
  d["theta1_rad"] = of(&ImpedancePoint::theta1_rad);
  d["theta2_rad"] = of(&ImpedancePoint::theta2_rad);
  return d;
}

/// The F/T samples since the last call: stamps (n) and wrenches (n x 6: f [N], m [N m]).
py::tuple drainWrenches(Session& s) {
  std::vector<FtSample> batch;
  if (FtStream* f = s.ft()) {
    py::gil_scoped_release release;
    FtSample x;
    while (f->pop(x)) batch.push_back(x);
  }
  py::array_t<double> t(static_cast<py::ssize_t>(batch.size())), w({static_cast<py::ssize_t>(batch.size()), py::ssize_t(6)});
  auto tv = t.mutable_unchecked<1>();
  auto wv = w.mutable_unchecked<2>();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    tv(py::ssize_t(i)) = batch[i].stamp_s;
    for (int k = 0; k < 6; ++k) wv(py::ssize_t(i), k) = batch[i].wrench[k];
  }
  return py::make_tuple(t, w);
}

}  // namespace

void bindRuntime(py::module_& m) {
  py::class_<DeviceReading>(m, "DeviceReading", "One tick's measurements (SI; NaN where the device has none).")
      .def_readonly("t_s", &DeviceReading::t_s)
      .def_readonly("force_N", &DeviceReading::force_N)
      .def_readonly("area_m2", &DeviceReading::area_m2)
      .def_readonly("frame", &DeviceReading::frame)
      .def_readonly("frame_capture_t_s", &DeviceReading::frame_capture_t_s)
      .def_readonly("depth_true_m", &DeviceReading::depth_true_m)
      .def_readonly("depth_est_m", &DeviceReading::depth_est_m)
      .def_readonly("force_true_N", &DeviceReading::force_true_N)
      .def_readonly("stretch_cmd_rad", &DeviceReading::stretch_cmd_rad)
      .def_readonly("stretch_measured_rad", &DeviceReading::stretch_measured_rad)
      .def_readonly("theta1_rad", &DeviceReading::theta1_rad)
      .def_readonly("theta2_rad", &DeviceReading::theta2_rad)
      .def_readonly("stiffness_true_N_per_m", &DeviceReading::stiffness_true_N_per_m)
      .def_readonly("crown_m", &DeviceReading::crown_m)
      .def_readonly("crown_ref_m", &DeviceReading::crown_ref_m);

  py::class_<Device>(m, "Device", "A device with its controller and safety, driven one tick at a time.")
      .def_property_readonly("info", [](const Device& d) { return infoDict(d.info()); })
      .def_property_readonly("limits", [](const Device& d) { return limitsDict(d.limits()); })
      .def_property_readonly("dt_s", &Device::dt_s)
      .def("configure",
           [](Device& d, const std::string& mode, double reference) {
             const ControlMode cm = parseMode(mode, true);
             if (const char* why = d.refuseMode(cm)) throw InputError("mode", why);
             d.configure(cm, finite(reference, "reference"));
           },
           py::arg("mode"), py::arg("reference"),
           "'stiffness' (sigma_r, N/m), 'fa' (xi_r, N/m^4) or 'manual' (theta_s, rad).")
      .def("restart", &Device::restart)
      .def("tick",
           [](Device& d, bool running, double finger_depth_m) {
             DeviceReading r;
             d.tick(running, finite(finger_depth_m, "finger_depth_m"), r);
             return r;
           },
           py::arg("running") = true, py::arg("finger_depth_m") = FingerPress::kRestDepth_m,
           "One tick: the controller when running (else relax), the simulated finger at finger_depth_m.")
      .def("halt", &Device::halt, "Stops the motors (a simulation holds still).")
      .def_property_readonly("safety", [](const Device& d) { return std::string(d.safetyName(d.safety())); })
      .def("reset_safety", &Device::resetSafety);

  py::class_<Fyd2Device, Device>(m, "Fyd2Device",
                                 "The simulated FYD-2 (ch. 5): the model's controller behind the safety supervisor,\n"
                                 "the same tick as `softness track`, the dashboard and the board.")
      .def(py::init([](const Fyd2Model& f, const std::string& controller, std::uint64_t seed, bool render) {
             return simulatedFyd2Device(f, parseController(controller), seed, render);
           }),
           py::arg("model"), py::arg("controller") = "improved", py::arg("seed") = 1, py::arg("render_frames") = false)
      .def("set_fault_plan",
           [](Fyd2Device& d, const std::string& path) {
             static_cast<SimulatedFyd2Plant&>(d.plant()).simulator().setFaultPlan(loadFaultPlan(path));
           },
           py::arg("path"), "A fault plan file (docs/faults.md) on the channels force_N, stretch_rad, area_m2.");

  py::class_<FydDevice, Device>(m, "FydDevice", "The simulated FYD (ch. 4): crown drive, comparator, guard, finger, camera.")
      .def(py::init<const FydModel&, std::uint64_t>(), py::arg("model"), py::arg("seed") = 1)
      .def_property_readonly("crown_m", &FydDevice::crown_m)
      .def("set_fault_plan", [](FydDevice& d, const std::string& path) { d.setFaultPlan(loadFaultPlan(path)); },
           py::arg("path"), "A fault plan file on the channel crown_position_m.");

  py::class_<FingerPress>(m, "FingerPress", "The one finger-press profile of every session (ch. 5.3.3).")
      .def(py::init([](const Fyd2Model& f) { return FingerPress(f.finger); }), py::arg("model"))
      .def("press",
           [](FingerPress& p, double force, int count, double delay) {
             if (count == 0 || count < FingerPress::kForever) throw InputError("count", "must be >= 1 or -1 (forever), got " + showValue(count));
             p.press(positive(force, "force_N"), count, finite(delay, "delay_s"));
           },
           py::arg("force_N"), py::arg("count") = 1, py::arg("delay_s") = 0.0)
      .def("withdraw", &FingerPress::withdraw)
      .def("step", [](FingerPress& p, double f, double dt) { return p.step(f, positive(dt, "dt_s")); }, py::arg("force_N"),
           py::arg("dt_s"), "Advances dt_s with the felt force; returns the depth, m.")
      .def_property_readonly("depth_m", &FingerPress::depth_m)
      .def_property_readonly("started", &FingerPress::started)
      .def_property_readonly("completed", &FingerPress::completed);

  m.def("make_controller",
        [](const Fyd2Model& f, const std::string& controller, const std::string& mode, double reference, double sample_time_s) {
          const auto family = parseController(controller);
          const ControlMode cm = parseMode(mode, false);
          const double ts = sample_time_s > 0.0 ? sample_time_s : 1.0 / controllerRate_hz(f, family, cm);
          return makeFyd2Controller(f, family, cm, reference, ts);
        },
        py::arg("model"), py::arg("controller"), py::arg("mode"), py::arg("reference"), py::arg("sample_time_s") = 0.0,
        py::keep_alive<0, 1>(),
        "The factory's controller ('thesis' | 'improved', 'stiffness' | 'fa'), its law from the model file;\n"
        "sample_time_s 0: the model's declared rate.");

  py::class_<Session>(m, "Session",
                      "A live session, as `bioaware serve` and `bioaware bridge` run it: the device and its loop, the F/T\n"
                      "sensor, the VSA, the hand and the recorder of one configuration (the YAML of serve's --config).\n"
                      "Its streams are drained as NumPy arrays; commands are the command language's JSON.")
      .def(py::init([](const std::string& config, const std::string& path) {
             SessionConfig c;
             if (!path.empty()) loadSessionConfig(path, c);
             if (!config.empty()) parseSessionConfig(config, "config", c);
             TransportOptions o;
             o.ft_ring = true;  // every F/T sample kept for wrenches()
             return std::make_unique<Session>(c, o);
           }),
           py::arg("config") = "", py::arg("path") = "",
           "config: YAML text; path: a config file (config's keys then override its own).")
      .def_property_readonly("devices", [](const Session& s) { return pyJson(s.devicesJson()); })
      .def("record",
           [](Session& s, const std::string& dir, double max_mb) {
             if (!(max_mb == 0.0 || (std::isfinite(max_mb) && max_mb > 0.0))) throw InputError("max_mb", "must be 0 (no cap) or > 0, got " + showValue(max_mb));
             s.record(dir, "python", max_mb * 1e6);
           },
           py::arg("dir"), py::arg("max_mb") = 0.0,
           "Record every tick from start() to dir/session-python.csv and .mat; max_mb > 0 caps the files, MB.")
      .def("start", [](Session& s) {
             py::gil_scoped_release release;
             s.start();
           })
      .def("stop",
           [](Session& s) {
             {
               py::gil_scoped_release release;
               s.stop();
             }
             return pyJson(s.recordingJson());
           },
           "Stops every thread (motors halted), finishes the recording; returns its summary.")
      .def("command",
           [](Session& s, const std::string& text) {
             CommandContext ctx;
             ctx.fyd = &s.fyd();
             const CommandMessage msg = parseCommand(text, ctx);
             if (msg.kind == CommandMessage::Kind::Hand) {
               const char* why = s.hand() ? s.hand()->setClosure(msg.closure_percent) : "no hand in this session";
               if (why) throw InputError("closure_percent", why);
               return;
             }
             if (msg.kind != CommandMessage::Kind::Command) throw InputError("type", "a device command, got " + showValue(msg.type));
             if (!s.loop().submit(msg.command)) throw InputError("message", "command queue full, try again");
           },
           py::arg("message"), "One command of the command language (JSON text); its reply comes from replies().")
      .def("replies",
           [](Session& s) {
             py::list out;
             CommandReply r;
             while (s.loop().popReply(r)) out.append(pyJson(replyJson(r, s.loop().limits())));
             return out;
           })
      .def("samples", &drainSamples, "The loop's samples since the last call: a dict of NumPy columns (SI).")
      .def("impedance", &drainImpedance, "The VSA's estimates since the last call: a dict of NumPy columns (SI; truth NaN on a device).")
      .def("wrenches", &drainWrenches, "The F/T samples since the last call: (stamps_s (n,), wrenches (n, 6): f N, m N m).")
      .def_property_readonly("ticks", [](const Session& s) { return s.loop().ticks(); })
      .def_property_readonly("recording", [](const Session& s) { return pyJson(s.recordingJson()); })
      .def("__enter__", [](Session& s) -> Session& { return s; })
      .def("__exit__", [](Session& s, py::args) {
             py::gil_scoped_release release;
             s.stop();
           });

  m.def("run_session",
        [](const Fyd2Model& f, const std::string& mode, bool improved, double reference, double duration_s,
           std::uint64_t seed, bool render_frames, int log_every) {
          SessionOptions o;
          o.mode = parseMode(mode, false);
          o.controller = improved ? Fyd2ControllerFamily::Improved : Fyd2ControllerFamily::Thesis;
          o.reference_SI = finite(reference, "reference");
          o.duration_s = finite(duration_s, "duration_s");
          if (o.duration_s > 3600.0) throw InputError("duration_s", "must be <= 3600 s");
          o.seed = seed;
          o.render_frames = render_frames;
          if (log_every < 1) throw InputError("log_every", "must be >= 1, got " + std::to_string(log_every));
          o.log_every = log_every;
          SessionResult r;
          {
            py::gil_scoped_release release;
            r = runSession(f, o);
          }
          py::dict log;
          log["t_s"] = fromStdVector(r.log.t_s);
          log["depth_mm"] = fromStdVector(r.log.depth_mm);
          log["force_N"] = fromStdVector(r.log.force_N);
          log["stretch_deg"] = fromStdVector(r.log.stretch_deg);
          log["stiffness_true_N_per_mm"] = fromStdVector(r.log.stiffness_true_N_per_mm);
          log["stiffness_reference_N_per_mm"] = fromStdVector(r.log.stiffness_reference_N_per_mm);
          log["pair_area_mm2"] = fromStdVector(r.log.pair_area_mm2);
          log["pair_force_N"] = fromStdVector(r.log.pair_force_N);
          log["pair_reference_area_mm2"] = fromStdVector(r.log.pair_reference_area_mm2);
          log["pair_t_s"] = fromStdVector(r.log.pair_t_s);
          py::dict d;
          d["log"] = log;
          d["stiffness_rmse_N_per_mm"] = r.stiffness_rmse_N_per_mm;
          d["stiffness_samples"] = r.stiffness_samples;
          d["within25_fraction"] = r.within25_fraction;
          d["area_rmse_mm2"] = r.area_rmse_mm2;
          d["area_rmsep"] = r.area_rmsep;
          d["fa_pairs"] = r.fa_pairs;
          d["safety"] = softness::toString(r.safety);
          d["presses"] = r.presses;
          return d;
        },
        py::arg("model"), py::arg("mode") = "stiffness", py::arg("improved") = false, py::arg("reference") = 0.0,
        py::arg("duration_s") = 10.0, py::arg("seed") = 1, py::arg("render_frames") = true, py::arg("log_every") = 10,
        "A tracking session on the simulated FYD-2 (ch. 5.3): mode 'stiffness' (sigma_r, N/m) or 'fa'\n"
        "(xi_r, N/m^4; 0 = the model's default), thesis or improved controller behind the safety supervisor.");
}

}  // namespace bioaware::python
