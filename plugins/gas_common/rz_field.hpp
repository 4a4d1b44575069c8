// SPDX-License-Identifier: MIT
#pragma once
// An axisymmetric gas field in the scene: an RzGrid (rz_grid.hpp) placed on an
// axis, sampled at points in x, y, z. For a point x with d = x - origin:
//   z   = d . a                 (a: the unit axis)
//   rho = |d - z a|,  e_r = (d - z a) / rho,  e_theta = a x e_r
//   u      = u_r e_r + u_theta e_theta + u_z a
//   grad p = dp_dr e_r + dp_dz a
// so a positive u_theta swirls counterclockwise about +a (right-handed). On the
// axis (rho = 0) e_r is undefined and only the axial components remain
// (RzGrid::interpolate already takes the radial ones to 0 there).
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "gas_common/rz_grid.hpp"
#include "granula/plugin.hpp"
#include "granula/vec3.hpp"

namespace granula::gas {

struct AxisFrame {
  Vec3 origin;
  Vec3 axis{0.0, 0.0, 1.0};  // unit

  // Normalizes `axis`; throws std::invalid_argument for a zero or non-finite one.
  static AxisFrame make(const Vec3& origin, const Vec3& axis) {
    const double n = norm(axis);
    if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("the axis must be a non-zero, finite vector");
    return {origin, axis / n};
  }
};

// Velocity and pressure gradient of `grid` on `frame` at x; false if x lies
// outside the grid and was clamped to its edge.
inline bool sample_axisymmetric(const RzGrid& grid, const AxisFrame& frame, const Vec3& x, Vec3* velocity,
                                Vec3* pressure_gradient) {
  const Vec3 d = x - frame.origin;
  const double z = dot(d, frame.axis);
  const Vec3 radial = d - z * frame.axis;
  const double rho = norm(radial);
  RzValues v;
  const bool inside = grid.interpolate(rho, z, &v);
  if (rho > 0.0) {
    const Vec3 e_r = (1.0 / rho) * radial;
    const Vec3 e_theta = cross(frame.axis, e_r);
    *velocity = v.u_r * e_r + v.u_theta * e_theta + v.u_z * frame.axis;
    *pressure_gradient = v.dp_dr * e_r + v.dp_dz * frame.axis;
  } else {
    *velocity = v.u_z * frame.axis;
    *pressure_gradient = v.dp_dz * frame.axis;
  }
  return inside;
}

// What a gas-field plugin serving an RzGrid needs: Plugin::sample_gas in one
// call, with constant gas properties, counting the samples that fell outside
// the grid. sample() is const and thread-safe: several plugins (or threads of
// one) may call it at once; each call adds its count to the atomic counter
// once.
class RzGasField {
 public:
  RzGasField(RzGrid grid, const AxisFrame& frame, double density, double viscosity)
      : grid_(std::move(grid)), frame_(frame), density_(density), viscosity_(viscosity) {}

  void sample(const Vec3* x, std::size_t n, GasSample* out) const {
    std::uint64_t outside = 0;
    for (std::size_t k = 0; k < n; ++k) {
      GasSample& s = out[k];
      if (!sample_axisymmetric(grid_, frame_, x[k], &s.velocity, &s.pressure_gradient)) ++outside;
      s.density = density_;
      s.viscosity = viscosity_;
    }
    if (outside > 0) clamped_.fetch_add(outside, std::memory_order_relaxed);
  }

  // Samples outside the grid since construction.
  std::uint64_t clamped() const { return clamped_.load(std::memory_order_relaxed); }
  // A restart continues the count (the gas plugins' restore_state).
  void set_clamped(std::uint64_t n) { clamped_.store(n, std::memory_order_relaxed); }
  const RzGrid& grid() const { return grid_; }
  const AxisFrame& frame() const { return frame_; }
  double density() const { return density_; }
  double viscosity() const { return viscosity_; }

 private:
  RzGrid grid_;
  AxisFrame frame_;
  double density_, viscosity_;
  mutable std::atomic<std::uint64_t> clamped_{0};
};

}  // namespace granula::gas
