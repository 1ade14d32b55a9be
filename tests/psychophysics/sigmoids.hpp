// Every sigmoid of psychometric.hpp, for the psychometric tests that sweep them all
// (test_psychometric, test_psychometric_fit).
#pragma once

#include "bioaware/psychophysics/psychometric.hpp"

namespace bioaware::psychophysics {

inline constexpr Sigmoid kAllSigmoids[] = {Sigmoid::norm,  Sigmoid::logistic, Sigmoid::gumbel, Sigmoid::rgumbel,
                                           Sigmoid::tdist, Sigmoid::weibull,  Sigmoid::logn};

}  // namespace bioaware::psychophysics
