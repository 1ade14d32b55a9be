// The grids of `softness search-regime`: full, quick, or one device parameter swept.
#include "bioaware/runtime/fyd2_search_request.hpp"

#include "bioaware/core/error.hpp"

namespace bioaware::runtime {

const char* toString(Fyd2Sweep s) {
  switch (s) {
    case Fyd2Sweep::None: return "none";
    case Fyd2Sweep::Camera: return "camera";
    case Fyd2Sweep::Lambda: return "lambda";
    case Fyd2Sweep::AreaCorrection: return "area_correction";
  }
  return "unknown";
}

Fyd2RegimeGrid fyd2SearchGrid(const softness::Fyd2Model& m, const Fyd2SearchRequest& r) {
  if (!(r.duration_s > 0.0) || !(r.duration_s <= kMaxSearchDuration_s)) {
    throw InputError("duration_s", "must be in (0, " + showValue(kMaxSearchDuration_s) + "] s, got " + showValue(r.duration_s));
  }
  using Pi = softness::Fyd2PiSpec;
  Fyd2RegimeGrid g;
  g.duration_s = r.duration_s, g.render_frames = r.render_frames;
  if (r.quick) {
    g.stiffness_error_units = {Pi::ErrorUnit::NPerMm}, g.fa_error_units = {Pi::ErrorUnit::Relative};
    g.command_units = {Pi::CommandUnit::Deg}, g.integrals = {Pi::IntegralTimeBase::PerSample}, g.rates_hz = {100.0};
    g.stiffness_finger_speeds_m_per_s = {0.03}, g.camera_latencies_s = {0.1};
  }
  if (r.sweep == Fyd2Sweep::None) return g;
  // The thesis regime's reading held (both loops share its unit, form, integral and rate)
  // while a device parameter the thesis leaves open varies. The camera: 7.5-30 fps spans a
  // 1.3 MP USB 2.0 webcam's modes, 40-60 fps shows what a faster camera would do. The
  // lambda table (5.1): the thesis prints no values, ours is chosen (fyd2.yaml).
  const softness::Fyd2Regime& t = softness::findRegime(m, "thesis");
  g.stiffness_error_units = {t.thesis_stiffness.error_unit}, g.fa_error_units = {t.thesis_fa.error_unit};
  g.command_units = {t.thesis_fa.command_unit}, g.forms = {t.thesis_fa.form};
  g.integrals = {t.thesis_fa.integral}, g.rates_hz = {t.thesis_fa.rate_hz}, g.xi_pairings = {t.thesis_fa.xi_pairing};
  g.stiffness_finger_speeds_m_per_s = {t.stiffness_finger_speed_m_per_s};
  if (r.sweep == Fyd2Sweep::Camera) {
    g.camera_frame_rates_hz = {7.5, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0};
    g.camera_latencies_s = {0.1}, g.camera_latency_frames = {1.0};
  } else {
    g.camera_latencies_s = {t.camera_latency_s}, g.lambda_scales = {0.6, 0.8, 1.0, 1.25, 1.6};
  }
  // Table 5.1's C.F. varies 1.5-6 with theta; the plant's area follows it or the constant.
  if (r.sweep == Fyd2Sweep::AreaCorrection) {
    g.area_corrections = {softness::AreaCorrectionSource::Constant, softness::AreaCorrectionSource::ByTheta};
  }
  return g;
}

Fyd2RegimeSearch searchFyd2Regime(const softness::Fyd2Model& m, const Fyd2SearchRequest& r, std::ostream* progress) {
  return searchFyd2Regime(m, fyd2SearchGrid(m, r), {}, progress);
}

}  // namespace bioaware::runtime
