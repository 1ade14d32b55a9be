// Every sigmoid of psychometric.hpp, for the psychometric tests that sweep them all
// (test_psychometric, test_psychometric_fit).
#pragma once

#include "bioaware/psychophysics/psychometric.hpp"

namespace bioaware::psychophysics {

inline constexpr Sigmoid kAllSigmoids[] = {Sigmoid::Norm,  Sigmoid::Logistic, Sigmoid::Gumbel, Sigmoid::ReverseGumbel,
                                           Sigmoid::TDist, Sigmoid::Weibull,  Sigmoid::LogNormal};

}  // namespace bioaware::psychophysics
