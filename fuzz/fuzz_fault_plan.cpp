// Fuzz target: fault plans (YAML or JSON, core/fault_plan.hpp) as `impedance simulate --faults`
// reads them, then the injector built for the VSA's sensor channels and applied: bad plans end
// in InputError only; an accepted plan's injector runs without throwing and keeps times finite.
#include "bioaware/core/fault_plan.hpp"
#include "bioaware/impedance/faulty_sensors.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("fault_plan", [&] {
    const FaultPlan plan = parseFaultPlan(fuzz::text(data, size), "plan.yaml");
    impedance::FaultySensors sensors(plan, 1e-3);
    for (int k = 0; k < 200; ++k) {
      impedance::ImpedanceSample s;
      s.t_s = k * 1e-3;
      s.q_rad = 0.1 * k;
      const FaultEffect e = sensors.apply(s);
      fuzz::requireFinite(e.t_s, "time stamp");
    }
  });
  return 0;
}
