// `softness track` and `softness search-regime` as typed calls: the session a request names
// (the same numbers as runSession), its reference checked and clamped, the grids of the sweeps.
#include "bioaware/runtime/fyd2_track.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/limits.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd2_search_request.hpp"
#include "bioaware/runtime/fyd2_track_json.hpp"
#include "test_util.hpp"

namespace bioaware::runtime {
namespace {

using softness::defaultFyd2Model;

TEST(Track, IsTheSessionItNames) {
  const auto m = defaultFyd2Model();
  TrackRequest r;
  r.duration_s = 2.0;
  r.render_frames = false;
  const TrackResult t = track(m, r);
  SessionOptions o;
  o.controller = Fyd2ControllerFamily::Improved;
  o.reference_SI = m.sigma_ref_N_per_m;
  o.duration_s = 2.0;
  o.render_frames = false;
  const SessionResult s = runSession(m, o);
  EXPECT_EQ(t.rmse_N_per_mm, s.stiffness_rmse_N_per_mm);
  EXPECT_EQ(t.samples, s.stiffness_samples);
  EXPECT_EQ(t.reference_N_per_mm, m.sigma_ref_N_per_m * 1e-3);
  EXPECT_FALSE(t.xi_N_per_mm4.has_value());
  const Json j = toJson(t);
  EXPECT_EQ(j["mode"], "stiffness");
  EXPECT_EQ(j["safety"], "ok");
  EXPECT_FALSE(j.contains("within25_fraction"));
  // F(A): specimen 2's xi is the default reference.
  r.mode = ControlMode::Fa;
  r.specimen = 2;
  r.duration_s = 1.0;
  const TrackResult f = track(m, r);
  EXPECT_NEAR(*f.xi_N_per_mm4, m.xi_specimen2_N_per_m4 * 1e-12, 1e-18);
  EXPECT_EQ(f.specimen, 2);
  EXPECT_FALSE(toJson(f).contains("rmse_N_per_mm"));
}

TEST(Track, TheReferenceIsCheckedAgainstTheDevice) {
  const auto m = defaultFyd2Model();
  const DeviceLimits lim = deviceLimits(m);
  TrackRequest r;
  r.duration_s = 1.0;
  r.render_frames = false;
  r.reference_SI = 100e3;  // 100 N/mm
  EXPECT_THROW(track(m, r), BeyondLimitsError);
  r.clamp = true;
  const TrackResult t = track(m, r);
  EXPECT_EQ(t.clamped_from, 100.0);
  EXPECT_NEAR(*t.reference_N_per_mm, lim.sigma_max_N_per_m * 1e-3, 1e-12);
  r.reference_SI = -1.0;
  test::expectInputError([&] { track(m, r); }, "reference_SI", "-1");
  r.reference_SI = 0.0;
  r.specimen = 3;
  test::expectInputError([&] { track(m, r); }, "specimen", "3");
  r.specimen = 1;
  r.duration_s = 601.0;
  test::expectInputError([&] { track(m, r); }, "duration_s", "601");
  r.duration_s = 1.0;
  r.regime = "easy";
  test::expectInputError([&] { track(m, r); }, "regime", "easy");
}

TEST(Track, TheLogIsWrittenInTheCsvColumns) {
  TrackRequest r;
  r.duration_s = 1.0;
  r.render_frames = false;
  const TrackResult t = track(defaultFyd2Model(), r);
  const std::string path = (std::filesystem::temp_directory_path() / "bioaware_track_log.csv").string();
  writeTrackLog(path, t.session.log);
  const CsvTable back = CsvTable::read(path);
  EXPECT_EQ(back.header(), (std::vector<std::string>{"t_s", "depth_mm", "force_N", "stretch_deg", "stiffness_N_per_mm"}));
  ASSERT_EQ(back.rows(), t.session.log.t_s.size());
  EXPECT_EQ(back.numbers("force_N").back(), t.session.log.force_N.back());
  std::filesystem::remove(path);
}

TEST(SearchRequest, EachSweepIsItsGrid) {
  const auto m = defaultFyd2Model();
  Fyd2SearchRequest r;
  r.quick = true;
  const Fyd2RegimeGrid quick = fyd2SearchGrid(m, r);
  EXPECT_EQ(quick.rates_hz, std::vector<double>{100.0});
  EXPECT_EQ(quick.forms.size(), 2u);
  r.quick = false;
  r.sweep = Fyd2Sweep::Camera;
  const Fyd2RegimeGrid camera = fyd2SearchGrid(m, r);
  EXPECT_EQ(camera.camera_frame_rates_hz.size(), 9u);
  EXPECT_EQ(camera.forms.size(), 1u);  // the thesis regime's reading held
  r.sweep = Fyd2Sweep::AreaCorrection;
  const Fyd2RegimeGrid cf = fyd2SearchGrid(m, r);
  EXPECT_EQ(cf.area_corrections.size(), 2u);
  EXPECT_EQ(cf.lambda_scales.size(), 5u);
  r.duration_s = 0.0;
  test::expectInputError([&] { fyd2SearchGrid(m, r); }, "duration_s", "(0, 120]");
  EXPECT_STREQ(toString(Fyd2Sweep::AreaCorrection), "area_correction");
}

}  // namespace
}  // namespace bioaware::runtime
