// SPDX-License-Identifier: MIT
// Normal impacts through the real loop: elastic Hertz theory (contact time,
// maximum overlap and force) and the coefficient of restitution over e and
// impact speed, particle-particle and particle-wall.
#include <gtest/gtest.h>

#include <cmath>

#include "support/scene.hpp"

namespace {

using granula::Vec3;
using nlohmann::json;

constexpr double kRadius = 2.1e-3, kDensity = 2922.0, kYoung = 1.68e9, kPoisson = 0.25;
const double kMass = kDensity * 4.0 / 3.0 * M_PI * kRadius * kRadius * kRadius;
// Same material on both sides (the wall too): 1/E* = 2 (1 - nu^2) / E.
const double kEStar = kYoung / (2.0 * (1.0 - kPoisson * kPoisson));

struct Hertz {
  double m_eff, r_eff;
  // Johnson (1985), Contact Mechanics, Sec. 11.4: elastic impact of spheres.
  double contact_time(double v) const { return 2.8683 * std::pow(m_eff * m_eff / (r_eff * kEStar * kEStar * v), 0.2); }
  double max_overlap(double v) const { return std::pow(15.0 * m_eff * v * v / (16.0 * kEStar * std::sqrt(r_eff)), 0.4); }
  double max_force(double v) const { return 4.0 / 3.0 * kEStar * std::sqrt(r_eff) * std::pow(max_overlap(v), 1.5); }
};
const Hertz kPair{kMass / 2.0, kRadius / 2.0};
const Hertz kWall{kMass, kRadius};

struct Outcome {
  double restitution = 0.0;
  granula::kernel::EndedContact contact;
};

json contact_law(double e, const std::string& damping = "tsuji") {
  return {{"plugin", "contact.hertz_mindlin"},
          {"params", {{"restitution", e}, {"friction", 0.5}, {"rolling_model", "none"}, {"damping", damping}}}};
}

// Two spheres approaching head-on along x at relative speed v (wall = false),
// or one sphere falling onto the plane z = 0 at speed v (wall = true).
Outcome impact(double e, double v, bool wall, const std::string& damping = "tsuji", double dt = 0.0) {
  const Hertz& h = wall ? kWall : kPair;
  if (dt <= 0.0) dt = h.contact_time(v) / 400.0;  // 400 steps per contact: time error < 0.3 %
  const double gap = 1e-6;
  const auto dir = granula::test::scratch_dir("impact");
  std::vector<granula::test::Particle> ps;
  if (wall) {
    ps.push_back({{0, 0, kRadius + gap}, {0, 0, -v}, {}, kRadius});
  } else {
    ps.push_back({{-kRadius - gap / 2, 0, 0}, {v / 2, 0, 0}, {}, kRadius});
    ps.push_back({{kRadius + gap / 2, 0, 0}, {-v / 2, 0, 0}, {}, kRadius});
  }
  granula::test::write_particles_csv(dir / "p.csv", ps);
  const std::uint64_t steps = static_cast<std::uint64_t>((gap / v + 3.0 * h.contact_time(v)) / dt);
  json doc = granula::test::pellet_scene(dt, steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  if (wall)
    doc["walls"] = json::array({{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}},
                                 {"material", "pellet"}}});
  doc["pipeline"] = json::array({contact_law(e, damping)});
  auto sim = granula::test::build(doc, dir);
  Outcome out;
  std::vector<granula::kernel::EndedContact> ended;
  while (sim->step_index() < steps && ended.empty()) {
    sim->step();
    ended = sim->take_ended_contacts();
  }
  EXPECT_EQ(ended.size(), 1u) << "one contact expected to start and end";
  if (!ended.empty()) out.contact = ended.front();
  const auto& vel = sim->store().velocity;
  out.restitution = wall ? vel[0].z / v : (vel[1].x - vel[0].x) / v;
  return out;
}

}  // namespace

TEST(HertzImpact, ElasticPairMatchesHertzTheory) {
  for (double v : {0.01, 0.5, 10.0}) {
    const Outcome o = impact(1.0, v, false);
    // 1 %: the bound; the discretization error at 400 steps per contact
    // is about 0.25 % on the duration (quantized to dt) and less on the maxima.
    EXPECT_NEAR(o.contact.t_end - o.contact.t_start, kPair.contact_time(v), 0.01 * kPair.contact_time(v)) << v;
    EXPECT_NEAR(o.contact.max_overlap, kPair.max_overlap(v), 0.01 * kPair.max_overlap(v)) << v;
    EXPECT_NEAR(o.contact.max_normal_force, kPair.max_force(v), 0.01 * kPair.max_force(v)) << v;
    EXPECT_NEAR(o.restitution, 1.0, 1e-3) << v;
  }
}

TEST(HertzImpact, ElasticWallMatchesHertzTheory) {
  for (double v : {0.01, 0.5, 10.0}) {
    const Outcome o = impact(1.0, v, true);
    EXPECT_NEAR(o.contact.t_end - o.contact.t_start, kWall.contact_time(v), 0.01 * kWall.contact_time(v)) << v;
    EXPECT_NEAR(o.contact.max_overlap, kWall.max_overlap(v), 0.01 * kWall.max_overlap(v)) << v;
    EXPECT_NEAR(o.contact.max_normal_force, kWall.max_force(v), 0.01 * kWall.max_force(v)) << v;
    EXPECT_TRUE(o.contact.wall);
  }
}

TEST(HertzImpact, RestitutionIsTheInputAtEverySpeed) {
  // The default damping relation makes e exact for a Hertz contact whatever the
  // speed; 1 % is the bound (measured deviations are ~0.1 %, from the
  // finite step).
  for (bool wall : {false, true})
    for (double e : {0.1, 0.3, 0.5, 0.73, 0.95})
      for (double v : {0.01, 0.1, 1.0, 10.0}) {
        const Outcome o = impact(e, v, wall);
        EXPECT_NEAR(o.restitution, e, 0.01 * e) << "e = " << e << ", v = " << v << (wall ? ", wall" : ", pair");
      }
}

TEST(HertzImpact, PeerVariantReproducesLiggghtsRestitution) {
  // LIGGGHTS 3.8.0 measured e = 0.7306 (pair) and 0.7310 (wall) for input 0.73 at
  // 0.5 m/s and dt = 2e-6 s with its damping relation (shared/bench/README.md);
  // run at the peer's dt, the variant must land on the peer's values, not on
  // the input: within 0.05 % (the peer printed four digits).
  EXPECT_NEAR(impact(0.73, 0.5, false, "liggghts", 2e-6).restitution, 0.7306, 0.0005 * 0.73);
  EXPECT_NEAR(impact(0.73, 0.5, true, "liggghts", 2e-6).restitution, 0.7310, 0.0005 * 0.73);
}
