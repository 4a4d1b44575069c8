// SPDX-License-Identifier: MIT
#pragma once
// alpha(e) for the Tsuji damping of a Hertz contact (paper Eq. 8; Tsuji,
// Tanaka & Ishida 1992).
//
// m* d'' = -k_n d^{3/2} - 2 alpha sqrt(m* k_n) d^{1/4} d', with d = d* x,
// t = tau s, d* = (m* v0^2 / k_n)^{2/5}, tau = d*/v0, becomes
//     x'' = -x^{3/2} - 2 alpha x^{1/4} x',   x(0) = 0, x'(0) = 1,
// which has no parameter left but alpha: the coefficient of restitution
// e = -x'(end) depends on alpha only, never on the impact speed, the masses or
// the moduli. We integrate it once per distinct e at setup and invert e(alpha).
//
// Clipped (default): the force is max(F, 0), so the contact cannot pull. Once F
// returns to zero during restitution it stays zero (x^{5/4} falls while -2 alpha
// x' does not grow), so e = -x' at that moment. Unclipped (Tsuji's original):
// the contact ends at x = 0, pulling slightly just before; beyond alpha ~ 1 the
// motion is overdamped and the spheres never separate (e = 0).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granula::hertz {

struct DimensionlessImpact {
  double restitution = 0.0;  // -x'(end)
  double duration = 0.0;     // s at the end, in units of tau = d*/v0
  double max_overlap = 0.0;  // max x, in units of d*
};

namespace detail {
struct OdeState {
  double x, v;
};

inline double tsuji_force(double x, double v, double alpha) {
  const double xp = std::max(x, 0.0);
  return xp * std::sqrt(xp) + 2.0 * alpha * std::sqrt(std::sqrt(xp)) * v;
}

inline OdeState rk4_step(OdeState y, double h, double alpha, bool clipped) {
  auto acc = [&](double x, double v) {
    const double f = tsuji_force(x, v, alpha);
    return -(clipped ? std::max(f, 0.0) : f);
  };
  const double k1x = y.v, k1v = acc(y.x, y.v);
  const double k2x = y.v + 0.5 * h * k1v, k2v = acc(y.x + 0.5 * h * k1x, y.v + 0.5 * h * k1v);
  const double k3x = y.v + 0.5 * h * k2v, k3v = acc(y.x + 0.5 * h * k2x, y.v + 0.5 * h * k2v);
  const double k4x = y.v + h * k3v, k4v = acc(y.x + h * k3x, y.v + h * k3v);
  return {y.x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
          y.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

inline bool contact_ended(OdeState y, double alpha, bool clipped) {
  return y.x <= 0.0 || (clipped && y.v < 0.0 && tsuji_force(y.x, y.v, alpha) <= 0.0);
}
}  // namespace detail

// Integrates one dimensionless impact. RK4 with a step proportional to x/|x'|
// near the ends, where x^{1/4} is not smooth (capped at 2e-3 in the bulk), and
// the end of contact located by bisecting the last step: e is accurate to about
// 1e-11 (checked against a 100x finer integration while developing).
inline DimensionlessImpact tsuji_impact(double alpha, bool clipped) {
  constexpr double kMaxStep = 2e-3, kStepPerGap = 2e-2, kMinStep = 1e-8;
  constexpr double kGiveUp = 20.0;  // elastic duration is 3.218; beyond this: overdamped
  detail::OdeState y{0.0, 1.0};
  double s = 0.0, x_max = 0.0;
  while (s < kGiveUp) {
    const double h = std::clamp(kStepPerGap * y.x / std::max(std::fabs(y.v), 1e-3), kMinStep, kMaxStep);
    const detail::OdeState next = detail::rk4_step(y, h, alpha, clipped);
    if (detail::contact_ended(next, alpha, clipped)) {
      double lo = 0.0, hi = h;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (detail::contact_ended(detail::rk4_step(y, mid, alpha, clipped), alpha, clipped) ? hi : lo) = mid;
      }
      return {-detail::rk4_step(y, hi, alpha, clipped).v, s + hi, x_max};
    }
    y = next;
    s += h;
    x_max = std::max(x_max, y.x);
  }
  return {0.0, s, x_max};  // overdamped: the spheres stay together
}

// The alpha for which a Hertz-Tsuji contact has coefficient of restitution e,
// by bisection on the monotone e(alpha) to a relative width of 1e-13.
inline double tsuji_alpha(double restitution, bool clipped) {
  if (!(restitution > 0.0 && restitution <= 1.0)) {
    throw std::invalid_argument("restitution: expected a value in (0, 1], found " + std::to_string(restitution));
  }
  if (restitution == 1.0) return 0.0;
  double lo = 0.0, hi = 0.5;
  while (tsuji_impact(hi, clipped).restitution > restitution) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) throw std::runtime_error("tsuji_alpha: no alpha found for e = " + std::to_string(restitution));
  }
  while (hi - lo > 1e-13 * hi) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_impact(mid, clipped).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace granula::hertz
