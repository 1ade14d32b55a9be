// `bioaware softness area|capture|synth|track|search-regime|init`: contact area from a frame, camera
// capture timing, synthetic frames, FYD-2 tracking sessions (simulated), the regime search, FYD Initialization.
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/fyd2_device.hpp"
#include "bioaware/runtime/fyd2_regime_search.hpp"
#include "bioaware/runtime/fyd2_session.hpp"
#include "bioaware/softness/capture.hpp"
#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/fyd.hpp"
#include "bioaware/softness/synthetic_frame.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "progress.hpp"

namespace bioaware::cli {
namespace {

using namespace bioaware::softness;


cv::Mat readImage(const std::string& path, const std::string& option) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(option, "no such file " + showValue(path));
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty()) throw InputError(option, "cannot decode image " + showValue(path));
  return img;
}

void positive(double v, const std::string& option) {
  if (!(v > 0.0)) throw InputError(option, "must be > 0, got " + showValue(v));
}

void addArea(CLI::App& parent) {
  struct Opts {
    std::string image, background, fyd_model = "fyd";
    double frame_area = 0.0, crown = -1.0, threshold = -1.0;
    bool json = false, clamp = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("area", "Contact area of one camera frame (4.1): thesis threshold or automatic");
  cmd->add_option("--image", o->image, "Frame (PNG, JPEG, ...)")->required();
  cmd->add_option("--frame-area-mm2", o->frame_area, "Fabric area the frame covers, A_c of (4.1)")->required();
  auto* crown = cmd->add_option("--crown-mm", o->crown, "Crown position: threshold from the FYD model's table (thesis method)");
  auto* thr = cmd->add_option("--threshold", o->threshold, "Red-channel threshold 0..255 (thesis method)");
  crown->excludes(thr);
  cmd->add_option("--background", o->background, "Frame without finger for the automatic method");
  cmd->add_option("--fyd-model", o->fyd_model, "FYD model (threshold table)")->capture_default_str();
  cmd->add_flag("--clamp", o->clamp, "A --crown-mm beyond the crown's travel runs at the nearest end instead of being refused");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, crown, thr] {
    positive(o->frame_area, "--frame-area-mm2");
    const cv::Mat img = readImage(o->image, "--image");
    AreaResult r;
    std::string method;
    std::vector<ContactBlob> blobs;
    Json crown_used;
    if (*thr || *crown) {
      double t = o->threshold;
      if (*crown) {
        const FydModel fyd = loadFydModel(modelFile(o->fyd_model, "--fyd-model"));
        const double p = withinLimits(o->crown, {fyd.travel_lo_m * 1e3, fyd.travel_hi_m * 1e3}, o->clamp, "--crown-mm",
                                      "crown position", "mm", "the FYD crown");
        crown_used = p;
        t = thresholdAtCrown(fyd.thresholds, p * 1e-3);
      }
      if (!(t >= 0.0 && t <= 255.0)) throw InputError("--threshold", "must be in 0..255, got " + showValue(t));
      r = segmentThesis(img, t, o->frame_area);
      blobs = thesisBlobs(img, t, o->frame_area);
      method = "thesis";
    } else {
      AutoSegmenter seg;
      if (!o->background.empty()) {
        const cv::Mat bg = readImage(o->background, "--background");
        if (bg.size() != img.size()) throw InputError("--background", "size differs from --image");
        seg.setBackground(bg);
      }
      r = seg.segment(img, o->frame_area);
      blobs = seg.lastBlobs();
      method = "automatic";
    }
    Json out{{"area_mm2", r.area_mm2}, {"pixels", r.pixels}, {"threshold", r.threshold}, {"method", method},
             {"found", r.found}, {"width", img.cols}, {"height", img.rows}, {"coverage", r.coverage}};
    if (!r.found) out["reason"] = r.reason;
    if (!crown_used.is_null()) out["crown_mm"] = crown_used;
    // Every bright region, largest first (at most 20): the thesis method counts them all, the
    // automatic one keeps the largest (blob 0).
    Json list = Json::array();
    for (std::size_t i = 0; i < blobs.size() && i < 20; ++i) {
      const ContactBlob& b = blobs[i];
      list.push_back({{"area_mm2", b.area_mm2}, {"centroid_px", {b.centroid_x_px, b.centroid_y_px}},
                      {"box_px", {b.left, b.top, b.width, b.height}}});
    }
    out["blobs"] = list;
    out["blob_count"] = blobs.size();
    out["counted"] = method == "thesis" ? "all blobs (4.1)" : "the largest blob";
    out["chosen_blob"] = method == "automatic" && r.found ? Json(0) : Json(nullptr);
    if (blobs.size() > 1 && method == "automatic" && r.found)
      std::cerr << "softness area: " << blobs.size() << " bright regions; the largest (" << blobs[0].area_mm2
                << " mm^2) is the contact\n";
    emit(out, o->json);
  });
}

void addSynth(CLI::App& parent) {
  struct Opts {
    SyntheticFrameSpec spec;
    std::string out, background_out;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("synth", "Write a synthetic fabric frame with a contact of known area");
  cmd->add_option("--out", o->out, "Output image (PNG)")->required();
  cmd->add_option("--background-out", o->background_out, "Also write the frame without contact");
  cmd->add_option("--area-mm2", o->spec.area_mm2, "Contact area")->capture_default_str();
  cmd->add_option("--frame-area-mm2", o->spec.frame_area_mm2, "Fabric area covered by the frame")->capture_default_str();
  cmd->add_option("--width", o->spec.width, "Pixels")->capture_default_str();
  cmd->add_option("--height", o->spec.height, "Pixels")->capture_default_str();
  cmd->add_option("--vignetting", o->spec.vignetting, "LED fall-off at the corners")->capture_default_str();
  cmd->add_option("--noise", o->spec.noise_std, "Sensor noise, levels")->capture_default_str();
  cmd->add_option("--seed", o->spec.seed, "Noise seed")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    const cv::Mat f = syntheticFrame(o->spec);
    if (!cv::imwrite(o->out, f)) throw InputError("--out", "cannot write " + showValue(o->out));
    if (!o->background_out.empty() && !cv::imwrite(o->background_out, syntheticBackground(o->spec))) {
      throw InputError("--background-out", "cannot write " + showValue(o->background_out));
    }
    emit({{"out", o->out}, {"area_mm2", o->spec.area_mm2}, {"frame_area_mm2", o->spec.frame_area_mm2},
          {"width", o->spec.width}, {"height", o->spec.height}},
         o->json);
  });
}

void addCapture(CLI::App& parent) {
  struct Opts {
    std::string source;
    int frames = 100, width = 0, height = 0;
    double frame_area = 0.0;
    bool json = false, no_background = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("capture", "Read frames from a camera, video or image sequence; time them, segment them");
  cmd->add_option("--source", o->source, "Device index (0), device path, video file or pattern (f_%04d.png)")->required();
  cmd->add_option("--frames", o->frames, "Frames to read at most")->capture_default_str();
  cmd->add_option("--frame-area-mm2", o->frame_area, "Fabric area the frame covers")->required();
  cmd->add_option("--width", o->width, "Ask the camera for this width (320 FYD, 1280 FYD-2)");
  cmd->add_option("--height", o->height, "Ask the camera for this height");
  cmd->add_flag("--no-background", o->no_background, "Do not take the first frame as background");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    positive(o->frame_area, "--frame-area-mm2");
    if (o->frames < 1) throw InputError("--frames", "must be >= 1, got " + showValue(o->frames));
    FrameSource src(o->source, o->width, o->height);
    const StopListener polling;  // SIGINT/SIGTERM: the frames read so far are reported
    const CaptureReport r = captureAreas(src, o->frames, o->frame_area, !o->no_background);
    emit({{"source", o->source}, {"backend", r.backend}, {"frames", r.frames}, {"width", r.width}, {"height", r.height},
          {"frame_period_mean_s", r.frame_period_mean_s}, {"frame_period_std_s", r.frame_period_std_s},
          {"read_latency_mean_s", r.read_latency_mean_s}, {"read_latency_max_s", r.read_latency_max_s},
          {"segmentation_mean_s", r.segmentation_mean_s}, {"area_mm2", r.area_mm2},
          {"signal", r.stopped ? stopSignal() : 0}},
         o->json);
  });
}

void addTrack(CLI::App& parent) {
  struct Opts {
    std::string mode, controller = "improved", model = "fyd2", csv, regime;
    int specimen = 1;
    double duration = 10.0, reference = 0.0;
    std::uint64_t seed = 1;
    bool json = false, no_render = false, clamp = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("track", "FYD-2 tracking session on the simulated device (ch. 5.3.2-5.3.3)");
  cmd->add_option("--mode", o->mode, "stiffness (sigma_r) or fa (F = xi A^2)")->required();
  cmd->add_option("--controller", o->controller, "thesis (PI of the thesis) or improved")->capture_default_str();
  cmd->add_option("--specimen", o->specimen, "fa mode: silicone specimen 1 or 2 (fig. 5.8)")->capture_default_str();
  cmd->add_option("--reference", o->reference, "sigma_r in N/mm (stiffness) or xi in N/mm^4 (fa); overrides the default");
  cmd->add_option("--duration-s", o->duration, "Session length")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Noise seed")->capture_default_str();
  cmd->add_option("--model", o->model, "FYD-2 model YAML")->capture_default_str();
  cmd->add_option("--regime", o->regime, "A regime of the model's `regimes` (thesis, hard): its PI reading, finger speed, camera latency");
  cmd->add_option("--csv", o->csv, "Write the log (t, depth, force, stretch, stiffness) to this CSV");
  cmd->add_flag("--no-render", o->no_render, "Camera reports the true area + 1% noise instead of segmenting frames");
  cmd->add_flag("--clamp", o->clamp, "A --reference beyond the FYD-2's range runs at the nearest limit instead of being refused");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    runtime::SessionOptions so;
    if (o->mode == "stiffness") so.mode = runtime::ControlMode::Stiffness;
    else if (o->mode == "fa") so.mode = runtime::ControlMode::Fa;
    else throw InputError("--mode", "must be 'stiffness' or 'fa', got " + showValue(o->mode));
    if (o->controller != "thesis" && o->controller != "improved") {
      throw InputError("--controller", "must be 'thesis' or 'improved', got " + showValue(o->controller));
    }
    if (o->specimen != 1 && o->specimen != 2) throw InputError("--specimen", "must be 1 or 2, got " + showValue(o->specimen));
    positive(o->duration, "--duration-s");
    if (o->duration > 600.0) throw InputError("--duration-s", "must be <= 600, got " + showValue(o->duration));
    if (o->reference != 0.0) positive(o->reference, "--reference");
    Fyd2Model m = loadFyd2Model(modelFile(o->model, "--model"));
    if (!o->regime.empty()) m = inRegime(m, findRegime(m, o->regime), so.mode == runtime::ControlMode::Stiffness);
    so.controller = o->controller == "improved" ? runtime::Fyd2ControllerFamily::Improved : runtime::Fyd2ControllerFamily::Thesis;
    so.duration_s = o->duration, so.seed = o->seed, so.render_frames = !o->no_render;
    // The FYD-2 renders what its characterization reaches (the dashboard's limits): a
    // reference beyond is refused with the range, not run into an RMSE of the distance.
    const runtime::DeviceLimits lim = runtime::deviceLimits(m);
    Json clamped_from;
    if (so.mode == runtime::ControlMode::Stiffness) {
      const double asked = o->reference > 0.0 ? o->reference : m.sigma_ref_N_per_m * 1e-3;
      const double v = withinLimits(asked, {lim.sigma_min_N_per_m * 1e-3, lim.sigma_max_N_per_m * 1e-3}, o->clamp, "--reference",
                                    "stiffness", "N/mm", "the FYD-2");
      if (v != asked) clamped_from = asked;
      so.reference_SI = v * 1e3;
    } else {
      const double asked = o->reference > 0.0 ? o->reference : (o->specimen == 1 ? m.xi_specimen1_N_per_m4 : m.xi_specimen2_N_per_m4) * 1e-12;
      const double v = withinLimits(asked, {lim.xi_min_N_per_m4 * 1e-12, lim.xi_max_N_per_m4 * 1e-12}, o->clamp, "--reference",
                                    "F(A) coefficient", "N/mm^4", "the FYD-2");
      if (v != asked) clamped_from = asked;
      so.reference_SI = v * 1e12;
    }
    const StopListener polling;  // SIGINT/SIGTERM: the session ends at the next tick, its figures cover the time run
    Progress progress("softness track");
    so.progress = std::ref(progress);
    const runtime::SessionResult r = runtime::runSession(m, so);
    if (!o->csv.empty()) {
      CsvWriter w(o->csv, {"t_s", "depth_mm", "force_N", "stretch_deg", "stiffness_N_per_mm"}, 1000);
      for (std::size_t i = 0; i < r.log.t_s.size(); ++i) {
        w.row({r.log.t_s[i], r.log.depth_mm[i], r.log.force_N[i], r.log.stretch_deg[i], r.log.stiffness_true_N_per_mm[i]});
      }
    }
    Json out{{"mode", o->mode}, {"controller", o->controller}, {"simulated", true}, {"duration_s", o->duration},
             {"presses", r.presses}, {"safety", toString(r.safety)}, {"signal", r.stopped ? stopSignal() : 0}};
    if (!clamped_from.is_null()) out["clamped_from"] = clamped_from;
    if (r.stopped) out["simulated_s"] = r.log.t_s.empty() ? 0.0 : r.log.t_s.back();
    if (!o->regime.empty()) out["regime"] = o->regime;
    if (so.mode == runtime::ControlMode::Stiffness) {
      out["reference_N_per_mm"] = so.reference_SI * 1e-3;
      out["rmse_N_per_mm"] = r.stiffness_rmse_N_per_mm;
      out["samples"] = r.stiffness_samples;
    } else {
      out["specimen"] = o->specimen;
      out["xi_N_per_mm4"] = so.reference_SI * 1e-12;
      out["within25_fraction"] = r.within25_fraction;
      out["area_rmse_mm2"] = r.area_rmse_mm2;
      out["area_rmsep"] = r.area_rmsep;
      out["pairs"] = r.fa_pairs;
    }
    emit(out, o->json);
  });
}

void addSearchRegime(CLI::App& parent) {
  struct Opts {
    std::string model = "fyd2", markdown;
    double duration = 12.0;
    bool json = false, quick = false, no_render = false, camera_sweep = false, lambda_sweep = false, cf_sweep = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("search-regime",
                                    "Search the reading (units, rate, discrete form) and regime in which the thesis's FYD-2 PI reproduces figs. 5.7-5.10");
  cmd->add_option("--model", o->model, "FYD-2 model YAML (its control block's gains are never changed)")->capture_default_str();
  cmd->add_option("--duration-s", o->duration, "Length of every session")->capture_default_str();
  cmd->add_option("--markdown", o->markdown, "Also write both result tables, every row, as Markdown to this file");
  cmd->add_flag("--quick", o->quick, "A small grid: both discrete forms (and both xi pairings for F(A)) at 100 Hz, per-sample, deg, 30 mm/s, 0.1 s (the tests' version)");
  cmd->add_flag("--camera-sweep", o->camera_sweep,
                "The thesis regime's readings only, F(A) at 7.5-60 fps with 0.1 s or one frame of latency (docs/softness.md)");
  cmd->add_flag("--lambda-sweep", o->lambda_sweep,
                "The thesis regime's readings and camera, F(A) with the lambda table scaled by 0.6-1.6 (docs/softness.md)");
  cmd->add_flag("--cf-sweep", o->cf_sweep,
                "The thesis regime's readings and camera, F(A) with the plant's area correction constant or table 5.1's "
                "C.F. of theta, each with the lambda table scaled by 0.6-1.6 (docs/softness.md)");
  cmd->add_flag("--no-render", o->no_render, "F(A): the camera reports the true area + 1% noise instead of segmenting frames");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    positive(o->duration, "--duration-s");
    if (o->duration > 120.0) throw InputError("--duration-s", "must be <= 120, got " + showValue(o->duration));
    const Fyd2Model m = loadFyd2Model(modelFile(o->model, "--model"));
    runtime::Fyd2RegimeGrid g;
    g.duration_s = o->duration, g.render_frames = !o->no_render;
    if (o->quick) {
      using Pi = Fyd2PiSpec;
      g.stiffness_error_units = {Pi::ErrorUnit::NPerMm}, g.fa_error_units = {Pi::ErrorUnit::Relative};
      g.command_units = {Pi::CommandUnit::Deg}, g.integrals = {Pi::IntegralTimeBase::PerSample}, g.rates_hz = {100.0};
      g.stiffness_finger_speeds_m_per_s = {0.03}, g.camera_latencies_s = {0.1};
    }
    if (int(o->camera_sweep) + int(o->lambda_sweep) + int(o->cf_sweep) > 1)
      throw InputError(o->cf_sweep ? "--cf-sweep" : "--lambda-sweep", "--camera-sweep, --lambda-sweep and --cf-sweep exclude each other");
    if (o->camera_sweep || o->lambda_sweep || o->cf_sweep) {
      // The thesis regime's reading held (both loops share its unit, form, integral and rate)
      // while a device parameter the thesis leaves open varies. The camera: 7.5-30 fps spans a
      // 1.3 MP USB 2.0 webcam's modes, 40-60 fps shows what a faster camera would do. The
      // lambda table (5.1): the thesis prints no values, ours is chosen (fyd2.yaml).
      const Fyd2Regime& r = findRegime(m, "thesis");
      g.stiffness_error_units = {r.thesis_stiffness.error_unit}, g.fa_error_units = {r.thesis_fa.error_unit};
      g.command_units = {r.thesis_fa.command_unit}, g.forms = {r.thesis_fa.form};
      g.integrals = {r.thesis_fa.integral}, g.rates_hz = {r.thesis_fa.rate_hz}, g.xi_pairings = {r.thesis_fa.xi_pairing};
      g.stiffness_finger_speeds_m_per_s = {r.stiffness_finger_speed_m_per_s};
      if (o->camera_sweep) {
        g.camera_frame_rates_hz = {7.5, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0};
        g.camera_latencies_s = {0.1}, g.camera_latency_frames = {1.0};
      } else {
        g.camera_latencies_s = {r.camera_latency_s}, g.lambda_scales = {0.6, 0.8, 1.0, 1.25, 1.6};
      }
      // Table 5.1's C.F. varies 1.5-6 with theta; the plant's area follows it or the constant.
      if (o->cf_sweep) g.area_corrections = {AreaCorrectionSource::Constant, AreaCorrectionSource::ByTheta};
    }
    std::ofstream md;
    if (!o->markdown.empty()) {
      md.open(o->markdown);  // opened before the search so that a bad path fails at once
      if (!md) throw InputError("--markdown", "cannot write " + showValue(o->markdown));
    }
    const runtime::Fyd2RegimeSearch s = runtime::searchFyd2Regime(m, g, {}, &std::cerr);
    if (md.is_open()) md << runtime::toMarkdown(s);
    emit(runtime::toJson(s), o->json);
  });
}

void addInit(CLI::App& parent) {
  struct Opts {
    double stiffness = 0.0;
    std::string model = "fyd";
    bool json = false, clamp = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("init", "FYD Initialization: stiffness coefficient -> crown position (ch. 4.1.4)");
  cmd->add_option("--stiffness-N-per-mm", o->stiffness, "Requested stiffness coefficient")->required();
  cmd->add_option("--model", o->model, "FYD model YAML")->capture_default_str();
  cmd->add_flag("--clamp", o->clamp, "A stiffness beyond the FYD's range runs at the nearest end instead of being refused");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    const FydModel m = loadFydModel(modelFile(o->model, "--model"));
    const Limits range = fydStiffnessRange(m);
    const double k = withinLimits(o->stiffness, {range.lo * 1e-3, range.hi * 1e-3}, o->clamp, "--stiffness-N-per-mm",
                                  "stiffness", "N/mm", "the FYD");
    const double p = initializationCrown(m, k * 1e3);
    Json out{{"stiffness_N_per_mm", k}, {"crown_mm", p * 1e3}, {"fa_slope_N_per_mm2", fydForceFromArea(m, p, 1e-6)},
             {"threshold", thresholdAtCrown(m.thresholds, p)}};
    if (k != o->stiffness) out["clamped_from"] = o->stiffness;
    emit(out, o->json);
  });
}

}  // namespace

void addSoftness(CLI::App& app) {
  auto* cmd = app.add_subcommand("softness", "FYD / FYD-2 softness displays (thesis ch. 4-5)");
  cmd->require_subcommand(1);
  addArea(*cmd);
  addSynth(*cmd);
  addCapture(*cmd);
  addTrack(*cmd);
  addSearchRegime(*cmd);
  addInit(*cmd);
}

}  // namespace bioaware::cli
