// SPDX-License-Identifier: MIT
// particles_final.csv as a particle input (issue 11, item 1): a wet bed poured
// for a while is written in granula's own output format, read back by a
// second scene as a "csv" entry, and the second scene starts from the same
// state, bit for bit: positions, velocities, angular velocities, radii,
// masses and the liquid plugin's per-particle fields restored by name.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "granula/particle_csv.hpp"
#include "sim/run.hpp"
#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using nlohmann::json;

json wet_pipeline() {
  return json::array(
      {{{"plugin", "body.gravity"}},
       {{"plugin", "contact.hertz_mindlin"}, {"params", {{"restitution", 0.73}, {"friction", 0.456}}}},
       {{"plugin", "liquid.bridges"},
        {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", 1e-9}, {"initial_wall_film_thickness", 5e-6}}}},
       {{"plugin", "liquid.capillary_israelachvili"},
        {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}}});
}

void write_final(granula::kernel::Simulation& sim, const std::filesystem::path& file) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  sim.with_output_context(0, true, [&](const granula::OutputContext& c) { granula::write_particle_csv(out, c); });
  std::fclose(out);
}

// Store index by particle id.
std::map<std::uint64_t, std::size_t> by_id(granula::kernel::Simulation& sim) {
  std::map<std::uint64_t, std::size_t> m;
  for (std::size_t i = 0; i < sim.store().size(); ++i) m[sim.store().id[i]] = i;
  return m;
}

}  // namespace

TEST(ParticleRoundTrip, ParticlesFinalCsvStartsTheSameState) {
  const auto dir = granula::test::scratch_dir("first");
  json doc = granula::test::wet_pour_scene(dir);
  doc["pipeline"] = wet_pipeline();
  auto first = granula::test::build(doc, dir);
  for (int s = 0; s < 1500; ++s) first->step();  // 3 ms: the bed lands, wet contacts form
  write_final(*first, dir / "particles_final.csv");

  const auto dir2 = granula::test::scratch_dir("second");
  json doc2 = granula::test::wet_pour_scene(dir2);
  doc2["pipeline"] = wet_pipeline();
  doc2["particles"] = json::array({{{"type", "csv"}, {"file", (dir / "particles_final.csv").string()}}});
  auto second = granula::test::build(doc2, dir2);

  ASSERT_EQ(second->store().size(), first->store().size());
  const auto a = by_id(*first), b = by_id(*second);
  const auto& s1 = first->store();
  const auto& s2 = second->store();
  std::size_t fields_compared = 0;
  for (const auto& [id, i] : a) {
    ASSERT_TRUE(b.count(id)) << "particle " << id;
    const std::size_t j = b.at(id);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(s1.position[i][k], s2.position[j][k]) << id;
      EXPECT_EQ(s1.velocity[i][k], s2.velocity[j][k]) << id;
      EXPECT_EQ(s1.angular_velocity[i][k], s2.angular_velocity[j][k]) << id;
    }
    EXPECT_EQ(s1.radius[i], s2.radius[j]) << id;
    EXPECT_EQ(s1.mass[i], s2.mass[j]) << id;
    EXPECT_EQ(s1.species[i], s2.species[j]) << id;
    for (const auto& f : s1.scalar_fields()) {
      const auto other = second->store().find_scalar(f.name);
      ASSERT_TRUE(other.valid()) << f.name;
      EXPECT_EQ(f.data[i], const_cast<granula::kernel::ParticleStore&>(s2).scalar(other)[j]) << f.name << " of " << id;
      ++fields_compared;
    }
  }
  // liquid.bridges' fields (liquid_volume, liquid_received) came back by name.
  EXPECT_GE(fields_compared, 2 * a.size());
  double liquid = 0.0;
  const auto lv = second->store().find_scalar("liquid_volume");
  ASSERT_TRUE(lv.valid());
  for (double v : second->store().scalar(lv)) liquid += v;
  EXPECT_GT(liquid, 0.0);
}

TEST(ParticleRoundTrip, AFieldNoPluginDeclaresIsAnError) {
  // The wet bed's file read by a dry pipeline: liquid_volume is nobody's.
  const auto dir = granula::test::scratch_dir("wet");
  json doc = granula::test::wet_pour_scene(dir);
  doc["pipeline"] = wet_pipeline();
  auto wet = granula::test::build(doc, dir);
  write_final(*wet, dir / "particles_final.csv");
  json dry = granula::test::wet_pour_scene(dir);
  dry["pipeline"] = json::array({wet_pipeline()[0], wet_pipeline()[1]});
  dry["particles"] = json::array({{{"type", "csv"}, {"file", "particles_final.csv"}}});
  try {
    granula::test::build(dry, dir);
    FAIL() << "expected the unknown column to be refused";
  } catch (const granula::kernel::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/particles/0: "), std::string::npos) << what;
    EXPECT_NE(what.find("particles_final.csv:1: unknown column 'liquid_volume': neither the kernel nor a plugin of "
                        "this pipeline declares a particle field of that name"),
              std::string::npos)
        << what;
  }
}
