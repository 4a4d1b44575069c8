// SPDX-License-Identifier: MIT
#pragma once
// A minimal stand-in for the kernel, for plugin tests that load a built contact
// plugin and drive it through its Plugin interface: it records declarations,
// answers setup queries from a small table, and owns the history arrays.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/dll/shared_library.hpp>
#include <nlohmann/json.hpp>

#include "granula/granula.hpp"

namespace granula::contact::testing {

struct FakeMaterial {
  std::string name;
  std::map<std::string, double> properties;
};

struct FakeSpecies {
  std::string name;
  int material = 0;
  double density = 0.0;
  double radius = 0.0;
};

// Records what a plugin declares. Pair and wall histories share one numbering
// here (the kernel keeps them in separate stores), so FakeHistory can serve both.
class FakeDeclarations final : public Declarations {
 public:
  struct Scalar {
    std::string name;
    FieldUse use;
    std::string unit;
  };
  struct History {
    std::string name;
    int width;
    bool antisymmetric;
    bool wall;
  };
  std::vector<Scalar> scalars;
  std::vector<History> histories;
  std::vector<std::string> material_properties;
  std::vector<std::string> observables;

  ParticleScalarId particle_scalar(const char* name, FieldUse use, double, const char* unit) override {
    scalars.push_back({name, use, unit});
    return {static_cast<std::int32_t>(scalars.size() - 1)};
  }
  ParticleVec3Id particle_vec3(const char*, FieldUse, const char*) override { return {}; }
  WallScalarId wall_scalar(const char*, FieldUse, double, const char*) override { return {}; }
  PairHistoryId pair_history(const char* name, int width, bool antisymmetric) override {
    histories.push_back({name, width, antisymmetric, false});
    return {static_cast<std::int32_t>(histories.size() - 1), width};
  }
  PairHistoryId wall_history(const char* name, int width) override {
    histories.push_back({name, width, false, true});
    return {static_cast<std::int32_t>(histories.size() - 1), width};
  }
  void material_property(const char* name, const char*) override { material_properties.push_back(name); }
  ObservableId observable(const char* name, const char*) override {
    observables.push_back(name);
    return {static_cast<std::int32_t>(observables.size() - 1)};
  }
};

// Collects observables by id.
class FakeSink final : public ObservableSink {
 public:
  std::map<std::int32_t, double> values;
  void set(ObservableId id, double value) override { values[id.index] = value; }
  void add(ObservableId id, double value) override { values[id.index] += value; }
};

class FakeSetup final : public SetupContext {
 public:
  std::vector<FakeMaterial> materials;
  std::vector<FakeSpecies> species_list;
  std::vector<std::int32_t> wall_materials;  // one per wall element
  double dt_ = 1e-6;
  double impact_speed = 5.0;

  double dt() const override { return dt_; }
  int material_count() const override { return static_cast<int>(materials.size()); }
  const char* material_name(int m) const override { return materials.at(m).name.c_str(); }
  double material_property(int m, const char* name) const override {
    const auto it = materials.at(m).properties.find(name);
    if (it == materials.at(m).properties.end()) {
      throw std::runtime_error("material '" + materials.at(m).name + "' lacks '" + name + "'");
    }
    return it->second;
  }
  int species_count() const override { return static_cast<int>(species_list.size()); }
  SpeciesInfo species(int s) const override {
    const FakeSpecies& f = species_list.at(s);
    return {f.name.c_str(), f.material, f.density, f.radius, f.radius};
  }
  ParticleView particles() const override { return {}; }
  WallElementView wall_elements() const override {
    WallElementView v;
    v.size = wall_materials.size();
    v.material = wall_materials.data();
    return v;
  }
  Plugin* find_plugin(const char*) const override { return nullptr; }
  const char* output_dir() const override { return "."; }
  double expected_impact_speed() const override { return impact_speed; }
  bool liquid(const char* name, LiquidProperties* out) const override {
    const auto it = liquids.find(name ? name : "");
    if (it == liquids.end()) return false;
    if (out) *out = it->second;
    return true;
  }
  void domain(Vec3* lo, Vec3* hi) const override {
    if (lo) *lo = domain_min;
    if (hi) *hi = domain_max;
  }
  std::map<std::string, LiquidProperties> liquids;
  Vec3 domain_min{-1, -1, -1}, domain_max{1, 1, 1};
};

class FakeTimeStepReport final : public TimeStepReport {
 public:
  std::vector<std::pair<double, std::string>> limits, time_scales;
  void limit(double dt, const char* what) override { limits.emplace_back(dt, what); }
  void time_scale(double s, const char* what) override { time_scales.emplace_back(s, what); }
};

// History storage for `slots` slots of every declared field.
class FakeHistory {
 public:
  FakeHistory(const FakeDeclarations& d, std::size_t slots) {
    for (const auto& h : d.histories) data_.emplace_back(slots * h.width, 0.0);
    for (auto& v : data_) pointers_.push_back(v.data());
  }
  HistoryArrays arrays() { return {pointers_.data()}; }
  std::vector<double>& field(int index) { return data_.at(index); }

 private:
  std::vector<std::vector<double>> data_;
  std::vector<double*> pointers_;
};

// Owns an instance the library created; the library destroys it.
struct PluginDeleter {
  const Descriptor* d;
  void operator()(Plugin* p) const { d->destroy(p); }
};
using PluginPtr = std::unique_ptr<Plugin, PluginDeleter>;

// A loaded plugin library and its descriptor.
struct LoadedPlugin {
  boost::dll::shared_library library;
  const Descriptor* descriptor = nullptr;
};

inline LoadedPlugin load_plugin(const std::string& file) {
  LoadedPlugin p;
  p.library = boost::dll::shared_library(file);
  p.descriptor = &p.library.get_alias<const Descriptor>(GRANULA_PP_STR(GRANULA_DESCRIPTOR_SYMBOL));
  return p;
}

// Creates an instance; throws with the plugin's own message on failure.
inline Plugin* create_instance(const Descriptor& d, const nlohmann::json& params) {
  const std::string text = params.dump();
  const CreateArgs args{GRANULA_ABI_VERSION, d.id, text.c_str(), nullptr};
  char error[512] = {};
  Plugin* p = d.create(&args, error, sizeof error);
  if (!p) throw std::runtime_error(error);
  return p;
}

}  // namespace granula::contact::testing
