// SPDX-License-Identifier: MIT
// The stability map of the three schemes, through the built plugin: one sphere
// bridged to a wall below the minimum gap (so c_n = 6 pi eta r^2/h_min and c_t
// are constant), approaching and sliding, its velocity and spin updated by the
// kernel's rule v += F dt/m, w += T dt/I. The geometry is frozen so that each
// mode is exactly the 1-DOF damper m du/dt = -c u of liquid_common's analysis.
// Swept: viscosity over four decades, and dt at fixed fractions of the explicit
// limit 2 m/c_n of each viscosity, bracketing it by 2 % on either side.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "liquid_bridges/bridge_state.hpp"
#include "viscous_fake_host.hpp"

namespace gt = granula::contact::testing;
namespace gvt = granula::viscous::testing;
using granula::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 2.1e-3, kRho = 2922.0, kFraction = 0.01;
const double kMass = kRho * 4.0 / 3.0 * kPi * kR * kR * kR, kInertia = 0.4 * kMass * kR * kR;
constexpr int kSteps = 300;

struct Trajectory {
  std::vector<double> u_n, u_t;  // normal (approach > 0) and sliding speed, per step, before the step
  bool blown_up = false;         // non-finite, or a speed above the initial one
};

Trajectory run(granula::Plugin& plugin, const gt::FakeDeclarations& d, double dt) {
  const double gap = 0.5 * kFraction * kR;  // below h_min: constant coefficients
  const double c = kR + 0.5 * gap;
  const Vec3 n{0, 0, -1};  // the wall is below
  Vec3 v{0.05, 0.0, -0.1}, w;
  double radius = kR, mass = kMass, inertia = kInertia;
  std::int32_t material = 0;
  granula::ParticleView p;
  p.size = 1;
  p.radius = &radius;
  p.mass = &mass;
  p.inertia = &inertia;
  p.material = &material;
  granula::StepContext ctx;
  ctx.dt = dt;
  ctx.particles = p;
  gt::FakeHistory histories(d, 1);
  histories.field(1)[granula::liquid::BridgeLayout::kVolume] = 1e-9;  // the wall bridge (slot 0)
  const std::int32_t particle = 0, element = 0, slot = 0;
  const Vec3 wall_w;
  Vec3 v_rel, force, torque;
  granula::WallBatch b;
  b.size = 1;
  b.particle = &particle;
  b.element = &element;
  b.slot = &slot;
  b.normal = &n;
  b.gap = &gap;
  b.v_rel = &v_rel;
  b.wall_angular_velocity = &wall_w;
  b.force = &force;
  b.torque = &torque;
  b.history = histories.arrays();
  Trajectory out;
  for (int k = 0; k <= kSteps; ++k) {
    v_rel = v + cross(w, c * n);  // the kernel's wall v_rel
    const double u_n = dot(v_rel, n);
    const double u_t = granula::norm(v_rel - u_n * n);
    out.u_n.push_back(u_n);
    out.u_t.push_back(u_t);
    if (!std::isfinite(u_n) || !std::isfinite(u_t) || std::fabs(u_n) > out.u_n[0] || u_t > out.u_t[0]) {
      out.blown_up = true;
      break;
    }
    force = torque = Vec3{};
    ctx.step = static_cast<std::uint64_t>(k);
    plugin.wall_forces(ctx, b);
    v += force * (dt / mass);
    w += torque * (dt / inertia);
  }
  return out;
}

}  // namespace

TEST(ViscousStabilityMap, ExplicitFailsExactlyBeyondTwoMassOverDampingTheOthersNever) {
  gt::LoadedPlugin loaded = gt::load_plugin(gvt::library_path());
  const double h_min = kFraction * kR;
  // Tangential effective mass of a solid sphere at a wall: (2/7) m at c = r,
  // here with the lever arm c = r + gap/2 the plugin uses.
  const double c = kR + 0.25 * h_min;
  const double m_t = 1.0 / (1.0 / kMass + c * c / kInertia);
  int cells = 0, explicit_blown = 0;
  for (const double eta : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    const double c_n = 6.0 * kPi * eta * kR * kR / h_min;               // Eq. 17 at h_min
    const double c_t = 2.0 * kPi * eta * kR * std::log(1.0 + kR / (2.0 * h_min));  // Eq. 18
    const double limit = 2.0 * kMass / c_n;
    for (const double ratio : {0.1, 0.5, 0.9, 0.98, 1.02, 1.1, 2.0, 10.0}) {
      const double dt = ratio * limit;
      const double x_n = c_n * dt / kMass, x_t = c_t * dt / m_t;
      ASSERT_LT(x_t, 2.0);  // the sliding mode stays inside its own explicit limit here
      for (const std::string scheme : {"explicit", "exponential", "implicit"}) {
        const std::string where = scheme + ", eta " + std::to_string(eta) + ", dt/limit " + std::to_string(ratio);
        const std::string params = R"({"viscosity": )" + std::to_string(eta) + R"(, "min_gap_fraction": 0.01, "scheme": ")" +
                                   scheme + R"("})";
        gt::PluginPtr plugin(gt::create_instance(*loaded.descriptor, nlohmann::json::parse(params)),
                              gt::PluginDeleter{loaded.descriptor});
        gt::FakeDeclarations d;
        plugin->declare(d);
        const Trajectory r = run(*plugin, d, dt);
        ++cells;
        if (scheme == "explicit") {
          // |1 - x| > 1 exactly when x > 2, i.e. dt > 2 m/c_n: at 1.02 the
          // speed grows by 1.04 a step and passes u_0 at once; at 0.98 it
          // decays by 0.96 a step.
          EXPECT_EQ(r.blown_up, ratio > 1.0) << where;
          explicit_blown += r.blown_up;
          continue;
        }
        ASSERT_FALSE(r.blown_up) << where;
        ASSERT_EQ(r.u_n.size(), static_cast<std::size_t>(kSteps + 1)) << where;
        for (int k = 1; k <= kSteps; ++k) {
          const double exact_n = r.u_n[0] * std::exp(-x_n * k), exact_t = r.u_t[0] * std::exp(-x_t * k);
          if (scheme == "exponential") {
            // The exact decay, to round-off accumulated over the steps
            // (a few ulp per step relative to the current value).
            EXPECT_NEAR(r.u_n[k], exact_n, 1e-12 * r.u_n[0]) << where << ", step " << k;
            EXPECT_NEAR(r.u_t[k], exact_t, 1e-12 * r.u_t[0]) << where << ", step " << k;
          } else {
            // Backward Euler: (1 + x)^-k, monotone, never overshooting; first
            // order, so it departs from exp(-x k) by at most x/(2e) of u_0
            // (the maximum over k of (1 + x)^-k - exp(-x k), reached near
            // x k = 1): 0.19 x. Within 5 % of u_0 for dt up to 0.13 of the
            // explicit limit.
            EXPECT_NEAR(r.u_n[k], r.u_n[0] * std::pow(1.0 + x_n, -k), 1e-12 * r.u_n[0]) << where;
            // (round-off of the velocity update: 1e-15 of u_0)
            EXPECT_LE(r.u_n[k], r.u_n[k - 1] + 1e-15 * r.u_n[0]) << where;
            EXPECT_GE(r.u_n[k], -1e-15 * r.u_n[0]) << where;
            EXPECT_NEAR(r.u_n[k], exact_n, 0.19 * x_n * r.u_n[0] + 1e-15) << where << ", step " << k;
            EXPECT_NEAR(r.u_t[k], exact_t, 0.19 * x_t * r.u_t[0] + 1e-15) << where << ", step " << k;
          }
        }
      }
    }
  }
  EXPECT_EQ(cells, 5 * 8 * 3);
  EXPECT_EQ(explicit_blown, 5 * 4);
}
