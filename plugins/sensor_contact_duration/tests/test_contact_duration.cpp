// SPDX-License-Identifier: MIT
// sensor.contact_duration through the real loop: a dry head-on Hertz impact
// against Johnson's contact time and the one-body Verlet impact of the Hertz
// tests; a wet impact whose interaction lasts until its bridge ruptures, in
// either pipeline order; a dry pour against the kernel's own contact log (and
// bitwise the same physics, one batch entry more per ended contact); the file;
// bad input.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "contact_common/testing/descriptor_checks.hpp"
#include "contact_hertz_mindlin/tests/hertz_fixture.hpp"
#include "contact_hertz_mindlin/tsuji_restitution.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using granula::Vec3;
using granula::test::observable;
using nlohmann::json;
namespace st = granula::sensor::testing;

constexpr double kRadius = 2.1e-3;

json sensor(json params = json::object()) { return {{"plugin", "sensor.contact_duration"}, {"params", params}}; }

json hertz(double restitution) {
  return {{"plugin", "contact.hertz_mindlin"},
          {"params", {{"restitution", restitution}, {"friction", 0.456}, {"rolling_model", "none"}}}};
}

// Two pellets on the x axis, `gap` apart, closing at `speed` (each moves at
// half of it). No gravity: the impact is exactly head-on.
json head_on(const std::filesystem::path& dir, double speed, double gap, double dt, std::uint64_t steps) {
  const double x = kRadius + 0.5 * gap;
  granula::test::write_particles_csv(
      dir / "p.csv", {{{-x, 0, 0}, {0.5 * speed, 0, 0}, {}, kRadius}, {{x, 0, 0}, {-0.5 * speed, 0, 0}, {}, kRadius}});
  json doc = granula::test::pellet_scene(dt, steps);
  doc["particles"] = json::array({{{"type", "csv"}, {"file", "p.csv"}, {"species", "p"}}});
  return doc;
}

double gap_of(granula::kernel::Simulation& sim) {
  const auto& s = sim.store();
  return granula::norm(s.position[1] - s.position[0]) - s.radius[0] - s.radius[1];
}

// Steps until the sensor reports `n` ended contacts (or `max_steps`).
void step_until_ended(granula::kernel::Simulation& sim, double n, int max_steps) {
  for (int s = 0; s < max_steps && observable(sim, "contacts_ended") < n; ++s) sim.step();
}

}  // namespace

TEST(ContactDuration, DryHertzImpactLastsHertzsContactTime) {
  // Johnson (1985), Sec. 11.4: t_c = 2.8683 (m*^2 / (R* E*^2 v))^(1/5) for
  // an elastic impact at closing speed v; the constant is exactly
  // 2 (2/5) B(2/5, 1/2) (5/4)^(2/5) (3/4)^(2/5) = 2.868266 (the dimensionless
  // impact of tsuji_restitution.hpp), used here. With restitution 1 the Tsuji
  // damping is zero. 1e-7 s steps resolve t_c (59 us at 1 m/s) by 590 steps;
  // the sensor interpolates first touch and separation within the step from
  // the gap and its rate, so what is left is Verlet's error in the motion,
  // O((dt/t_c)^2) ~ 3e-6. 2e-5 relative bounds it; without the interpolation
  // the error would be up to 2 dt / t_c = 3e-3.
  const granula::hertz::testing::Material m;
  const auto p = granula::hertz::testing::partners(m, false);
  for (const double v : {0.3, 1.0, 3.0}) {
    const auto dir = granula::test::scratch_dir("v" + std::to_string(v));
    json doc = head_on(dir, v, 1.37e-6, 1e-7, 100000);
    doc["pipeline"] = json::array({hertz(1.0), sensor()});
    auto sim = granula::test::build(doc, dir);
    step_until_ended(*sim, 1.0, 5000);
    ASSERT_EQ(observable(*sim, "contacts_ended"), 1.0) << v;
    const double johnson = 2.0 * 0.4 * std::tgamma(0.4) * std::sqrt(std::numbers::pi) / std::tgamma(0.9) *
                           std::pow(1.25, 0.4) * std::pow(0.75, 0.4);
    ASSERT_NEAR(johnson, 2.8683, 1e-4);
    const double t_c = johnson * std::pow(p.m_eff * p.m_eff / (p.r_eff * p.e_star * p.e_star * v), 0.2);
    EXPECT_NEAR(observable(*sim, "mean_contact_duration") / t_c, 1.0, 2e-5) << "v " << v;
    std::printf("v %g m/s: t_c %.6g s, sensor / t_c - 1 = %.2g\n", v, t_c,
                observable(*sim, "mean_contact_duration") / t_c - 1.0);
    // Dry: the interaction is the solid contact.
    EXPECT_EQ(observable(*sim, "mean_interaction_duration"), observable(*sim, "mean_contact_duration"));
    // No force acts before the touch: the impact speed is the closing speed.
    EXPECT_NEAR(observable(*sim, "mean_impact_speed"), v, 1e-15 * v);
  }
}

TEST(ContactDuration, DampedHertzImpactMatchesTheOneBodyVerletImpact) {
  // With e = 0.73 (the paper's) the clipped Tsuji damping lengthens the
  // overlap beyond t_c. Reference: the head-on impact of the Hertz tests
  // (contact_common/testing/two_body_impact.hpp: one body of mass m*, the
  // plugin's own force function, the kernel's Verlet, end interpolated) at
  // the same dt. The two start at different phases of the step; both end
  // times are interpolated, so they agree to O((dt/t_c)^2): 1e-4 relative.
  const granula::hertz::testing::Material m;
  const auto p = granula::hertz::testing::partners(m, false);
  const double e = 0.73, v = 1.0, dt = 1e-7;
  const auto c = granula::hertz::hertz_coefficients(p.e_star, p.g_star, granula::hertz::Damping::kTsuji,
                                                    granula::hertz::tsuji_alpha(e, true), true, 0.456, 0.0);
  const double reference = granula::hertz::testing::impact(c, p, v, dt).contact_time;
  const double t_c = granula::hertz::hertz_contact_time(p.m_eff, p.r_eff, p.e_star, v);
  ASSERT_GT(reference, 1.01 * t_c);  // the damping matters at this tolerance
  const auto dir = granula::test::scratch_dir("damped");
  json doc = head_on(dir, v, 1.37e-6, dt, 100000);
  doc["pipeline"] = json::array({hertz(e), sensor()});
  auto sim = granula::test::build(doc, dir);
  step_until_ended(*sim, 1.0, 5000);
  ASSERT_EQ(observable(*sim, "contacts_ended"), 1.0);
  EXPECT_NEAR(observable(*sim, "mean_contact_duration") / reference, 1.0, 1e-4);
  std::printf("t_c %.6g s, damped reference %.6g s, sensor %.6g s\n", t_c, reference,
              observable(*sim, "mean_contact_duration"));
}

namespace {

// Two wet pellets (1e-11 m^3 of film each, ~0.18 um) closing at 0.5 m/s:
// the films form a bridge just before the touch, the pellets rebound (e =
// 0.73) and the bridge, V_b = 2e-11 m^3, ruptures at h_rup = (1 + theta/2)
// V_b^(1/3) = 0.34 mm (Eq. 15), about 1 ms later.
json wet_impact(const std::filesystem::path& dir, bool sensor_first) {
  json doc = head_on(dir, 0.5, 2e-6, 1e-6, 3000);
  const json bridges = {{"plugin", "liquid.bridges"},
                        {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", 1e-11}}}};
  const json capillary = {{"plugin", "liquid.capillary_israelachvili"},
                          {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}};
  // liquid.bridges before the capillary plugin: the provider of
  // liquid_volume must be declared before a plugin that requires it, or the
  // field starts at the requirer's 0 instead of initial_liquid_volume.
  doc["pipeline"] = sensor_first ? json::array({hertz(0.73), sensor(), bridges, capillary})
                                 : json::array({hertz(0.73), bridges, capillary, sensor()});
  return doc;
}

struct WetRun {
  double rupture_step_time = 0.0;         // time of the step at which the bridge ruptured
  double gap_before = 0.0, gap_at = 0.0;  // the gaps of the step before and of that step
  double h_rup = 0.0;
  double solid = 0.0, interaction = 0.0;
  std::filesystem::path dir;
};

WetRun run_wet(const std::string& name, bool sensor_first) {
  WetRun r;
  r.dir = granula::test::scratch_dir(name);
  auto sim = granula::test::build(wet_impact(r.dir, sensor_first), r.dir);
  double gap = gap_of(*sim);
  for (int s = 0; s < 3000; ++s) {
    const double before = gap;
    const double v_b = observable(*sim, "liquid_in_bridges");
    sim->step();
    gap = gap_of(*sim);
    const double ruptured = observable(*sim, "bridges_ruptured");
    // The sensor ends the interaction at the very step the bridge ruptures.
    EXPECT_EQ(observable(*sim, "contacts_ended"), ruptured) << name << " step " << s;
    if (ruptured == 1.0) {
      r.rupture_step_time = sim->time();
      r.gap_before = before;
      r.gap_at = gap;
      r.h_rup = (1.0 + 0.5 * 28.65 * std::numbers::pi / 180.0) * std::cbrt(v_b);
      break;
    }
  }
  r.solid = observable(*sim, "mean_contact_duration");
  r.interaction = observable(*sim, "mean_interaction_duration");
  sim->write_outputs(1, true);  // finish(): the file
  return r;
}

}  // namespace

TEST(ContactDuration, WetImpactLastsUntilTheBridgeRupturesInEitherPipelineOrder) {
  const WetRun after = run_wet("after", false), first = run_wet("first", true);
  ASSERT_GT(after.rupture_step_time, 0.0) << "the bridge never ruptured";
  std::printf("wet impact: solid %.6g s, interaction %.6g s, rupture at step time %.9g s\n", after.solid,
              after.interaction, after.rupture_step_time);
  // The rebound leaves the bridge stretching for ~1 ms: far longer than the
  // ~70 us of overlap.
  EXPECT_GT(after.solid, 0.0);
  EXPECT_GT(after.interaction, 5.0 * after.solid);
  // The end: the gap passed h_rup within the step of the rupture, at the
  // time linear interpolation of the two steps' gaps gives (the drift is
  // linear within a step, head-on); 1e-9 s covers the rounding of gaps of
  // ~3e-4 m (1e-19 m / 0.36 m/s is ~1e-18 s) many times over.
  const double dt = 1e-6;
  const double crossing =
      after.rupture_step_time - dt * (after.gap_at - after.h_rup) / (after.gap_at - after.gap_before);
  const auto file = st::read_csv(after.dir / "out" / "contact_durations.csv");
  ASSERT_EQ(file.rows.size(), 1u);
  const auto& row = file.rows[0];
  const double t_start = row[file.column("t_start")], t_end = row[file.column("t_end_interaction")];
  EXPECT_NEAR(t_end, crossing, 1e-9);
  EXPECT_LE(t_end, after.rupture_step_time);
  EXPECT_GE(t_end, after.rupture_step_time - dt);
  EXPECT_EQ(row[file.column("wet")], 1.0);
  EXPECT_EQ(row[file.column("overlaps")], 1.0);
  EXPECT_DOUBLE_EQ(row[file.column("interaction_duration")], t_end - t_start);
  EXPECT_DOUBLE_EQ(row[file.column("interaction_duration")], after.interaction);
  ASSERT_FALSE(file.comments.empty());
  EXPECT_NE(file.comments[0].find("ended 1 (wet 1)"), std::string::npos) << file.comments[0];
  st::expect_no_temporary_files(after.dir / "out");
  // The same motion either way (the sensor adds no force), and the same
  // times: before liquid.bridges the sensor predicts the rupture by the rule
  // liquid.bridges applies (gap > h_rup), after it sees the volume gone.
  EXPECT_EQ(first.rupture_step_time, after.rupture_step_time);
  EXPECT_EQ(first.solid, after.solid);
  EXPECT_EQ(first.interaction, after.interaction);
}

namespace {

// The dry pour of the liquid tests (300 pellets onto a mesh floor in a
// cylinder), Hertz-Mindlin and gravity, 5000 steps: the bed lands and
// hundreds of contacts begin and end.
json dry_pour(const std::filesystem::path& dir, const json& sensors) {
  json doc = granula::test::wet_pour_scene(dir);
  doc["time"]["steps"] = 5000;
  doc["pipeline"] = json::array({{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}}, hertz(0.73)});
  for (const auto& s : sensors) doc["pipeline"].push_back(s);
  return doc;
}

}  // namespace

TEST(ContactDuration, DryPourMatchesTheKernelsContactLogAndLeavesThePhysicsAlone) {
  const auto dir = granula::test::scratch_dir("pour");
  const json all = sensor(), late = {{"plugin", "sensor.contact_duration"},
                                     {"name", "late"},
                                     {"params", {{"file", "late.csv"}, {"start", 6e-3}}}};
  auto with = granula::test::build(dry_pour(dir, {all, late}), dir);
  auto without = granula::test::build(dry_pour(dir, json::array()), dir);
  std::map<std::pair<std::uint64_t, std::int64_t>, std::vector<granula::kernel::EndedContact>> kernel_log;
  std::size_t kernel_pairs = 0;
  for (int s = 0; s < 5000; ++s) {
    with->step();
    without->step();
    for (const auto& c : with->take_ended_contacts()) {
      if (c.wall) continue;
      kernel_log[{c.i, c.j}].push_back(c);
      ++kernel_pairs;
    }
  }
  // The sensor only reads and holds: positions bitwise equal.
  for (std::size_t i = 0; i < with->store().size(); ++i) {
    ASSERT_EQ(with->store().position[i].x, without->store().position[i].x) << i;
    ASSERT_EQ(with->store().position[i].z, without->store().position[i].z) << i;
  }
  const double ended = observable(*with, "contacts_ended");
  EXPECT_GT(ended, 200.0);
  EXPECT_EQ(ended, static_cast<double>(kernel_pairs));
  // Its cost in the batch: each ended contact stays one step longer (the step
  // it is seen apart), nothing else.
  EXPECT_EQ(with->pair_batch_total() - without->pair_batch_total(), static_cast<std::uint64_t>(ended));
  double sensor_s = 0.0, total_s = 0.0;
  for (const auto& slot : with->plugins()) {
    total_s += slot.seconds;
    if (slot.instance->library().id() == "sensor.contact_duration") sensor_s += slot.seconds;
  }
  std::printf(
      "dry pour: %g contacts ended; batch %llu pair-steps, +%.2g %%; sensors' wall time %.3g s of the plugins' %.3g "
      "s\n",
      ended, static_cast<unsigned long long>(without->pair_batch_total()),
      100.0 * ended / static_cast<double>(without->pair_batch_total()), sensor_s, total_s);
  with->write_outputs(1, true);
  // Every row is a contact of the kernel's log: same pair, and the
  // interpolated times within the step before the kernel's step times.
  const auto file = st::read_csv(dir / "out" / "contact_durations.csv");
  ASSERT_EQ(file.rows.size(), kernel_pairs);
  const double dt = 2e-6;
  std::size_t late_expected = 0;
  for (const auto& row : file.rows) {
    const auto i = static_cast<std::uint64_t>(row[0]);
    const auto j = static_cast<std::int64_t>(row[1]);
    const auto it = kernel_log.find({i, j});
    ASSERT_NE(it, kernel_log.end()) << i << "," << j;
    const double t0 = row[file.column("t_start")], t1 = row[file.column("t_end_solid")];
    bool matched = false;
    for (const auto& c : it->second)
      matched = matched || (t0 <= c.t_start && t0 >= c.t_start - dt && t1 <= c.t_end && t1 >= c.t_end - dt);
    EXPECT_TRUE(matched) << i << "," << j << " " << t0 << " " << t1;
    EXPECT_EQ(row[file.column("wet")], 0.0);
    EXPECT_EQ(row[file.column("t_end_interaction")], t1);
    EXPECT_GT(row[file.column("impact_speed")], 0.0);  // approaching at first touch
    late_expected += t0 >= 6e-3 - 0.5 * dt;
  }
  // The second instance: its own record field, window, file and columns.
  const auto late_file = st::read_csv(dir / "out" / "late.csv");
  EXPECT_EQ(late_file.rows.size(), late_expected);
  EXPECT_EQ(observable(*with, "contacts_ended_late"), static_cast<double>(late_expected));
  EXPECT_GT(late_expected, 0u);
  EXPECT_LT(late_expected, kernel_pairs);
  for (const auto& row : late_file.rows) EXPECT_GE(row[late_file.column("t_start")], 6e-3 - 0.5 * dt);
  st::expect_no_temporary_files(dir / "out");
}

TEST(ContactDuration, BadInputNamesTheJsonPath) {
  const auto dir = granula::test::scratch_dir("bad");
  st::expect_refused(sensor({{"start", -1}}), dir, {"/pipeline/0/params/start"});
  st::expect_refused(sensor({{"file", "../x.csv"}}), dir, {"/pipeline/0/params/file"});
  st::expect_refused(sensor({{"file", "contacts.csv"}}), dir, {"/pipeline/0/params", "file", "kernel's own"});
  st::expect_refused(sensor({{"start", 2.0}, {"stop", 1.0}}), dir, {"/pipeline/0/params", "stop", "must be >= start"});
  st::expect_refused(sensor({{"bridges", "yes"}}), dir, {"/pipeline/0/params/bridges"});
  st::expect_refused(sensor({{"windw", 1}}), dir, {"/pipeline/0/params/windw"});
}

TEST(ContactDuration, DescriptorSchemaAndReadme) {
  granula::contact::testing::expect_descriptor_schema_and_readme("sensor_contact_duration", "sensor.contact_duration",
                                                                 granula::kRoleProcess | granula::kRoleWriter);
}
