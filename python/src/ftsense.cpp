// bioaware.ftsense: contact detection from wrenches (6.14)-(6.16), vectorised over many wrenches
// (loop in C++), and the 36-axis sensorized object: model, rig, calibration (6.1)-(6.13).
#include <random>

#include "bioaware/core/json.hpp"
#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/contact.hpp"
#include "bioaware/ftsense/surface_json.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::ftsense;

namespace {

constexpr ContactStatus kStatuses[] = {ContactStatus::Contact,         ContactStatus::ForceBelowThreshold,
                                       ContactStatus::AxisMissesSurface, ContactStatus::NotPressing,
                                       ContactStatus::NoConvergence,   ContactStatus::InvalidSurface};
constexpr const char* kStatusNames[] = {"contact",      "force_below_threshold", "axis_misses_surface",
                                        "not_pressing", "no_convergence",        "invalid_surface"};

int statusCode(ContactStatus s) {
  for (int i = 0; i < 6; ++i)
    if (kStatuses[i] == s) return i;
  return 5;
}

Json toJsonValue(const py::object& obj, const char* source) {
  const std::string text = py::module_::import("json").attr("dumps")(obj).cast<std::string>();
  return json::parse(text, source);
}

ContactOptions contactOptions(double min_force_N, int max_iterations, double tolerance, bool allow_iterative) {
  ContactOptions o;
  if (!(min_force_N >= 0.0) || !std::isfinite(min_force_N)) {
    throw InputError("min_force_N", "must be >= 0 and finite, got " + showValue(min_force_N));
  }
  if (max_iterations < 1) throw InputError("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  o.min_force_N = min_force_N;
  o.max_iterations = max_iterations;
  o.tolerance = positive(tolerance, "tolerance");
  o.allow_iterative = allow_iterative;
  return o;
}

PatchShape parseShape(const std::string& s) {
  if (s == "cube") return PatchShape::Cube;
  if (s == "sphere") return PatchShape::Sphere;
  if (s == "ellipsoid") return PatchShape::Ellipsoid;
  throw InputError("shape", "expected 'cube', 'sphere' or 'ellipsoid', got " + showValue(s));
}

int checkedFace(int face) {
  if (face < 1 || face > kFaces) throw InputError("face", "must be in 1..6, got " + std::to_string(face));
  return face;
}

Flange parseFlange(const std::string& s) {
  if (s == "frame") return Flange::Frame;
  if (s == "face") return Flange::Face;
  throw InputError("flange", "expected 'frame' (flange 1) or 'face' (flange 2), got " + showValue(s));
}

py::dict resultDict(const ContactResult& r) {
  py::dict d;
  d["status"] = kStatusNames[statusCode(r.status)];
  d["contact"] = r.contact();
  d["reason"] = describe(r.status);
  d["point_m"] = toVectorArray(r.point);
  d["force_N"] = toVectorArray(r.force);
  d["normal"] = toVectorArray(r.normal);
  d["normal_torque_Nm"] = r.normal_torque_N_m;
  d["iterations"] = r.iterations;
  d["residual"] = r.residual;
  return d;
}

}  // namespace

void bindFtsense(py::module_& m) {
  m.attr("STATUS_NAMES") = std::vector<std::string>(std::begin(kStatusNames), std::end(kStatusNames));

  py::class_<Surface>(m, "Surface", "A known surface (ellipsoid (6.16), sphere, cylinder, plane, superquadric) placed in the sensor frame.")
      .def(py::init([](const py::object& spec) { return surfaceFromJson(toJsonValue(spec, "spec"), "spec"); }),
           py::arg("spec"),
           "From the CLI's SPEC dict, e.g. {'type': 'sphere', 'radius_m': 0.02, 'center_m': [0, 0, 0.01]}\n"
           "(docs/ftsense.md); ValueError names the field.")
      .def_property_readonly("type", [](const Surface& s) { return shapeName(s.shape); })
      .def("spec", [](const Surface& s) { return py::module_::import("json").attr("loads")(surfaceToJson(s).dump()); },
           "The SPEC dict of this surface.")
      .def("__repr__", [](const Surface& s) { return "<Surface " + surfaceToJson(s).dump() + ">"; });

  m.def("detect_contact",
        [](const Surface& surface, const py::object& wrenches, double min_force_N, int max_iterations,
           double tolerance, bool allow_iterative, bool iterative) -> py::object {
          const ContactOptions o = contactOptions(min_force_N, max_iterations, tolerance, allow_iterative);
          const DoubleArray a = asDoubleArray(wrenches, "wrenches");
          const bool single = a.ndim() == 1;
          if (!(single && a.shape(0) == 6) && !(a.ndim() == 2 && a.shape(1) == 6)) {
            throw InputError("wrenches", "expected shape (6,) or (n, 6) rows [fx, fy, fz, mx, my, mz] (N, N m), got " +
                                             shapeText(a));
          }
          const py::ssize_t n = single ? 1 : a.shape(0);
          const double* w = a.data();
          for (py::ssize_t i = 0; i < 6 * n; ++i) {
            if (!std::isfinite(w[i])) {
              throw InputError("wrenches[" + std::to_string(i / 6) + "][" + std::to_string(i % 6) + "]",
                               "must be finite, got " + showValue(w[i]));
            }
          }
          auto detect = [&](py::ssize_t i) {
            Wrench wr;
            wr.f = Eigen::Map<const Eigen::Vector3d>(w + 6 * i);
            wr.m = Eigen::Map<const Eigen::Vector3d>(w + 6 * i + 3);
            return iterative ? detectContactIterative(surface, wr, o) : detectContact(surface, wr, o);
          };
          if (single) return resultDict(detect(0));
          py::array_t<double> point({n, py::ssize_t{3}}), normal({n, py::ssize_t{3}});
          py::array_t<double> K(n), residual(n);
          py::array_t<std::int8_t> status(n);
          py::array_t<bool> contact(n);
          py::array_t<std::int32_t> iterations(n);
          double* P = point.mutable_data();
          double* N = normal.mutable_data();
          double* Kd = K.mutable_data();
          double* Rd = residual.mutable_data();
          std::int8_t* S = status.mutable_data();
          bool* C = contact.mutable_data();
          std::int32_t* It = iterations.mutable_data();
          {
            py::gil_scoped_release release;
            for (py::ssize_t i = 0; i < n; ++i) {
              const ContactResult r = detect(i);
              for (int k = 0; k < 3; ++k) {
                P[3 * i + k] = r.point[k];
                N[3 * i + k] = r.normal[k];
              }
              Kd[i] = r.normal_torque_N_m;
              Rd[i] = r.residual;
              S[i] = static_cast<std::int8_t>(statusCode(r.status));
              C[i] = r.contact();
              It[i] = r.iterations;
            }
          }
          py::dict d;
          d["contact"] = contact;
          d["status"] = status;
          d["point_m"] = point;
          d["normal"] = normal;
          d["normal_torque_Nm"] = K;
          d["iterations"] = iterations;
          d["residual"] = residual;
          return d;
        },
        py::arg("surface"), py::arg("wrenches"), py::arg("min_force_N") = 1e-2, py::arg("max_iterations") = 60,
        py::arg("tolerance") = 1e-13, py::arg("allow_iterative") = true, py::arg("iterative") = false,
        "Contact centroid c, normal n and normal torque K from wrenches [f, m] at the sensor origin\n"
        "(sensor frame): m = c x f + K n (6.14)-(6.15) on the surface (6.16); closed forms for quadrics and\n"
        "planes, Levenberg-Marquardt for superquadrics (or every shape with iterative=True).\n"
        "A (6,) wrench gives a dict of scalars and 'status'/'reason' strings; an (n, 6) array gives a dict of\n"
        "arrays (the loop runs in C++ without the GIL): contact (bool), status (int8 index into STATUS_NAMES),\n"
        "point_m (n x 3, NaN without contact), normal (n x 3), normal_torque_Nm, iterations, residual.");
  m.def("wrench_from_contact",
        [](const Surface& s, const py::object& c, const py::object& f, double K) {
          const Wrench w = wrenchFromContact(s, vector3(c, "c_m"), vector3(f, "f_N"), finite(K, "K_Nm"));
          Eigen::Matrix<double, 6, 1> out;
          out << w.f, w.m;
          return toVectorArray(out);
        },
        py::arg("surface"), py::arg("c_m"), py::arg("f_N"), py::arg("K_Nm"),
        "The wrench [f, m] (6,) a contact (c, f, K) produces at the sensor origin: m = c x f + K n(c).");
  m.def("surface_normal",
        [](const Surface& s, const py::object& c) { return toVectorArray(surfaceNormal(s, vector3(c, "c_m"))); },
        py::arg("surface"), py::arg("c_m"), "Outward unit normal at a point of the surface (sensor frame).");

  py::class_<SensorModel>(m, "SensorModel", "The 36-axis sensorized object (fig. 6.1): s = B w + offset + noise.")
      .def_readonly("cube_side_m", &SensorModel::cube_side_m)
      .def_readonly("flange_face", &SensorModel::flange_face)
      .def_readonly("noise_counts", &SensorModel::noise_counts)
      .def_property_readonly("B", [](const SensorModel& s) { return toArray(s.B); })
      .def_property_readonly("offset", [](const SensorModel& s) { return toVectorArray(s.offset); })
      .def_property_readonly("full_scale", [](const SensorModel& s) { return toVectorArray(s.full_scale); });
  m.def("load_sensor_model",
        [](const py::object& path) {
          return loadSensorModel(path.is_none() ? defaultSensorModelPath() : modelFile(path.cast<std::string>()));
        },
        py::arg("path") = py::none(), "Reads models/sensors/sensorized_object.yaml (default) or another file.");
  m.def("patch_surface",
        [](const SensorModel& s, int face, const std::string& shape) {
          return patchSurface(s, checkedFace(face), parseShape(shape));
        },
        py::arg("model"), py::arg("face"), py::arg("shape") = "cube",
        "The patch on face 1..6 ('cube', 'sphere', 'ellipsoid' of fig. 6.2) in that face's frame.");
  m.def("gauge_readings",
        [](const SensorModel& s, const py::object& w, const py::object& seed) {
          const Eigen::VectorXd wv = vector(w, "w", kAxes);
          if (seed.is_none()) return toVectorArray(gaugeReadings(s, wv, nullptr));
          std::mt19937_64 rng(seed.cast<std::uint64_t>());
          return toVectorArray(gaugeReadings(s, wv, &rng));
        },
        py::arg("model"), py::arg("w"), py::arg("seed") = py::none(), "s = B w + offset (+ noise when seeded).");

  py::class_<CalibrationDataset>(m, "CalibrationDataset", "W (36 x N) reference face wrenches, S (36 x N) gauges.")
      .def_property_readonly("W", [](const CalibrationDataset& d) { return toArray(d.W); })
      .def_property_readonly("S", [](const CalibrationDataset& d) { return toArray(d.S); })
      .def_readonly("loaded", &CalibrationDataset::loaded)
      .def("__len__", &CalibrationDataset::samples)
      .def("append", &CalibrationDataset::append);
  m.def("read_dataset", &readDataset, py::arg("path"));
  m.def("write_dataset", &writeDataset, py::arg("data"), py::arg("path"));
  m.def("simulate_rig",
        [](const SensorModel& s, const std::vector<std::vector<int>>& face_sets, int per_set, double load_fraction,
           const std::string& flange, int flange_face, std::uint64_t seed) {
          for (const auto& set : face_sets)
            for (int f : set) checkedFace(f);
          if (per_set < 1) throw InputError("per_set", "must be >= 1, got " + std::to_string(per_set));
          std::mt19937_64 rng(seed);
          return simulateRig(s, face_sets, per_set, positive(load_fraction, "load_fraction"), parseFlange(flange),
                             checkedFace(flange_face), rng);
        },
        py::arg("model"), py::arg("face_sets"), py::arg("per_set"), py::arg("load_fraction") = 0.5,
        py::arg("flange") = "face", py::arg("flange_face") = 6, py::arg("seed") = 1,
        "The simulated calibration rig (figs. 6.3, 6.4, 6.13): per face set, per_set random wrenches.");

  py::class_<Calibration>(m, "Calibration", "W_est = C s + bias (C 36 x 36).")
      .def_property_readonly("method", [](const Calibration& c) { return methodName(c.method); })
      .def_property_readonly("C", [](const Calibration& c) { return toArray(c.C); })
      .def_property_readonly("bias", [](const Calibration& c) { return toVectorArray(c.bias); })
      .def_property_readonly("full_scale", [](const Calibration& c) { return toVectorArray(c.full_scale); })
      .def_readonly("fit_rms_percent_fs", &Calibration::fit_rms_percent_fs)
      .def_property_readonly("diagnostics", [](const Calibration& c) {
        py::dict d;
        d["samples"] = c.diagnostics.samples;
        d["samples_per_face"] = c.diagnostics.samples_per_face;
        d["gauge_rank"] = c.diagnostics.gauge_rank;
        d["unknowns"] = c.diagnostics.unknowns;
        d["condition"] = c.diagnostics.condition;
        d["singular_values"] = toVectorArray(c.diagnostics.singular_values);
        d["notes"] = c.diagnostics.notes;
        return d;
      });
  m.def("calibrate",
        [](const CalibrationDataset& data, const std::string& method, bool offsets, int flange_face,
           const py::object& full_scale) {
          CalibrationOptions o;
          o.method = parseMethod(method, "method");
          o.estimate_offsets = offsets;
          o.flange_face = checkedFace(flange_face);
          const Vector6d fs = vector(full_scale, "full_scale", 6);
          py::gil_scoped_release release;
          return calibrate(data, o, fs);
        },
        py::arg("data"), py::arg("method") = "global", py::arg("estimate_offsets") = true, py::arg("flange_face") = 6,
        py::arg("full_scale"),
        "Least squares C = W S^+: 'face-by-face' (6.1)-(6.3), 'quasi-global' (6.4)-(6.8), 'global' (6.9)-(6.13).");
  m.def("estimate_wrenches",
        [](const Calibration& c, const py::object& s) {
          const DoubleArray a = asDoubleArray(s, "s");
          if (a.ndim() == 1) return toVectorArray(estimateWrenches(c, vector(s, "s", kAxes)));
          const Eigen::MatrixXd S = matrix(s, "s", -1, kAxes);
          const Eigen::MatrixXd W = (c.C * S.transpose()).colwise() + c.bias;
          return toArray(Eigen::MatrixXd(W.transpose()));
        },
        py::arg("calibration"), py::arg("s"), "Face wrenches (36,) from gauges (36,), or (n, 36) from (n, 36).");
  m.def("evaluate",
        [](const Calibration& c, const CalibrationDataset& data, const std::vector<int>& faces) {
          const Evaluation e = evaluate(c, data);
          py::dict d;
          d["rms_percent_fs"] = toArray(e.rms_percent_fs);
          d["overall_rms_percent_fs"] = e.overall_rms_percent_fs;
          if (!faces.empty()) {
            for (int f : faces) checkedFace(f);
            d["faces_rms_percent_fs"] = overallRmsPercentFs(e, faces);
          }
          return d;
        },
        py::arg("calibration"), py::arg("data"), py::arg("faces") = std::vector<int>{},
        "Per-face per-axis rms error of C s + b - W, % of full scale; 'faces' adds their overall rms.");
  m.def("save_calibration", &saveCalibration, py::arg("calibration"), py::arg("path"));
  m.def("load_calibration", &loadCalibration, py::arg("path"));
}

}  // namespace bioaware::python
