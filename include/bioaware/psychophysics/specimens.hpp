// The five rendered softness specimens SS1-SS5 of the psychophysical experiments (table 4.1)
// and the labels that name them in response files ("SS1".."SS5", or "1".."5").
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace bioaware::psychophysics {

/// Number of specimens of the thesis's experiments (SS1..SS5, ch. 4.2.2).
inline constexpr int kSpecimenCount = 5;
/// Index (0-based) of the pairwise standard SS3 (ch. 4.2.3.1).
inline constexpr int kStandard = 2;

/// Stiffness coefficients of table 4.1 (0.67, 1.00, 1.18, 1.28, 1.71 N/cm) in N/m.
/// SS1 is the softest; "ranked as SSj" means "judged the j-th softest".
inline constexpr std::array<double, kSpecimenCount> kTable41Stiffness_N_per_m = {67.0, 100.0, 118.0,
                                                                                 128.0, 171.0};

/// The largest schedule pairwiseSchedule and rankingSchedule build, and the most rankings
/// rankingsFromConfusion rebuilds: subjects x repetitions <= 10000 (40000 pairwise trials,
/// 10000 rankings), refused beyond it before anything is allocated.
inline constexpr std::size_t kMaxSessionsPerSchedule = 10000;

/// "SS1" for index 0, ..., "SS5" for index 4.
std::string specimenLabel(int index);
/// Index of a label "SS1".."SS5" (any case) or "1".."5"; nullopt for anything else.
std::optional<int> parseSpecimen(const std::string& text);

}  // namespace bioaware::psychophysics
