// SPDX-License-Identifier: MIT
// The stability guard through the real loop and plugins: a binary Hertz impact
// past the stable step trips it, naming the step, the pair, the contact law and
// a smaller step that then gives the right restitution; resolved runs never
// trip it; the energy check's auto rule; a NaN force; particles lost at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/stability_guard.hpp"
#include "support/scene.hpp"

namespace {

using granula::Vec3;
using granula::kernel::StabilityError;
using granula::kernel::StabilityFailure;
using nlohmann::json;

constexpr double kRadius = 2.1e-3, kDensity = 2922.0, kYoung = 1.68e9, kPoisson = 0.25;
const double kMass = kDensity * 4.0 / 3.0 * M_PI * kRadius * kRadius * kRadius;
const double kEStar = kYoung / (2.0 * (1.0 - kPoisson * kPoisson));
// Johnson (1985), Sec. 11.4: elastic contact time of two equal spheres at v.
double contact_time(double v) {
  const double m_eff = kMass / 2.0, r_eff = kRadius / 2.0;
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * kEStar * kEStar * v), 0.2);
}

json contact_law(double e) {
  return {{"plugin", "contact.hertz_mindlin"},
          {"params", {{"restitution", e}, {"friction", 0.5}, {"rolling_model", "none"}}}};
}

// Two pellets approaching head-on along x at relative speed v, 1 um apart.
json impact_scene(const std::filesystem::path& dir, double e, double v, double dt) {
  const double gap = 1e-6;
  granula::test::write_particles_csv(dir / "p.csv", {{{-kRadius - gap / 2, 0, 0}, {v / 2, 0, 0}, {}, kRadius},
                                                     {{kRadius + gap / 2, 0, 0}, {-v / 2, 0, 0}, {}, kRadius}});
  const auto steps = static_cast<std::uint64_t>(std::ceil((gap / v + 3.0 * contact_time(v)) / dt));
  json doc = granula::test::pellet_scene(dt, steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({contact_law(e)});
  return doc;
}

std::size_t index_of(const granula::kernel::Simulation& sim, std::uint64_t id) {
  auto& ids = const_cast<granula::kernel::Simulation&>(sim).store().id;
  return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

// Runs to the end; the guard's error, if it trips, is returned.
std::optional<StabilityError> run(granula::kernel::Simulation& sim) {
  try {
    while (sim.step_index() < sim.settings().steps) sim.step();
  } catch (const StabilityError& e) {
    return e;
  }
  return std::nullopt;
}

// The ids of impact_scene's left and right pellet (csv order: ids 1, 2).
constexpr std::uint64_t kLeft = 1, kRight = 2;

// Restitution of a run of impact_scene: relative speed after over before.
double restitution(granula::kernel::Simulation& sim, double v) {
  const auto& vel = sim.store().velocity;
  return (vel[index_of(sim, kRight)].x - vel[index_of(sim, kLeft)].x) / v;
}

}  // namespace

TEST(StabilityGuard, RoundsSuggestionsDownToTwoDigits) {
  EXPECT_DOUBLE_EQ(granula::kernel::round_down_2_digits(1.57e-6), 1.5e-6);
  EXPECT_DOUBLE_EQ(granula::kernel::round_down_2_digits(1.5e-6), 1.5e-6);
  EXPECT_DOUBLE_EQ(granula::kernel::round_down_2_digits(9.99e-7), 9.9e-7);
  EXPECT_DOUBLE_EQ(granula::kernel::round_down_2_digits(4.4999e-6), 4.4e-6);
  EXPECT_DOUBLE_EQ(granula::kernel::round_down_2_digits(123.0), 120.0);
  for (double x : {3.3e-7, 1e-5, 2.345678e-6, 7.07e-8}) EXPECT_LE(granula::kernel::round_down_2_digits(x), x) << x;
}

TEST(StabilityGuard, ImpactPastTheStableStepTripsAndItsSuggestionRecovers) {
  const auto dir = granula::test::scratch_dir("impact");
  const double v = 5.0, e = 0.73;
  // dt = 2e-5 s: twice the contact law's own limit (Mindlin tangential
  // stiffness, 9.9e-6 s) and 4.4 times the kernel's (0.3 Rayleigh, 4.5e-6 s);
  // the contact (43 us at 5 m/s) gets two steps and throws the pair apart
  // with 4 times its energy.
  const double dt = 2e-5;
  auto sim = granula::test::build(impact_scene(dir, e, v, dt), dir);
  ASSERT_TRUE(sim->stability_guard().energy_active) << sim->stability_guard().energy_off_reason;
  const auto error = run(*sim);
  ASSERT_TRUE(error.has_value()) << "the guard must stop a run past the stable step";
  const StabilityFailure& f = error->failure();
  const std::string message = error->what();
  EXPECT_TRUE(f.check == "overlap" || f.check == "energy_growth") << message;
  std::vector<std::uint64_t> ids = f.particles;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{kLeft, kRight})) << message;
  EXPECT_EQ(f.plugin, "contact.hertz_mindlin") << message;
  EXPECT_GT(f.step, 0u);
  EXPECT_DOUBLE_EQ(f.dt, dt);
  EXPECT_GT(f.suggested_dt, 0.0);
  EXPECT_LT(f.suggested_dt, dt);
  for (const std::string& part :
       {"step " + std::to_string(f.step), std::string("contact.hertz_mindlin"), std::string("suggested dt")})
    EXPECT_NE(message.find(part), std::string::npos) << part << " in: " << message;
  const bool names_pair =
      message.find("particles 1 and 2") != std::string::npos ||
      (message.find("particle 1 ") != std::string::npos && message.find("particle 2 ") != std::string::npos);
  EXPECT_TRUE(names_pair) << message;

  // The suggestion (a twentieth of the Hertz contact time at the expected
  // 5 m/s: 2.1e-6 s) resolves the contact with 20 steps. The Tsuji damping
  // reads the half-step velocity, so its error on e is first order in dt
  // (the plugin's README: within 1e-3 at 5000 steps per contact); at 20 steps
  // it is 0.3 % (1.3 % at 10). 1 % is the bound the physics tests hold
  // the plugin to (impact_test, the requirement); a blown-up run is
  // off by far more (here its energy grew fourfold).
  const auto dir2 = granula::test::scratch_dir("impact_rerun");
  auto rerun = granula::test::build(impact_scene(dir2, e, v, f.suggested_dt), dir2);
  const auto again = run(*rerun);
  ASSERT_FALSE(again.has_value()) << again->what();
  EXPECT_NEAR(restitution(*rerun, v), e, 0.01 * e);
  EXPECT_LT(f.suggested_dt, contact_time(v) / 19.0);
}

TEST(StabilityGuard, ResolvedImpactsNeverTrip) {
  // 400 steps per contact (impact_test's step); elastic and nearly elastic
  // pairs too, where any energy growth would be closest to the tolerance.
  for (double e : {0.3, 0.73, 0.99, 1.0})
    for (double v : {0.1, 5.0}) {
      const auto dir = granula::test::scratch_dir("resolved");
      auto sim = granula::test::build(impact_scene(dir, e, v, contact_time(v) / 400.0), dir);
      ASSERT_TRUE(sim->stability_guard().energy_active);
      const auto error = run(*sim);
      EXPECT_FALSE(error.has_value()) << "e = " << e << ", v = " << v << ": " << error->what();
      EXPECT_NEAR(restitution(*sim, v), e, 0.01 * e);
    }
}

TEST(StabilityGuard, TurnedOffItLetsTheBlowUpRun) {
  const auto dir = granula::test::scratch_dir("off");
  json doc = impact_scene(dir, 0.73, 5.0, 1e-5);
  doc["run"] = {{"stability_guard", {{"enabled", false}}}};
  auto sim = granula::test::build(doc, dir);
  EXPECT_FALSE(run(*sim).has_value());
}

TEST(StabilityGuard, EnergyCheckIsOffInAutoModeUnderGravity) {
  const auto dir = granula::test::scratch_dir("gravity");
  // A pellet falls 5 mm onto a plane and bounces: it gains kinetic energy
  // legitimately.
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, kRadius + 5e-3}, {}, {}, kRadius}});
  json doc = granula::test::pellet_scene(2e-6, 25000);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "pellet"}}});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}}, contact_law(0.73)});
  auto sim = granula::test::build(doc, dir);
  EXPECT_FALSE(sim->stability_guard().energy_active);
  EXPECT_NE(sim->stability_guard().energy_off_reason.find("body.gravity"), std::string::npos)
      << sim->stability_guard().energy_off_reason;
  const auto error = run(*sim);
  EXPECT_FALSE(error.has_value()) << error->what();
  EXPECT_GT(granula::test::observable(*sim, "kinetic_energy"), 0.0);

  // Forced on, the same scene trips at once, and gravity is named.
  const auto dir2 = granula::test::scratch_dir("gravity_on");
  granula::test::write_particles_csv(dir2 / "p.csv", {{{0, 0, kRadius + 5e-3}, {}, {}, kRadius}});
  doc["run"] = {{"stability_guard", {{"energy_check", "on"}}}};
  auto forced = granula::test::build(doc, dir2);
  ASSERT_TRUE(forced->stability_guard().energy_active);
  const auto tripped = run(*forced);
  ASSERT_TRUE(tripped.has_value());
  EXPECT_EQ(tripped->failure().check, "energy_growth");
  EXPECT_EQ(tripped->failure().step, 1u);
  EXPECT_EQ(tripped->failure().plugin, "body.gravity") << tripped->what();
}

TEST(StabilityGuard, EnergyCheckAutoRuleNamesEachInput) {
  const auto dir = granula::test::scratch_dir("auto_rule");
  json doc = impact_scene(dir, 0.73, 1.0, 1e-7);
  // A rotating wall puts energy in.
  doc["walls"] =
      json::array({{{"name", "rotor"},
                    {"type", "disc"},
                    {"center", {0, 0, -0.05}},
                    {"normal", {0, 0, 1}},
                    {"radius", 0.05},
                    {"material", "pellet"},
                    {"motion", {{"rotation", {{"axis_point", {0, 0, 0}}, {"axis", {0, 0, 1}}, {"rpm", 60}}}}}}});
  auto sim = granula::test::build(doc, dir);
  EXPECT_FALSE(sim->stability_guard().energy_active);
  EXPECT_NE(sim->stability_guard().energy_off_reason.find("wall rotor moves"), std::string::npos);
}

TEST(StabilityGuard, NanForceTripsAndNamesThePlugin) {
  const auto dir = granula::test::scratch_dir("nan");
  const double v = 1.0;
  json doc = impact_scene(dir, 0.73, v, contact_time(v) / 100.0);
  doc["pipeline"].push_back({{"plugin", "test.bad_force"}, {"name", "bad"}, {"params", {{"from_step", 2}}}});
  granula::kernel::PluginRegistry registry({GRANULA_TEST_PLUGIN_DIR, TEST_BAD_FORCE_DIR});
  const auto config = granula::kernel::load_config_json(doc, "<test>", dir, {}, registry);
  granula::kernel::SceneOptions options;
  options.threads = 1;
  options.progress = false;
  auto sim = granula::kernel::build_scene(config, registry, options);
  // test.bad_force declares nothing: not passive, so no energy check.
  EXPECT_FALSE(sim->stability_guard().energy_active);
  const auto error = run(*sim);
  ASSERT_TRUE(error.has_value());
  const StabilityFailure& f = error->failure();
  EXPECT_EQ(f.check, "non_finite") << error->what();
  EXPECT_EQ(f.plugin, "bad") << error->what();
  EXPECT_EQ(f.plugin_id, "test.bad_force");
  ASSERT_EQ(f.particles.size(), 1u);
  const std::string message = error->what();
  EXPECT_NE(message.find("test.bad_force"), std::string::npos) << message;
  EXPECT_NE(message.find("velocity, force"), std::string::npos) << message;

  // Checked one step in four, it trips at the next checked step.
  const auto dir2 = granula::test::scratch_dir("nan_every_4");
  doc["run"] = {{"stability_guard", {{"check_every", 4}}}};
  impact_scene(dir2, 0.73, v, contact_time(v) / 100.0);
  auto sparse = granula::kernel::build_scene(granula::kernel::load_config_json(doc, "<test>", dir2, {}, registry),
                                             registry, options);
  const auto late = run(*sparse);
  ASSERT_TRUE(late.has_value());
  EXPECT_EQ(late->failure().check, "non_finite");
  EXPECT_EQ(late->failure().step % 4, 0u);
  EXPECT_GE(late->failure().step, f.step);
  EXPECT_LT(late->failure().step, f.step + 4);
}

TEST(StabilityGuard, ParticlesLostAtOnceTrip) {
  const auto dir = granula::test::scratch_dir("lost");
  // Ten pellets 1 cm apart leave the domain's +x face together at 1 m/s.
  std::vector<granula::test::Particle> ps;
  for (int k = 0; k < 10; ++k) ps.push_back({{0.097, -0.05 + 0.01 * k, 0}, {1.0, 0, 0}, {}, kRadius});
  granula::test::write_particles_csv(dir / "p.csv", ps);
  json doc = granula::test::pellet_scene(1e-5, 1000);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({contact_law(0.73)});
  auto sim = granula::test::build(doc, dir);
  const auto error = run(*sim);
  ASSERT_TRUE(error.has_value());
  const StabilityFailure& f = error->failure();
  EXPECT_EQ(f.check, "particles_lost");
  ASSERT_EQ(f.particles.size(), 1u);
  // They cross x = 0.1 after 300 steps; the removal follows within the half
  // skin (0.5 mm, 50 steps) that triggers the next list rebuild.
  EXPECT_GE(f.step, 300u);
  EXPECT_LE(f.step, 360u);
  const std::string message = error->what();
  EXPECT_NE(message.find("10 of 10 particles"), std::string::npos) << message;
  EXPECT_NE(message.find("particle " + std::to_string(f.particles[0]) + " at (0.1"), std::string::npos) << message;
  EXPECT_TRUE(f.plugin.empty()) << "no force acts on a free particle: " << message;
  // The failing state keeps them (nothing was removed).
  EXPECT_EQ(sim->store().size(), 10u);
  EXPECT_EQ(sim->particles_lost(), 0u);

  // One of twenty (5 %) is below the 10 % default.
  const auto dir2 = granula::test::scratch_dir("lost_one");
  ps.clear();
  for (int k = 0; k < 20; ++k)
    ps.push_back({{k == 0 ? 0.097 : 0.0, -0.095 + 0.01 * k, 0}, {k == 0 ? 1.0 : 0.0, 0, 0}, {}, kRadius});
  granula::test::write_particles_csv(dir2 / "p.csv", ps);
  auto one = granula::test::build(doc, dir2);
  const auto none = run(*one);
  EXPECT_FALSE(none.has_value()) << none->what();
  EXPECT_EQ(one->particles_lost(), 1u);
}

TEST(StabilityGuard, ParticleLeavingWithMoreEnergyThanTheSceneHadTrips) {
  // A blown-up force can throw a particle out of the domain within one step,
  // so that the removal takes it before an end-of-step check sees its energy:
  // the removal compares it with the scene's running maximum. Here gravity
  // (energy check forced on, end-of-step checks made rare) accelerates a
  // pellet from 0.1 m/s out through the domain's floor with 100 times the
  // scene's initial kinetic energy.
  const auto dir = granula::test::scratch_dir("leaving_energy");
  granula::test::write_particles_csv(dir / "p.csv", {{{0, 0, -0.095}, {0, 0, -0.1}, {}, kRadius}});
  json doc = granula::test::pellet_scene(1e-5, 5000);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}}, contact_law(0.73)});
  doc["run"] = {{"stability_guard", {{"energy_check", "on"}, {"check_every", 1000000}}}};
  auto sim = granula::test::build(doc, dir);
  const auto error = run(*sim);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->failure().check, "energy_growth");
  EXPECT_NE(std::string(error->what()).find("left the domain"), std::string::npos) << error->what();
  EXPECT_EQ(sim->store().size(), 1u) << "kept in the failing state";
}

TEST(StabilityGuard, TurnedOffItsFloorStillStopsNanAndParticlesLostAtOnce) {
  // enabled = false leaves the floor (issue 11, item 4): a NaN force ...
  const auto dir = granula::test::scratch_dir("floor_nan");
  const double v = 1.0;
  json doc = impact_scene(dir, 0.73, v, contact_time(v) / 100.0);
  doc["pipeline"].push_back({{"plugin", "test.bad_force"}, {"name", "bad"}, {"params", {{"from_step", 2}}}});
  doc["run"] = {{"stability_guard", {{"enabled", false}}}};
  granula::kernel::PluginRegistry registry({GRANULA_TEST_PLUGIN_DIR, TEST_BAD_FORCE_DIR});
  granula::kernel::SceneOptions options;
  options.threads = 1;
  options.progress = false;
  auto sim = granula::kernel::build_scene(granula::kernel::load_config_json(doc, "<test>", dir, {}, registry),
                                          registry, options);
  EXPECT_FALSE(sim->stability_guard().energy_active);
  const auto error = run(*sim);
  ASSERT_TRUE(error.has_value()) << "a NaN state must stop the run with the guard off too";
  EXPECT_EQ(error->failure().check, "non_finite") << error->what();
  ASSERT_EQ(error->failure().particles.size(), 1u);
  const std::string message = error->what();
  EXPECT_NE(message.find("non_finite at step " + std::to_string(error->failure().step)), std::string::npos) << message;
  EXPECT_NE(message.find("particle " + std::to_string(error->failure().particles[0]) + " has a non-finite"),
            std::string::npos)
      << message;

  // ... and ten pellets leaving at once.
  const auto dir2 = granula::test::scratch_dir("floor_lost");
  std::vector<granula::test::Particle> ps;
  for (int k = 0; k < 10; ++k) ps.push_back({{0.097, -0.05 + 0.01 * k, 0}, {1.0, 0, 0}, {}, kRadius});
  granula::test::write_particles_csv(dir2 / "p.csv", ps);
  json lost = granula::test::pellet_scene(1e-5, 1000);
  lost["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  lost["pipeline"] = json::array({contact_law(0.73)});
  lost["run"] = {{"stability_guard", {{"enabled", false}}}};
  auto gone = granula::test::build(lost, dir2);
  const auto lost_error = run(*gone);
  ASSERT_TRUE(lost_error.has_value()) << "losing every particle at once must stop the run with the guard off too";
  EXPECT_EQ(lost_error->failure().check, "particles_lost");
  EXPECT_NE(std::string(lost_error->what()).find("10 of 10 particles"), std::string::npos) << lost_error->what();
}
