// `reproduce ftsense`: thesis ch. 6 in simulation -- face-by-face / quasi-global / global
// calibration with one and two faces loaded (figs. 6.5-6.17), the contact experiment of
// fig. 6.21 on a Nano17 and on the calibrated sensorized object, and the issue's test vector.
#include <Eigen/Geometry>
#include <cmath>

#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/contact_experiment.hpp"
#include "bioaware/reproduce/sections.hpp"
#include "bioaware/core/model_path.hpp"

namespace bioaware::reproduce {
namespace {

using namespace bioaware::ftsense;

const std::vector<std::vector<int>> kSingles = {{1}, {2}, {3}, {4}, {5}, {6}};
const std::vector<std::vector<int>> kFive = {{1}, {2}, {3}, {4}, {5}};
const std::vector<std::vector<int>> kPairs = {{1, 3}, {2, 4}, {5, 2}, {5, 3}, {5, 4}};  // figs. 6.7, 6.11, 6.16

Json experimentToJson(const ContactExperiment& e) {
  Json est = Json::array();
  for (const auto& t : e.touches) {
    est.push_back(Json{{"target_mm", toJson(1e3 * t.target.head<2>())},
                       {"estimate_mm", toJson(1e3 * t.estimate.head<2>())},
                       {"error_mm", 1e3 * t.error_m}});
  }
  return Json{{"mean_error_mm", 1e3 * e.mean_error_m},
              {"max_error_mm", 1e3 * e.max_error_m},
              {"missed", e.missed},
              {"touches", est}};
}

Json issueTestVector() {
  Ellipsoid e;
  e.A = Eigen::Vector3d(1.0, 10.0 / 12.0, 0.5).asDiagonal();
  e.R = 0.010;
  const ContactResult r =
      contact(Surface{e}, {Eigen::Vector3d(1, 0.5, -5), Eigen::Vector3d(-0.01, 0.02, 0.002)});
  return Json{{"expected_point_m", {0.0, 0.0, 0.020}},
              {"point_m", toJson(r.point_m)},
              {"normal_torque_Nm", r.normal_torque_Nm},
              {"error_m", (r.point_m - Eigen::Vector3d(0, 0, 0.020)).norm()}};
}

Json runFtsense(Context& ctx) {
  const bool quick = ctx.quick();
  const int per = quick ? 15 : 60;
  std::mt19937_64 rng(2012);
  const SensorModel model = loadSensorModel(defaultSensorModelPath());
  const Vector6d fs = model.full_scale;
  ctx.addRegime({"nominal", "the sensorized object of models/sensors/sensorized_object.yaml on a simulated calibration rig",
                 {{"sensor", "models/sensors/sensorized_object.yaml (linear, cross-talk, gauge noise)"},
                  {"gauge_noise_counts_rms", model.noise_counts},
                  {"calibration_loads_per_face", per},
                  {"touches", quick ? 3 : 20}}});

  ctx.progress() << "ftsense: calibrating (face by face, quasi-global, global)\n";
  CalibrationDataset fbfData = simulateRig(model, kFive, per, 0.8, Flange::Frame, 6, rng);
  fbfData.append(simulateRig(model, {{6}}, per, 0.8, Flange::Frame, 1, rng));  // flange moved for face 6
  const Calibration fbf = calibrate(fbfData, {CalibrationMethod::FaceByFace, true, 6}, fs);
  const Calibration quasi = calibrate(simulateRig(model, kFive, per, 0.8, Flange::Frame, 6, rng),
                                      {CalibrationMethod::QuasiGlobal, true, 6}, fs);
  const Calibration global = calibrate(simulateRig(model, kSingles, per, 0.8, Flange::Face, 6, rng),
                                       {CalibrationMethod::Global, true, 6}, fs);

  // Test sets as in the thesis: one face at a time 1-5, then the pairs; each method with its mount.
  const int nTest = quick ? 8 : 30;
  const std::vector<int> faces15 = {1, 2, 3, 4, 5};
  struct Row {
    std::string name;
    const Calibration* cal;
    Flange flange;
    double single = 0, pair = 0;
    Evaluation pairEval;
  };
  std::vector<Row> rows = {{"face_by_face", &fbf, Flange::Frame, 0, 0, {}},
                           {"quasi_global", &quasi, Flange::Frame, 0, 0, {}},
                           {"global", &global, Flange::Face, 0, 0, {}}};
  const CalibrationDataset singleFrame = simulateRig(model, kFive, nTest, 0.5, Flange::Frame, 6, rng);
  const CalibrationDataset pairFrame = simulateRig(model, kPairs, nTest, 0.5, Flange::Frame, 6, rng);
  const CalibrationDataset singleFace = simulateRig(model, kFive, nTest, 0.5, Flange::Face, 6, rng);
  const CalibrationDataset pairFace = simulateRig(model, kPairs, nTest, 0.5, Flange::Face, 6, rng);
  Json calib = Json::object();
  for (auto& r : rows) {
    const bool frame = r.flange == Flange::Frame;
    r.single = overallRmsPercentFs(evaluate(*r.cal, frame ? singleFrame : singleFace), faces15);
    r.pairEval = evaluate(*r.cal, frame ? pairFrame : pairFace);
    r.pair = overallRmsPercentFs(r.pairEval, faces15);
    Json perFace = Json::array();
    for (int f : faces15) perFace.push_back(std::sqrt(r.pairEval.rms_percent_fs.row(f - 1).squaredNorm() / 6.0));
    calib[r.name] = Json{{"fit_rms_percent_fs", r.cal->fit_rms_percent_fs},
                         {"one_face_rms_percent_fs", r.single},
                         {"two_faces_rms_percent_fs", r.pair},
                         {"two_faces_per_face_rms_percent_fs", perFace},
                         {"condition", r.cal->diagnostics.condition}};
  }
  ctx.addFigure({"fig6.5", "face-by-face calibration, one face loaded: rms error faces 1-5", std::nullopt,
                 rows[0].single, "% FS", "lower", "prediction", "nominal"});
  ctx.addFigure({"fig6.7", "face-by-face calibration, two faces loaded: rms error faces 1-5", std::nullopt,
                 rows[0].pair, "% FS", "lower", "prediction", "nominal"});
  ctx.addFigure({"fig6.11", "quasi-global calibration, two faces loaded: rms error faces 1-5", std::nullopt,
                 rows[1].pair, "% FS", "lower", "prediction", "nominal"});
  ctx.addFigure({"fig6.14", "global calibration, one face loaded: rms error faces 1-5", std::nullopt,
                 rows[2].single, "% FS", "lower", "prediction", "nominal"});
  ctx.addFigure({"fig6.16", "global calibration, two faces loaded: rms error faces 1-5", std::nullopt,
                 rows[2].pair, "% FS", "lower", "prediction", "nominal"});

  Plot perFacePlot{"fig6_7_vs_6_16.png", "Two faces loaded (1-3, 2-4, 5-2, 5-3, 5-4): error per face",
                   "face", "rms error (% FS)", true, {}, ""};
  for (const auto& r : rows) {
    Plot::Series s{r.name, {}, {}, "o-"};
    for (int f : faces15) {
      s.x.push_back(f);
      s.y.push_back(std::sqrt(r.pairEval.rms_percent_fs.row(f - 1).squaredNorm() / 6.0));
    }
    perFacePlot.series.push_back(s);
  }
  perFacePlot.caption = "With the model's cross-talk, face-by-face calibration (6.1)-(6.3) reads fictitious "
                        "wrenches when two faces are loaded (thesis figs. 6.7-6.8); global calibration "
                        "(6.9)-(6.13) does not (figs. 6.16-6.17).";
  perFacePlot.figures = {"fig6.5", "fig6.7", "fig6.11", "fig6.14", "fig6.16"};
  ctx.addPlot(perFacePlot);

  // Fig. 6.7/6.16-like trace: face 1 Fz read with face 1 and face 3 loaded together.
  {
    Plot trace{"fig6_7_trace.png", "Faces 1 and 3 loaded together: face 1 Fz", "sample", "Fz face 1 (N)", false, {}, ""};
    Plot::Series ref{"reference (ATI Delta)", {}, {}, "k--"}, a{"face by face", {}, {}, "r-"}, b{"global", {}, {}, "b-"};
    const Eigen::MatrixXd estFbf = (fbf.C * pairFrame.S).colwise() + fbf.bias;
    const Eigen::MatrixXd estGlob = (global.C * pairFace.S).colwise() + global.bias;
    for (int k = 0; k < nTest; ++k) {
      ref.x.push_back(k), a.x.push_back(k), b.x.push_back(k);
      ref.y.push_back(pairFrame.W(2, k));
      a.y.push_back(estFbf(2, k));
      b.y.push_back(estGlob(2, k) - pairFace.W(2, k) + pairFrame.W(2, k));  // global error on the same trace
    }
    trace.series = {ref, a, b};
    trace.caption = "Reference face-1 Fz and the value read; the global curve shows its error added to the "
                    "same reference for comparison.";
    ctx.addPlot(trace);
  }

  ctx.progress() << "ftsense: contact experiment of fig. 6.21\n";
  const int touches = quick ? 3 : 20;
  const Nano17Model nano = loadNano17Model(findModel("sensors/ati_nano17.yaml").string());
  const FingertipPress press;
  const ContactExperiment a = runNano17Experiment(nano, touches, press, rng);
  const ContactExperiment b = runSensorizedObjectExperiment(model, global, 5, touches, press, rng);
  ctx.addFigure({"fig6.21a", "contact point error on the ATI Nano17 model (mean over touches)", std::nullopt,
                 1e3 * a.mean_error_m, "mm", "lower", "prediction", "nominal"});
  ctx.addFigure({"fig6.21b", "contact point error on face 5 of the sensorized object after global calibration",
                 3.0, 1e3 * b.mean_error_m, "mm", "lower", "reproduction", "nominal", 2.5, std::nullopt,
                 "docs/ftsense.md#why-fig-621b-is-not-reproduced"});
  Plot pts{"fig6_21.png", "Contact points on the 46x46 mm patch (fig. 6.21)", "x (mm)", "y (mm)", false, {}, ""};
  Plot::Series ref{"touched points", {}, {}, "ks"}, pa{"Nano17", {}, {}, "r."}, pb{"sensorized object", {}, {}, "b."};
  for (const auto& p : fig621Points()) ref.x.push_back(1e3 * p.x()), ref.y.push_back(1e3 * p.y());
  for (const auto& t : a.touches) {
    if (t.contact) pa.x.push_back(1e3 * t.estimate.x()), pa.y.push_back(1e3 * t.estimate.y());
  }
  for (const auto& t : b.touches) {
    if (t.contact) pb.x.push_back(1e3 * t.estimate.x()), pb.y.push_back(1e3 * t.estimate.y());
  }
  pts.series = {ref, pa, pb};
  pts.figures = {"fig6.21a", "fig6.21b"};
  pts.caption = "Black: the 8 points of the 26x26 mm square and the centre. Red: Nano17 (datasheet noise). "
                "Blue: sensorized object, face 5, after global calibration (model noise).";
  ctx.addPlot(pts);

  // The curved patches of fig. 6.2 on face 5: presses near the top of the sphere and the
  // ellipsoid (within 10 mm of the face centre), read through the global calibration.
  Json patches = Json::object();
  for (auto [name, shape] : {std::pair{"cube", PatchShape::Cube}, std::pair{"sphere", PatchShape::Sphere},
                             std::pair{"ellipsoid", PatchShape::Ellipsoid}}) {
    const Surface patch = patchSurface(model, 5, shape);
    std::uniform_real_distribution<double> u(-0.010, 0.010);
    double sum = 0.0;
    int n = 0, missed = 0;
    for (int k = 0; k < 9 * touches; ++k) {
      // The patch point above (x, y) of the face, by bisection along the face normal.
      const double x = u(rng), y = u(rng);
      double lo = 0.0, hi = 0.08;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector3d pF = patch.rotation.transpose() * (Eigen::Vector3d(x, y, mid) - patch.center_m);
        (surfaceFunction(patch.shape, pF, nullptr) < 0.0 ? lo : hi) = mid;
      }
      const Eigen::Vector3d c(x, y, 0.5 * (lo + hi));
      const Eigen::Vector3d nrm = surfaceNormal(patch, c);
      const Eigen::Vector3d f = -2.5 * nrm + 0.5 * nrm.unitOrthogonal();
      const SensorWrench w = wrenchFromContact(patch, c, f, 2e-4);
      Vector6d w6;
      w6 << w.force_N, w.moment_Nm;
      const Vector6d read = readFaceWrench(model, global, 5, w6, &rng);
      const ContactResult r = contact(patch, {read.head<3>(), read.tail<3>()});
      if (r.contact()) {
        sum += (r.point_m - c).norm();
        ++n;
      } else {
        ++missed;
      }
    }
    patches[name] = Json{{"mean_error_mm", n ? 1e3 * sum / n : NAN}, {"touches", n + missed}, {"missed", missed}};
  }

  // Noise sensitivity: contact error against the gauge noise of the sensorized object.
  Plot noise{"ftsense_noise.png", "Contact error vs gauge noise (sensorized object, face 5)",
             "gauge noise (counts rms)", "mean contact error (mm)", true, {}, ""};
  Plot::Series ns{"global calibration", {}, {}, "o-"};
  Json noiseJson = Json::array();
  for (double scale : quick ? std::vector<double>{0.5, 2, 8} : std::vector<double>{0.25, 0.5, 1, 2, 4, 8, 16}) {
    SensorModel m = model;
    m.noise_counts = model.noise_counts * scale;
    const Calibration c = calibrate(simulateRig(m, kSingles, per, 0.8, Flange::Face, 6, rng),
                                    {CalibrationMethod::Global, true, 6}, fs);
    const double err = 1e3 * runSensorizedObjectExperiment(m, c, 5, touches, press, rng).mean_error_m;
    ns.x.push_back(m.noise_counts);
    ns.y.push_back(err);
    noiseJson.push_back(Json{{"noise_counts", m.noise_counts}, {"mean_error_mm", err}});
  }
  noise.series = {ns};
  noise.caption = "The gauge noise goes through both the calibration and the measurement; the error grows "
                  "about linearly with it.";
  ctx.addPlot(noise);

  return Json{{"ftsense",
               Json{{"calibration", calib},
                    {"contact_fig6_21",
                     Json{{"points_mm", [] {
                             Json p = Json::array();
                             for (const auto& x : fig621Points()) p.push_back(toJson(1e3 * x));
                             return p;
                           }()},
                          {"nano17", experimentToJson(a)},
                          {"sensorized_object", experimentToJson(b)}}},
                    {"contact_patches_fig6_2", patches},
                    {"noise_sensitivity", noiseJson},
                    {"issue_test_vector", issueTestVector()}}}};
}

}  // namespace

Section ftsenseSection() {
  return {"ftsense", "ch. 6: multi-face F/T calibration (face by face, quasi-global, global), contact points (fig. 6.21)",
          runFtsense};
}

}  // namespace bioaware::reproduce
