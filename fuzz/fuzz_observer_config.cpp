// Fuzz target: the tuning of `bioaware impedance observe --config` (a bare observer map as
// models/vsa/observer_default.yaml, or a whole models/vsa/*.yaml model): parseObserverTuning,
// then the observers it builds, fed through observe() as the CLI feeds them.
#include <cmath>

#include "bioaware/impedance/observe.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("observer_config", [&] {
    const ObserverTuning t = parseObserverTuning(fuzz::text(data, size), "fuzz.yaml");
    ObserveRequest r;
    r.config = t.config;
    r.model = t.model;
    r.config.B1_kg_m2 = 1e-3;  // the motor equation's B1, D1 as a command line would give them
    r.config.D1_N_m_s_per_rad = 1e-2;
    r.log.resize(300);
    for (int k = 0; k < 300; ++k) {
      ImpedanceSample& s = r.log[static_cast<std::size_t>(k)];
      s.t_s = k * 1e-3;
      s.q_rad = 0.1 * std::sin(0.05 * k);
      s.theta1_rad = 0.12 * std::sin(0.05 * k);
      s.tau_spring_Nm = 0.5 * std::sin(0.05 * k);
      s.tau_ext_Nm = s.tau_spring_Nm;
    }
    for (auto kind : {ObserverKind::Decoupled, ObserverKind::Combined}) {
      r.observer = kind;
      const ObserveResult out = observe(r);  // InputError (estimates that cannot be right) is a refusal
      fuzz::require(out.samples == r.log.size(), "every sample counted");
    }
  });
  return 0;
}
