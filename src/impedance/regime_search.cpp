// The thesis-regime search: a factorial grid run on worker threads, scored cell by cell.
#include "bioaware/impedance/regime_search.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"

namespace bioaware::impedance {
namespace {

std::vector<double> axis(const yaml::Field& f, const std::string& key, double base, bool positive) {
  if (!f.has(key)) return {base};
  const auto list = f[key];
  if (list.size() == 0) throw InputError(list.path, "needs at least one value");
  std::vector<double> v;
  for (std::size_t i = 0; i < list.size(); ++i) v.push_back(positive ? list[i].asPositive() : list[i].asNonNegative());
  return v;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::size_t RegimeGrid::size() const {
  return sample_time_s.size() * duration_s.size() * motion_scale.size() * stiffness_mean_scale.size() *
         stiffness_variation_scale.size() * frequency_scale.size() * sensors.size() * discrete_model.size() *
         angle_unit.size();
}

ImpedanceRegime RegimeGrid::cell(std::size_t index, const ImpedanceRegime& base) const {
  ImpedanceRegime r = base;
  // Mixed-radix digits of `index`, the last axis fastest.
  const auto digit = [&index](std::size_t n) {
    const std::size_t d = index % n;
    index /= n;
    return d;
  };
  r.angle_unit = angle_unit[digit(angle_unit.size())];
  r.discrete_model = discrete_model[digit(discrete_model.size())];
  const auto& s = sensors[digit(sensors.size())];
  r.encoder_bits = s.first;
  r.torque_noise_fraction = s.second;
  r.frequency_scale = frequency_scale[digit(frequency_scale.size())];
  r.stiffness_variation_scale = stiffness_variation_scale[digit(stiffness_variation_scale.size())];
  r.stiffness_mean_scale = stiffness_mean_scale[digit(stiffness_mean_scale.size())];
  r.motion_scale = motion_scale[digit(motion_scale.size())];
  r.duration_s = duration_s[digit(duration_s.size())];
  r.sample_time_s = sample_time_s[digit(sample_time_s.size())];
  return r;
}

RegimeGrid readRegimeGrid(const yaml::Field& f, const ImpedanceRegime& base) {
  RegimeGrid g;
  g.sample_time_s = axis(f, "sample_time_s", base.sample_time_s, true);
  g.duration_s = axis(f, "duration_s", base.duration_s, true);
  g.motion_scale = axis(f, "motion_scale", base.motion_scale, false);
  g.stiffness_mean_scale = axis(f, "stiffness_mean_scale", base.stiffness_mean_scale, false);
  g.stiffness_variation_scale = axis(f, "stiffness_variation_scale", base.stiffness_variation_scale, false);
  g.frequency_scale = axis(f, "frequency_scale", base.frequency_scale, true);
  if (f.has("sensors")) {
    const auto list = f["sensors"];
    if (list.size() == 0) throw InputError(list.path, "needs at least one value");
    for (std::size_t i = 0; i < list.size(); ++i) {
      // Each entry read as a regime over the base, so it is checked the same way.
      const ImpedanceRegime s = readRegime(list[i], base, base.name);
      g.sensors.emplace_back(s.encoder_bits, s.torque_noise_fraction);
    }
  } else {
    g.sensors = {{base.encoder_bits, base.torque_noise_fraction}};
  }
  const auto names = [&f](const std::string& key, auto base_value, auto parse) {
    using T = decltype(base_value);
    if (!f.has(key)) return std::vector<T>{base_value};
    const auto list = f[key];
    if (list.size() == 0) throw InputError(list.path, "needs at least one value");
    std::vector<T> v;
    for (std::size_t i = 0; i < list.size(); ++i) v.push_back(parse(list[i].asString(), list[i].path));
    return v;
  };
  g.discrete_model = names("discrete_model", base.discrete_model, parseDiscreteModel);
  g.angle_unit = names("angle_unit", base.angle_unit, parseAngleUnit);
  return g;
}

ThesisFigure readThesisFigure(const yaml::Field& f) {
  ThesisFigure t;
  t.id = f["id"].asString();
  t.mre.stiffness_mre = f["stiffness_mre"].asPositive();
  t.mre.damping_mre = f["damping_mre"].asPositive();
  t.mre.inertia_mre = f["inertia_mre"].asPositive();
  return t;
}

RegimeScore scoreRegime(const ImpedanceErrors& b, const ImpedanceErrors& i, const ImpedanceErrors& t, double factor) {
  const double base[3] = {b.stiffness_mre, b.damping_mre, b.inertia_mre};
  const double ours[3] = {i.stiffness_mre, i.damping_mre, i.inertia_mre};
  const double thesis[3] = {t.stiffness_mre, t.damping_mre, t.inertia_mre};
  RegimeScore s{true, true, 0.0};
  for (int q = 0; q < 3; ++q) {
    const double ratio = base[q] / thesis[q];
    const bool finite = std::isfinite(ratio) && ratio > 0.0;
    s.reproduced = s.reproduced && finite && ratio >= 1.0 / factor && ratio <= factor;
    s.improved_half = s.improved_half && std::isfinite(ours[q]) && ours[q] <= 0.5 * thesis[q];
    s.distance = std::max(s.distance, finite ? std::abs(std::log(ratio)) : INFINITY);
  }
  return s;
}

RegimeSearch searchRegimes(const VsaExperiment& e, const ImpedanceRegime& base, const RegimeGrid& grid,
                           const ImpedanceErrors& thesis, double factor, int threads, std::ostream* progress) {
  RegimeSearch out;
  const std::size_t n = grid.size();
  out.cells.resize(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      RegimeCell& c = out.cells[i];
      c.regime = grid.cell(i, base);
      try {
        const RegimeRun r = runInRegime(e, c.regime, {.combined = true, .improved_combined = false, .keep_series = false});
        c.baseline = r.baseline_errors;
        c.improved = r.improved_errors;
        c.baseline_combined = r.baseline_combined_errors;
      } catch (const std::exception& ex) {
        c.failure = ex.what();  // e.g. the simulated actuator left its range
        c.baseline = c.improved = c.baseline_combined = {1.0, 1.0, 1.0};
      }
      c.score = scoreRegime(c.baseline, c.improved, thesis, factor);
      const std::size_t k = ++done;
      if (progress && (k % std::max<std::size_t>(1, n / 20) == 0 || k == n)) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        *progress << "search-regime: " << k << " / " << n << " cells\n" << std::flush;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = out.cells[i].score;
    if (out.closest < 0 || s.distance < out.cells[out.closest].score.distance) out.closest = static_cast<long>(i);
    if (s.reproduced && s.improved_half && (out.best < 0 || s.distance < out.cells[out.best].score.distance)) {
      out.best = static_cast<long>(i);
    }
  }
  return out;
}

const std::vector<std::string>& regimeSearchColumns() {
  static const std::vector<std::string> c = {
      "sample_time_s", "duration_s", "motion_scale", "stiffness_mean_scale", "stiffness_variation_scale",
      "frequency_scale", "encoder_bits", "torque_noise_fraction", "discrete_model", "angle_unit",
      "baseline_stiffness_mre", "baseline_damping_mre", "baseline_inertia_mre",
      "improved_stiffness_mre", "improved_damping_mre", "improved_inertia_mre",
      "baseline_combined_stiffness_mre", "baseline_combined_damping_mre", "baseline_combined_inertia_mre",
      "reproduced", "improved_half", "distance", "failure"};
  return c;
}

void writeRegimeSearchCsv(const std::string& path, const RegimeSearch& search) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write");
  const auto& cols = regimeSearchColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << '\n';
  for (const auto& c : search.cells) {
    const auto& r = c.regime;
    const auto errors = [&out](const ImpedanceErrors& e) {
      out << number(e.stiffness_mre) << ',' << number(e.damping_mre) << ',' << number(e.inertia_mre) << ',';
    };
    out << number(r.sample_time_s) << ',' << number(r.duration_s) << ',' << number(r.motion_scale) << ','
        << number(r.stiffness_mean_scale) << ',' << number(r.stiffness_variation_scale) << ','
        << number(r.frequency_scale) << ',' << r.encoder_bits << ',' << number(r.torque_noise_fraction) << ','
        << toString(r.discrete_model) << ',' << toString(r.angle_unit) << ',';
    errors(c.baseline);
    errors(c.improved);
    errors(c.baseline_combined);
    std::string failure = c.failure;
    for (char& ch : failure) {
      if (ch == ',' || ch == '\n' || ch == '"') ch = ' ';
    }
    out << (c.score.reproduced ? 1 : 0) << ',' << (c.score.improved_half ? 1 : 0) << ',' << number(c.score.distance)
        << ',' << failure << '\n';
  }
  if (!out) throw InputError(path, "write failed");
}

RegimeSearchSummary searchRegime(const RegimeSearchRequest& request, std::ostream* progress) {
  if (!(request.factor >= 1.0 && request.factor <= 100.0)) {
    throw InputError("factor", "must be in [1, 100], got " + showValue(request.factor));
  }
  if (request.threads < 1 || request.threads > 64) {
    throw InputError("threads", "must be in [1, 64], got " + showValue(request.threads));
  }
  const VsaExperiment e = loadVsaExperiment(request.model_path);
  const ThesisFigure thesis = loadThesisFigure(request.model_path);
  const ImpedanceRegime base = baseRegime(e, "search");
  const RegimeGrid grid = loadRegimeGrid(request.model_path, base, request.quick);
  if (progress) *progress << "search-regime: " << grid.size() << " cells on " << request.threads << " threads\n";
  RegimeSearchSummary s;
  s.search = searchRegimes(e, base, grid, thesis.mre, request.factor, request.threads, progress);
  s.model = e.model.name;
  s.figure = thesis.id;
  s.thesis = thesis.mre;
  s.factor = request.factor;
  s.cells = s.search.cells.size();
  for (const auto& c : s.search.cells) {
    s.reproduced += c.score.reproduced;
    s.reproduced_and_improved_half += c.score.reproduced && c.score.improved_half;
  }
  if (s.search.best >= 0) s.best = s.search.cells[static_cast<std::size_t>(s.search.best)];
  if (s.search.closest >= 0) s.closest = s.search.cells[static_cast<std::size_t>(s.search.closest)];
  return s;
}

}  // namespace bioaware::impedance
