// bioaware.impedance: VSA models (3.10), (3.31)-(3.37), the RK4 simulator, and the impedance
// observers of sec. 3.4 (EKF (3.25)-(3.27) + stiffness (3.16)/(3.28)), over a log or step by step.
#include "bioaware/impedance/evaluation.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::impedance;

namespace {

constexpr int kColumns = 8;

ObserverKind parseKind(const std::string& kind) {
  if (kind == "decoupled") return ObserverKind::Decoupled;
  if (kind == "combined") return ObserverKind::Combined;
  throw InputError("kind", "expected 'decoupled' or 'combined', got " + showValue(kind));
}

const char* statusName(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::WarmingUp: return "warming_up";
    case StepStatus::RejectedNonFinite: return "rejected_non_finite";
    case StepStatus::Resynchronized: return "resynchronized";
  }
  return "unknown";
}

ImpedanceSample sampleFromRow(const double* r) {
  return ImpedanceSample{r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]};
}

/// N x 8 log array (columns LOG_COLUMNS) to samples. Non-finite cells are kept: the observers
/// reject such samples and count them (as in real time), they never misbehave on them.
std::vector<ImpedanceSample> logFromArray(const py::object& obj, const std::string& field) {
  DoubleArray a = asDoubleArray(obj, field);
  if (a.ndim() != 2 || a.shape(1) != kColumns) {
    throw InputError(field, "expected shape (n, 8) with columns t_s, q_rad, theta1_rad, theta2_rad, tau1_Nm, "
                            "tau2_Nm, tau_spring_Nm, tau_ext_Nm; got " + shapeText(a));
  }
  std::vector<ImpedanceSample> log(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) log[static_cast<std::size_t>(i)] = sampleFromRow(a.data(i, 0));
  return log;
}

py::array_t<double> logToArray(const std::vector<ImpedanceSample>& log) {
  py::array_t<double> out({static_cast<py::ssize_t>(log.size()), py::ssize_t{kColumns}});
  auto r = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto& s = log[i];
    const double row[kColumns] = {s.t_s, s.q_rad, s.theta1_rad, s.theta2_rad, s.tau1_Nm, s.tau2_Nm,
                                  s.tau_spring_Nm, s.tau_ext_Nm};
    for (int j = 0; j < kColumns; ++j) r(static_cast<py::ssize_t>(i), j) = row[j];
  }
  return out;
}

py::dict estimateDict(const ImpedanceEstimate& e) {
  py::dict d;
  d["t_s"] = e.t_s;
  d["stiffness_Nm_per_rad"] = e.stiffness_Nm_per_rad;
  d["damping_Nms_per_rad"] = e.damping_Nms_per_rad;
  d["inertia_kgm2"] = e.inertia_kgm2;
  return d;
}

py::dict errorsDict(const ImpedanceErrors& e) {
  py::dict d;
  d["stiffness_mre"] = e.stiffness_mre;
  d["damping_mre"] = e.damping_mre;
  d["inertia_mre"] = e.inertia_mre;
  return d;
}

template <class F>
py::array_t<double> column(const EstimateSeries& s, F f) {
  py::array_t<double> out(static_cast<py::ssize_t>(s.estimates.size()));
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < s.estimates.size(); ++i) d[i] = f(s.estimates[i]);
  return out;
}

}  // namespace

void bindImpedance(py::module_& m) {
  m.attr("LOG_COLUMNS") = impedanceLogColumns();

  py::class_<VsaModel>(m, "VsaModel", "An immutable VSA (3.10): link I, N; motors B1, D1, B2, D2; AwAS or agonist-antagonist.")
      .def_readonly("name", &VsaModel::name)
      .def_property_readonly("kind", [](const VsaModel& v) { return toString(v.kind); })
      .def_readonly("I", &VsaModel::I_kg_m2).def_readonly("N", &VsaModel::N_N_m_s_per_rad)
      .def_readonly("B1", &VsaModel::B1_kg_m2).def_readonly("D1", &VsaModel::D1_N_m_s_per_rad)
      .def_readonly("B2", &VsaModel::B2_kg_m2).def_readonly("D2", &VsaModel::D2_N_m_s_per_rad)
      .def_readonly("k_s", &VsaModel::k_s_N_per_m).def_readonly("r0", &VsaModel::r0_m).def_readonly("n", &VsaModel::n_m_per_rad)
      .def_readonly("r_min", &VsaModel::r_min_m).def_readonly("K_cubic", &VsaModel::K_cubic_N_m_per_rad3)
      .def_readonly("torque_full_scale_Nm", &VsaModel::torque_full_scale_Nm);

  py::class_<ImpedanceObserverConfig>(m, "ObserverConfig", "Tuning of an impedance observer (sec. 3.4-3.5).")
      .def_readonly("sample_time_s", &ImpedanceObserverConfig::sample_time_s)
      .def_property("B1", [](const ImpedanceObserverConfig& c) { return c.B1_kg_m2; },
                    [](ImpedanceObserverConfig& c, double v) { c.B1_kg_m2 = positive(v, "B1"); },
                    "Motor 1 inertia, kg m^2 (spring_torque 'motor_equation').")
      .def_property("D1", [](const ImpedanceObserverConfig& c) { return c.D1_N_m_s_per_rad; },
                    [](ImpedanceObserverConfig& c, double v) {
                      if (!(v >= 0.0) || !std::isfinite(v)) throw InputError("D1", "must be >= 0, got " + showValue(v));
                      c.D1_N_m_s_per_rad = v;
                    })
      .def_property("spring_torque",
                    [](const ImpedanceObserverConfig& c) {
                      return c.spring_torque == SpringTorqueSource::Sensor ? "sensor" : "motor_equation";
                    },
                    [](ImpedanceObserverConfig& c, const std::string& s) {
                      if (s == "sensor") c.spring_torque = SpringTorqueSource::Sensor;
                      else if (s == "motor_equation") c.spring_torque = SpringTorqueSource::MotorEquation;
                      else throw InputError("spring_torque", "expected 'sensor' or 'motor_equation', got " + showValue(s));
                    },
                    "Where Sigma comes from: 'sensor' (tau_spring) or 'motor_equation' (second of (3.10)).");

  py::class_<VsaExperiment>(m, "VsaExperiment", "A models/vsa/*.yaml file: model, simulated experiment, both tunings.")
      .def_readonly("model", &VsaExperiment::model)
      .def_readonly("baseline", &VsaExperiment::baseline)
      .def_readonly("improved", &VsaExperiment::improved)
      .def_property_readonly("duration_s", [](const VsaExperiment& e) { return e.simulation.duration_s; })
      .def_property_readonly("sample_time_s", [](const VsaExperiment& e) { return e.simulation.sample_time_s; })
      .def_property_readonly("seed", [](const VsaExperiment& e) { return e.simulation.seed; });

  m.def("load_vsa_experiment", [](const std::string& path) { return loadVsaExperiment(modelFile(path)); },
        py::arg("path"), "Reads models/vsa/awas.yaml-style files: a path or a model name ('awas').");
  m.def("load_observer_config",
        [](const std::string& path, double T) {
          const double dt = positive(T, "sample_time_s");
          return loadObserverConfig(modelFile(path), dt);
        },
        py::arg("path"), py::arg("sample_time_s"), "Reads an observer map (e.g. models/vsa/observer_default.yaml).");

  py::class_<SimulatedRun>(m, "SimulatedRun", "A sampled run: the sensor log (n x 8, LOG_COLUMNS) and the truth.")
      .def_property_readonly("log", [](const SimulatedRun& r) { return logToArray(r.log); })
      .def_property_readonly("stiffness_true_Nm_per_rad", [](const SimulatedRun& r) { return fromStdVector(r.stiffness_true_Nm_per_rad); })
      .def_readonly("inertia_true_kgm2", &SimulatedRun::inertia_true_kgm2)
      .def_readonly("damping_true_Nms_per_rad", &SimulatedRun::damping_true_Nms_per_rad)
      .def("__len__", [](const SimulatedRun& r) { return r.log.size(); });

  m.def("simulate",
        [](const VsaExperiment& e, const py::object& duration_s, const py::object& seed) {
          SimulationConfig c = e.simulation;
          if (!duration_s.is_none()) c.duration_s = positive(duration_s.cast<double>(), "duration_s");
          if (!seed.is_none()) {
            const long long s = seed.cast<long long>();
            if (s < 0) throw InputError("seed", "must be >= 0, got " + std::to_string(s));
            c.seed = static_cast<std::uint64_t>(s);
          }
          py::gil_scoped_release release;
          return simulate(e.model, c);
        },
        py::arg("experiment"), py::arg("duration_s") = py::none(), py::arg("seed") = py::none(),
        "RK4 simulation of (3.10) under the experiment's torques, sampled through 14-bit encoders and noisy\n"
        "torque sensors (seeded).");

  py::class_<EstimateSeries>(m, "EstimateSeries", "Estimates in time order, one per sample once the observer is warm.")
      .def_property_readonly("t_s", [](const EstimateSeries& s) { return column(s, [](const auto& e) { return e.t_s; }); })
      .def_property_readonly("stiffness_Nm_per_rad",
                             [](const EstimateSeries& s) { return column(s, [](const auto& e) { return e.stiffness_Nm_per_rad; }); })
      .def_property_readonly("damping_Nms_per_rad",
                             [](const EstimateSeries& s) { return column(s, [](const auto& e) { return e.damping_Nms_per_rad; }); })
      .def_property_readonly("inertia_kgm2",
                             [](const EstimateSeries& s) { return column(s, [](const auto& e) { return e.inertia_kgm2; }); })
      .def_readonly("lag", &EstimateSeries::lag)
      .def_readonly("rejected", &EstimateSeries::rejected)
      .def("__len__", [](const EstimateSeries& s) { return s.estimates.size(); });

  m.def("run_observer",
        [](const std::string& kind, const ImpedanceObserverConfig& config, const py::object& log) {
          const ObserverKind k = parseKind(kind);
          std::vector<ImpedanceSample> samples =
              py::isinstance<SimulatedRun>(log) ? log.cast<const SimulatedRun&>().log : logFromArray(log, "log");
          py::gil_scoped_release release;
          return runObserver(k, config, samples);
        },
        py::arg("kind"), py::arg("config"), py::arg("log"),
        "Runs the 'decoupled' (3.25)-(3.30) or 'combined' (3.22)-(3.24) observer over a log (n x 8 array in\n"
        "LOG_COLUMNS order, or a SimulatedRun). Non-finite rows are rejected and counted.");
  m.def("mean_relative_errors",
        [](const EstimateSeries& s, const SimulatedRun& run, double T, double start) {
          return errorsDict(meanRelativeErrors(s, run, positive(T, "sample_time_s"), finite(start, "start_s")));
        },
        py::arg("series"), py::arg("run"), py::arg("sample_time_s"), py::arg("start_s"),
        "Mean |estimate - truth| / |truth| after start_s: the figure of merit of figs. 3.5 and 3.7.");

  py::class_<ImpedanceObserver>(m, "ImpedanceObserver", "Step-by-step observer; step() never throws nor allocates.")
      .def(py::init([](const std::string& kind, const ImpedanceObserverConfig& c) {
             return ImpedanceObserver(parseKind(kind), c);
           }),
           py::arg("kind"), py::arg("config"))
      .def("step",
           [](ImpedanceObserver& o, double t, double q, double th1, double th2, double tau1, double tau2,
              double tau_spring, double tau_ext) {
             return statusName(o.step(ImpedanceSample{t, q, th1, th2, tau1, tau2, tau_spring, tau_ext}));
           },
           py::arg("t_s"), py::arg("q_rad"), py::arg("theta1_rad"), py::arg("theta2_rad"), py::arg("tau1_Nm"),
           py::arg("tau2_Nm"), py::arg("tau_spring_Nm"), py::arg("tau_ext_Nm"),
           "One sample; returns 'ok', 'warming_up', 'rejected_non_finite' or 'resynchronized' (a time-stamp jump).")
      .def("step_row",
           [](ImpedanceObserver& o, const py::object& row) {
             const DoubleArray a = asDoubleArray(row, "row");
             if (a.ndim() != 1 || a.shape(0) != kColumns) throw InputError("row", "expected shape (8,), got " + shapeText(a));
             return statusName(o.step(sampleFromRow(a.data())));
           },
           py::arg("row"), "One log row (8 values in LOG_COLUMNS order).")
      .def("estimate", [](const ImpedanceObserver& o) { return estimateDict(o.estimate()); })
      .def_property_readonly("lag", &ImpedanceObserver::lag)
      .def_property_readonly("rejected_samples", &ImpedanceObserver::rejectedSamples)
      .def_property_readonly("covariance_repairs", &ImpedanceObserver::covarianceRepairs);

  m.def("read_impedance_log", [](const std::string& path) { return logToArray(readImpedanceLog(path)); },
        py::arg("path"), "A log CSV as an n x 8 array (LOG_COLUMNS); ValueError names file, line, column.");
  m.def("write_impedance_log",
        [](const std::string& path, const py::object& log) { writeImpedanceLog(path, logFromArray(log, "log")); },
        py::arg("path"), py::arg("log"));

  m.def("lever_arm", [](const VsaModel& v, const DArg& th2) { return py::vectorize([&v](double t) { return leverArm(v, t); })(th2); },
        py::arg("model"), py::arg("theta2_rad"),
        "AwAS lever arm (3.34) r = r0 - n theta2, held at its end stops (m).");
  m.def("elastic_torque",
        [](const VsaModel& v, const DArg& q, const DArg& t1, const DArg& t2) {
          return py::vectorize([&v](double a, double b, double c) { return elasticTorque(v, a, b, c); })(q, t1, t2);
        },
        py::arg("model"), py::arg("q_rad"), py::arg("theta1_rad"),
        py::arg("theta2_rad"), "Sigma of (3.10): (3.32) or K1 + K2 (3.37), N m; vectorised.");
  m.def("link_stiffness",
        [](const VsaModel& v, const DArg& q, const DArg& t1, const DArg& t2) {
          return py::vectorize([&v](double a, double b, double c) { return linkStiffness(v, a, b, c); })(q, t1, t2);
        },
        py::arg("model"), py::arg("q_rad"), py::arg("theta1_rad"),
        py::arg("theta2_rad"), "dSigma/dq at fixed motor angles (3.33), N m/rad; vectorised.");
  m.def("vsa_dynamics",
        [](const VsaModel& v, const py::object& x, double tau1, double tau2, double tau_ext) {
          const VsaState s = vector(x, "x", 6);
          return toVectorArray(vsaDynamics(v, s, finite(tau1, "tau1_Nm"), finite(tau2, "tau2_Nm"), finite(tau_ext, "tau_ext_Nm")));
        },
        py::arg("model"), py::arg("x"), py::arg("tau1_Nm"), py::arg("tau2_Nm"), py::arg("tau_ext_Nm"),
        "dx/dt of (3.10) for x = [q, dq, theta1, dtheta1, theta2, dtheta2].");
}

}  // namespace bioaware::python
