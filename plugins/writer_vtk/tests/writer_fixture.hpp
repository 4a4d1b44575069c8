// SPDX-License-Identifier: MIT
#pragma once
// Test kit for writer plugins (used by writer.vtk's and writer.csv's tests): a
// synthetic OutputContext that owns its arrays, the built plugin loaded from
// GRANULA_TEST_PLUGIN_DIR the way the kernel loads it, schema validation with
// valijson, default filling as the kernel does it, and the README's usage snippet.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "granula/granula.hpp"

namespace writer_test {

using granula::Vec3;

// Particles, fields, walls and observables with values chosen to catch lost
// precision: thirds, tiny and huge magnitudes, negative zero, a denormal.
class SyntheticOutput {
 public:
  static constexpr std::size_t kParticles = 5;

  SyntheticOutput() {
    const double odd[kParticles] = {1.0 / 3.0, -2.5e-300, 7.0e300, -0.0, std::numeric_limits<double>::denorm_min()};
    for (std::size_t i = 0; i < kParticles; ++i) {
      const double s = static_cast<double>(i);
      id_.push_back(1000 + 7 * i + (i == 4 ? (std::uint64_t{1} << 60) : 0));
      species_.push_back(static_cast<std::int32_t>(i % 2));
      material_.push_back(0);
      position_.push_back({0.1 * s, odd[i], -1e-3 * s});
      velocity_.push_back({odd[i], 2.0 + s, -s / 7.0});
      angular_velocity_.push_back({s * 11.0, -odd[i], 0.25});
      force_.push_back({-9.81 * s, 1e-12, odd[(i + 1) % kParticles]});
      torque_.push_back({s, s * s, -s});
      radius_.push_back(2.1e-3 * (1.0 + s / 3.0));
      mass_.push_back(1.1e-4 + s * 1e-7);
      inertia_.push_back(0.4 * mass_.back() * radius_.back() * radius_.back());
      liquid_.push_back(1e-12 * s / 3.0);
      dry_.push_back(odd[(i + 2) % kParticles]);
      drag_.push_back({s / 9.0, -s, odd[(i + 3) % kParticles]});
    }
    scalar_ptrs_ = {liquid_.data(), dry_.data()};
    vec3_ptrs_ = {drag_.data()};

    // Wall 0: a unit square of two triangles (elements 0, 1); wall 1: one
    // triangle (element 2), so triangle vertex ids must be renumbered.
    square_ = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    square_triangles_ = {0, 1, 2, 0, 2, 3};
    square_elements_ = {0, 1};
    lid_ = {{0, 0, 0.5}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    lid_triangles_ = {0, 1, 2};
    lid_elements_ = {2};
    element_wall_ = {0, 0, 1};
    element_material_ = {0, 0, 0};
    element_area_ = {0.5, 0.5, 0.125};
    wall_liquid_ = {1.0 / 3.0, 2e-9, -0.0};
    wall_scalar_ptrs_ = {wall_liquid_.data()};
    walls_.resize(2);
    walls_[0] = {"floor", "mesh", 0, 2, square_.data(), 4, square_triangles_.data(), square_elements_.data(), 2};
    walls_[1] = {"lid", "mesh", 2, 1, lid_.data(), 3, lid_triangles_.data(), lid_elements_.data(), 1};

    observable_values_ = {0.5, 3.0, 1.0 / 7.0};
  }

  // Moves everything a little, so that two frames differ in every value.
  void advance() {
    for (std::size_t i = 0; i < kParticles; ++i) {
      position_[i] += Vec3{1e-3, -2e-3, 1.0 / 3.0};
      velocity_[i] *= 0.5;
      liquid_[i] += 1e-13;
      drag_[i] += Vec3{0.1, 0.2, 0.3};
    }
    for (Vec3& v : square_) v.z += 0.01;
    wall_liquid_[0] *= 3.0;
    for (double& v : observable_values_) v += 1.0 / 3.0;
  }

  granula::OutputContext context(std::int32_t frame, double time, std::uint64_t step, bool final = false) {
    granula::OutputContext out;
    out.step = step;
    out.time = time;
    out.frame = frame;
    out.final = final;
    out.output_dir = output_dir_.c_str();
    granula::ParticleView& p = out.particles;
    p.size = kParticles;
    p.id = id_.data();
    p.species = species_.data();
    p.material = material_.data();
    p.position = position_.data();
    p.velocity = velocity_.data();
    p.angular_velocity = angular_velocity_.data();
    p.force = force_.data();
    p.torque = torque_.data();
    p.radius = radius_.data();
    p.mass = mass_.data();
    p.inertia = inertia_.data();
    p.scalar_fields = scalar_ptrs_.data();
    p.vec3_fields = vec3_ptrs_.data();
    out.particle_scalar_names = scalar_names_;
    out.n_particle_scalars = 2;
    out.particle_vec3_names = vec3_names_;
    out.n_particle_vec3 = 1;
    out.wall_elements = {3, element_wall_.data(), element_material_.data(), element_area_.data(),
                         wall_scalar_ptrs_.data()};
    out.wall_scalar_names = wall_scalar_names_;
    out.n_wall_scalars = 1;
    out.walls = walls_.data();
    out.n_walls = 2;
    out.observable_names = observable_names_;
    out.observable_values = observable_values_.data();
    out.n_observables = 3;
    return out;
  }

  void set_output_dir(const std::filesystem::path& dir) { output_dir_ = dir.string(); }

  const char* scalar_names_[2] = {"liquid_volume", "dry_volume"};
  const char* vec3_names_[1] = {"drag_force"};
  const char* wall_scalar_names_[1] = {"wall_liquid_volume"};
  const char* observable_names_[3] = {"mean_speed", "bridge_count", "liquid_on_particles"};

  std::vector<std::uint64_t> id_;
  std::vector<std::int32_t> species_, material_;
  std::vector<Vec3> position_, velocity_, angular_velocity_, force_, torque_, drag_;
  std::vector<double> radius_, mass_, inertia_, liquid_, dry_;
  std::vector<double*> scalar_ptrs_;
  std::vector<Vec3*> vec3_ptrs_;
  std::vector<Vec3> square_, lid_;
  std::vector<std::int32_t> square_triangles_, square_elements_, lid_triangles_, lid_elements_;
  std::vector<std::int32_t> element_wall_, element_material_;
  std::vector<double> element_area_, wall_liquid_;
  std::vector<double*> wall_scalar_ptrs_;
  std::vector<granula::WallSurfaceView> walls_;
  std::vector<double> observable_values_;
  std::string output_dir_ = ".";
};

// Messages a plugin logged, by level.
struct CapturedLog {
  std::vector<std::string> lines;
  granula::LogSink sink{this, &CapturedLog::write, 0};
  static void write(void* self, int /*level*/, const char* message, std::size_t length) {
    static_cast<CapturedLog*>(self)->lines.emplace_back(message, length);
  }
};

inline std::vector<std::string> schema_errors(const nlohmann::json& schema_json, const nlohmann::json& document) {
  valijson::Schema schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_json);
  parser.populateSchema(schema_adapter, schema);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter document_adapter(document);
  std::vector<std::string> errors;
  if (!validator.validate(schema, document_adapter, &results)) {
    valijson::ValidationResults::Error error;
    while (results.popError(error)) errors.push_back(error.description);
  }
  return errors;
}

// What the kernel does before create(): top-level defaults from the schema.
inline nlohmann::json with_defaults(const nlohmann::json& schema, nlohmann::json params) {
  for (const auto& [key, property] : schema.at("properties").items()) {
    if (!params.contains(key) && property.contains("default")) params[key] = property["default"];
  }
  return params;
}

// A plugin library loaded from the build's plugin folder, as the kernel loads it.
class PluginLibrary {
 public:
  explicit PluginLibrary(const std::string& file)
      : library_(std::filesystem::path(GRANULA_TEST_PLUGIN_DIR) / file),
        descriptor_(library_.get_alias<const granula::Descriptor>(GRANULA_PP_STR(GRANULA_DESCRIPTOR_SYMBOL))) {}

  const granula::Descriptor& descriptor() const { return descriptor_; }
  nlohmann::json schema() const { return nlohmann::json::parse(descriptor_.schema_json); }

  // Validates params against the schema, fills defaults and creates the plugin;
  // throws with the plugin's message when create() refuses.
  std::shared_ptr<granula::Plugin> create(nlohmann::json params, const granula::LogSink* log = nullptr) const {
    if (params.is_null()) params = nlohmann::json::object();  // `{}` in C++ is null
    const nlohmann::json schema_json = schema();
    const std::vector<std::string> errors = schema_errors(schema_json, params);
    if (!errors.empty()) throw std::invalid_argument("schema: " + errors.front());
    return create_unchecked(with_defaults(schema_json, params), log);
  }

  std::shared_ptr<granula::Plugin> create_unchecked(const nlohmann::json& params,
                                                    const granula::LogSink* log = nullptr) const {
    const std::string text = params.dump();
    const granula::CreateArgs args{GRANULA_ABI_VERSION, descriptor_.id, text.c_str(), log};
    char error[512] = {0};
    granula::Plugin* plugin = descriptor_.create(&args, error, sizeof error);
    if (!plugin) throw std::runtime_error(error);
    const auto destroy = descriptor_.destroy;
    return std::shared_ptr<granula::Plugin>(plugin, [destroy](granula::Plugin* p) { destroy(p); });
  }

 private:
  boost::dll::shared_library library_;
  const granula::Descriptor& descriptor_;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every ```json block under "## Usage" of a README (at least one).
inline std::vector<nlohmann::json> readme_usage_snippets(const std::filesystem::path& readme) {
  const std::string text = read_text(readme);
  const std::size_t usage = text.find("\n## Usage");
  if (usage == std::string::npos) throw std::runtime_error(readme.string() + ": no '## Usage' section");
  const std::size_t next_section = std::min(text.find("\n## ", usage + 1), text.size());
  std::vector<nlohmann::json> snippets;
  for (std::size_t open = text.find("```json\n", usage); open < next_section; open = text.find("```json\n", open + 1)) {
    const std::size_t begin = open + 8;
    const std::size_t end = text.find("```", begin);
    snippets.push_back(nlohmann::json::parse(text.substr(begin, end - begin)));
  }
  if (snippets.empty()) throw std::runtime_error(readme.string() + ": no ```json block in '## Usage'");
  return snippets;
}

// Conventions every granula plugin schema follows (docs/config.md, STYLE.md):
// draft-07, closed objects, and per property a description, a default that is
// itself valid, a unit and a stated range.
inline void expect_schema_conventions(const nlohmann::json& schema) {
  EXPECT_EQ(schema.value("$schema", ""), "http://json-schema.org/draft-07/schema#");
  EXPECT_EQ(schema.value("type", ""), "object");
  EXPECT_EQ(schema.value("additionalProperties", true), false);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& [key, property] : schema.at("properties").items()) {
    SCOPED_TRACE(key);
    EXPECT_TRUE(property.contains("description"));
    EXPECT_TRUE(property.contains("x-unit"));
    ASSERT_TRUE(property.contains("default"));
    const bool has_range = property.contains("enum") || property.contains("minimum") ||
                           property.contains("pattern") || property.contains("items");
    EXPECT_TRUE(has_range) << "no enum, minimum, pattern or items constraint";
    defaults[key] = property["default"];
  }
  EXPECT_EQ(schema_errors(schema, defaults), std::vector<std::string>{});
  EXPECT_EQ(schema_errors(schema, nlohmann::json::object()), std::vector<std::string>{});
}

// The README's Usage snippets are pipeline entries of this plugin with valid
// params, and its Parameters section names every schema property.
inline void expect_readme_matches(const std::filesystem::path& readme, const nlohmann::json& schema,
                                  const std::string& id) {
  for (const nlohmann::json& entry : readme_usage_snippets(readme)) {
    EXPECT_EQ(entry.value("plugin", ""), id) << entry.dump();
    ASSERT_TRUE(entry.contains("params")) << entry.dump();
    EXPECT_EQ(schema_errors(schema, entry["params"]), std::vector<std::string>{}) << entry.dump();
  }
  const std::string text = read_text(readme);
  const std::size_t parameters = text.find("\n## Parameters");
  ASSERT_NE(parameters, std::string::npos);
  const std::string section = text.substr(parameters, text.find("\n## ", parameters + 1) - parameters);
  for (const auto& [key, property] : schema.at("properties").items()) {
    EXPECT_NE(section.find("| `" + key + "` |"), std::string::npos) << key << " missing from Parameters";
  }
}

// A fresh, empty folder for one test's output, under GRANULA_WRITER_TEST_OUT if
// set (vtk_reader_check.py uses its own, so that it never races a parallel ctest).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const char* root = std::getenv("GRANULA_WRITER_TEST_OUT");
  const std::filesystem::path dir =
      (root && *root ? std::filesystem::path(root) : std::filesystem::path(GRANULA_TEST_BINARY_DIR) / "out") / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace writer_test
