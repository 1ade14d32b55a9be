// The thesis-regime search: the grid's cells, the score, determinism across threads, the CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/impedance/regime_search.hpp"
#include "bioaware/impedance/model_text.hpp"
#include "test_util.hpp"

using namespace bioaware;
using namespace bioaware::impedance;

TEST(RegimeGrid, EveryCombinationIsOneCell) {
  const auto e = loadVsaExperiment(findModel("vsa/awas.yaml").string());
  const ImpedanceRegime base = baseRegime(e, "x");
  const RegimeGrid g = parseRegimeGrid("sample_time_s: [1.0e-3, 2.0e-4]\nmotion_scale: [0.1, 0.5, 1.0]\n"
                                                       "sensors: [{encoder_bits: 14}, {encoder_bits: 20, torque_noise_fraction: 0}]\n"
                                                       "angle_unit: [rad, deg]", "grid.yaml", base);
  ASSERT_EQ(g.size(), 2u * 3u * 2u * 2u);
  std::set<std::tuple<double, double, int, double, int>> seen;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const ImpedanceRegime r = g.cell(i, base);
    seen.insert({r.sample_time_s, r.motion_scale, r.encoder_bits, r.torque_noise_fraction, static_cast<int>(r.angle_unit)});
    EXPECT_EQ(r.frequency_scale, 1.0);   // an absent axis keeps the base's value
    EXPECT_EQ(r.duration_s, base.duration_s);
  }
  EXPECT_EQ(seen.size(), g.size());
  // The last axis varies fastest, the first slowest.
  EXPECT_EQ(g.cell(0, base).angle_unit, AngleUnit::Radian);
  EXPECT_EQ(g.cell(1, base).angle_unit, AngleUnit::Degree);
  EXPECT_EQ(g.cell(g.size() - 1, base).sample_time_s, 2e-4);
  EXPECT_EQ(g.cell(g.size() / 2 - 1, base).sample_time_s, 1e-3);
  // A sensors entry without noise keeps the base's noise.
  EXPECT_EQ(g.cell(0, base).torque_noise_fraction, base.torque_noise_fraction);
  test::expectInputError([&] { parseRegimeGrid("motion_scale: []", "grid.yaml", base); }, "motion_scale",
                         "at least one");
  test::expectInputError([&] { parseRegimeGrid("angle_unit: [rad, turns]", "grid.yaml", base); },
                         "angle_unit", "turns");
}

TEST(RegimeScore, WithinAFactorOnBothSides) {
  const ImpedanceErrors thesis{0.05, 0.10, 0.20};
  const ImpedanceErrors half{0.025, 0.05, 0.1};
  auto s = scoreRegime({0.05, 0.10, 0.20}, half, thesis, 2.5);
  EXPECT_TRUE(s.reproduced);
  EXPECT_TRUE(s.improved_half);
  EXPECT_DOUBLE_EQ(s.distance, 0.0);
  s = scoreRegime({0.05 * 2.4, 0.10 / 2.4, 0.20}, half, thesis, 2.5);
  EXPECT_TRUE(s.reproduced);
  EXPECT_NEAR(s.distance, std::log(2.4), 1e-12);
  EXPECT_FALSE(scoreRegime({0.05 / 2.6, 0.10, 0.20}, half, thesis, 2.5).reproduced);  // too good is not the thesis's
  EXPECT_FALSE(scoreRegime({0.05, 0.10, INFINITY}, half, thesis, 2.5).reproduced);
  EXPECT_FALSE(scoreRegime(thesis, {0.025, 0.0501, 0.1}, thesis, 2.5).improved_half);
}

TEST(RegimeSearch, QuickGridIsTheSameOnOneOrTwoThreadsAndItsCsvHasEveryCell) {
  const std::string path = findModel("vsa/awas.yaml").string();
  const auto e = loadVsaExperiment(path);
  const ImpedanceRegime base = baseRegime(e, "search");
  const RegimeGrid grid = loadRegimeGrid(path, base, true);
  const ThesisFigure thesis = loadThesisFigure(path);
  EXPECT_EQ(thesis.id, "fig3.5");
  const RegimeSearch one = searchRegimes(e, base, grid, thesis.mre, 2.5, 1, nullptr);
  const RegimeSearch two = searchRegimes(e, base, grid, thesis.mre, 2.5, 2, nullptr);
  ASSERT_EQ(one.cells.size(), grid.size());
  ASSERT_EQ(two.cells.size(), grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(one.cells[i].baseline.stiffness_mre, two.cells[i].baseline.stiffness_mre) << i;
    EXPECT_EQ(one.cells[i].improved.inertia_mre, two.cells[i].improved.inertia_mre) << i;
    EXPECT_EQ(one.cells[i].regime.sample_time_s, grid.cell(i, base).sample_time_s);
    // The cell's score is the score of its errors.
    const RegimeScore s = scoreRegime(one.cells[i].baseline, one.cells[i].improved, thesis.mre, 2.5);
    EXPECT_EQ(s.reproduced, one.cells[i].score.reproduced);
  }
  EXPECT_EQ(one.best, two.best);
  EXPECT_EQ(one.closest, two.closest);
  ASSERT_GE(one.closest, 0);
  for (const auto& c : one.cells) EXPECT_GE(c.score.distance, one.cells[one.closest].score.distance);
  const std::string csv = ::testing::TempDir() + "regime_search.csv";
  writeRegimeSearchCsv(csv, one);
  const CsvTable t = CsvTable::read(csv);
  EXPECT_EQ(t.rows(), grid.size());
  EXPECT_EQ(t.header(), regimeSearchColumns());
  const double damping = one.cells[0].baseline.damping_mre;
  EXPECT_NEAR(t.number(0, t.column("baseline_damping_mre")), damping, 1e-5 * damping);  // 6 digits
  EXPECT_EQ(t.text(0, t.column("angle_unit")), "rad");
}
