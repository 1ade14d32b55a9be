// `bioaware ftsense calibrate|evaluate|rig`: the 36-axis object's calibration (6.1)-(6.13)
// from a dataset CSV, its evaluation in % of full scale, and the simulated rig that writes one.
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"
#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/json.hpp"
#include "args.hpp"
#include "cmd_ftsense.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

std::vector<std::vector<int>> parseLoadings(const std::string& text) {
  std::vector<std::vector<int>> sets;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::vector<int> faces;
    std::stringstream parts(item);
    std::string p;
    while (std::getline(parts, p, '+')) {
      if (p.size() != 1 || p[0] < '1' || p[0] > '6') {
        throw InputError("--loadings", "expected faces 1..6 such as '1,2,3' or '1+3,2+4', got " + showValue(text));
      }
      faces.push_back(p[0] - '0');
    }
    if (faces.empty()) throw InputError("--loadings", "empty face set in " + showValue(text));
    sets.push_back(faces);
  }
  if (sets.empty()) throw InputError("--loadings", "no face given");
  return sets;
}

/// Runs `fn`; an InputError about a library field (or an element of it, "face_sets[2]") comes
/// out naming the option that gave it.
template <class F>
decltype(auto) withOptions(const std::vector<std::pair<std::string, std::string>>& fields, F&& fn) {
  try {
    return std::forward<F>(fn)();
  } catch (const InputError& e) {
    for (const auto& [field, option] : fields) {
      const std::string& f = e.field();
      if (f == field || (f.rfind(field + "[", 0) == 0)) {
        const std::string what = e.what();
        throw InputError(option, what.substr(std::min(what.size(), f.size() + 2)));
      }
    }
    throw;
  }
}

}  // namespace

void addFtsenseCalibration(CLI::App& ft) {
  {
    struct Opts {
      std::string method, data, out, sensor = ftsense::defaultSensorModelPath();
      int flange_face = 6;
      bool no_offsets = false, json = false;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = ft.add_subcommand("calibrate", "Least-squares calibration matrix of the 36-axis object (thesis 6.1)");
    cmd->add_option("--method", o->method, "face-by-face | quasi-global | global")->required();
    cmd->add_option("--data", o->data, "Dataset CSV: loaded_face, f1_fx_N..f6_tz_Nm, g01..g36")->required();
    cmd->add_option("--out", o->out, "Calibration YAML to write");
    cmd->add_option("--sensor", o->sensor, "Sensor model YAML (full scale)")->capture_default_str();
    cmd->add_option("--flange-face", o->flange_face, "Face covered by flange 1 (quasi-global)")->capture_default_str();
    cmd->add_flag("--no-offsets", o->no_offsets, "Fit W = C s without the offset column");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->callback([o] {
      ftsense::CalibrationOptions opts;
      opts.method = ftsense::parseMethod(o->method, "--method");
      opts.estimate_offsets = !o->no_offsets;
      opts.flange_face = o->flange_face;
      const ftsense::SensorModel model = ftsense::loadSensorModel(o->sensor);
      const ftsense::CalibrationDataset data = ftsense::readDataset(o->data);
      const ftsense::Calibration cal =
          asOption("--flange-face", "flange_face", [&] { return ftsense::calibrate(data, opts, model.full_scale); });
      if (!o->out.empty()) ftsense::saveCalibration(cal, o->out);
      emit(ftsense::calibrationToJson(cal), o->json);
    });
  }
  {
    struct Opts {
      std::string calibration, data;
      AtiEvaluateOptions ati;
      bool json = false;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = ft.add_subcommand("evaluate",
                                  "Per-face, per-axis rms error of a calibration on a dataset (% of full scale), or the "
                                  "wrenches of gauge voltages through an ATI .cal calibration");
    cmd->add_option("--calibration", o->calibration,
                    "Calibration YAML (from `ftsense calibrate --out`) or an ATI calibration file FTxxxxx.cal")->required();
    cmd->add_option("--data", o->data, "Dataset CSV (YAML calibration)");
    cmd->add_option("--gauges", o->ati.gauges, "Gauge voltages CSV, columns g1_V..g6_V (ATI .cal calibration)");
    cmd->add_option("--bias-samples", o->ati.bias_samples,
                    "With --gauges: subtract the mean of the first N samples (the unloaded sensor's bias)")->capture_default_str();
    cmd->add_option("--out", o->ati.out, "With --gauges: write the wrenches to this CSV (fx_N .. tz_Nm)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->callback([o] {
      if (ftsense::looksLikeAtiCalibration(o->calibration)) {
        if (!o->data.empty()) throw InputError("--data", "an ATI .cal calibration converts gauge voltages: give --gauges G.csv");
        if (o->ati.gauges.empty()) throw InputError("--gauges", "required with an ATI .cal calibration (columns g1_V..g6_V)");
        emit(evaluateAtiCalibration(o->calibration, o->ati), o->json);
        return;
      }
      if (!o->ati.gauges.empty()) throw InputError("--gauges", "needs an ATI .cal calibration; a YAML calibration is evaluated on --data");
      if (o->data.empty()) throw InputError("--data", "required with a YAML calibration (dataset CSV)");
      const ftsense::Calibration cal = ftsense::loadCalibration(o->calibration);
      const ftsense::Evaluation e = ftsense::evaluate(cal, ftsense::readDataset(o->data));
      emit(ftsense::evaluationToJson(cal, e), o->json);
    });
  }
  {
    struct Opts {
      std::string loadings = "1,2,3,4,5,6", flange = "face", out, sensor = ftsense::defaultSensorModelPath();
      int per_set = 40, flange_face = 6;
      double load_fraction = 0.8;
      unsigned seed = 1;
      bool json = false;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = ft.add_subcommand("rig", "Simulated calibration rig: writes a dataset CSV of known wrenches and gauges");
    cmd->add_option("--loadings", o->loadings, "Face sets loaded in turn: '1,2,3' or '1+3,2+4'")->capture_default_str();
    cmd->add_option("--per-set", o->per_set, "Random wrenches per face set")->capture_default_str();
    cmd->add_option("--flange", o->flange, "frame (flange 1) | face (flange 2)")->capture_default_str();
    cmd->add_option("--flange-face", o->flange_face, "Face the flange is on")->capture_default_str();
    cmd->add_option("--load-fraction", o->load_fraction, "Wrench amplitude, fraction of full scale")->capture_default_str();
    cmd->add_option("--seed", o->seed, "Random seed")->capture_default_str();
    cmd->add_option("--sensor", o->sensor, "Sensor model YAML")->capture_default_str();
    cmd->add_option("--out", o->out, "Dataset CSV to write")->required();
    cmd->add_flag("--json", o->json, "Print one JSON object");
    cmd->callback([o] {
      const auto sets = parseLoadings(o->loadings);
      if (o->flange != "frame" && o->flange != "face") {
        throw InputError("--flange", "expected 'frame' or 'face', got " + showValue(o->flange));
      }
      const auto flange = o->flange == "frame" ? ftsense::Flange::Frame : ftsense::Flange::Face;
      const ftsense::SensorModel model = ftsense::loadSensorModel(o->sensor);
      std::mt19937_64 rng(o->seed);
      const auto d = withOptions(
          {{"face_sets", "--loadings"}, {"per_set", "--per-set"}, {"load_fraction", "--load-fraction"},
           {"flange_face", "--flange-face"}},
          [&] { return ftsense::simulateRig(model, sets, o->per_set, o->load_fraction, flange, o->flange_face, rng); });
      ftsense::writeDataset(d, o->out);
      emit(Json{{"samples", d.samples()}, {"out", o->out}, {"flange", o->flange}, {"flange_face", o->flange_face}},
           o->json);
    });
  }
}

}  // namespace bioaware::cli
