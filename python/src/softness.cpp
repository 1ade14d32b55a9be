// bioaware.softness: contact-area segmentation on NumPy images (4.1), synthetic frames, the FYD
// (ch. 4: characterization, Initialization, crown control, (4.2)-(4.6) cones) and the FYD-2
// (ch. 5: contact model (5.1)-(5.11), simulator, controllers, safety; sessions: bioaware.runtime);
// area / synth / capture / initialize_fyd / track / search_regime: the CLI's commands, typed.
#include <random>

#include "bioaware/runtime/fyd2_search_request.hpp"
#include "bioaware/runtime/fyd2_track_json.hpp"
#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/frame_file.hpp"
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/json.hpp"
#include "bioaware/softness/fyd2_control.hpp"
#include "bioaware/softness/fyd2_safety.hpp"
#include "bioaware/softness/synthetic_frame.hpp"
#include "common.hpp"

namespace bioaware::python {

using namespace bioaware::softness;

namespace {

/// A uint8 H x W or H x W x 3 (BGR) image as a cv::Mat over the array's memory (no copy when
/// C-contiguous). The returned array keeps the memory alive.
cv::Mat imageMat(const py::object& obj, const std::string& field, py::array& keep) {
  py::array raw = py::array::ensure(obj);
  if (!raw) throw InputError(field, "expected a NumPy image");
  if (!raw.dtype().is(py::dtype::of<std::uint8_t>())) {
    throw InputError(field, "expected dtype uint8 (8-bit levels), got '" + std::string(py::str(raw.dtype())) + "'");
  }
  if (!(raw.ndim() == 2 || (raw.ndim() == 3 && raw.shape(2) == 3))) {
    throw InputError(field, "expected shape (H, W) or (H, W, 3) BGR, got " + shapeText(raw));
  }
  if (raw.shape(0) < 1 || raw.shape(1) < 1) throw InputError(field, "is empty: " + shapeText(raw));
  keep = py::array_t<std::uint8_t, py::array::c_style>::ensure(raw);
  const int type = raw.ndim() == 2 ? CV_8UC1 : CV_8UC3;
  return cv::Mat(static_cast<int>(raw.shape(0)), static_cast<int>(raw.shape(1)), type,
                 const_cast<void*>(keep.data()));
}

py::array_t<std::uint8_t> matToArray(const cv::Mat& m) {
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() > 1) shape.push_back(m.channels());
  py::array_t<std::uint8_t> out(shape);
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  std::memcpy(out.mutable_data(), c.data, c.total() * c.elemSize());
  return out;
}

py::dict areaDict(const AreaResult& r) {
  py::dict d;
  d["area_mm2"] = r.area_mm2;
  d["pixels"] = r.pixels;
  d["threshold"] = r.threshold;
  d["found"] = r.found;
  d["coverage"] = r.coverage;  // fraction of the frame; above 0.8 no plausible contact
  d["reason"] = r.reason;      // why not found, "" when found
  return d;
}

/// A FYD or FYD-2 model argument: the model itself, or a path or name.
template <class Model, class Load>
Model modelArgument(const py::object& obj, Load load) {
  if (py::isinstance<py::str>(obj)) return load(modelFile(obj.cast<std::string>()));
  return obj.cast<Model>();
}

double checkedThreshold(double t) {
  if (!(t >= 0.0 && t <= 255.0)) throw InputError("threshold", "must be in [0, 255], got " + showValue(t));
  return t;
}

}  // namespace

void bindSoftness(py::module_& m) {
  // --- segmentation (ch. 4.1.2) -----------------------------------------------------------------
  m.def("segment_thesis",
        [](const py::object& image, double threshold, double frame_area_mm2) {
          py::array keep;
          const cv::Mat frame = imageMat(image, "image", keep);
          return areaDict(segmentThesis(frame, checkedThreshold(threshold), positive(frame_area_mm2, "frame_area_mm2")));
        },
        py::arg("image"), py::arg("threshold"), py::arg("frame_area_mm2"),
        "(4.1) C_area = N_p A_c / S_p: red-channel pixels above threshold. image: uint8 (H, W) or (H, W, 3) BGR.");
  m.def("segment_thesis_naive",
        [](const py::object& image, double threshold, double frame_area_mm2) {
          py::array keep;
          const cv::Mat frame = imageMat(image, "image", keep);
          return areaDict(segmentThesisNaive(frame, checkedThreshold(threshold), positive(frame_area_mm2, "frame_area_mm2")));
        },
        py::arg("image"), py::arg("threshold"), py::arg("frame_area_mm2"), "The same count by a per-pixel loop.");

  py::class_<AutoSegmenter>(m, "AutoSegmenter",
                            "Automatic segmentation: background subtraction, blur, Otsu, morphology, largest\n"
                            "component, sub-pixel area. Workspaces kept between frames.")
      .def(py::init([](int blur, int morph, bool subpixel, double min_contrast) {
             auto odd = [](int v, const char* f) {
               if (v < 1 || v % 2 == 0) throw InputError(f, "must be an odd number >= 1, got " + std::to_string(v));
               return v;
             };
             AutoSegmentationOptions o;
             o.blur_kernel_px = odd(blur, "blur_kernel_px");
             o.morphology_px = odd(morph, "morphology_px");
             o.subpixel = subpixel;
             o.min_contrast = finite(min_contrast, "min_contrast");
             return AutoSegmenter(o);
           }),
           py::arg("blur_kernel_px") = 5, py::arg("morphology_px") = 5, py::arg("subpixel") = true,
           py::arg("min_contrast") = 12.0)
      .def("set_background",
           [](AutoSegmenter& s, const py::object& image) {
             py::array keep;
             s.setBackground(imageMat(image, "image", keep).clone());
           },
           py::arg("image"), "The fabric without a finger (same size and channels as the frames).")
      .def_property_readonly("has_background", &AutoSegmenter::hasBackground)
      .def("segment",
           [](AutoSegmenter& s, const py::object& image, double frame_area_mm2) {
             py::array keep;
             const cv::Mat frame = imageMat(image, "image", keep);
             return areaDict(s.segment(frame, positive(frame_area_mm2, "frame_area_mm2")));
           },
           py::arg("image"), py::arg("frame_area_mm2"))
      .def_property_readonly("last_mask", [](const AutoSegmenter& s) { return matToArray(s.lastMask()); },
                             "uint8 mask (255 inside) of the last contact region.");

  m.def("synthetic_frame",
        [](int width, int height, double frame_area_mm2, double area_mm2, double cx, double cy, double ecc,
           double background_level, double contact_level, double vignetting, double texture, double noise,
           std::uint64_t seed, bool background) {
          SyntheticFrameSpec s;
          s.width = width;
          s.height = height;
          s.frame_area_mm2 = frame_area_mm2;
          s.area_mm2 = area_mm2;
          s.center_x_px = cx;
          s.center_y_px = cy;
          s.eccentricity = ecc;
          s.background_level = background_level;
          s.contact_level = contact_level;
          s.vignetting = vignetting;
          s.texture_amplitude = texture;
          s.noise_std = noise;
          s.seed = seed;
          checkSyntheticFrameSpec(s);  // `softness synth`'s checks: sizes, memory, a contact inside the frame
          return matToArray(background ? syntheticBackground(s) : syntheticFrame(s));
        },
        py::arg("width") = 320, py::arg("height") = 240, py::arg("frame_area_mm2") = 1200.0, py::arg("area_mm2") = 100.0,
        py::arg("center_x_px") = -1.0, py::arg("center_y_px") = -1.0, py::arg("eccentricity") = 1.0,
        py::arg("background_level") = 70.0, py::arg("contact_level") = 160.0, py::arg("vignetting") = 0.35,
        py::arg("texture_amplitude") = 6.0, py::arg("noise_std") = 3.0, py::arg("seed") = 1,
        py::arg("background") = false,
        "A synthetic uint8 (H, W, 3) BGR frame of the fabric's underside with a contact disc of area_mm2\n"
        "(its expected covered area is exactly area_mm2); background=True: the same scene without contact.\n"
        "ValueError for a frame beyond 512 MiB or a disc that would be clipped by the frame.");
  m.def("read_frame", [](const std::string& path) { return matToArray(readFrame(path, "path")); }, py::arg("path"),
        "An image file as a uint8 (H, W, 3) BGR frame; ValueError for a missing file, a directory, no image.");
  m.def("write_frame",
        [](const std::string& path, const py::object& image) {
          py::array keep;
          writeFrame(path, imageMat(image, "image", keep), "path");
        },
        py::arg("path"), py::arg("image"), "Writes a uint8 frame in the format the extension names (ValueError: none).");
  m.def("synth",
        [](const std::string& out, const py::object& background_out, double area_mm2, double frame_area_mm2, int width,
           int height, double vignetting, double noise, std::uint64_t seed) {
          SynthRequest r;
          r.out = out;
          if (!background_out.is_none()) r.background_out = background_out.cast<std::string>();
          r.spec.area_mm2 = area_mm2;
          r.spec.frame_area_mm2 = frame_area_mm2;
          r.spec.width = width;
          r.spec.height = height;
          r.spec.vignetting = vignetting;
          r.spec.noise_std = noise;
          r.spec.seed = seed;
          return fromJsonTree(toJson(writeSyntheticFrames(r)));
        },
        py::arg("out"), py::arg("background_out") = py::none(), py::arg("area_mm2") = SyntheticFrameSpec{}.area_mm2,
        py::arg("frame_area_mm2") = SyntheticFrameSpec{}.frame_area_mm2, py::arg("width") = SyntheticFrameSpec{}.width,
        py::arg("height") = SyntheticFrameSpec{}.height, py::arg("vignetting") = SyntheticFrameSpec{}.vignetting,
        py::arg("noise_std") = SyntheticFrameSpec{}.noise_std, py::arg("seed") = SyntheticFrameSpec{}.seed,
        "`softness synth`: writes the frame (and the background) as image files; returns the CLI's JSON object.");
  m.def("area",
        [](const py::object& image, double frame_area_mm2, const py::object& threshold, const py::object& crown_mm,
           const py::object& background, const py::object& fyd_model, bool clamp) {
          AreaRequest r;
          py::array keep_image, keep_background;
          r.image = py::isinstance<py::str>(image) ? readFrame(image.cast<std::string>(), "image") : imageMat(image, "image", keep_image);
          r.frame_area_mm2 = frame_area_mm2;
          if (!threshold.is_none()) r.threshold = threshold.cast<double>();
          if (!crown_mm.is_none()) {
            r.crown_mm = crown_mm.cast<double>();
            r.fyd = modelArgument<FydModel>(fyd_model, [](const std::string& p) { return loadFydModel(p); });
          }
          if (!background.is_none()) {
            r.background = py::isinstance<py::str>(background) ? readFrame(background.cast<std::string>(), "background")
                                                               : imageMat(background, "background", keep_background);
          }
          r.clamp = clamp;
          return fromJsonTree(toJson(analyzeArea(r)));
        },
        py::arg("image"), py::arg("frame_area_mm2"), py::arg("threshold") = py::none(), py::arg("crown_mm") = py::none(),
        py::arg("background") = py::none(), py::arg("fyd_model") = "fyd", py::arg("clamp") = false,
        "`softness area`: the contact area of a frame (uint8 array or image path) by the thesis's threshold (given,\n"
        "or the FYD table's at crown_mm) or the automatic method (with an optional background); the CLI's JSON object.");
  m.def("capture",
        [](const std::string& source, double frame_area_mm2, int frames, int width, int height, bool background_first) {
          CaptureRequest r;
          r.source = source;
          r.frame_area_mm2 = frame_area_mm2;
          r.frames = frames;
          r.width = width;
          r.height = height;
          r.background_first = background_first;
          CaptureReport rep = withoutGil([&] { return capture(r); });
          return fromJsonTree(toJson(rep));
        },
        py::arg("source"), py::arg("frame_area_mm2"), py::arg("frames") = 100, py::arg("width") = 0, py::arg("height") = 0,
        py::arg("background_first") = true,
        "`softness capture`: frames from a camera, video or image sequence, timed and segmented; the CLI's JSON object.");
  m.def("initialize_fyd",
        [](const py::object& model, double stiffness_N_per_mm, bool clamp) {
          const FydModel f = modelArgument<FydModel>(model, [](const std::string& p) { return loadFydModel(p); });
          return fromJsonTree(toJson(initializeFyd(f, {stiffness_N_per_mm, clamp})));
        },
        py::arg("model"), py::arg("stiffness_N_per_mm"), py::arg("clamp") = false,
        "`softness init`: FYD Initialization, a stiffness (N/mm, within the FYD's range unless clamp) to its crown\n"
        "position, F(A) slope and threshold; the CLI's JSON object.");
  m.def("track",
        [](const py::object& model, const std::string& mode, const std::string& controller, int specimen,
           double reference_SI, double duration_s, std::uint64_t seed, const std::string& regime, bool render_frames,
           bool clamp) {
          const Fyd2Model f = modelArgument<Fyd2Model>(model, [](const std::string& p) { return loadFyd2Model(p); });
          runtime::TrackRequest r;
          r.mode = runtime::parseTrackMode(mode, "mode");
          r.controller = runtime::parseControllerFamily(controller, "controller");
          r.specimen = specimen;
          r.reference_SI = reference_SI;
          r.duration_s = duration_s;
          r.seed = seed;
          r.regime = regime;
          r.render_frames = render_frames;
          r.clamp = clamp;
          runtime::TrackResult t = withoutGil([&] { return runtime::track(f, r); });
          py::dict d = fromJsonTree(toJson(t));
          py::dict log;
          log["t_s"] = fromStdVector(t.session.log.t_s);
          log["depth_mm"] = fromStdVector(t.session.log.depth_mm);
          log["force_N"] = fromStdVector(t.session.log.force_N);
          log["stretch_deg"] = fromStdVector(t.session.log.stretch_deg);
          log["stiffness_N_per_mm"] = fromStdVector(t.session.log.stiffness_true_N_per_mm);
          d["log"] = log;
          return d;
        },
        py::arg("model") = "fyd2", py::arg("mode") = "stiffness", py::arg("controller") = "improved", py::arg("specimen") = 1,
        py::arg("reference_SI") = 0.0, py::arg("duration_s") = 10.0, py::arg("seed") = 1, py::arg("regime") = "",
        py::arg("render_frames") = true, py::arg("clamp") = false,
        "`softness track`: a session on the simulated FYD-2; reference_SI is sigma_r in N/m or xi in N/m^4 (0: the\n"
        "model's). Returns the CLI's JSON object with 'log' (the --csv columns as arrays).");
  m.def("search_regime",
        [](const py::object& model, double duration_s, bool quick, const std::string& sweep, bool render_frames) {
          const Fyd2Model f = modelArgument<Fyd2Model>(model, [](const std::string& p) { return loadFyd2Model(p); });
          runtime::Fyd2SearchRequest r;
          r.duration_s = duration_s;
          r.quick = quick;
          r.render_frames = render_frames;
          bool known = false;
          for (auto s : {runtime::Fyd2Sweep::None, runtime::Fyd2Sweep::Camera, runtime::Fyd2Sweep::Lambda,
                         runtime::Fyd2Sweep::AreaCorrection}) {
            if (sweep == toString(s)) r.sweep = s, known = true;
          }
          if (!known) throw InputError("sweep", "expected 'none', 'camera', 'lambda' or 'area_correction', got " + showValue(sweep));
          return fromJsonTree(runtime::toJson(withoutGil([&] { return runtime::searchFyd2Regime(f, r); })));
        },
        py::arg("model") = "fyd2", py::arg("duration_s") = 12.0, py::arg("quick") = false, py::arg("sweep") = "none",
        py::arg("render_frames") = true,
        "`softness search-regime` (sweep 'camera' | 'lambda' | 'area_correction' as --camera-sweep, --lambda-sweep,\n"
        "--cf-sweep); the CLI's JSON object.");

  // --- FYD (ch. 4) -------------------------------------------------------------------------------
  py::class_<FydModel>(m, "FydModel", "The FYD: table 4.1 specimens, characterization k(P), crown drive.")
      .def_property_readonly("specimens", [](const FydModel& f) {
        py::list l;
        for (const auto& s : f.specimens) {
          py::dict d;
          d["name"] = s.name;
          d["stiffness_N_per_m"] = s.stiffness_N_per_m;
          d["crown_m"] = s.crown_m;
          d["casr_pressure_bar"] = s.casr_pressure_bar;
          l.append(d);
        }
        return l;
      })
      .def_readonly("indenter_radius_m", &FydModel::indenter_radius_m)
      .def_readonly("frame_area_m2", &FydModel::frame_area_m2)
      .def_readonly("rate_hz", &FydModel::rate_hz)
      .def_readonly("vr_top_radius_m", &FydModel::vr_top_radius_m);
  m.def("default_fyd_model", &defaultFydModel, "models/softness/fyd.yaml.");
  m.def("load_fyd_model", [](const std::string& path) { return loadFydModel(modelFile(path)); }, py::arg("path"),
        "A path or a model name ('fyd').");
  m.def("fyd_force_from_depth",
        [](const FydModel& f, const DArg& a, const DArg& b) {
          return py::vectorize([&f](double x, double y) { return fydForceFromDepth(f, x, y); })(a, b);
        },
        py::arg("model"), py::arg("crown_m"),
        py::arg("depth_m"), "F(delta) = k(P) delta (N); vectorised.");
  m.def("fyd_force_from_area",
        [](const FydModel& f, const DArg& a, const DArg& b) {
          return py::vectorize([&f](double x, double y) { return fydForceFromArea(f, x, y); })(a, b);
        },
        py::arg("model"), py::arg("crown_m"),
        py::arg("area_m2"), "F(A) = k(P) / (2 pi R) A (N); vectorised.");
  m.def("initialization_crown",
        [](const FydModel& f, const DArg& k) { return py::vectorize([&f](double x) { return initializationCrown(f, x); })(k); },
        py::arg("model"), py::arg("stiffness_N_per_m"),
        "'Initialization': stiffness -> crown reference P_ref (m); vectorised.");
  m.def("simulate_crown",
        [](const FydModel& f, double p_ref, double duration_s, bool deadband, std::uint64_t seed) {
          finite(p_ref, "p_ref_m");
          const double dt = 1.0 / f.rate_hz;
          const long n = static_cast<long>(positive(duration_s, "duration_s") * f.rate_hz);
          if (n > 10'000'000) throw InputError("duration_s", "too long (more than 1e7 steps)");
          CrownController c(f, deadband);
          CrownState x;
          std::mt19937_64 rng(seed);
          std::vector<double> t(static_cast<std::size_t>(n)), pos(t.size()), meas(t.size());
          std::vector<int> cmd(t.size());
          for (long k = 0; k < n; ++k) {
            const double p = potentiometer(f, x.position_m, rng);
            const int s = c.step(p_ref, p);
            crownStep(f, x, s, dt);
            t[static_cast<std::size_t>(k)] = (k + 1) * dt;
            pos[static_cast<std::size_t>(k)] = x.position_m;
            meas[static_cast<std::size_t>(k)] = p;
            cmd[static_cast<std::size_t>(k)] = s;
          }
          py::dict d;
          d["t_s"] = fromStdVector(t);
          d["position_m"] = fromStdVector(pos);
          d["measured_m"] = fromStdVector(meas);
          d["command"] = fromStdVector(cmd);
          return d;
        },
        py::arg("model"), py::arg("p_ref_m"), py::arg("duration_s"), py::arg("deadband") = true, py::arg("seed") = 1,
        "The crown drive under fig. 4.4's comparator (deadband=False: the thesis's three levels), read\n"
        "through the noisy potentiometer at the model's rate.");
  m.def("indentation_cone",
        [](double R, double A, double i) {
          const IndentationCone c = indentationCone(finite(R, "top_radius_m"), finite(A, "contact_area_m2"),
                                                    finite(i, "indentation_m"));
          py::dict d;
          d["R_m"] = c.R_m;
          d["r_m"] = c.r_m;
          d["i_m"] = c.i_m;
          d["h_m"] = c.h_m;
          return d;
        },
        py::arg("top_radius_m"), py::arg("contact_area_m2"), py::arg("indentation_m"),
        "(4.2)-(4.6): the truncated cone; r = sqrt(A / pi), h = R i / (R - r).");
  m.def("indentation_mesh",
        [](double R, double A, double i, int segments, int rings) {
          if (segments < 3 || rings < 1) throw InputError("segments/rings", "need segments >= 3 and rings >= 1");
          const Mesh mesh = indentationMesh(indentationCone(finite(R, "top_radius_m"), finite(A, "contact_area_m2"),
                                                            finite(i, "indentation_m")),
                                            segments, rings);
          py::array_t<double> v({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t{3}});
          py::array_t<std::int32_t> t({static_cast<py::ssize_t>(mesh.triangles.size()), py::ssize_t{3}});
          std::memcpy(v.mutable_data(), mesh.vertices.data(), mesh.vertices.size() * sizeof(mesh.vertices[0]));
          for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
            for (int j = 0; j < 3; ++j) t.mutable_data()[3 * k + j] = mesh.triangles[k][static_cast<std::size_t>(j)];
          return py::make_tuple(v, t);
        },
        py::arg("top_radius_m"), py::arg("contact_area_m2"), py::arg("indentation_m"), py::arg("segments") = 48,
        py::arg("rings") = 8, "(vertices (n, 3) m, triangles (k, 3)) of the VR window's cone (fig. 4.11).");

  // --- FYD-2 (ch. 5) -----------------------------------------------------------------------------
  py::class_<Fyd2Model>(m, "Fyd2Model", "FYD-2 parameters (models/softness/fyd2.yaml), SI units.")
      .def_readonly("finger_radius_m", &Fyd2Model::finger_radius_m)
      .def_readonly("half_length_m", &Fyd2Model::half_length_m)
      .def_readonly("board_rate_hz", &Fyd2Model::board_rate_hz)
      .def_readonly("sigma_ref_N_per_m", &Fyd2Model::sigma_ref_N_per_m)
      .def_readonly("xi_specimen1_N_per_m4", &Fyd2Model::xi_specimen1_N_per_m4)
      .def_readonly("xi_specimen2_N_per_m4", &Fyd2Model::xi_specimen2_N_per_m4)
      .def_readonly("stretch_min_rad", &Fyd2Model::stretch_min_rad)
      .def_readonly("stretch_max_rad", &Fyd2Model::stretch_max_rad)
      .def_property_readonly("finger", [](const Fyd2Model& f) {
        py::dict d;
        d["speed_m_per_s"] = f.finger.speed_m_per_s;
        d["max_force_N"] = f.finger.max_force_N;
        d["max_depth_m"] = f.finger.max_depth_m;
        d["hold_s"] = f.finger.hold_s;
        d["pause_s"] = f.finger.pause_s;
        return d;
      }, "The finger-press profile's speed, force, depth limit, hold and pause (SI).")
      .def_property_readonly("controllers", [](const Fyd2Model& f) {
        const auto pi = [](const Fyd2PiSpec& s) {
          py::dict d;
          d["P"] = s.P;
          d["I"] = s.I;
          d["error_unit"] = toString(s.error_unit);
          d["command_unit"] = toString(s.command_unit);
          d["discrete_form"] = toString(s.form);
          d["integral"] = toString(s.integral);
          d["rate_hz"] = s.rate_hz;
          return d;
        };
        py::dict improved;
        improved["rate_hz"] = f.improved.rate_hz;
        improved["lead_s"] = f.improved.lead_s;
        improved["trim_gain_per_s"] = f.improved.trim_gain_per_s;
        improved["trim_limit"] = f.improved.trim_limit;
        improved["kappa_gain"] = f.improved.kappa_gain;
        improved["depth_rate_filter_s"] = f.improved.depth_rate_filter_s;
        py::dict d;
        d["thesis_stiffness"] = pi(f.thesis_stiffness);
        d["thesis_fa"] = pi(f.thesis_fa);
        d["improved"] = improved;
        return d;
      }, "The controllers the model file declares (`control` of fyd2.yaml): the thesis's PI loops and the improved ones.")
      .def("lambda_at", [](const Fyd2Model& f, double th) { return f.lambda.at(finite(th, "theta_s_rad")); },
           py::arg("theta_s_rad"), "The characterization lambda(theta_s), N/m^2 (5.1).");
  m.def("default_fyd2_model", &defaultFyd2Model, "models/softness/fyd2.yaml.");
  m.def("load_fyd2_model", [](const std::string& path) { return loadFyd2Model(modelFile(path)); }, py::arg("path"),
        "A path or a model name ('fyd2').");
  m.def("indentation_from_force", py::vectorize(&indentationFromForce), py::arg("force_N"), py::arg("lambda_N_per_m2"),
        "(5.3) delta = sqrt(F / lambda); vectorised.");
  m.def("stiffness_at", py::vectorize(&stiffnessAt), py::arg("lambda_N_per_m2"), py::arg("delta_m"),
        "(5.1) sigma = 2 lambda delta; vectorised.");
  m.def("fabric_angle", py::vectorize(&fabricAngle), py::arg("delta_m"), py::arg("half_length_m"), "(5.4).");
  m.def("contact_angle", py::vectorize(&contactAngle), py::arg("delta_m"), py::arg("finger_radius_m"),
        py::arg("half_length_m"), "phi of fig. 5.4 in closed form; vectorised.");
  m.def("contact_angle_tangent_formula", py::vectorize(&contactAngleTangentFormula), py::arg("delta_m"),
        py::arg("finger_radius_m"), py::arg("half_length_m"), "(5.11) as corrected (docs/softness.md).");
  m.def("contact_angle_as_printed", py::vectorize(&contactAngleAsPrinted), py::arg("delta_m"),
        py::arg("finger_radius_m"), py::arg("half_length_m"), "(5.11) exactly as printed.");
  m.def("model_contact_area", py::vectorize(&modelContactArea), py::arg("delta_m"), py::arg("finger_radius_m"),
        py::arg("half_length_m"), "(5.5) A_mo = pi (R_f sin phi)^2 (m^2); vectorised.");

  py::class_<Fyd2Reading>(m, "Fyd2Reading", "What the device's sensors report at one board tick (SI).")
      .def(py::init<>())
      .def_readwrite("t_s", &Fyd2Reading::t_s)
      .def_readwrite("stretch_measured_rad", &Fyd2Reading::stretch_measured_rad)
      .def_readwrite("force_N", &Fyd2Reading::force_N)
      .def_readwrite("force_fresh", &Fyd2Reading::force_fresh)
      .def_readwrite("overrange", &Fyd2Reading::overrange)
      .def_readwrite("frame_ready", &Fyd2Reading::frame_ready)
      .def_readwrite("area_m2", &Fyd2Reading::area_m2)
      .def_readwrite("frame_capture_t_s", &Fyd2Reading::frame_capture_t_s);
  py::class_<Fyd2Truth>(m, "Fyd2Truth", "Ground truth of the simulated device (SI).")
      .def_readonly("theta1_rad", &Fyd2Truth::theta1_rad).def_readonly("theta2_rad", &Fyd2Truth::theta2_rad)
      .def_readonly("depth_m", &Fyd2Truth::depth_m).def_readonly("force_N", &Fyd2Truth::force_N)
      .def_readonly("area_m2", &Fyd2Truth::area_m2).def_readonly("lambda_N_per_m2", &Fyd2Truth::lambda_N_per_m2)
      .def_property_readonly("stiffness_N_per_m", &Fyd2Truth::stiffness_N_per_m);

  py::class_<Fyd2Simulator>(m, "Fyd2Simulator", "Simulated FYD-2 (5.2): motors, fabric, encoders, load cell, camera.")
      .def(py::init<const Fyd2Model&, std::uint64_t, bool>(), py::arg("model"), py::arg("seed") = 1,
           py::arg("render_frames") = false)
      .def("command_stretch", [](Fyd2Simulator& s, double th) { s.commandStretch(finite(th, "theta_s_rad")); },
           py::arg("theta_s_rad"))
      .def("set_finger_depth", [](Fyd2Simulator& s, double d) { s.setFingerDepth(finite(d, "depth_m")); },
           py::arg("depth_m"))
      .def("tick", [](Fyd2Simulator& s) { return s.tick(); }, "Advances one board tick; returns a copy of the reading.")
      .def_property_readonly("truth", [](const Fyd2Simulator& s) { return s.truth(); })
      .def_property_readonly("dt_s", &Fyd2Simulator::dt_s);

  // The controllers take their law from the model (gains, units, rate, form); the sample time
  // defaults to the model's declared rate. Sessions that drive them: bioaware.runtime.
  py::class_<Fyd2Controller>(m, "Fyd2Controller", "A stretch-angle controller: step(reading) -> theta_s (rad).")
      .def("step", &Fyd2Controller::step, py::arg("reading"))
      .def_property_readonly("period_s", &Fyd2Controller::period_s);
  const auto sampleTime = [](double t, double rate_hz) { return t > 0.0 ? finite(t, "sample_time_s") : 1.0 / rate_hz; };
  py::class_<ThesisStiffnessController, Fyd2Controller>(m, "ThesisStiffnessController", "Fig. 5.6a, (5.3), (5.12): the model's thesis_stiffness PI.")
      .def(py::init([sampleTime](const Fyd2Model& f, double s, double t) {
             return new ThesisStiffnessController(f, positive(s, "sigma_ref_N_per_m"), sampleTime(t, f.thesis_stiffness.rate_hz));
           }),
           py::arg("model"), py::arg("sigma_ref_N_per_m"), py::arg("sample_time_s") = 0.0, py::keep_alive<1, 2>())
      .def_property_readonly("sigma_actual_N_per_m", &ThesisStiffnessController::sigmaActual_N_per_m);
  py::class_<ThesisFaController, Fyd2Controller>(m, "ThesisFaController", "Fig. 5.6b: F(A) = xi A^2, the model's thesis_fa PI.")
      .def(py::init([sampleTime](const Fyd2Model& f, double x, double t) {
             return new ThesisFaController(f, positive(x, "xi_ref_N_per_m4"), sampleTime(t, f.thesis_fa.rate_hz));
           }),
           py::arg("model"), py::arg("xi_ref_N_per_m4"), py::arg("sample_time_s") = 0.0, py::keep_alive<1, 2>());
  py::class_<ImprovedStiffnessController, Fyd2Controller>(m, "ImprovedStiffnessController",
                                                          "Feed-forward from the characterization + trim (the model's `improved`).")
      .def(py::init([sampleTime](const Fyd2Model& f, double s, double t) {
             return new ImprovedStiffnessController(f, positive(s, "sigma_ref_N_per_m"), sampleTime(t, f.improved.rate_hz));
           }),
           py::arg("model"), py::arg("sigma_ref_N_per_m"), py::arg("sample_time_s") = 0.0, py::keep_alive<1, 2>());
  py::class_<ImprovedFaController, Fyd2Controller>(m, "ImprovedFaController",
                                                   "Contact-model feed-forward, latency-compensated area (the model's `improved`).")
      .def(py::init([sampleTime](const Fyd2Model& f, double x, double t) {
             return new ImprovedFaController(f, positive(x, "xi_ref_N_per_m4"), sampleTime(t, f.improved.rate_hz));
           }),
           py::arg("model"), py::arg("xi_ref_N_per_m4"), py::arg("sample_time_s") = 0.0, py::keep_alive<1, 2>())
      .def_property_readonly("kappa", &ImprovedFaController::kappa);
  py::class_<SafetySupervisor>(m, "SafetySupervisor", "Clamps commands, relaxes on overrange, holds on a silent load cell.")
      .def(py::init<const Fyd2Model&>(), py::arg("model"), py::keep_alive<1, 2>())
      .def("filter",
           [](SafetySupervisor& s, double requested, const Fyd2Reading& r, double dt) {
             return s.filter(requested, r, positive(dt, "dt_s"));
           },
           py::arg("requested_rad"), py::arg("reading"), py::arg("dt_s"))
      .def_property_readonly("status", [](const SafetySupervisor& s) { return toString(s.status()); })
      .def("reset", &SafetySupervisor::reset);
}

}  // namespace bioaware::python
