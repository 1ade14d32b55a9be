// Fuzz target: the sensor log CSV of `bioaware impedance observe --log` (parseImpedanceLog):
// accepted logs have >= 2 rows, a finite time, finite sensor cells or gaps, and strictly
// increasing time.
#include <cmath>

#include "bioaware/impedance/impedance_log.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("impedance_log", [&] {
    const auto log = impedance::parseImpedanceLog(fuzz::text(data, size), "fuzz.csv");
    fuzz::require(log.size() >= 2, "at least 2 rows");
    for (std::size_t i = 0; i < log.size(); ++i) {
      const auto& s = log[i];
      fuzz::requireFinite(s.t_s, "t_s");
      // An empty sensor cell is a gap, NaN by contract (docs/faults.md); any other is finite.
      for (double v : {s.q_rad, s.theta1_rad, s.theta2_rad, s.tau1_Nm, s.tau2_Nm, s.tau_spring_Nm, s.tau_ext_Nm})
        fuzz::require(std::isfinite(v) || std::isnan(v), "a sensor cell is finite or a gap (NaN)");
      if (i > 0) fuzz::require(s.t_s > log[i - 1].t_s, "time strictly increasing");
    }
  });
  return 0;
}
