// Calibration of the 36-axis object: known matrices recovered, the thesis's face-by-face vs
// global finding, refusal of datasets that cannot determine C, CSV and YAML round trips.
#include "bioaware/ftsense/calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>
#include <fstream>

#include "bioaware/core/error.hpp"
#include "test_util.hpp"

using namespace bioaware::ftsense;

namespace {

SensorModel model(bool noisy = true) {
  SensorModel m = loadSensorModel(defaultSensorModelPath());
  if (!noisy) {
    m.noise_counts = 0.0;
    m.reference_noise_N = m.reference_noise_Nm = 0.0;
  }
  return m;
}

const std::vector<std::vector<int>> kSingles = {{1}, {2}, {3}, {4}, {5}, {6}};
const std::vector<std::vector<int>> kFiveSingles = {{1}, {2}, {3}, {4}, {5}};
const std::vector<std::vector<int>> kPairs = {{1, 3}, {2, 4}, {5, 2}, {5, 3}, {5, 4}};  // figs. 6.7-6.8

CalibrationDataset faceByFaceData(const SensorModel& m, int per, std::mt19937_64& rng) {
  // Faces 1-5 with flange 1 on face 6, then face 6 with the flange moved to face 1.
  CalibrationDataset d = simulateRig(m, kFiveSingles, per, 0.8, Flange::Frame, 6, rng);
  d.append(simulateRig(m, {{6}}, per, 0.8, Flange::Frame, 1, rng));
  return d;
}

std::string tmpPath(const std::string& name) { return "/tmp/bioaware_ftsense_test_" + name; }

}  // namespace

TEST(Calibration, GlobalRecoversTheInverseResponseAndOffsets) {
  const SensorModel m = model(false);
  std::mt19937_64 rng(1);
  const CalibrationDataset d = simulateRig(m, kSingles, 12, 0.8, Flange::Face, 6, rng);
  const Calibration cal = calibrate(d, {CalibrationMethod::Global, true, 6}, m.full_scale);
  const Eigen::MatrixXd Binv = m.B.inverse();
  EXPECT_LT((cal.C - Binv).norm() / Binv.norm(), 1e-9);
  EXPECT_LT((cal.bias + Binv * m.offset).norm(), 1e-8);
  EXPECT_LT(cal.fit_rms_percent_fs, 1e-8);
  EXPECT_EQ(cal.diagnostics.gauge_rank, 37);
  EXPECT_EQ(cal.diagnostics.unknowns, 37);
  EXPECT_GT(cal.diagnostics.condition, 1.0);
  // Without offset estimation the offsets are not absorbed: the fit is visibly worse.
  const Calibration noOffset = calibrate(d, {CalibrationMethod::Global, false, 6}, m.full_scale);
  EXPECT_GT(noOffset.fit_rms_percent_fs, 1.0);
}

TEST(Calibration, FaceByFaceRecoversBlocksWithoutCrossTalk) {
  SensorModel m = model(false);
  for (int i = 0; i < kFaces; ++i) {
    for (int k = 0; k < kFaces; ++k) {
      if (i != k) m.B.block<6, 6>(6 * i, 6 * k).setZero();
    }
  }
  std::mt19937_64 rng(2);
  const Calibration cal = calibrate(faceByFaceData(m, 10, rng), {CalibrationMethod::FaceByFace, true, 6}, m.full_scale);
  EXPECT_LT((cal.C - m.B.inverse()).norm() / m.B.inverse().norm(), 1e-9);
  // With no cross-talk face by face is as good as global even with two faces loaded.
  const CalibrationDataset pairs = simulateRig(m, kPairs, 10, 0.5, Flange::Frame, 6, rng);
  EXPECT_LT(evaluate(cal, pairs).overall_rms_percent_fs, 1e-8);
}

TEST(Calibration, CrossTalkBreaksFaceByFaceNotGlobal) {
  // Thesis figs. 6.7-6.8 vs 6.16-6.17, with the model's cross-talk and noise.
  const SensorModel m = model(true);
  std::mt19937_64 rng(3);
  const Calibration fbf = calibrate(faceByFaceData(m, 40, rng), {CalibrationMethod::FaceByFace, true, 6}, m.full_scale);
  const Calibration glob = calibrate(simulateRig(m, kSingles, 40, 0.8, Flange::Face, 6, rng),
                                     {CalibrationMethod::Global, true, 6}, m.full_scale);
  const double errFbf = overallRmsPercentFs(
      evaluate(fbf, simulateRig(m, kPairs, 20, 0.5, Flange::Frame, 6, rng)), {1, 2, 3, 4, 5});
  const double errGlob = overallRmsPercentFs(
      evaluate(glob, simulateRig(m, kPairs, 20, 0.5, Flange::Face, 6, rng)), {1, 2, 3, 4, 5});
  std::printf("two faces loaded: face-by-face %.3f %% FS, global %.3f %% FS\n", errFbf, errGlob);
  EXPECT_GT(errFbf, 2.0);
  EXPECT_LT(errGlob, 0.5);
  EXPECT_GT(errFbf, 10.0 * errGlob);
}

TEST(Calibration, QuasiGlobalZeroesTheFlangeRowsAndReportsConditioning) {
  const SensorModel m = model(true);
  std::mt19937_64 rng(4);
  const CalibrationDataset d = simulateRig(m, kFiveSingles, 40, 0.8, Flange::Frame, 6, rng);
  const Calibration q = calibrate(d, {CalibrationMethod::QuasiGlobal, true, 6}, m.full_scale);
  EXPECT_EQ(q.C.middleRows(30, 6).norm(), 0.0);
  EXPECT_GT(q.C.topRows(30).norm(), 0.0);
  // The flange face's gauges only ever see cross-talk: six weak directions in the data.
  EXPECT_GT(q.diagnostics.condition, 30.0);
  EXPECT_FALSE(q.diagnostics.notes.empty());
  const double single = overallRmsPercentFs(
      evaluate(q, simulateRig(m, kFiveSingles, 10, 0.5, Flange::Frame, 6, rng)), {1, 2, 3, 4, 5});
  std::printf("quasi-global single faces: %.3f %% FS, condition %.1f\n", single, q.diagnostics.condition);
  EXPECT_LT(single, 1.0);
}

TEST(Calibration, RefusesDatasetsThatCannotDetermineTheMatrix) {
  const SensorModel m = model(true);
  std::mt19937_64 rng(5);
  using bioaware::test::expectInputError;
  const Vector6d fs = m.full_scale;
  // A face never loaded.
  const CalibrationDataset noFace3 = simulateRig(m, {{1}, {2}, {4}, {5}, {6}}, 20, 0.8, Flange::Face, 6, rng);
  expectInputError([&] { calibrate(noFace3, {CalibrationMethod::Global, true, 6}, fs); }, "data", "face 3 is never loaded");
  expectInputError([&] { calibrate(noFace3, {CalibrationMethod::FaceByFace, true, 6}, fs); }, "data",
                   "face 3 is never loaded on its own");
  // Too few loadings for 36 gauges + offset.
  const CalibrationDataset few = simulateRig(m, kSingles, 6, 0.8, Flange::Face, 6, rng);
  expectInputError([&] { calibrate(few, {CalibrationMethod::Global, true, 6}, fs); }, "data", "cannot determine 37");
  // Only forces applied on face 2: its torques are never excited.
  CalibrationDataset forcesOnly = faceByFaceData(m, 10, rng);
  for (std::size_t k = 0; k < forcesOnly.samples(); ++k) {
    if (forcesOnly.loaded[k] == std::vector<int>{2}) forcesOnly.W.block<3, 1>(9, static_cast<Eigen::Index>(k)).setZero();
  }
  expectInputError([&] { calibrate(forcesOnly, {CalibrationMethod::FaceByFace, true, 6}, fs); }, "data",
                   "face 2 span only 3 of its 6");
  // Every sample loads faces 1 and 2 together: their wrenches cannot be told apart if equal.
  CalibrationDataset tied = simulateRig(m, {{1, 2}, {3}, {4}, {5}, {6}}, 20, 0.8, Flange::Face, 6, rng);
  tied.W.middleRows(6, 6) = tied.W.middleRows(0, 6);
  expectInputError([&] { calibrate(tied, {CalibrationMethod::Global, true, 6}, fs); }, "data", "span only");
}

TEST(Calibration, DatasetCsvAndCalibrationYamlRoundTrip) {
  const SensorModel m = model(true);
  std::mt19937_64 rng(6);
  CalibrationDataset d = simulateRig(m, kSingles, 8, 0.8, Flange::Face, 6, rng);
  d.append(simulateRig(m, {{1, 3}}, 2, 0.5, Flange::Face, 6, rng));
  writeDataset(d, tmpPath("data.csv"));
  const CalibrationDataset back = readDataset(tmpPath("data.csv"));
  EXPECT_EQ(back.loaded, d.loaded);
  EXPECT_TRUE(bioaware::test::matricesNear(back.W, d.W, 0.0));
  EXPECT_TRUE(bioaware::test::matricesNear(back.S, d.S, 0.0));
  const Calibration cal = calibrate(d, {CalibrationMethod::Global, true, 6}, m.full_scale);
  saveCalibration(cal, tmpPath("cal.yaml"));
  const Calibration loaded = loadCalibration(tmpPath("cal.yaml"));
  EXPECT_TRUE(bioaware::test::matricesNear(loaded.C, cal.C, 0.0));
  EXPECT_TRUE(bioaware::test::matricesNear(loaded.bias, cal.bias, 0.0));
  EXPECT_EQ(loaded.method, CalibrationMethod::Global);

  const auto cols = datasetColumns();
  ASSERT_EQ(cols.size(), 73u);
  EXPECT_EQ(cols[1], "f1_fx_N");
  EXPECT_EQ(cols[36], "f6_tz_Nm");
  EXPECT_EQ(cols[72], "g36");
  std::string header;
  for (std::size_t i = 0; i < cols.size(); ++i) header += (i ? "," : "") + cols[i];
  std::string row = "2+7";
  for (int i = 0; i < 72; ++i) row += ",0";
  bioaware::test::expectInputError([&] { parseDataset(header + "\n" + row + "\n", "d.csv"); },
                                   "d.csv:2: column 'loaded_face'", "'2+7'");
  bioaware::test::expectInputError([&] { parseDataset("loaded_face,f1_fx_N\n1,0\n", "d.csv"); }, "d.csv",
                                   "f1_fy_N");
  bioaware::test::expectInputError([] { parseMethod("total", "--method"); }, "--method", "'total'");
}
