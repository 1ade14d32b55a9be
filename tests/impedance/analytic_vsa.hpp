// Test fixtures: a VSA with a linear spring of prescribed stiffness K(t) between a motor whose
// angle is prescribed and a link, integrated finely, sampled without noise.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "bioaware/impedance/impedance_log.hpp"

namespace bioaware::impedance::test {

struct AnalyticRun {
  std::vector<ImpedanceSample> log;
  std::vector<double> stiffness;  ///< K at each sample
  double I, N;
};

/// I q'' + N q' + K(t) (q - th1(t)) = tau_ext(t); Sigma = K (q - th1); motor 1 follows
/// th1(t) = 0.3 sin(2 pi 1.1 t) + 0.2 sin(2 pi 2.7 t); tau1 from the motor equation with B1, D1.
inline AnalyticRun linearSpringRun(std::function<double(double)> K, double duration_s, double I = 0.05,
                                   double N = 0.3, double B1 = 0.1, double D1 = 1.0,
                                   std::function<double(double)> tau_ext = [](double) { return 0.0; }) {
  const double T = 1e-3, h = 1e-5, w1 = 2 * M_PI * 1.1, w2 = 2 * M_PI * 2.7;
  const auto th = [&](double t) { return 0.3 * std::sin(w1 * t) + 0.2 * std::sin(w2 * t); };
  const auto dth = [&](double t) { return 0.3 * w1 * std::cos(w1 * t) + 0.2 * w2 * std::cos(w2 * t); };
  const auto ddth = [&](double t) { return -0.3 * w1 * w1 * std::sin(w1 * t) - 0.2 * w2 * w2 * std::sin(w2 * t); };
  AnalyticRun r{{}, {}, I, N};
  double q = 0.0, dq = 0.0;
  const auto acc = [&](double t, double q_, double dq_) { return (tau_ext(t) - N * dq_ - K(t) * (q_ - th(t))) / I; };
  const long n = std::lround(duration_s / T);
  const long sub = std::lround(T / h);
  for (long k = 0; k <= n; ++k) {
    const double t = k * T;
    const double sigma = K(t) * (q - th(t));
    r.log.push_back({t, q, th(t), 0.0, B1 * ddth(t) + D1 * dth(t) - sigma, 0.0, sigma, tau_ext(t)});
    r.stiffness.push_back(K(t));
    for (long j = 0; j < sub; ++j) {  // classical RK4 on (q, dq)
      const double tj = t + j * h;
      const double k1q = dq, k1v = acc(tj, q, dq);
      const double k2q = dq + h / 2 * k1v, k2v = acc(tj + h / 2, q + h / 2 * k1q, dq + h / 2 * k1v);
      const double k3q = dq + h / 2 * k2v, k3v = acc(tj + h / 2, q + h / 2 * k2q, dq + h / 2 * k2v);
      const double k4q = dq + h * k3v, k4v = acc(tj + h, q + h * k3q, dq + h * k3v);
      q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      dq += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return r;
}

}  // namespace bioaware::impedance::test
