// `softness search-regime` as one typed call: the grid a request names (the full one, the
// tests' quick one, or a sweep of one device parameter in the thesis regime) and its search.
#pragma once

#include <ostream>

#include "bioaware/runtime/fyd2_regime_search.hpp"

namespace bioaware::runtime {

/// A device parameter the thesis leaves open, swept with the thesis regime's readings held.
enum class Fyd2Sweep {
  None,            ///< the full grid over the PI loops' reading
  Camera,          ///< F(A) at 7.5-60 fps, 0.1 s or one frame of latency
  Lambda,          ///< F(A) with the lambda table (5.1) scaled by 0.6-1.6
  AreaCorrection,  ///< F(A) with the constant area correction or table 5.1's C.F. of theta, each lambda-scaled
};
/// "none", "camera", "lambda", "area_correction".
const char* toString(Fyd2Sweep sweep);

/// The longest session of a search, s.
inline constexpr double kMaxSearchDuration_s = 120.0;

struct Fyd2SearchRequest {
  double duration_s = 12.0;   ///< every session's length, (0, kMaxSearchDuration_s]
  bool quick = false;         ///< the small grid of the tests (both forms, 100 Hz, per-sample, deg)
  Fyd2Sweep sweep = Fyd2Sweep::None;
  bool render_frames = true;  ///< F(A): render and segment every frame
};

/// The grid the request names over `model`. InputError("duration_s", ...) outside its range;
/// a sweep needs the model's "thesis" regime (InputError naming it otherwise).
Fyd2RegimeGrid fyd2SearchGrid(const softness::Fyd2Model& model, const Fyd2SearchRequest& request);

/// fyd2SearchGrid, then searchFyd2Regime with the thesis's targets (progress lines if given).
Fyd2RegimeSearch searchFyd2Regime(const softness::Fyd2Model& model, const Fyd2SearchRequest& request,
                                  std::ostream* progress = nullptr);

}  // namespace bioaware::runtime
