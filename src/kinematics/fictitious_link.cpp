// The fictitious link of a coupled distal pair (1.13)–(1.19), for any two lengths.
#include <cmath>

#include "bioaware/kinematics/inverse_kinematics.hpp"

namespace bioaware::kinematics {

FictitiousLink fictitiousLink(double a3_m, double a4_m, double k, double sigma_rad) {
  // The pair (a3 at q3 = σ, a4 at q4 = k σ) ends where one link of length |a3 + a4 e^{i q4}|
  // at angle q3 + arg(a3 + a4 e^{i q4}) ends. With a3 = a4 this is (1.16)–(1.17):
  // a34 = 2 a3 cos(q4/2), q34 = q3 + q4/2 = σ (1 + k/2).
  const double q4 = k * sigma_rad;
  const double x = a3_m + a4_m * std::cos(q4);
  const double y = a4_m * std::sin(q4);
  return {sigma_rad + std::atan2(y, x), std::hypot(x, y)};
}

double sigmaFromFictitiousAngle(double a3_m, double a4_m, double k, double q34_rad) {
  // Newton on q34(σ) − q34 = 0 from the equal-length guess (1.18); dq34/dσ > 0 for k >= 0
  // and a3 >= a4·k-free bound, so the root is unique; bounded iterations.
  double sigma = q34_rad / (1.0 + 0.5 * k);
  for (int it = 0; it < 50; ++it) {
    const FictitiousLink f = fictitiousLink(a3_m, a4_m, k, sigma);
    const double q4 = k * sigma;
    const double dq34 = 1.0 + k * a4_m * (a4_m + a3_m * std::cos(q4)) / (f.a34_m * f.a34_m);
    const double step = (f.q34_rad - q34_rad) / dq34;
    sigma -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return sigma;
}

}  // namespace bioaware::kinematics
