// Fuzz target: VSA experiment YAML (models/vsa/awas.yaml format: model, experiment, observers),
// read as impedance::loadVsaExperiment does; accepted models give finite torques, and the
// accepted observer configs build observers whose steps stay finite.
#include "bioaware/core/yaml.hpp"
#include "bioaware/impedance/impedance_observer.hpp"
#include "bioaware/impedance/simulator.hpp"
#include "bioaware/impedance/vsa_model.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("vsa_model", [&] {
    const yaml::Field root = yaml::loadString(fuzz::text(data, size), "fuzz.yaml");
    const VsaModel m = loadVsaModel(root["model"]);
    for (double q : {-0.3, 0.0, 0.2}) {
      fuzz::requireFinite(elasticTorque(m, q, 0.1, 0.05), "elastic torque");
      fuzz::requireFinite(linkStiffness(m, q, 0.1, 0.05), "link stiffness");
      fuzz::requireFinite(vsaDynamics(m, VsaState::Constant(0.1), 0.1, 0.1, 0.0), "dynamics");
    }
    const SimulationConfig sim = loadSimulationConfig(root["experiment"]);
    fuzz::requireFinite(sim.sample_time_s, "sample time");
    ImpedanceObserverConfig c = loadObserverConfig(root["observers"]["baseline"], sim.sample_time_s);
    c.B1 = m.B1;
    c.D1 = m.D1;
    for (auto kind : {ObserverKind::Decoupled, ObserverKind::Combined}) {
      ImpedanceObserver obs(kind, c);
      ImpedanceSample s;
      for (int k = 0; k < 300; ++k) {
        s.t_s = k * sim.sample_time_s;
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
