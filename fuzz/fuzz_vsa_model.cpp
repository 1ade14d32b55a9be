// Fuzz target: VSA experiment YAML (models/vsa/awas.yaml format: model, experiment, observers),
// read as impedance::loadVsaExperiment does (parseVsaExperiment); accepted models give finite
// torques, and the accepted observer configs build observers whose steps stay finite.
#include "bioaware/impedance/model_text.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("vsa_model", [&] {
    const VsaExperiment e = parseVsaExperiment(fuzz::text(data, size), "fuzz.yaml");
    const VsaModel& m = e.model;
    for (double q : {-0.3, 0.0, 0.2}) {
      fuzz::requireFinite(elasticTorque(m, q, 0.1, 0.05), "elastic torque");
      fuzz::requireFinite(linkStiffness(m, q, 0.1, 0.05), "link stiffness");
      fuzz::requireFinite(vsaDynamics(m, VsaState::Constant(0.1), 0.1, 0.1, 0.0), "dynamics");
    }
    const SimulationConfig& sim = e.simulation;
    fuzz::requireFinite(sim.sample_time_s, "sample time");
    const ImpedanceObserverConfig& c = e.baseline;  // B1, D1 the model's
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
