// Fuzz target: the observer config YAML of `bioaware impedance observe --config`
// (models/vsa/observer_default.yaml): parseObserverConfig, then the observers it builds.
#include "bioaware/impedance/model_text.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("observer_config", [&] {
    const ImpedanceObserverConfig c = parseObserverConfig(fuzz::text(data, size), "fuzz.yaml", 1e-3);
    for (auto kind : {ObserverKind::Decoupled, ObserverKind::Combined}) {
      ImpedanceObserver obs(kind, c);
      ImpedanceSample s;
      for (int k = 0; k < 300; ++k) {
        s.t_s = k * 1e-3;
        s.q_rad = 0.1 * std::sin(0.05 * k);
        s.theta1_rad = 0.12 * std::sin(0.05 * k);
        s.tau_spring_Nm = 0.5 * std::sin(0.05 * k);
        s.tau_ext_Nm = s.tau_spring_Nm;
        obs.step(s);
      }
    }
  });
  return 0;
}
