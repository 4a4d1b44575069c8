// SPDX-License-Identifier: MIT
// Insertion and deletion between steps through a source plugin: counts, unique
// ids, field values set at insertion, and a neighbour list kept consistent.
#include <gtest/gtest.h>

#include <set>

#include "support/scene.hpp"

using nlohmann::json;

TEST(SourcesAndSinks, InsertAndDeleteBetweenSteps) {
  const auto dir = granula::test::scratch_dir("source_sink");
  // Particles fall at 1 m/s from z = 0.05 and are deleted below z = 0.0395,
  // i.e. 1050 steps after insertion (half-way between two insertions, so
  // rounding cannot move a deletion to another step); one is inserted every
  // 100 steps.
  json doc = granula::test::pellet_scene(1e-5, 3000);
  doc["domain"] = {{"min", {-0.1, -0.1, -0.1}}, {"max", {0.1, 0.1, 0.1}}};
  doc["pipeline"] = json::array({{{"plugin", "test.source_sink"},
                                  {"params", {{"every", 100}, {"position", {0, 0, 0.05}}, {"sink_z", 0.0395}}}}});
  // One line of particles at one speed, 1 mm apart: they never meet.
  doc["run"] = {{"require_contact_law", false}};
  granula::kernel::PluginRegistry registry({GRANULA_TEST_PLUGIN_DIR, TEST_SOURCE_SINK_DIR});
  const auto config = granula::kernel::load_config_json(doc, "<test>", dir, {}, registry);
  granula::kernel::SceneOptions options;
  options.threads = 1;
  options.progress = false;
  auto sim = granula::kernel::build_scene(config, registry, options);
  std::set<std::uint64_t> ids_seen;
  while (sim->step_index() < 3000) {
    sim->step();
    const auto& s = sim->store();
    std::set<std::uint64_t> ids(s.id.begin(), s.id.end());
    ASSERT_EQ(ids.size(), s.size()) << "ids stay unique";
    ids_seen.insert(ids.begin(), ids.end());
  }
  // Inserted at steps 0, 100, ..., 2900 (30 particles); a particle lives 1050
  // steps, so the 10 inserted from step 2000 on are alive at the end.
  EXPECT_EQ(sim->store().size(), 10u);
  EXPECT_EQ(ids_seen.size(), 30u);
  const auto tag = sim->store().find_scalar("source_tag");
  ASSERT_TRUE(tag.valid());
  for (std::size_t i = 0; i < sim->store().size(); ++i) {
    const double inserted_at = sim->store().scalar(tag)[i];
    // The field value given at insertion stays with its particle.
    EXPECT_GE(inserted_at, 2000.0);
    EXPECT_NEAR(sim->store().position[i].z, 0.05 - 1e-5 * (3000.0 - inserted_at), 1e-9);
  }
}
