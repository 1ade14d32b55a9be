// Paired benchmark impedance/decoupled_observer_step: one step of our decoupled impedance
// observer vs the same observer as an Octave script (bench/peers/decoupled_observer.m) on one log.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "bioaware/impedance/evaluation.hpp"
#include "paired.hpp"

namespace bioaware::bench {
namespace {

using namespace impedance;

struct Fixture {
  VsaExperiment experiment;
  std::vector<ImpedanceSample> log;
};

std::shared_ptr<Fixture> fixture() {
  static std::shared_ptr<Fixture> f = [] {
    auto p = std::make_shared<Fixture>();
    p->experiment = loadVsaExperiment(std::string(BIOAWARE_SOURCE_DIR) + "/models/vsa/awas.yaml");
    p->experiment.simulation.duration_s = 5.0;
    p->log = simulate(p->experiment.model, p->experiment.simulation).log;
    return p;
  }();
  return f;
}

void oursStep(benchmark::State& state) {
  const auto f = fixture();
  ImpedanceObserver observer(ObserverKind::Decoupled, f->experiment.improved);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(observer.step(f->log[k]));
    if (++k == f->log.size()) k = 0;
  }
}

double octavePeerNs() {
  const auto f = fixture();
  const auto& c = f->experiment.improved;
  const auto path = std::filesystem::temp_directory_path() / "bioaware_impedance_bench_log.csv";
  writeImpedanceLog(path.string(), f->log);
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "octave --no-gui --no-window-system -q " << BIOAWARE_SOURCE_DIR << "/bench/peers/decoupled_observer.m "
      << path.string() << ' ' << c.sample_time_s << ' ' << c.derivative.half_window << ' ' << c.derivative.degree << ' '
      << c.stiffness.forgetting << ' ' << c.stiffness.p0;
  for (int i = 0; i < 4; ++i) cmd << ' ' << c.ekf.Q(i, i);
  for (int i = 0; i < 2; ++i) cmd << ' ' << c.ekf.R(i, i);
  for (int i = 0; i < 4; ++i) cmd << ' ' << c.ekf.P0(i, i);
  cmd << " 2>/dev/null";
  FILE* pipe = popen(cmd.str().c_str(), "r");
  double ns = NAN, K = NAN, N = NAN, I = NAN;
  if (pipe) {
    if (std::fscanf(pipe, "%lf %lf %lf %lf", &ns, &K, &N, &I) != 4) ns = NAN;
    pclose(pipe);
  }
  std::filesystem::remove(path);
  if (!std::isfinite(ns)) {
    std::cerr << "bench: the Octave peer failed to run: " << cmd.str() << "\n";
    return NAN;
  }
  // Same observer, same inputs: the final estimates must agree.
  const auto ours = runObserver(ObserverKind::Decoupled, c, f->log).estimates.back();
  const auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); };
  const double worst = std::max({rel(K, ours.stiffness_Nm_per_rad), rel(N, ours.damping_Nms_per_rad), rel(I, ours.inertia_kgm2)});
  std::cerr << "bench: Octave peer final estimates K " << K << ", N " << N << ", I " << I
            << " (ours " << ours.stiffness_Nm_per_rad << ", " << ours.damping_Nms_per_rad << ", " << ours.inertia_kgm2
            << "; max relative difference " << worst << ")\n";
  return ns;
}

}  // namespace

void registerImpedance() {
  if (std::system("command -v octave > /dev/null 2>&1") != 0) {
    std::cerr << "bench: skipping impedance/decoupled_observer_step: octave is not installed "
                 "(scripts/install-deps installs it)\n";
    return;
  }
  add({"impedance/decoupled_observer_step", "GNU Octave (bench/peers/decoupled_observer.m)", oursStep, {},
       octavePeerNs});
}

}  // namespace bioaware::bench
