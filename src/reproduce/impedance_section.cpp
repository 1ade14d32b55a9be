// Reproduction of thesis ch. 3: the impedance observers on the simulated AwAS (fig. 3.5) and
// agonist-antagonist (fig. 3.7) actuators, baseline vs improved, and the robustness study.
#include <cmath>
#include <random>
#include <string>

#include "bioaware/impedance/evaluation.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/reproduce/sections.hpp"

namespace bioaware::reproduce {
namespace {

using namespace impedance;

std::string vsaModel(const std::string& file) { return findModel("vsa/" + file).string(); }
constexpr double kStartup_s = kScoreStart_s;  // the MRE ignores the first second (docs/impedance.md)
constexpr double kConvergedBelow = 0.10;   // robustness: converged if every tail MRE < 10 %

Json errorsJson(const ImpedanceErrors& e) {
  return {{"stiffness_mre", numberOrNull(e.stiffness_mre)},
          {"damping_mre", numberOrNull(e.damping_mre)},
          {"inertia_mre", numberOrNull(e.inertia_mre)}};
}

void addFigures(Context& ctx, const std::string& fig, const std::string& model, const ImpedanceErrors& e,
                const double thesis[3], const std::string& config, const std::string& observer = "decoupled") {
  const char* what[3] = {"stiffness", "damping", "inertia"};
  const double ours[3] = {e.stiffness_mre, e.damping_mre, e.inertia_mre};
  for (int i = 0; i < 3; ++i) {
    const std::string suffix = (observer == "decoupled" ? "" : "." + observer) + (config == "improved" ? "" : "." + config);
    ctx.addFigure({fig + "." + what[i] + suffix,
                   model + " link " + what[i] + " mean relative error after 1 s, " + observer + " observer, " + config +
                       " configuration, sensor noise on",
                   thesis[i], ours[i], "fraction", "lower"});
  }
}

void addPlots(Context& ctx, const std::string& file_stem, const std::string& model, const std::string& fig,
              const SimulatedRun& run, const EstimateSeries& improved, const EstimateSeries& baseline) {
  const double T = run.log[1].t_s - run.log[0].t_s;
  const char* what[3] = {"stiffness", "damping", "inertia"};
  const char* unit[3] = {"N m/rad", "N m s/rad", "kg m^2"};
  for (int i = 0; i < 3; ++i) {
    Plot p;
    p.file = file_stem + "_" + what[i] + ".png";
    p.title = model + ": link " + what[i] + ", estimate vs truth (as thesis " + fig + ")";
    p.xlabel = "t [s]";
    p.ylabel = std::string(what[i]) + " [" + unit[i] + "]";
    Plot::Series truth{"truth", {}, {}, "-"}, ours{"decoupled, improved", {}, {}, "--"},
        base{"decoupled, baseline (thesis tuning)", {}, {}, ":"};
    bool baseline_plotted = true;
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < run.log.size(); k += 10) {
      const double v = i == 0 ? run.stiffness_true_Nm_per_rad[k] : i == 1 ? run.damping_true_Nms_per_rad : run.inertia_true_kgm2;
      truth.x.push_back(run.log[k].t_s);
      truth.y.push_back(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const auto value = [&](const ImpedanceEstimate& e) {
      return i == 0 ? e.stiffness_Nm_per_rad : i == 1 ? e.damping_Nms_per_rad : e.inertia_kgm2;
    };
    for (std::size_t k = 0; k < improved.estimates.size(); k += 10) {
      const double v = value(improved.estimates[k]);
      if (!std::isfinite(v)) continue;
      ours.x.push_back(improved.estimates[k].t_s);
      ours.y.push_back(v);
    }
    for (std::size_t k = 0; k < baseline.estimates.size(); k += 10) {
      const double v = value(baseline.estimates[k]);
      if (!std::isfinite(v) || std::abs(v) > 3.0 * std::max(std::abs(lo), std::abs(hi))) {
        baseline_plotted = false;  // diverged: it would only flatten the other curves
        break;
      }
      base.x.push_back(baseline.estimates[k].t_s);
      base.y.push_back(v);
    }
    p.series.push_back(truth);
    p.series.push_back(ours);
    if (baseline_plotted) p.series.push_back(base);
    p.caption = "Estimates are plotted at the time they describe (the improved observer answers " +
                std::to_string(improved.lag) + " samples of " + std::to_string(T * 1e3) + " ms late)." +
                (baseline_plotted ? "" : " The baseline diverged under the sensor noise and is not drawn.");
    ctx.addPlot(p);
  }
}

struct ModelResult {
  Json json;
  SimulatedRun run;
};

Json runModel(Context& ctx, const std::string& file, const std::string& fig, const std::string& label,
              const double thesis[3], const std::string& stem) {
  auto e = loadVsaExperiment(vsaModel(file));
  if (ctx.quick()) e.simulation.duration_s = 4.0;
  ctx.progress() << "impedance: " << label << ", " << e.simulation.duration_s << " s simulated\n";
  const auto run = simulate(e.model, e.simulation);
  const double T = e.simulation.sample_time_s;
  const auto base = runObserver(ObserverKind::Decoupled, e.baseline, run.log);
  const auto impr = runObserver(ObserverKind::Decoupled, e.improved, run.log);
  const auto eb = meanRelativeErrors(base, run, T, kStartup_s);
  const auto ei = meanRelativeErrors(impr, run, T, kStartup_s);
  addFigures(ctx, fig, label, ei, thesis, "improved");
  addFigures(ctx, fig, label, eb, thesis, "baseline");
  // The thesis's observer on noise-free sensors (what its simulations show): for insight.
  auto clean = e.simulation;
  clean.torque_noise_fraction = 0.0;
  clean.encoder_bits = 32;
  const auto clean_run = simulate(e.model, clean);
  const auto ec = meanRelativeErrors(runObserver(ObserverKind::Decoupled, e.baseline, clean_run.log), clean_run, T, kStartup_s);
  addFigures(ctx, fig, label, ec, thesis, "baseline_noise_free");
  // The combined observer (3.22)-(3.24) on the same log, for comparison.
  addFigures(ctx, fig, label, meanRelativeErrors(runObserver(ObserverKind::Combined, e.improved, run.log), run, T, kStartup_s),
             thesis, "improved", "combined");
  addFigures(ctx, fig, label, meanRelativeErrors(runObserver(ObserverKind::Combined, e.baseline, run.log), run, T, kStartup_s),
             thesis, "baseline", "combined");
  addPlots(ctx, stem, label, fig, run, impr, base);
  return {{"baseline", errorsJson(eb)}, {"improved", errorsJson(ei)}};
}

/// Draws every physical parameter uniformly within +-spread of its nominal value.
VsaModel perturbed(const VsaModel& m, double spread, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(1.0 - spread, 1.0 + spread);
  VsaModel p = m;
  for (double* x : {&p.I, &p.N, &p.B1, &p.D1, &p.B2, &p.D2, &p.k_s, &p.K_cubic}) *x *= u(rng);
  return p;
}

bool converged(const ImpedanceErrors& e) {
  return std::isfinite(e.stiffness_mre) && e.stiffness_mre < kConvergedBelow && e.damping_mre < kConvergedBelow &&
         e.inertia_mre < kConvergedBelow;
}

Json robustness(Context& ctx) {
  const int runs = ctx.quick() ? 4 : 100;
  const double spread = 0.3;
  Json out = {{"runs", runs},
              {"parameter_spread", spread},
              {"criterion", "mean relative error of stiffness, damping and inertia over the second half of the run all below 0.1"}};
  std::mt19937_64 rng(20261214);
  for (const auto& [key, file] : {std::pair{"awas", "awas.yaml"}, std::pair{"aa", "agonist_antagonist.yaml"}}) {
    const auto e = loadVsaExperiment(vsaModel(file));
    // The combined observer needs fair initial guesses (sec. 3.4.2): a third configuration
    // starts both observers from the nominal model (the drawn truth is up to 30 % away).
    ImpedanceObserverConfig warm = e.improved;
    warm.ekf.x0 = Eigen::Vector4d(0.0, 0.0, 1.0 / e.model.I, e.model.N / e.model.I);
    warm.ekf.P0.diagonal().tail<2>() = (spread * warm.ekf.x0.tail<2>()).array().square();
    warm.stiffness.initial_Nm_per_rad = linkStiffness(e.model, 0.0, 0.0, 0.0);
    int ok[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // [config][observer]
    for (int r = 0; r < runs; ++r) {
      const VsaModel m = perturbed(e.model, spread, rng);
      auto sim = e.simulation;
      sim.seed = rng();
      if (ctx.quick()) sim.duration_s = 4.0;
      SimulatedRun run;
      try {
        run = simulate(m, sim);
      } catch (const std::exception&) {
        continue;  // a drawn actuator that leaves its range counts as a failure for both
      }
      const ImpedanceObserverConfig* cfg[3] = {&e.baseline, &e.improved, &warm};
      for (int c = 0; c < 3; ++c) {
        for (int o = 0; o < 2; ++o) {
          const auto s = runObserver(o == 0 ? ObserverKind::Combined : ObserverKind::Decoupled, *cfg[c], run.log);
          ok[c][o] += converged(tailRelativeErrors(s, run, sim.sample_time_s, 0.5));
        }
      }
    }
    const char* configs[3] = {"baseline", "improved", "improved_warm_start"};
    for (int c = 0; c < 3; ++c) {
      out[configs[c]][key] = {{"combined", static_cast<double>(ok[c][0]) / runs},
                              {"decoupled", static_cast<double>(ok[c][1]) / runs}};
      for (int o = 0; o < 2; ++o) {
        ctx.addFigure({std::string("sec3.4.3.robustness.") + key + "." + (o ? "decoupled" : "combined") + "." + configs[c],
                       std::string(key == std::string("awas") ? "AwAS" : "agonist-antagonist") +
                           ": fraction of runs (parameters +-30 %, random seeds) where the " +
                           (o ? "decoupled" : "combined") + " observer converges, " + configs[c] + " configuration",
                       std::nullopt, static_cast<double>(ok[c][o]) / runs, "fraction", "higher"});
      }
    }
    ctx.progress() << "impedance: robustness " << key << " done (" << runs << " runs)\n";
  }
  return out;
}

}  // namespace

Section impedanceSection() {
  return {"impedance", "VSA impedance observers on AwAS and agonist-antagonist simulations (thesis ch. 3)",
          [](Context& ctx) {
            const double awas_thesis[3] = {0.051, 0.067, 0.098};  // fig. 3.5
            const double aa_thesis[3] = {0.032, 0.047, 0.088};    // fig. 3.7
            Json out;
            out["awas"] = runModel(ctx, "awas.yaml", "fig3.5", "AwAS", awas_thesis, "fig3_5_awas");
            out["aa"] = runModel(ctx, "agonist_antagonist.yaml", "fig3.7", "agonist-antagonist", aa_thesis, "fig3_7_aa");
            out["robustness"] = robustness(ctx);
            return out;
          }};
}

}  // namespace bioaware::reproduce
