// `bioaware impedance observe --log FILE.csv --motor-inertia B1 --motor-damping D1
// [--observer decoupled|combined] --out EST.csv [--json]`: runs an impedance observer over a log;
// `bioaware impedance simulate --model M.yaml --out LOG.csv [--faults PLAN]`: writes such a log from a model;
// `bioaware impedance search-regime --model M [--quick] [--out CELLS.csv]`: the thesis-regime search.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <functional>
#include <memory>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/impedance/faulty_sensors.hpp"
#include "bioaware/impedance/plausibility.hpp"
#include "bioaware/impedance/regime_search.hpp"
#include "bioaware/reproduce/impedance_json.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "progress.hpp"

namespace bioaware::cli {
namespace {

struct ObserveOptions {
  std::string log, out, truth, observer = "decoupled", spring_torque = "motor_equation";
  std::string config = "observer_default";
  double B1 = 0.0, D1 = 0.0;
  bool json = false;
};

void observe(const ObserveOptions& o) {
  using namespace impedance;
  if (!(o.B1 > 0.0) || !std::isfinite(o.B1)) throw InputError("--motor-inertia", "must be > 0 kg m^2, got " + showValue(o.B1));
  if (!(o.D1 >= 0.0) || !std::isfinite(o.D1)) throw InputError("--motor-damping", "must be >= 0 N m s/rad, got " + showValue(o.D1));
  const auto log = readImpedanceLog(o.log);
  // The sample time: the median step (the mean would be stretched by samples a device dropped).
  std::vector<double> steps(log.size() - 1);
  for (std::size_t i = 1; i < log.size(); ++i) steps[i - 1] = log[i].t_s - log[i - 1].t_s;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double T = steps[steps.size() / 2];
  // What was given, checked before anything is computed from it: a sample time in ms or
  // angles in degrees give numbers that look like estimates but cannot be.
  Plausibility check;
  checkLog(log, T, check);
  for (const auto& w : check.warnings) std::cerr << "warning: " << o.log << ": " << w << '\n';
  auto config = loadObserverConfig(modelFile(o.config, "--config"), T);
  config.B1_kg_m2 = o.B1;
  config.D1_N_m_s_per_rad = o.D1;
  config.spring_torque = o.spring_torque == "sensor" ? SpringTorqueSource::Sensor : SpringTorqueSource::MotorEquation;
  const ObserverKind kind = o.observer == "combined" ? ObserverKind::Combined : ObserverKind::Decoupled;
  const int window = config.derivative.kind == DerivativeKind::SavitzkyGolay ? 2 * config.derivative.half_window + 1 : 4;
  if (static_cast<int>(log.size()) < window) {
    throw InputError(o.log, "needs at least " + std::to_string(window) + " rows for the derivative window, got " +
                                std::to_string(log.size()));
  }
  const ImpedanceTruth truth = o.truth.empty() ? ImpedanceTruth{} : readImpedanceTruth(o.truth);  // bad files first
  const auto series = runObserver(kind, config, log);
  if (series.estimates.empty()) throw InputError(o.log, "the observer produced no estimate");
  // And what came out: a wrong B1 gives a negative inertia over the whole log.
  const std::size_t from_log = check.warnings.size();
  checkEstimates(series, check);
  for (std::size_t i = from_log; i < check.warnings.size(); ++i) std::cerr << "warning: " << o.log << ": " << check.warnings[i] << '\n';
  if (check.certainly_wrong) {
    throw InputError(o.log, "the estimates cannot be right: " + check.wrong_reason + " (no estimate written; motor inertia " +
                                showValue(o.B1) + ", damping " + showValue(o.D1) + ")");
  }
  CsvWriter w(o.out, {"t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"}, 1000);
  for (const auto& e : series.estimates) w.row({e.t_s, e.stiffness_Nm_per_rad, e.damping_Nms_per_rad, e.inertia_kgm2});
  w.flush();
  const auto& last = series.estimates.back();
  Json result = {{"samples", log.size()},
                 {"skipped_samples", series.rejected},
                 {"sample_time_s", T},
                 {"final",
                  {{"stiffness_Nm_per_rad", numberOrNull(last.stiffness_Nm_per_rad)},
                   {"damping_Nms_per_rad", numberOrNull(last.damping_Nms_per_rad)},
                   {"inertia_kgm2", numberOrNull(last.inertia_kgm2)}}},
                 {"warnings", check.warnings}};
  if (!o.truth.empty()) {
    // Scored as the reproduce report scores the thesis's figures 3.5 and 3.7 (docs/impedance.md).
    long scored = 0;
    const ImpedanceErrors e = meanRelativeErrors(series, truth, impedance::kScoreStart_s, &scored);
    if (scored == 0) throw InputError("--truth", "no estimate falls within the truth's time span after " + showValue(impedance::kScoreStart_s) + " s");
    result["errors"] = {{"stiffness_mre", e.stiffness_mre}, {"damping_mre", e.damping_mre}, {"inertia_mre", e.inertia_mre},
                        {"start_s", impedance::kScoreStart_s}, {"scored_estimates", scored}};
  }
  if (series.rejected > 0)
    std::cerr << "impedance: " << series.rejected << " samples with gaps (empty cells) skipped, the observer holding its state\n";
  if (!o.json) {
    std::cerr << "impedance: " << series.estimates.size() << " estimates written to " << o.out << " (latency "
              << series.lag << " samples)\n";
  }
  emit(result, o.json);
}

struct SimulateOptions {
  std::string model, out, truth, faults;
  double duration_s = 0.0;
  long seed = -1;
  bool json = false;
};

void simulateLog(const SimulateOptions& o) {
  using namespace impedance;
  auto e = loadVsaExperiment(modelFile(o.model, "--model"));
  if (o.duration_s > 0.0) e.simulation.duration_s = o.duration_s;
  if (o.seed >= 0) e.simulation.seed = static_cast<std::uint64_t>(o.seed);
  checkSimulationSize(e.simulation, o.duration_s > 0.0 ? "--duration" : o.model + ": experiment.duration_s");
  const FaultPlan plan = o.faults.empty() ? FaultPlan{} : loadFaultPlan(o.faults);  // bad plans before the run
  const StopListener polling;  // SIGINT/SIGTERM: the log simulated so far is written
  Progress progress("impedance simulate");
  const auto run = simulate(e.model, e.simulation, std::ref(progress));
  Json faults;
  if (o.faults.empty()) {
    writeImpedanceLog(o.out, run.log);
  } else {
    // The sensors behind a fault plan (docs/faults.md); the truth stays the true one.
    const auto faulty = applyFaults(run.log, plan, e.simulation.sample_time_s);
    writeImpedanceLog(o.out, faulty.samples);
    faults = {{"plan", o.faults}, {"delivered", faulty.samples.size()}, {"dropped", run.log.size() - faulty.samples.size()}};
  }
  double lo = INFINITY, hi = -INFINITY;
  for (double k : run.stiffness_true_Nm_per_rad) {
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  if (!o.truth.empty()) {
    CsvWriter w(o.truth, {"t_s", "stiffness_Nm_per_rad", "damping_Nms_per_rad", "inertia_kgm2"}, 1000);
    for (std::size_t i = 0; i < run.log.size(); ++i) {
      w.row({run.log[i].t_s, run.stiffness_true_Nm_per_rad[i], run.damping_true_Nms_per_rad, run.inertia_true_kgm2});
    }
  }
  Json result = {{"samples", run.log.size()},
                 {"model", e.model.name},
                 {"stiffness_range_Nm_per_rad", {lo, hi}},
                 {"damping_Nms_per_rad", e.model.N_N_m_s_per_rad},
                 {"inertia_kgm2", e.model.I_kg_m2},
                 {"motor_inertia_kgm2", e.model.B1_kg_m2},
                 {"motor_damping_Nms_per_rad", e.model.D1_N_m_s_per_rad}};
  if (!faults.is_null()) result["faults"] = faults;
  result["signal"] = run.stopped ? stopSignal() : 0;
  if (run.stopped)
    std::cerr << "impedance simulate: stopped at t = " << (run.log.empty() ? 0.0 : run.log.back().t_s) << " s; the log so far is written\n";
  emit(result, o.json);
}

struct SearchOptions {
  std::string model, out;
  bool quick = false, json = false;
  int threads = 2;
  double factor = 2.5;
};

void searchRegime(const SearchOptions& o) {
  using namespace impedance;
  if (o.threads < 1 || o.threads > 64) throw InputError("--threads", "must be in [1, 64], got " + showValue(o.threads));
  const std::string path = modelFile(o.model, "--model");
  const auto e = loadVsaExperiment(path);
  const ThesisFigure thesis = loadThesisFigure(path);
  const ImpedanceRegime base = baseRegime(e, "search");
  const RegimeGrid grid = loadRegimeGrid(path, base, o.quick);
  std::cerr << "search-regime: " << grid.size() << " cells on " << o.threads << " threads\n";
  const RegimeSearch s = searchRegimes(e, base, grid, thesis.mre, o.factor, o.threads, &std::cerr);
  if (!o.out.empty()) writeRegimeSearchCsv(o.out, s);
  long reproduced = 0, both = 0;
  for (const auto& c : s.cells) {
    reproduced += c.score.reproduced;
    both += c.score.reproduced && c.score.improved_half;
  }
  Json result = {{"model", e.model.name},
                 {"figure", thesis.id},
                 {"thesis", {{"stiffness_mre", thesis.mre.stiffness_mre},
                             {"damping_mre", thesis.mre.damping_mre},
                             {"inertia_mre", thesis.mre.inertia_mre}}},
                 {"factor", o.factor},
                 {"cells", s.cells.size()},
                 {"reproduced", reproduced},
                 {"reproduced_and_improved_half", both},
                 {"best", s.best >= 0 ? reproduce::regimeCellToJson(s.cells[s.best]) : Json(nullptr)},
                 {"closest", s.closest >= 0 ? reproduce::regimeCellToJson(s.cells[s.closest]) : Json(nullptr)}};
  if (!o.json) {
    std::cerr << "search-regime: " << reproduced << " of " << s.cells.size() << " cells reproduce " << thesis.id
              << " within a factor " << o.factor << ", " << both << " with ours at most half\n";
  }
  emit(result, o.json);
}

}  // namespace

void addImpedance(CLI::App& app) {
  auto* cmd = app.add_subcommand("impedance", "Impedance observers for variable stiffness actuators (thesis ch. 3)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ObserveOptions>();
  auto* obs = cmd->add_subcommand("observe", "Run an impedance observer over a recorded VSA log");
  obs->add_option("--log", o->log, "Log CSV: t_s,q_rad,theta1_rad,theta2_rad,tau1_Nm,tau2_Nm,tau_spring_Nm,tau_ext_Nm")
      ->required();
  obs->add_option("--motor-inertia", o->B1, "B1: link-motor inertia (reflected), kg m^2")->required();
  obs->add_option("--motor-damping", o->D1, "D1: link-motor damping (reflected), N m s/rad")->required();
  obs->add_option("--observer", o->observer, "decoupled (3.25)-(3.30) or combined (3.22)-(3.24)")
      ->check(CLI::IsMember({"decoupled", "combined"}))
      ->capture_default_str();
  obs->add_option("--spring-torque", o->spring_torque,
                  "Sigma for the decoupled stiffness update: motor_equation (B1, D1, tau1) or sensor (tau_spring_Nm)")
      ->check(CLI::IsMember({"motor_equation", "sensor"}))
      ->capture_default_str();
  obs->add_option("--config", o->config, "Observer tuning YAML (format of models/vsa/observer_default.yaml)")
      ->capture_default_str();
  obs->add_option("--out", o->out, "Estimates CSV: t_s,stiffness_Nm_per_rad,damping_Nms_per_rad,inertia_kgm2")
      ->required();
  obs->add_option("--truth", o->truth, "Truth CSV (from `impedance simulate --truth`): score the estimates by their mean relative errors");
  obs->add_flag("--json", o->json, "Print {samples, skipped_samples, sample_time_s, final, warnings[, errors]} as one JSON object");
  obs->callback([o] { observe(*o); });

  auto so = std::make_shared<SimulateOptions>();
  auto* sim = cmd->add_subcommand("simulate", "Simulate a VSA model's experiment (models/vsa/*.yaml) into a log CSV");
  sim->add_option("--model", so->model, "Model: a YAML file or a model name, e.g. awas or agonist_antagonist")->required();
  sim->add_option("--out", so->out, "Log CSV in the format `impedance observe` reads")->required();
  sim->add_option("--truth", so->truth, "Optional CSV of the true stiffness, damping and inertia");
  sim->add_option("--duration", so->duration_s, "Duration, s (default: the model file's)")->check(CLI::PositiveNumber);
  sim->add_option("--seed", so->seed, "Noise seed (default: the model file's)")->check(CLI::NonNegativeNumber);
  sim->add_option("--faults", so->faults,
                  "Fault plan YAML/JSON applied to the sensors (docs/faults.md; channels: the log's columns)");
  sim->add_flag("--json", so->json, "Print the summary as one JSON object");
  sim->callback([so] { simulateLog(*so); });

  auto ro = std::make_shared<SearchOptions>();
  auto* search = cmd->add_subcommand(
      "search-regime",
      "Search the regimes the thesis leaves open for one where its observers reach its figs. 3.5/3.7 (docs/impedance.md)");
  search->add_option("--model", ro->model, "Model with a regime_search grid: awas, agonist_antagonist or a YAML file")
      ->required();
  search->add_option("--out", ro->out, "CSV with one row per cell (regime, MREs, verdicts)");
  search->add_option("--threads", ro->threads, "Worker threads")->capture_default_str();
  search->add_option("--factor", ro->factor, "A baseline MRE reproduces the thesis's within this factor")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  search->add_flag("--quick", ro->quick, "The small grid of regime_search.quick (tests)");
  search->add_flag("--json", ro->json, "Print the summary (counts, best and closest cell) as one JSON object");
  search->callback([ro] { searchRegime(*ro); });
}

}  // namespace bioaware::cli
