// bioaware.impedance: VSA models (3.10), (3.31)-(3.37), the RK4 simulator, and the impedance
// observers of sec. 3.4 (EKF (3.25)-(3.27) + stiffness (3.16)/(3.28)), over a log or step by step;
// observe / simulate_experiment / search_regime are the CLI's commands on the typed calls.
#include "bioaware/impedance/json.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::impedance;

namespace {

constexpr int kColumns = 8;

ObserverKind parseKind(const std::string& kind) { return parseObserverKind(kind, "kind"); }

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

/// A log argument: an n x 8 array (LOG_COLUMNS), a SimulatedRun, or a log CSV's path.
std::vector<ImpedanceSample> logArgument(const py::object& log, const std::string& field) {
  if (py::isinstance<SimulatedRun>(log)) return log.cast<const SimulatedRun&>().log;
  if (py::isinstance<py::str>(log)) return readImpedanceLog(log.cast<std::string>());
  return logFromArray(log, field);
}

/// A truth argument: None, a truth CSV's path, or the SimulatedRun whose truth it is.
std::optional<ImpedanceTruth> truthArgument(const py::object& truth) {
  if (truth.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(truth)) return readImpedanceTruth(truth.cast<std::string>());
  if (py::isinstance<SimulatedRun>(truth)) {
    const SimulatedRun& run = truth.cast<const SimulatedRun&>();
    ImpedanceTruth t;
    t.t_s.reserve(run.log.size());
    for (const auto& s : run.log) t.t_s.push_back(s.t_s);
    t.stiffness_Nm_per_rad = run.stiffness_true_Nm_per_rad;
    t.damping_Nms_per_rad.assign(run.log.size(), run.damping_true_Nms_per_rad);
    t.inertia_kgm2.assign(run.log.size(), run.inertia_true_kgm2);
    return t;
  }
  throw InputError("truth", "expected None, a truth CSV's path or a SimulatedRun");
}

/// Every warning of a result as a Python UserWarning (warnings.warn), as the CLI prints them on stderr.
void warnEach(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) {
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0) throw py::error_already_set();
  }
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
      .def_property("spring_torque", [](const ImpedanceObserverConfig& c) { return toString(c.spring_torque); },
                    [](ImpedanceObserverConfig& c, const std::string& s) {
                      c.spring_torque = parseSpringTorqueSource(s, "spring_torque");
                    },
                    "Where Sigma comes from: 'sensor' (tau_spring) or 'motor_equation' (second of (3.10)).")
      .def_property_readonly("derivative", [](const ImpedanceObserverConfig& c) { return toString(c.derivative.kind); })
      .def_property_readonly("stiffness_law", [](const ImpedanceObserverConfig& c) { return toString(c.stiffness.law); });

  py::class_<ObserverTuning>(m, "ObserverTuning",
                             "A tuning as `impedance observe --config` reads it: `config`, and `model` (the VSA of a\n"
                             "model file, whose observers.improved and motor B1, D1 the config is; None for a bare map).")
      .def_readonly("config", &ObserverTuning::config)
      .def_readonly("model", &ObserverTuning::model);
  m.def("load_observer_tuning", [](const std::string& path) { return loadObserverTuning(modelFile(path)); },
        py::arg("path_or_name"),
        "A bare observer map (models/vsa/observer_default.yaml) or a VSA model ('agonist_antagonist'): its tuned observer.");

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
          SimulateRequest r;
          r.experiment = e;
          if (!duration_s.is_none()) r.duration_s = duration_s.cast<double>();
          if (!seed.is_none()) r.seed = seed.cast<std::int64_t>();
          py::gil_scoped_release release;
          return simulateExperiment(r).run;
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
          ObserveRequest r;
          r.observer = parseKind(kind);
          r.config = config;
          r.log = logArgument(log, "log");
          ObserveResult out = withoutGil([&] { return observe(r); });
          warnEach(out.warnings);
          return std::move(out.series);
        },
        py::arg("kind"), py::arg("config"), py::arg("log"),
        "Runs the 'decoupled' (3.25)-(3.30) or 'combined' (3.22)-(3.24) observer over a log (n x 8 array in\n"
        "LOG_COLUMNS order, a SimulatedRun or a log CSV's path) with `impedance observe`'s rules: the log's\n"
        "median step as sample time (the config's when they agree), the derivative window, B1 and D1 for\n"
        "spring_torque 'motor_equation', estimates that cannot be as UserWarnings, ValueError when they\n"
        "certainly cannot be right. Non-finite rows are rejected and counted.");
  m.def("observe",
        [](const py::object& log, const py::object& config, const std::string& observer, const py::object& B1,
           const py::object& D1, const py::object& spring_torque, const py::object& model, const py::object& truth,
           const std::string& log_name) {
          ObserveRequest r;
          r.observer = parseKind(observer);
          if (py::isinstance<py::str>(config)) {
            ObserverTuning t = loadObserverTuning(modelFile(config.cast<std::string>()));
            r.config = t.config;
            r.model = std::move(t.model);
          } else {
            r.config = config.cast<ImpedanceObserverConfig>();
          }
          // Given here: overrides the tuning; not given: the tuning's (as the CLI's options).
          if (!B1.is_none()) r.config.B1_kg_m2 = B1.cast<double>();
          if (!D1.is_none()) r.config.D1_N_m_s_per_rad = D1.cast<double>();
          if (!spring_torque.is_none()) r.config.spring_torque = parseSpringTorqueSource(spring_torque.cast<std::string>(), "spring_torque");
          if (!model.is_none()) r.model = model.cast<VsaModel>();
          r.log = logArgument(log, "log");
          r.log_name = log_name;
          r.truth = truthArgument(truth);
          ObserveResult out = withoutGil([&] { return observe(r); });
          py::dict d = fromJsonTree(toJson(out));
          d["series"] = py::cast(std::move(out.series));
          return d;
        },
        py::arg("log"), py::arg("config") = "observer_default", py::arg("observer") = "decoupled",
        py::arg("motor_inertia_kgm2") = py::none(), py::arg("motor_damping_Nms_per_rad") = py::none(),
        py::arg("spring_torque") = py::none(), py::arg("model") = py::none(), py::arg("truth") = py::none(),
        py::arg("log_name") = "log",
        "`impedance observe`: the log (n x 8 array, SimulatedRun or CSV path) through the observer of `config`\n"
        "(a tuning file or model name, whose model then judges the estimates, or an ObserverConfig);\n"
        "motor_inertia_kgm2, motor_damping_Nms_per_rad and spring_torque override it when given. Returns the\n"
        "CLI's JSON object as a dict (samples, skipped_samples, sample_time_s, final, warnings[, errors with a\n"
        "truth: a truth CSV path or the SimulatedRun]) and 'series' (EstimateSeries). ValueError names the field.");
  m.def("simulate_experiment",
        [](const py::object& experiment, const py::object& duration_s, const py::object& seed, const py::object& faults) {
          SimulateRequest r;
          if (py::isinstance<py::str>(experiment)) {
            r.experiment_name = experiment.cast<std::string>();
            r.experiment = loadVsaExperiment(modelFile(r.experiment_name));
          } else {
            r.experiment = experiment.cast<VsaExperiment>();
          }
          if (!duration_s.is_none()) r.duration_s = duration_s.cast<double>();
          if (!seed.is_none()) r.seed = seed.cast<std::int64_t>();
          if (!faults.is_none()) {
            r.faults_name = faults.cast<std::string>();
            r.faults = loadFaultPlan(r.faults_name);
          }
          SimulateResult out = withoutGil([&] { return simulateExperiment(r); });
          py::dict d = fromJsonTree(toJson(out));
          d["log"] = logToArray(out.sensorLog());
          d["run"] = py::cast(std::move(out.run));
          return d;
        },
        py::arg("experiment"), py::arg("duration_s") = py::none(), py::arg("seed") = py::none(),
        py::arg("faults") = py::none(),
        "`impedance simulate`: the experiment (a VsaExperiment, or a model path or name), its sensors behind\n"
        "the fault plan file `faults` if given. Returns the CLI's JSON object as a dict, with 'log' (n x 8, what\n"
        "the sensors delivered) and 'run' (the SimulatedRun: the true log and truth).");
  m.def("search_regime",
        [](const std::string& model, bool quick, double factor, int threads, const py::object& out_csv) {
          RegimeSearchRequest r;
          r.model_path = modelFile(model);
          r.quick = quick;
          r.factor = factor;
          r.threads = threads;
          RegimeSearchSummary s = withoutGil([&] { return searchRegime(r); });
          if (!out_csv.is_none()) writeRegimeSearchCsv(out_csv.cast<std::string>(), s.search);
          py::dict d = fromJsonTree(toJson(s));
          py::list rows;
          for (const auto& c : s.search.cells) rows.append(fromJsonTree(toJson(c)));
          d["rows"] = rows;
          return d;
        },
        py::arg("model"), py::arg("quick") = false, py::arg("factor") = 2.5, py::arg("threads") = 2,
        py::arg("out_csv") = py::none(),
        "`impedance search-regime`: the model file's regime_search grid (quick: its quick map). Returns the CLI's\n"
        "JSON object as a dict with 'rows' (every cell, in grid order); out_csv also writes the CLI's CSV.");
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
             return toString(o.step(ImpedanceSample{t, q, th1, th2, tau1, tau2, tau_spring, tau_ext}));
           },
           py::arg("t_s"), py::arg("q_rad"), py::arg("theta1_rad"), py::arg("theta2_rad"), py::arg("tau1_Nm"),
           py::arg("tau2_Nm"), py::arg("tau_spring_Nm"), py::arg("tau_ext_Nm"),
           "One sample; returns 'ok', 'warming_up', 'rejected_non_finite' or 'resynchronized' (a time-stamp jump).")
      .def("step_row",
           [](ImpedanceObserver& o, const py::object& row) {
             const DoubleArray a = asDoubleArray(row, "row");
             if (a.ndim() != 1 || a.shape(0) != kColumns) throw InputError("row", "expected shape (8,), got " + shapeText(a));
             return toString(o.step(sampleFromRow(a.data())));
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
  m.def("write_impedance_estimates", &writeImpedanceEstimates, py::arg("path"), py::arg("series"),
        "The estimate CSV of `impedance observe --out` (t_s, stiffness_Nm_per_rad, damping_Nms_per_rad, inertia_kgm2).");
  m.def("read_impedance_estimates", &readImpedanceEstimates, py::arg("path"),
        "An estimate CSV back as an EstimateSeries (an empty cell: NaN).");
  m.def("write_impedance_truth", [](const std::string& path, const SimulatedRun& run) { writeImpedanceTruth(path, run); },
        py::arg("path"), py::arg("run"), "The truth CSV of `impedance simulate --truth`.");
  m.def("read_impedance_truth",
        [](const std::string& path) {
          const ImpedanceTruth t = readImpedanceTruth(path);
          py::dict d;
          d["t_s"] = fromStdVector(t.t_s);
          d["stiffness_Nm_per_rad"] = fromStdVector(t.stiffness_Nm_per_rad);
          d["damping_Nms_per_rad"] = fromStdVector(t.damping_Nms_per_rad);
          d["inertia_kgm2"] = fromStdVector(t.inertia_kgm2);
          return d;
        },
        py::arg("path"), "A truth CSV as a dict of arrays (its columns).");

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
