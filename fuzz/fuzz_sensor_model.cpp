// Fuzz target: the F/T sensor model YAMLs (ftsense parseSensorModel, parseNano17Model) and a
// calibration file (parseCalibration), chosen by the first byte; accepted models are finite.
#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/model_text.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  fuzz::guard("sensor_model", [&] {
    switch (data[0] % 3) {
      case 0: {
        const ftsense::SensorModel m = ftsense::parseSensorModel(text, "fuzz.yaml");
        fuzz::requireFinite(m.B, "B");
        fuzz::requireFinite(m.offset, "offset");
        fuzz::requireFinite(m.full_scale, "full scale");
        fuzz::requireFinite(ftsense::gaugeReadings(m, Eigen::VectorXd::Ones(ftsense::kAxes), nullptr), "gauges");
        for (int face = 1; face <= ftsense::kFaces; ++face) ftsense::patchSurface(m, face, ftsense::PatchShape::Sphere);
        break;
      }
      case 1: {
        const ftsense::Nano17Model m = ftsense::parseNano17Model(text, "fuzz.yaml");
        fuzz::requireFinite(m.range, "range");
        fuzz::requireFinite(m.resolution, "resolution");
        break;
      }
      default: {
        const ftsense::Calibration c = ftsense::parseCalibration(text, "fuzz.yaml");
        fuzz::requireFinite(c.C, "C");
        fuzz::requireFinite(c.bias, "bias");
        fuzz::require(c.C.rows() == ftsense::kAxes && c.C.cols() == ftsense::kAxes, "C is 36x36");
        break;
      }
    }
  });
  return 0;
}
