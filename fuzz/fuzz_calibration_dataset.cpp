// Fuzz target: the calibration dataset CSV of `bioaware ftsense calibrate|evaluate --data`
// (ftsense::parseDataset): accepted datasets are consistent and finite.
#include "bioaware/ftsense/calibration_data.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::guard("calibration_dataset", [&] {
    const ftsense::CalibrationDataset d = ftsense::parseDataset(fuzz::text(data, size), "fuzz.csv");
    const auto n = static_cast<Eigen::Index>(d.samples());
    fuzz::require(d.W.rows() == ftsense::kAxes && d.S.rows() == ftsense::kAxes, "36 rows");
    fuzz::require(d.W.cols() == n && d.S.cols() == n, "one column per sample");
    fuzz::requireFinite(d.W, "W");
    fuzz::requireFinite(d.S, "S");
    for (const auto& faces : d.loaded)
      for (int f : faces) fuzz::require(f >= 1 && f <= ftsense::kFaces, "loaded face in 1..6");
  });
  return 0;
}
