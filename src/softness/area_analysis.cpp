// `softness area` and `softness init` in the library: the method chosen, the limits checked, the result.
#include "bioaware/softness/area_analysis.hpp"

#include <cmath>

#include "bioaware/core/error.hpp"
#include "bioaware/core/limits.hpp"

namespace bioaware::softness {

const char* toString(AreaMethod method) { return method == AreaMethod::Thesis ? "thesis" : "automatic"; }

AreaAnalysis analyzeArea(const AreaRequest& r) {
  if (r.image.empty()) throw InputError("image", "is empty");
  if (!(r.frame_area_mm2 > 0.0) || !std::isfinite(r.frame_area_mm2)) {
    throw InputError("frame_area_mm2", "must be > 0 mm^2 and finite, got " + showValue(r.frame_area_mm2));
  }
  if (r.threshold && r.crown_mm) throw InputError("crown_mm", "excludes threshold: the crown's table gives the threshold");
  AreaAnalysis out;
  AreaResult result;
  if (r.threshold || r.crown_mm) {
    double t = r.threshold.value_or(0.0);
    if (r.crown_mm) {
      if (!r.fyd) throw InputError("fyd", "a crown position needs the FYD model whose threshold table it reads");
      bool clamped = false;
      const double p = withinLimits(*r.crown_mm, {r.fyd->travel_lo_m * 1e3, r.fyd->travel_hi_m * 1e3}, r.clamp, clamped,
                                    "crown_mm", "crown position", "mm", "the FYD crown");
      out.crown_mm = p;
      if (clamped) out.clamped_from = *r.crown_mm;
      t = thresholdAtCrown(r.fyd->thresholds, p * 1e-3);
    }
    if (!(t >= 0.0 && t <= 255.0)) throw InputError("threshold", "must be in 0..255, got " + showValue(t));
    result = segmentThesis(r.image, t, r.frame_area_mm2);
    out.blobs = thesisBlobs(r.image, t, r.frame_area_mm2);
    out.method = AreaMethod::Thesis;
  } else {
    AutoSegmenter seg;
    if (!r.background.empty()) {
      if (r.background.size() != r.image.size()) {
        throw InputError("background", "its size " + showValue(r.background.cols) + " x " + showValue(r.background.rows) +
                                           " px differs from the image's " + showValue(r.image.cols) + " x " +
                                           showValue(r.image.rows) + " px");
      }
      seg.setBackground(r.background);
    }
    result = seg.segment(r.image, r.frame_area_mm2);
    out.blobs = seg.lastBlobs();
    out.method = AreaMethod::Automatic;
  }
  out.area_mm2 = result.area_mm2;
  out.pixels = result.pixels;
  out.threshold = result.threshold;
  out.found = result.found;
  out.width = r.image.cols;
  out.height = r.image.rows;
  out.coverage = result.coverage;
  out.reason = result.reason;
  // Every bright region: the thesis method counts them all, the automatic one keeps the largest.
  out.blob_count = out.blobs.size();
  if (out.blobs.size() > kMaxListedBlobs) out.blobs.resize(kMaxListedBlobs);
  out.counted = out.method == AreaMethod::Thesis ? "all blobs (4.1)" : "the largest blob";
  if (out.method == AreaMethod::Automatic && result.found) out.chosen_blob = 0;
  return out;
}

FydInitialization initializeFyd(const FydModel& m, const FydInitRequest& r) {
  const Limits range = fydStiffnessRange(m);
  bool clamped = false;
  FydInitialization out;
  out.stiffness_N_per_mm = withinLimits(r.stiffness_N_per_mm, {range.lo * 1e-3, range.hi * 1e-3}, r.clamp, clamped,
                                        "stiffness_N_per_mm", "stiffness", "N/mm", "the FYD");
  if (clamped) out.clamped_from = r.stiffness_N_per_mm;
  const double p = initializationCrown(m, out.stiffness_N_per_mm * 1e3);
  out.crown_mm = p * 1e3;
  out.fa_slope_N_per_mm2 = fydForceFromArea(m, p, 1e-6);
  out.threshold = thresholdAtCrown(m.thresholds, p);
  return out;
}

}  // namespace bioaware::softness
