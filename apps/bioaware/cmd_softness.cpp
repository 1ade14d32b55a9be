// `bioaware softness area|capture|synth|track|search-regime|init`: options parsed into the
// softness module's typed requests (softness/area_analysis.hpp, synth_request.hpp, capture.hpp)
// and the runtime's sessions (runtime/fyd2_track.hpp, fyd2_search_request.hpp); call, write, print.
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

#include "bioaware/core/error.hpp"
#include "bioaware/core/stop.hpp"
#include "bioaware/runtime/fyd2_search_request.hpp"
#include "bioaware/runtime/fyd2_track_json.hpp"
#include "bioaware/softness/frame_file.hpp"
#include "bioaware/softness/json.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "progress.hpp"

namespace bioaware::cli {
namespace {

using namespace bioaware::softness;

void addArea(CLI::App& parent) {
  struct Opts {
    std::string image, background, fyd_model = "fyd";
    double frame_area = 0.0, crown = 0.0, threshold = 0.0;
    bool json = false, clamp = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("area", "Contact area of one camera frame (4.1): thesis threshold or automatic");
  cmd->add_option("--image", o->image, "Frame image file (PNG, JPEG, PPM, ...), 8-bit")->required();
  cmd->add_option("--frame-area-mm2", o->frame_area, "Fabric area the frame covers, mm^2 > 0: A_c of (4.1)")->required();
  auto* crown = cmd->add_option("--crown-mm", o->crown,
                                "Crown position, mm, within the FYD's travel: the threshold from the FYD model's table "
                                "(thesis method)");
  auto* thr = cmd->add_option("--threshold", o->threshold, "Red-channel threshold, 0..255 levels (thesis method)");
  crown->excludes(thr);
  cmd->add_option("--background", o->background, "Frame without finger, the --image's size, for the automatic method");
  cmd->add_option("--fyd-model", o->fyd_model, "FYD model (threshold table)")->capture_default_str();
  cmd->add_flag("--clamp", o->clamp, "A --crown-mm beyond the crown's travel runs at the nearest end instead of being refused");
  cmd->add_flag("--json", o->json,
                "Print {area_mm2, pixels, threshold, method, found, width, height, coverage[, reason][, crown_mm], "
                "blobs (largest first, at most 20), blob_count, counted, chosen_blob} as one JSON object");
  cmd->callback([o, crown, thr] {
    AreaRequest r;
    r.frame_area_mm2 = o->frame_area;
    if (*thr) r.threshold = o->threshold;
    if (*crown) r.crown_mm = o->crown, r.fyd = loadFydModel(modelFile(o->fyd_model, "--fyd-model"));
    r.clamp = o->clamp;
    r.image = readFrame(o->image, "--image");
    if (!o->background.empty()) r.background = readFrame(o->background, "--background");
    const AreaAnalysis a = asOptions({{"--frame-area-mm2", "frame_area_mm2"}, {"--threshold", "threshold"},
                                      {"--background", "background"}, {"--image", "image"}},
                                     [&] { return asClampable("--crown-mm", "crown_mm", o->clamp, [&] { return analyzeArea(r); }); });
    if (a.clamped_from) {
      std::cerr << "warning: --crown-mm: crown position " << *a.clamped_from << " mm beyond the crown's travel; clamped to "
                << *a.crown_mm << " mm (--clamp)\n";
    }
    if (a.blob_count > 1 && a.method == AreaMethod::Automatic && a.found)
      std::cerr << "softness area: " << a.blob_count << " bright regions; the largest (" << a.blobs[0].area_mm2
                << " mm^2) is the contact\n";
    emit(toJson(a), o->json);
  });
}

void addSynth(CLI::App& parent) {
  struct Opts {
    SynthRequest r;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  SyntheticFrameSpec& s = o->r.spec;
  auto* cmd = parent.add_subcommand("synth", "Write a synthetic fabric frame with a contact of known area");
  cmd->add_option("--out", o->r.out, "Output image file; its extension names the format (.png, .jpg, .bmp, .ppm, .tif)")
      ->required();
  cmd->add_option("--background-out", o->r.background_out, "Also write the frame without contact (same format rules)");
  cmd->add_option("--area-mm2", s.area_mm2, "Contact area, mm^2 >= 0; the disc must fit inside the frame")->capture_default_str();
  cmd->add_option("--frame-area-mm2", s.frame_area_mm2, "Fabric area covered by the frame, mm^2 > 0")->capture_default_str();
  cmd->add_option("--width", s.width, "Frame width, px >= 8 (with --height at most 512 MiB to render: 8192 x 8192)")
      ->capture_default_str();
  cmd->add_option("--height", s.height, "Frame height, px >= 8")->capture_default_str();
  cmd->add_option("--vignetting", s.vignetting, "LED fall-off at the corners, a fraction in [0, 1)")->capture_default_str();
  cmd->add_option("--noise", s.noise_std, "Sensor noise, 8-bit levels (1 sigma) >= 0")->capture_default_str();
  cmd->add_option("--seed", s.seed, "Noise seed, an integer >= 0")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print {out, area_mm2, frame_area_mm2, width, height} as one JSON object");
  cmd->callback([o] {
    const SynthResult r = asOptions({{"--out", "out"}, {"--background-out", "background_out"}, {"--area-mm2", "area_mm2"},
                                     {"--frame-area-mm2", "frame_area_mm2"}, {"--width", "width"}, {"--height", "height"},
                                     {"--vignetting", "vignetting"}, {"--noise", "noise_std"}},
                                    [&] { return writeSyntheticFrames(o->r); });
    emit(toJson(r), o->json);
  });
}

void addCapture(CLI::App& parent) {
  struct Opts {
    CaptureRequest r;
    bool json = false, no_background = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("capture", "Read frames from a camera, video or image sequence; time them, segment them");
  cmd->add_option("--source", o->r.source, "Device index (0), device path, video file or pattern (f_%04d.png)")->required();
  cmd->add_option("--frames", o->r.frames, "Frames to read at most, >= 1")->capture_default_str();
  cmd->add_option("--frame-area-mm2", o->r.frame_area_mm2, "Fabric area a frame covers, mm^2 > 0")->required();
  cmd->add_option("--width", o->r.width, "Ask the camera for this width, px 0..16384 (320 FYD, 1280 FYD-2; 0: as is)");
  cmd->add_option("--height", o->r.height, "Ask the camera for this height, px 0..16384 (0: as is)");
  cmd->add_flag("--no-background", o->no_background, "Do not take the first frame as background");
  cmd->add_flag("--json", o->json,
                "Print {source, backend, frames, width, height, frame_period_mean_s, frame_period_std_s, "
                "read_latency_mean_s, read_latency_max_s, segmentation_mean_s, area_mm2 (one per frame), signal}");
  cmd->callback([o] {
    o->r.background_first = !o->no_background;
    const StopListener polling;  // SIGINT/SIGTERM: the frames read so far are reported
    const CaptureReport r = asOptions({{"--frames", "frames"}, {"--frame-area-mm2", "frame_area_mm2"}, {"--width", "width"},
                                       {"--height", "height"}, {"--source", "source"}},
                                      [&] { return softness::capture(o->r); });
    emit(toJson(r), o->json);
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
  cmd->add_option("--reference", o->reference,
                  "sigma_r in N/mm (stiffness) or xi in N/mm^4 (fa), > 0, within the FYD-2's range; 0: the model's "
                  "sigma_r or the specimen's xi");
  cmd->add_option("--duration-s", o->duration, "Session length, s, in (0, 600]")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Noise seed, an integer >= 0")->capture_default_str();
  cmd->add_option("--model", o->model, "FYD-2 model YAML")->capture_default_str();
  cmd->add_option("--regime", o->regime, "A regime of the model's `regimes` (thesis, hard): its PI reading, finger speed, camera latency");
  cmd->add_option("--csv", o->csv,
                  "Write the log to this CSV, one row every 10 board ticks: t_s,depth_mm,force_N,stretch_deg,"
                  "stiffness_N_per_mm (the true stiffness)");
  cmd->add_flag("--no-render", o->no_render, "Camera reports the true area + 1% noise instead of segmenting frames");
  cmd->add_flag("--clamp", o->clamp, "A --reference beyond the FYD-2's range runs at the nearest limit instead of being refused");
  cmd->add_flag("--json", o->json,
                "Print {mode, controller, simulated, duration_s, presses, safety, signal[, clamped_from][, regime], and "
                "reference_N_per_mm, rmse_N_per_mm, samples (stiffness) or specimen, xi_N_per_mm4, within25_fraction, "
                "area_rmse_mm2, area_rmsep, pairs (fa)} as one JSON object");
  cmd->callback([o] {
    runtime::TrackRequest r;
    r.mode = runtime::parseTrackMode(o->mode, "--mode");
    r.controller = runtime::parseControllerFamily(o->controller, "--controller");
    r.specimen = o->specimen;
    r.reference_SI = o->reference * (r.mode == runtime::ControlMode::Stiffness ? 1e3 : 1e12);  // N/mm, N/mm^4 -> SI
    r.duration_s = o->duration;
    r.seed = o->seed;
    r.regime = o->regime;
    r.render_frames = !o->no_render;
    r.clamp = o->clamp;
    const Fyd2Model m = loadFyd2Model(modelFile(o->model, "--model"));
    const StopListener polling;  // SIGINT/SIGTERM: the session ends at the next tick, its figures cover the time run
    Progress progress("softness track");
    r.progress = std::ref(progress);
    const runtime::TrackResult t =
        asOptions({{"--specimen", "specimen"}, {"--duration-s", "duration_s"}},
                  [&] { return asClampable("--reference", "reference_SI", o->clamp, [&] { return runtime::track(m, r); }); });
    if (t.clamped_from) {
      std::cerr << "warning: --reference: " << *t.clamped_from << " beyond the FYD-2's range; clamped to "
                << t.reference_N_per_mm.value_or(t.xi_N_per_mm4.value_or(0.0)) << " (--clamp)\n";
    }
    if (!o->csv.empty()) runtime::writeTrackLog(o->csv, t.session.log);
    emit(toJson(t), o->json);
  });
}

void addSearchRegime(CLI::App& parent) {
  struct Opts {
    std::string model = "fyd2", markdown;
    runtime::Fyd2SearchRequest r;
    bool json = false, no_render = false, camera_sweep = false, lambda_sweep = false, cf_sweep = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("search-regime",
                                    "Search the reading (units, rate, discrete form) and regime in which the thesis's FYD-2 PI reproduces figs. 5.7-5.10");
  cmd->add_option("--model", o->model, "FYD-2 model YAML (its control block's gains are never changed)")->capture_default_str();
  cmd->add_option("--duration-s", o->r.duration_s, "Length of every session, s, in (0, 120]")->capture_default_str();
  cmd->add_option("--markdown", o->markdown, "Also write both result tables, every row, as Markdown to this file");
  cmd->add_flag("--quick", o->r.quick, "A small grid: both discrete forms (and both xi pairings for F(A)) at 100 Hz, per-sample, deg, 30 mm/s, 0.1 s (the tests' version)");
  cmd->add_flag("--camera-sweep", o->camera_sweep,
                "The thesis regime's readings only, F(A) at 7.5-60 fps with 0.1 s or one frame of latency (docs/softness.md)");
  cmd->add_flag("--lambda-sweep", o->lambda_sweep,
                "The thesis regime's readings and camera, F(A) with the lambda table scaled by 0.6-1.6 (docs/softness.md)");
  cmd->add_flag("--cf-sweep", o->cf_sweep,
                "The thesis regime's readings and camera, F(A) with the plant's area correction constant or table 5.1's "
                "C.F. of theta, each with the lambda table scaled by 0.6-1.6 (docs/softness.md)");
  cmd->add_flag("--no-render", o->no_render, "F(A): the camera reports the true area + 1% noise instead of segmenting frames");
  cmd->add_flag("--json", o->json,
                "Print {stiffness: [rows], fa: [rows], best_stiffness, best_fa} as one JSON object (units in the key names)");
  cmd->callback([o] {
    if (int(o->camera_sweep) + int(o->lambda_sweep) + int(o->cf_sweep) > 1)
      throw InputError(o->cf_sweep ? "--cf-sweep" : "--lambda-sweep", "--camera-sweep, --lambda-sweep and --cf-sweep exclude each other");
    o->r.sweep = o->camera_sweep   ? runtime::Fyd2Sweep::Camera
                 : o->lambda_sweep ? runtime::Fyd2Sweep::Lambda
                 : o->cf_sweep     ? runtime::Fyd2Sweep::AreaCorrection
                                   : runtime::Fyd2Sweep::None;
    o->r.render_frames = !o->no_render;
    const Fyd2Model m = loadFyd2Model(modelFile(o->model, "--model"));
    const runtime::Fyd2RegimeGrid grid = asOption("--duration-s", "duration_s", [&] { return runtime::fyd2SearchGrid(m, o->r); });
    std::ofstream md;
    if (!o->markdown.empty()) {
      md.open(o->markdown);  // opened before the search so that a bad path fails at once
      if (!md) throw InputError("--markdown", "cannot write " + showValue(o->markdown));
    }
    const runtime::Fyd2RegimeSearch s = runtime::searchFyd2Regime(m, grid, {}, &std::cerr);
    if (md.is_open()) md << runtime::toMarkdown(s);
    emit(runtime::toJson(s), o->json);
  });
}

void addInit(CLI::App& parent) {
  struct Opts {
    FydInitRequest r;
    std::string model = "fyd";
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  auto* cmd = parent.add_subcommand("init", "FYD Initialization: stiffness coefficient -> crown position (ch. 4.1.4)");
  cmd->add_option("--stiffness-N-per-mm", o->r.stiffness_N_per_mm, "Requested stiffness coefficient, N/mm, within the FYD's range")
      ->required();
  cmd->add_option("--model", o->model, "FYD model YAML")->capture_default_str();
  cmd->add_flag("--clamp", o->r.clamp, "A stiffness beyond the FYD's range runs at the nearest end instead of being refused");
  cmd->add_flag("--json", o->json,
                "Print {stiffness_N_per_mm, crown_mm, fa_slope_N_per_mm2, threshold[, clamped_from]} as one JSON object");
  cmd->callback([o] {
    const FydModel m = loadFydModel(modelFile(o->model, "--model"));
    const FydInitialization i =
        asClampable("--stiffness-N-per-mm", "stiffness_N_per_mm", o->r.clamp, [&] { return initializeFyd(m, o->r); });
    if (i.clamped_from) {
      std::cerr << "warning: --stiffness-N-per-mm: stiffness " << *i.clamped_from << " N/mm beyond the FYD's range; clamped to "
                << i.stiffness_N_per_mm << " N/mm (--clamp)\n";
    }
    emit(toJson(i), o->json);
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
