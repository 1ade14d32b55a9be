// Fuzz target: the softness display models (softness parseFydModel for FYD, parseFyd2Model for
// FYD-2), chosen by the first byte; accepted models give finite interpolated values.
#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/fyd2_model.hpp"
#include "bioaware/softness/model_text.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  fuzz::guard("fyd_model", [&] {
    if (data[0] % 2 == 0) {
      const softness::FydModel m = softness::parseFydModel(text, "fuzz.yaml");
      for (double crown : {-1.0, 0.0, 0.002, 1.0}) {
        fuzz::requireFinite(softness::thresholdAtCrown(m.thresholds, crown), "threshold at crown");
      }
    } else {
      const softness::Fyd2Model m = softness::parseFyd2Model(text, "fuzz.yaml");
      fuzz::requireFinite(m.finger_radius_m, "finger radius");
      for (double delta : {0.0, 0.001, 0.004}) {
        fuzz::requireFinite(softness::modelContactArea(delta, m.finger_radius_m, m.half_length_m), "model area");
      }
    }
  });
  return 0;
}
