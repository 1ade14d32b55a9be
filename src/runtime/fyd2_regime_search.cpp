// The FYD-2 regime search: every grid row is a set of sessions of runtime::runSession.
#include "bioaware/runtime/fyd2_regime_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/runtime/fyd2_session.hpp"

namespace bioaware::runtime {

using namespace bioaware::softness;

namespace {

double logDistance(double value, double target, double factor) {
  if (!(value > 0.0)) return 1e9;  // nothing measured: never within a factor
  return std::abs(std::log(value / target)) / std::log(factor);
}

/// Every reading of the grid for one loop, in a fixed order (error unit, command unit, form,
/// integral, rate) so that the tables and the first-best tie-break are reproducible.
std::vector<Fyd2PiSpec> readings(const Fyd2PiSpec& gains, const std::vector<Fyd2PiSpec::ErrorUnit>& errors,
                                 const std::vector<Fyd2PiSpec::XiPairing>& pairings, const Fyd2RegimeGrid& g) {
  std::vector<Fyd2PiSpec> out;
  for (auto e : errors)
    for (auto c : g.command_units)
      for (auto f : g.forms)
        for (auto i : g.integrals)
          for (double r : g.rates_hz)
            for (auto x : pairings) {
              Fyd2PiSpec p = gains;
              p.error_unit = e, p.command_unit = c, p.form = f, p.integral = i, p.rate_hz = r, p.xi_pairing = x;
              out.push_back(p);
            }
  return out;
}

SessionResult session(const Fyd2Model& m, ControlMode mode, Fyd2ControllerFamily family, double reference,
                      const Fyd2RegimeGrid& g, std::uint64_t seed) {
  SessionOptions o;
  o.mode = mode, o.controller = family, o.reference_SI = reference, o.duration_s = g.duration_s;
  o.seed = seed, o.render_frames = g.render_frames, o.log_every = 1000000;
  return runSession(m, o);
}

std::string reading(const Fyd2PiSpec& p) {
  std::ostringstream s;
  s << toString(p.error_unit) << ' ' << toString(p.command_unit) << ' ' << toString(p.form) << ' '
    << toString(p.integral) << ' ' << p.rate_hz << " Hz " << toString(p.xi_pairing);
  return s.str();
}

Json piJson(const Fyd2PiSpec& p) {
  return {{"error_unit", toString(p.error_unit)}, {"command_unit", toString(p.command_unit)},
          {"discrete_form", toString(p.form)},   {"integral", toString(p.integral)}, {"rate_hz", p.rate_hz},
          {"xi_pairing", toString(p.xi_pairing)}};
}

}  // namespace

Fyd2RegimeSearch searchFyd2Regime(const Fyd2Model& base, const Fyd2RegimeGrid& g, const Fyd2ThesisTargets& t,
                                  std::ostream* progress) {
  // Refused before any session runs: a by_theta row needs the model's table.
  for (auto cf : g.area_corrections)
    if (cf == AreaCorrectionSource::ByTheta && base.area_correction_by_theta.empty())
      throw InputError("area_correction", "by_theta needs contact.area_correction_by_theta in the model");
  Fyd2RegimeSearch out;
  const auto stiff_readings = readings(base.thesis_stiffness, g.stiffness_error_units, {Fyd2PiSpec::XiPairing::Latest}, g);
  for (double speed : g.stiffness_finger_speeds_m_per_s) {
    Fyd2Model m = base;
    m.finger.speed_m_per_s = speed;
    const double ours = session(m, ControlMode::Stiffness, Fyd2ControllerFamily::Improved, m.sigma_ref_N_per_m, g, g.seed)
                            .stiffness_rmse_N_per_mm;
    for (const auto& pi : stiff_readings) {
      m.thesis_stiffness = pi;
      Fyd2StiffnessRow row;
      row.pi = pi, row.finger_speed_m_per_s = speed, row.improved_rmse_N_per_mm = ours;
      row.thesis_rmse_N_per_mm =
          session(m, ControlMode::Stiffness, Fyd2ControllerFamily::Thesis, m.sigma_ref_N_per_m, g, g.seed).stiffness_rmse_N_per_mm;
      row.distance = logDistance(row.thesis_rmse_N_per_mm, t.stiffness_rmse_N_per_mm, t.rmse_factor);
      row.reproduced = row.distance <= 1.0;
      row.ours_ok = ours <= t.ours_max_stiffness_rmse_N_per_mm;
      if (progress) *progress << "fyd2 search: stiffness " << speed * 1e3 << " mm/s, " << reading(pi) << ": "
                              << row.thesis_rmse_N_per_mm << " N/mm\n";
      out.stiffness.push_back(row);
    }
  }
  const double xis[2] = {base.xi_specimen1_N_per_m4, base.xi_specimen2_N_per_m4};
  const auto fa_readings = readings(base.thesis_fa, g.fa_error_units, g.xi_pairings, g);
  for (auto cf : g.area_corrections)
  for (double scale : g.lambda_scales)
  for (double rate : g.camera_frame_rates_hz) {
    std::vector<double> latencies = g.camera_latencies_s;
    for (double frames : g.camera_latency_frames)
      if (std::find(latencies.begin(), latencies.end(), frames / rate) == latencies.end()) latencies.push_back(frames / rate);
    for (double latency : latencies) {
      Fyd2Model m = base;
      for (double& l : m.lambda.y) l *= scale;
      m.area_correction_source = cf;
      m.finger.speed_m_per_s = g.fa_finger_speed_m_per_s, m.camera_latency_s = latency, m.frame_rate_hz = rate;
      double ours[2];
      for (int s = 0; s < 2; ++s)
        ours[s] = session(m, ControlMode::Fa, Fyd2ControllerFamily::Improved, xis[s], g, 11 + s).within25_fraction;
      for (const auto& pi : fa_readings) {
        m.thesis_fa = pi;
        Fyd2FaRow row;
        row.pi = pi, row.lambda_scale = scale, row.camera_frame_rate_hz = rate, row.camera_latency_s = latency;
        row.area_correction = cf;
        row.ours_ok = true;
        for (int s = 0; s < 2; ++s) {
          const SessionResult r = session(m, ControlMode::Fa, Fyd2ControllerFamily::Thesis, xis[s], g, 11 + s);
          row.within25[s] = r.within25_fraction, row.area_rmsep[s] = r.area_rmsep, row.improved_within25[s] = ours[s];
          row.distance = std::max({row.distance, std::abs(r.within25_fraction - t.within25[s]) / t.within_tolerance,
                                   logDistance(r.area_rmsep, t.area_rmsep[s], t.rmse_factor)});
          row.ours_ok = row.ours_ok && ours[s] >= t.within25[s];
        }
        row.reproduced = row.distance <= 1.0;
        if (progress) *progress << "fyd2 search: F(A) C.F. " << toString(cf) << ", lambda x" << scale << ", " << rate << " fps, latency " << latency << " s, " << reading(pi)
                                << ": within " << row.within25[0] << " / " << row.within25[1] << ", RMSEP "
                                << row.area_rmsep[0] << " / " << row.area_rmsep[1] << "\n";
        out.fa.push_back(row);
      }
    }
  }
  // The closest row where ours stays good; whether it reproduces is its `reproduced`.
  auto best = [](const auto& rows) {
    int b = -1;
    for (int i = 0; i < int(rows.size()); ++i)
      if (rows[i].ours_ok && (b < 0 || rows[i].distance < rows[b].distance)) b = i;
    return b;
  };
  out.best_stiffness = best(out.stiffness), out.best_fa = best(out.fa);
  return out;
}

Json toJson(const Fyd2RegimeSearch& s) {
  Json st = Json::array(), fa = Json::array();
  for (const auto& r : s.stiffness)
    st.push_back({{"reading", piJson(r.pi)}, {"finger_speed_mm_per_s", r.finger_speed_m_per_s * 1e3},
                  {"thesis_pi_rmse_N_per_mm", r.thesis_rmse_N_per_mm}, {"improved_rmse_N_per_mm", r.improved_rmse_N_per_mm},
                  {"reproduced", r.reproduced}, {"ours_ok", r.ours_ok}, {"distance", r.distance}});
  for (const auto& r : s.fa)
    fa.push_back({{"reading", piJson(r.pi)}, {"lambda_scale", r.lambda_scale}, {"area_correction", toString(r.area_correction)}, {"camera_frame_rate_hz", r.camera_frame_rate_hz}, {"camera_latency_s", r.camera_latency_s},
                  {"within25_thesis_pi", {r.within25[0], r.within25[1]}}, {"area_rmsep_thesis_pi", {r.area_rmsep[0], r.area_rmsep[1]}},
                  {"within25_improved", {r.improved_within25[0], r.improved_within25[1]}},
                  {"reproduced", r.reproduced}, {"ours_ok", r.ours_ok}, {"distance", r.distance}});
  return {{"stiffness", st}, {"fa", fa}, {"best_stiffness", s.best_stiffness}, {"best_fa", s.best_fa}};
}

std::string toMarkdown(const Fyd2RegimeSearch& s) {
  std::ostringstream o;
  char buf[320];
  o << "| error | command | form | integral | rate Hz | finger mm/s | thesis PI RMSE N/mm | improved N/mm | reproduced |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < int(s.stiffness.size()); ++i) {
    const auto& r = s.stiffness[i];
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %g | %g | %.4g | %.3g | %s%s |\n", toString(r.pi.error_unit),
                  toString(r.pi.command_unit), toString(r.pi.form), toString(r.pi.integral), r.pi.rate_hz,
                  r.finger_speed_m_per_s * 1e3, r.thesis_rmse_N_per_mm, r.improved_rmse_N_per_mm, r.reproduced ? "yes" : "no",
                  i == s.best_stiffness ? " **(chosen)**" : "");
    o << buf;
  }
  o << "\n| error | command | form | integral | rate Hz | xi pairing | C.F. | λ × | fps | latency s | within ±25% (1 / 2) | RMSEP (1 / 2) | improved within (1 / 2) | reproduced |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < int(s.fa.size()); ++i) {
    const auto& r = s.fa[i];
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %g | %s | %s | %g | %g | %.3g | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %s%s |\n",
                  toString(r.pi.error_unit), toString(r.pi.command_unit), toString(r.pi.form), toString(r.pi.integral),
                  r.pi.rate_hz, toString(r.pi.xi_pairing), toString(r.area_correction), r.lambda_scale, r.camera_frame_rate_hz, r.camera_latency_s, r.within25[0], r.within25[1], r.area_rmsep[0], r.area_rmsep[1],
                  r.improved_within25[0], r.improved_within25[1], r.reproduced ? "yes" : "no", i == s.best_fa ? " **(chosen)**" : "");
    o << buf;
  }
  return o.str();
}

}  // namespace bioaware::runtime
