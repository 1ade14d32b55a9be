// Fuzz target: ATI calibration files (ftsense parseAtiCalibration, XML) and a wrench through an
// accepted one: only InputError for a bad file, finite matrices and wrenches for a good one.
#include "bioaware/ftsense/ati_calibration.hpp"
#include "fuzz_util.hpp"

using namespace bioaware;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text(data, size);
  fuzz::guard("ati_calibration", [&] {
    const ftsense::AtiCalibration c = ftsense::parseAtiCalibration(text, "fuzz.cal");
    fuzz::require(c.matrix.rows() == 6 && c.matrix.cols() == c.gauges, "matrix is 6 x gauges");
    fuzz::requireFinite(c.matrix, "matrix");
    fuzz::requireFinite(c.basic, "basic matrix");
    fuzz::requireFinite(c.max_load, "max load");
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(c.gauges, 0.5), bias = Eigen::VectorXd::Zero(c.gauges);
    fuzz::requireFinite(ftsense::wrenchFromGauges(c, v, bias), "wrench");
  });
  return 0;
}
