// SPDX-License-Identifier: MIT
// The droplet phase's pure functions (droplet_physics.hpp): the cone's
// direction distribution and the droplet update.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "source_droplet_nozzle/droplet_physics.hpp"

using granula::Vec3;
namespace dr = granula::droplets;

namespace {

// Kolmogorov-Smirnov distance of samples from the uniform law on [0, 1].
double ks_uniform(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double d = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k)
    d = std::max({d, std::fabs(u[k] - static_cast<double>(k) / n), std::fabs(static_cast<double>(k + 1) / n - u[k])});
  return d;
}

}  // namespace

TEST(DropletPhysics, DirectionsAreUniformOverTheConesSolidAngle) {
  // The docs' law: cos(theta) uniform in [cos(alpha), 1] and phi uniform in
  // [0, 2 pi), alpha half the full angle (the paper's 60 degrees). Tested on
  // 200,000 droplets of the plugin's own generator: both reduced variables
  // must pass a Kolmogorov-Smirnov test at the 0.1 % level (D < 1.95 / sqrt(N));
  // a law uniform in theta instead of cos(theta) gives D above 0.2, 50x that bound.
  const Vec3 axis{0.0, 1.0, 0.0};
  const dr::ConeFrame c = dr::make_cone(axis, 60.0);
  const double cos_a = std::cos(std::numbers::pi / 6.0);
  const std::size_t n = 200000;
  std::vector<double> u_theta, u_phi;
  Vec3 mean{0, 0, 0};
  for (std::size_t j = 0; j < n; ++j) {
    const Vec3 d = dr::cone_direction(c, 12345, j);
    ASSERT_NEAR(granula::norm(d), 1.0, 1e-14);
    const double cos_t = granula::dot(d, axis);
    ASSERT_GE(cos_t, cos_a - 1e-14) << "droplet " << j << " leaves outside the cone";
    u_theta.push_back((1.0 - cos_t) / (1.0 - cos_a));
    const double phi = std::atan2(granula::dot(d, c.e2), granula::dot(d, c.e1));
    u_phi.push_back((phi < 0 ? phi + 2.0 * std::numbers::pi : phi) / (2.0 * std::numbers::pi));
    mean += d;
  }
  const double bound = 1.95 / std::sqrt(static_cast<double>(n));
  EXPECT_LT(ks_uniform(u_theta), bound);
  EXPECT_LT(ks_uniform(u_phi), bound);
  // The mean direction of that law is the axis times (1 + cos(alpha)) / 2; its
  // sampling error is ~ 1e-4 at this N, so 1e-3 is 10 standard errors.
  mean = mean / static_cast<double>(n);
  EXPECT_NEAR(mean.y, 0.5 * (1.0 + cos_a), 1e-3);
  EXPECT_NEAR(mean.x, 0.0, 1e-3);
  EXPECT_NEAR(mean.z, 0.0, 1e-3);
}

TEST(DropletPhysics, ADirectionDependsOnlyOnSeedAndNumber) {
  const dr::ConeFrame c = dr::make_cone({0.3, -1.0, 0.2}, 45.0);
  const Vec3 a = dr::cone_direction(c, 7, 1000), b = dr::cone_direction(c, 7, 1000);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  const Vec3 other = dr::cone_direction(c, 8, 1000);
  EXPECT_NE(a.x, other.x);
  // A zero angle is a jet along the axis.
  const dr::ConeFrame jet = dr::make_cone({0, 0, 2}, 0.0);
  const Vec3 d = dr::cone_direction(jet, 1, 5);
  EXPECT_DOUBLE_EQ(d.z, 1.0);
}

TEST(DropletPhysics, WithoutDragTheUpdateIsTheExactParabola) {
  // x(t) = x0 + v0 t + g t^2 / 2 to round-off (1e-13 m over 1000 steps).
  const Vec3 g{0, 0, -9.81}, v0{35.0, 0.0, 1.0};
  dr::DropletState s{{0, 0, 0}, v0};
  const double dt = 2e-6;
  for (int k = 0; k < 1000; ++k) s = dr::advance(s, g, {0, 0, 0}, 0.0, dt);
  const double t = 1000 * dt;
  EXPECT_NEAR(s.x.x, v0.x * t, 1e-13);
  EXPECT_NEAR(s.x.z, v0.z * t + 0.5 * g.z * t * t, 1e-13);
  EXPECT_NEAR(s.v.z, v0.z + g.z * t, 1e-12);
}

TEST(DropletPhysics, ConstantDragRelaxesToTheGasVelocityExponentially) {
  // dv/dt = beta (u - v): v(t) = u + (v0 - u) exp(-beta t). The implicit step
  // has a relative error of beta dt / 2 per unit of beta t; with beta dt = 1e-3
  // after beta t = 2 the error in v - u is below 1e-3 of (v0 - u).
  const Vec3 u{0, 0, 27.0}, v0{35.0, 0.0, 0.0};
  const double beta = 500.0, dt = 2e-6;
  dr::DropletState s{{0, 0, 0}, v0};
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) s = dr::advance(s, {0, 0, 0}, u, beta, dt);
  const double decay = std::exp(-beta * steps * dt);
  EXPECT_NEAR(s.v.x, v0.x * decay, 1e-3 * v0.x);
  EXPECT_NEAR(s.v.z, u.z * (1.0 - decay), 1e-3 * u.z);
  // Stable for any step: beta dt = 1000 lands on the gas velocity.
  const dr::DropletState big = dr::advance({{0, 0, 0}, v0}, {0, 0, 0}, u, 1e9, 1e-6);
  EXPECT_NEAR(big.v.z, u.z, 1e-3 * u.z);
  EXPECT_NEAR(big.v.x, 0.0, 1e-3 * v0.x);
}
