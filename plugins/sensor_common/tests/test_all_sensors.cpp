// SPDX-License-Identifier: MIT
// The five sensors in one wet run through run_simulation (what `granula run`
// does): every file appears, complete, beside the kernel's untouched files;
// timeseries.csv carries every sensor column; the output-file name checks;
// and the sensor snippet of docs/observables.md validates against the schemas.
// GCC bug 105651: see contact_common/testing/schema_checks.hpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "contact_common/testing/fake_host.hpp"
#include "contact_common/testing/schema_checks.hpp"
#include "sensor_common/sensor_output.hpp"
#include "sensor_common/testing/sensor_testing.hpp"
#include "sim/run.hpp"
#include "support/scene.hpp"
#include "support/wet_pour.hpp"

namespace {

using nlohmann::json;
namespace st = granula::sensor::testing;

const json kSensors = json::parse(R"([
  { "plugin": "sensor.contact_force", "params": { "every": 10 } },
  { "plugin": "sensor.contact_duration", "params": {} },
  { "plugin": "sensor.speed_histogram", "params": { "bins": 20, "max_speed": 2.0 } },
  { "plugin": "sensor.film_distribution", "params": { "times": [0.0, 0.004] } },
  { "plugin": "sensor.solid_fraction_rz",
    "params": { "r_max": 0.03, "z_min": 0.0, "z_max": 0.03, "nr": 6, "nz": 6, "assignment": "subsample" } }
])");

}  // namespace

TEST(AllSensors, OneWetRunWritesEveryFileBesideTheKernelsOwn) {
  // The wet pour of the liquid tests, 3000 steps of 2 us, output every 1 ms.
  const auto dir = granula::test::scratch_dir("run");
  json doc = granula::test::wet_pour_scene(dir);
  doc["time"] = {{"dt", 2e-6}, {"steps", 3000}};
  doc["output"] = {{"interval", 1e-3}};
  doc["pipeline"] = json::array(
      {{{"plugin", "body.gravity"}, {"params", {{"g", {0, 0, -9.81}}}}},
       {{"plugin", "contact.hertz_mindlin"},
        {"params", {{"restitution", 0.73}, {"friction", 0.456}, {"rolling_model", "none"}}}},
       {{"plugin", "liquid.bridges"}, {"params", {{"contact_angle", 28.65}, {"initial_liquid_volume", 1e-9}}}},
       {{"plugin", "liquid.capillary_israelachvili"},
        {"params", {{"surface_tension", 0.07575}, {"contact_angle", 28.65}}}}});
  for (const auto& s : kSensors) doc["pipeline"].push_back(s);
  const auto config = granula::kernel::load_config_json(doc, "<test>", dir, {}, granula::test::registry());
  granula::kernel::RunOptions options;
  options.out_dir = dir / "out";
  options.threads = 1;
  options.progress = false;
  ASSERT_EQ(granula::kernel::run_simulation(config, options, granula::test::registry()), 0);
  const auto out = dir / "out";
  for (const char* name : granula::sensor::kKernelFiles) EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  const auto series = st::read_csv(out / "timeseries.csv");
  for (const char* column :
       {"mean_particle_contact_force", "mean_particle_contact_force_in_contact", "particles_in_contact",
        "mean_contact_duration", "mean_interaction_duration", "contacts_ended", "mean_impact_speed"})
    series.column(column);            // fails the test if missing
  EXPECT_EQ(series.rows.size(), 7u);  // t = 0, 1, ..., 6 ms
  const auto durations = st::read_csv(out / "contact_durations.csv");
  EXPECT_GT(durations.rows.size(), 10u);
  EXPECT_EQ(static_cast<double>(durations.rows.size()), series.rows.back()[series.column("contacts_ended")]);
  const auto speeds = st::read_csv(out / "speed_histogram.csv");
  EXPECT_EQ(speeds.rows.size(), 21u);
  const auto films = st::read_csv(out / "film_thickness_cdf.csv");
  EXPECT_EQ(films.rows.size(), 2u * 300u);
  const auto solid = st::read_csv(out / "solid_fraction_rz.csv");
  EXPECT_EQ(solid.rows.size(), 36u);
  double most = 0.0;
  for (const auto& r : solid.rows) most = std::max(most, r[solid.column("solid_fraction")]);
  EXPECT_GT(most, 0.1);   // the bed is on the grid
  EXPECT_LT(most, 0.75);  // and no cell is fuller than spheres can be
  st::expect_no_temporary_files(out);
}

TEST(AllSensors, OutputFileNamesStayInTheFolderAndOffTheKernelsFiles) {
  namespace gs = granula::sensor;
  EXPECT_EQ(gs::checked_output_file("a/b.csv", "file"), "a/b.csv");
  for (const char* bad : {"../x.csv", "/tmp/x.csv", "a/../b.csv", "./x.csv", "", "dir/"})
    EXPECT_THROW(gs::checked_output_file(bad, "file"), std::invalid_argument) << bad;
  for (const char* kernel : gs::kKernelFiles)
    EXPECT_THROW(gs::checked_output_file(kernel, "file"), std::invalid_argument);
  EXPECT_EQ(gs::instance_suffix("sensor.contact_force", "sensor.contact_force"), "");
  EXPECT_EQ(gs::instance_suffix("Late-Window 2", "sensor.contact_force"), "_late_window_2");
}

TEST(AllSensors, TheDocsSnippetValidates) {
  // The pipeline entries of docs/observables.md, "Adding the sensors to a rotor run".
  std::ifstream in(std::string(GRANULA_SOURCE_DIR) + "/docs/observables.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto section = s.find("## Adding the sensors");
  ASSERT_NE(section, std::string::npos);
  const auto begin = s.find("```\n", section) + 4, end = s.find("```", begin);
  const json entries = json::parse("[" + s.substr(begin, end - begin) + "]");
  ASSERT_EQ(entries.size(), 5u);
  for (const auto& e : entries) {
    std::string folder = e.at("plugin").get<std::string>();
    folder.replace(folder.find('.'), 1, "_");
    const auto plugin =
        granula::contact::testing::load_plugin(std::string(GRANULA_TEST_PLUGIN_DIR) + "/" + folder + ".so");
    const json schema = json::parse(plugin.descriptor->schema_json);
    for (const auto& problem : granula::contact::testing::validate(schema, e.at("params")))
      ADD_FAILURE() << folder << ": " << problem;
  }
}
