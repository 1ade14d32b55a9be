// `softness area` as one typed call: a camera frame's contact area (4.1) by the thesis's
// threshold (given, or the FYD table's at a crown position) or the automatic method, with every blob.
#pragma once

#include <cstddef>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "bioaware/softness/contact_area.hpp"
#include "bioaware/softness/fyd.hpp"

namespace bioaware::softness {

enum class AreaMethod { Thesis, Automatic };
/// "thesis" | "automatic".
const char* toString(AreaMethod method);

struct AreaRequest {
  cv::Mat image;                   ///< 8-bit BGR (or single channel: the red one)
  double frame_area_mm2 = 0.0;     ///< fabric area the frame covers, A_c of (4.1), > 0
  std::optional<double> threshold; ///< the thesis method at this red-channel level, 0..255
  /// The thesis method at the threshold `fyd`'s table gives at this crown position (mm, within
  /// the crown's travel unless `clamp`); excludes `threshold`.
  std::optional<double> crown_mm;
  std::optional<FydModel> fyd;     ///< the FYD whose table `crown_mm` reads (required with it)
  cv::Mat background;              ///< the automatic method's frame without finger (empty: none)
  bool clamp = false;              ///< a crown beyond the travel runs at its nearest end
};

/// The bright regions listed at most (largest first).
inline constexpr std::size_t kMaxListedBlobs = 20;

/// What `softness area --json` prints (the JSON keys are these fields' names).
struct AreaAnalysis {
  double area_mm2 = 0.0, pixels = 0.0, threshold = 0.0;  ///< AreaResult's
  AreaMethod method = AreaMethod::Automatic;
  bool found = false;
  int width = 0, height = 0;  ///< the frame's, px
  double coverage = 0.0;
  std::string reason;                  ///< why not found (printed only then)
  std::optional<double> crown_mm;      ///< the crown position the threshold was read at
  std::optional<double> clamped_from;  ///< the crown position asked for, when clamped to the travel
  std::vector<ContactBlob> blobs;      ///< every bright region, largest first, at most kMaxListedBlobs
  std::size_t blob_count = 0;          ///< all of them
  std::string counted;                 ///< "all blobs (4.1)" (thesis) or "the largest blob" (automatic)
  std::optional<int> chosen_blob;      ///< the automatic method's contact (0) when found
};

/// Segments the frame. Throws InputError naming the field: frame_area_mm2, threshold (outside
/// 0..255), crown_mm (beyond the travel without clamp; with threshold), fyd (missing with
/// crown_mm), background (its size differs from the image's), image (empty).
AreaAnalysis analyzeArea(const AreaRequest& request);

/// `softness init`: FYD Initialization (ch. 4.1.4), a stiffness coefficient to a crown position.
struct FydInitRequest {
  double stiffness_N_per_mm = 0.0;  ///< within the FYD's range (fydStiffnessRange) unless `clamp`
  bool clamp = false;               ///< beyond the range: run at its nearest end
};

/// What `softness init --json` prints (the JSON keys are these fields' names).
struct FydInitialization {
  double stiffness_N_per_mm = 0.0;    ///< the stiffness rendered (the request's, or its clamped value)
  double crown_mm = 0.0;              ///< the crown position P_ref that renders it
  double fa_slope_N_per_mm2 = 0.0;    ///< F(A) slope at that crown, k(P) / (2 pi R)
  double threshold = 0.0;             ///< the binarization threshold at that crown
  std::optional<double> clamped_from; ///< the stiffness asked for, when clamped
};

/// InputError("stiffness_N_per_mm", "stiffness 0.5 N/mm beyond the FYD's 0.0459–0.2034 N/mm")
/// beyond the range without clamp, or for a value that is no finite number.
FydInitialization initializeFyd(const FydModel& model, const FydInitRequest& request);

}  // namespace bioaware::softness
