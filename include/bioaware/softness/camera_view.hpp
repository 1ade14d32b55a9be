// What the FYD-2's camera shows for a contact area, for display (the dashboard's Measurement
// page): the synthetic frame of the fabric's underside and its thesis binarization (4.1).
#pragma once

#include <cstdint>
#include <vector>

#include "bioaware/softness/fyd2_model.hpp"

namespace bioaware::softness {

struct CameraView {
  std::vector<unsigned char> frame_png;  ///< the rendered frame, PNG
  std::vector<unsigned char> mask_png;   ///< its red channel above the threshold, PNG
  double area_mm2 = 0.0;                 ///< (4.1) on the rendered frame
  double threshold = 0.0;                ///< red-channel level, 0..255
};

/// Renders the frame the model's camera would see for a contact of `area_m2` (capped at 80 %
/// of the frame; noise from `seed`) and binarizes it with the thesis's threshold (4.1) halfway
/// between the fabric's and the contact's levels.
CameraView renderCameraView(const Fyd2Model& model, double area_m2, std::uint64_t seed);

}  // namespace bioaware::softness
