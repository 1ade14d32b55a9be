// `bioaware ftsense calibrate|evaluate|rig`: the 36-axis object's calibration (6.1)-(6.13)
// from a dataset CSV, its evaluation in % of full scale, and the simulated rig that writes one.
#include <sstream>

#include "bioaware/core/error.hpp"
#include "bioaware/ftsense/ati_calibration.hpp"
#include "bioaware/ftsense/calibration.hpp"
#include "cmd_ftsense.hpp"
#include "commands.hpp"

namespace bioaware::cli {
namespace {

const char* kAxis[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};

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

Json diagnosticsToJson(const ftsense::CalibrationDiagnostics& d) {
  Json notes = Json::array();
  for (const auto& n : d.notes) notes.push_back(n);
  return Json{{"samples", d.samples},
              {"samples_per_face", d.samples_per_face},
              {"gauge_rank", d.gauge_rank},
              {"unknowns", d.unknowns},
              {"condition", d.condition},
              {"notes", notes}};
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
      if (o->flange_face < 1 || o->flange_face > 6) {
        throw InputError("--flange-face", "must be a face 1..6, got " + showValue(o->flange_face));
      }
      const ftsense::SensorModel model = ftsense::loadSensorModel(o->sensor);
      const ftsense::Calibration cal = ftsense::calibrate(ftsense::readDataset(o->data), opts, model.full_scale);
      if (!o->out.empty()) ftsense::saveCalibration(cal, o->out);
      emit(Json{{"method", ftsense::methodName(cal.method)},
                {"matrix", matrixToJson(cal.C)},
                {"bias", toJson(cal.bias)},
                {"fit_rms_percent_fs", cal.fit_rms_percent_fs},
                {"diagnostics", diagnosticsToJson(cal.diagnostics)}},
           o->json);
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
      Json faces = Json::array();
      for (int f = 0; f < 6; ++f) {
        Json axes;
        for (int a = 0; a < 6; ++a) axes[kAxis[a]] = e.rms_percent_fs(f, a);
        faces.push_back(Json{{"face", f + 1}, {"rms_percent_fs", axes}});
      }
      emit(Json{{"method", ftsense::methodName(cal.method)},
                {"faces", faces},
                {"overall_rms_percent_fs", e.overall_rms_percent_fs}},
           o->json);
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
      if (o->flange_face < 1 || o->flange_face > 6) {
        throw InputError("--flange-face", "must be a face 1..6, got " + showValue(o->flange_face));
      }
      const auto flange = o->flange == "frame" ? ftsense::Flange::Frame : ftsense::Flange::Face;
      for (const auto& s : sets) {
        for (int f : s) {
          if (flange == ftsense::Flange::Frame && f == o->flange_face) {
            throw InputError("--loadings", "face " + std::to_string(f) + " is covered by flange 1 and cannot be loaded");
          }
        }
      }
      if (o->per_set < 1) throw InputError("--per-set", "must be >= 1, got " + showValue(o->per_set));
      if (!(o->load_fraction > 0.0 && o->load_fraction <= 1.0)) {
        throw InputError("--load-fraction", "must be in (0, 1], got " + showValue(o->load_fraction));
      }
      const ftsense::SensorModel model = ftsense::loadSensorModel(o->sensor);
      std::mt19937_64 rng(o->seed);
      const auto d = ftsense::simulateRig(model, sets, o->per_set, o->load_fraction, flange, o->flange_face, rng);
      ftsense::writeDataset(d, o->out);
      emit(Json{{"samples", d.samples()}, {"out", o->out}, {"flange", o->flange}, {"flange_face", o->flange_face}},
           o->json);
    });
  }
}

}  // namespace bioaware::cli
