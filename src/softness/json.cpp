// JSON views of softness results: contact area, synthetic frames, captures, FYD Initialization.
#include "bioaware/softness/json.hpp"

namespace bioaware::softness {

Json toJson(const ContactBlob& b) {
  return {{"area_mm2", b.area_mm2}, {"centroid_px", b.centroid_px}, {"box_px", b.box_px}};
}

Json toJson(const AreaAnalysis& a) {
  Json out{{"area_mm2", a.area_mm2}, {"pixels", a.pixels},   {"threshold", a.threshold}, {"method", toString(a.method)},
           {"found", a.found},       {"width", a.width},     {"height", a.height},       {"coverage", a.coverage}};
  if (!a.found) out["reason"] = a.reason;
  if (a.crown_mm) out["crown_mm"] = *a.crown_mm;
  if (a.clamped_from) out["clamped_from"] = *a.clamped_from;
  Json list = Json::array();
  for (const auto& b : a.blobs) list.push_back(toJson(b));
  out["blobs"] = list;
  out["blob_count"] = a.blob_count;
  out["counted"] = a.counted;
  out["chosen_blob"] = a.chosen_blob ? Json(*a.chosen_blob) : Json(nullptr);
  return out;
}

Json toJson(const SynthResult& r) {
  return {{"out", r.out}, {"area_mm2", r.area_mm2}, {"frame_area_mm2", r.frame_area_mm2}, {"width", r.width},
          {"height", r.height}};
}

Json toJson(const CaptureReport& r) {
  return {{"source", r.source},
          {"backend", r.backend},
          {"frames", r.frames},
          {"width", r.width},
          {"height", r.height},
          {"frame_period_mean_s", r.frame_period_mean_s},
          {"frame_period_std_s", r.frame_period_std_s},
          {"read_latency_mean_s", r.read_latency_mean_s},
          {"read_latency_max_s", r.read_latency_max_s},
          {"segmentation_mean_s", r.segmentation_mean_s},
          {"area_mm2", r.area_mm2},
          {"signal", r.signal}};
}

Json toJson(const FydInitialization& i) {
  Json out{{"stiffness_N_per_mm", i.stiffness_N_per_mm},
           {"crown_mm", i.crown_mm},
           {"fa_slope_N_per_mm2", i.fa_slope_N_per_mm2},
           {"threshold", i.threshold}};
  if (i.clamped_from) out["clamped_from"] = *i.clamped_from;
  return out;
}

}  // namespace bioaware::softness
