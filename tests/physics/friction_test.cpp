// SPDX-License-Identifier: MIT
// Tangential physics through the real loop: oblique impacts in gross sliding
// against impulse theory, a sliding sphere reaching rolling, and a rotating disc
// dragging a resting particle.
#include <gtest/gtest.h>

#include <cmath>

#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

constexpr double kRadius = 2.1e-3, kDensity = 2922.0, kYoung = 1.68e9, kPoisson = 0.25, kG = 9.81;
const double kMass = kDensity * 4.0 / 3.0 * M_PI * kRadius * kRadius * kRadius;
const double kEStar = kYoung / (2.0 * (1.0 - kPoisson * kPoisson));

json contact_law(double e, double mu) {
  return {{"plugin", "contact.hertz_mindlin"},
          {"params", {{"restitution", e}, {"friction", mu}, {"rolling_model", "none"}}}};
}

json floor_wall(const std::string& type = "plane", double rpm = 0.0) {
  json w = {{"name", "floor"}, {"type", type}, {"material", "pellet"}};
  if (type == "plane") {
    w["point"] = {0, 0, 0};
    w["normal"] = {0, 0, 1};
  } else {
    w["center"] = {0, 0, 0};
    w["normal"] = {0, 0, 1};
    w["radius"] = 0.06;
  }
  if (rpm != 0.0) w["motion"] = {{"rotation", {{"axis_point", {0, 0, 0}}, {"axis", {0, 0, 1}}, {"rpm", rpm}}}};
  return w;
}

// Static Hertz overlap of a sphere resting on a plane under gravity.
double resting_overlap() {
  const double k = 4.0 / 3.0 * kEStar * std::sqrt(kRadius);
  return std::pow(kMass * kG / k, 2.0 / 3.0);
}

}  // namespace

TEST(Friction, ObliqueImpactInGrossSlidingFollowsImpulseTheory) {
  // A sphere hits the plane with normal speed vn and tangential speed vt. When
  // it slides throughout (vt / vn > 7/2 mu (1 + e)), impulse theory gives
  //   vt' = vt - mu (1 + e) vn,   w' = (5/2) mu (1 + e) vn / r
  // (Maw, Barber & Fawcett 1976; Thornton et al. 2013 Powder Technol. 233, 30).
  const double e = 0.73, mu = 0.3;
  for (double ratio : {3.0, 6.0}) {
    const double vn = 1.0, vt = ratio * 7.0 / 2.0 * mu * (1.0 + e) * vn;
    const auto dir = granula::test::scratch_dir("oblique");
    granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius + 1e-7}, {vt, 0, -vn}, {}, kRadius}});
    json doc = granula::test::pellet_scene(2.5e-7, 1200);  // contact ~ 50 us: ~200 steps
    doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
    doc["walls"] = json::array({floor_wall()});
    doc["pipeline"] = json::array({contact_law(e, mu)});
    auto sim = granula::test::build(doc, dir);
    while (sim->step_index() < 1200) sim->step();
    const Vec3 v = sim->store().velocity[0], w = sim->store().angular_velocity[0];
    const double vt_expected = vt - mu * (1.0 + e) * vn;
    const double w_expected = 2.5 * mu * (1.0 + e) * vn / kRadius;
    // 2 %: the bound; the brief stick at the start of the contact (the
    // tangential spring loading up) costs well under 1 % of the impulse here.
    EXPECT_NEAR(v.x, vt_expected, 0.02 * (vt - vt_expected)) << ratio;
    EXPECT_NEAR(w.y, w_expected, 0.02 * w_expected) << ratio;
    EXPECT_NEAR(v.z, e * vn, 0.01 * e * vn) << ratio;
  }
}

TEST(Friction, SlidingSphereReachesRollingAtFiveSevenths) {
  // Launched sliding with v0 and no spin on a plane: friction mu m g decelerates
  // it and spins it up until v = w r, at t* = 2 v0 / (7 mu g) with v* = 5/7 v0.
  const double mu = 0.3, v0 = 0.3, dt = 2e-6;
  const double t_star = 2.0 * v0 / (7.0 * mu * kG);
  const auto dir = granula::test::scratch_dir("rolling");
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius - resting_overlap()}, {v0, 0, 0}, {}, kRadius}});
  const auto steps = static_cast<std::uint64_t>(1.5 * t_star / dt);
  json doc = granula::test::pellet_scene(dt, steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array({floor_wall()});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -kG}}}}}, contact_law(0.5, mu)});
  auto sim = granula::test::build(doc, dir);
  double t_roll = -1.0;
  while (sim->step_index() < steps) {
    sim->step();
    const double slip = sim->store().velocity[0].x - sim->store().angular_velocity[0].y * kRadius;
    if (t_roll < 0.0 && slip <= 0.0) t_roll = sim->time();
  }
  // 2 %: the bound; the contact radius r - delta/2 and the spring's
  // micro-slip shift the roll-over by ~0.1 %.
  EXPECT_NEAR(t_roll, t_star, 0.02 * t_star);
  EXPECT_NEAR(sim->store().velocity[0].x, 5.0 / 7.0 * v0, 0.02 * 5.0 / 7.0 * v0);
}

TEST(Friction, RotatingDiscDragsARestingParticle) {
  // A particle at rest on a disc turning at 60 rpm about +z: wall motion must
  // reach the contact, so friction accelerates the particle in the sense of
  // rotation (w z x r = +y at (r0, 0)) toward the surface speed w r0.
  const double mu = 0.456, r0 = 0.03, rpm = 60.0, dt = 2e-6;
  const double surface_speed = rpm * 2.0 * M_PI / 60.0 * r0;
  const auto dir = granula::test::scratch_dir("disc_drag");
  granula::test::write_particles_csv(dir / "p.csv", {{{r0, 0, kRadius - resting_overlap()}, {}, {}, kRadius}});
  json doc = granula::test::pellet_scene(dt, 25000);  // 0.05 s
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array({floor_wall("disc", rpm)});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -kG}}}}}, contact_law(0.5, mu)});
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 2500) sim->step();
  // While it slides the particle accelerates at mu g along the slip (+y at the
  // start); the slip closes at 7/2 mu g, so sliding lasts u / (7/2 mu g) ~ 12 ms.
  // At 5 ms it still slides: v_y = mu g t within 5 % (the spring loads first).
  const double t1 = sim->time();
  EXPECT_NEAR(sim->store().velocity[0].y, mu * kG * t1, 0.05 * mu * kG * t1);
  while (sim->step_index() < 25000) sim->step();
  const Vec3 v = sim->store().velocity[0];
  EXPECT_GT(v.y, 0.0);
  // Sliding ends at v = u / (7/2) = 2/7 u. A sphere then rolling on a turntable
  // moves on a circle at constant speed (2/7 of the table's angular speed times
  // the circle's radius; e.g. Weltner 1979, Am. J. Phys. 47, 984), so |v| stays
  // 2/7 of the surface speed at r0: within 5 % (it moved ~0.3 mm while sliding).
  EXPECT_NEAR(std::hypot(v.x, v.y), 2.0 / 7.0 * surface_speed, 0.05 * 2.0 / 7.0 * surface_speed);
}
