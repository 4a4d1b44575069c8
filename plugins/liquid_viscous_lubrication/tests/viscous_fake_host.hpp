// SPDX-License-Identifier: MIT
#pragma once
// What the plugin tests need from a kernel beyond contact_common's fake host:
// declarations that record fields and observables (and hand out valid ids),
// history storage with a bridge volume per slot, an observable sink, and the
// loaded plugin as an owning pointer.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contact_common/testing/fake_host.hpp"
#include "granula/granula.hpp"

namespace granula::viscous::testing {

class RecordingDeclarations final : public Declarations {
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
  std::vector<std::string> observables;
  std::vector<std::string> material_properties;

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

// One array per declared history, `slots` slots each, zeroed.
class Histories {
 public:
  Histories(const RecordingDeclarations& d, std::size_t slots) {
    for (const auto& h : d.histories) data_.emplace_back(slots * static_cast<std::size_t>(h.width), 0.0);
    for (auto& v : data_) pointers_.push_back(v.data());
  }
  HistoryArrays arrays() { return {pointers_.data()}; }
  std::vector<double>& field(std::size_t index) { return data_.at(index); }

 private:
  std::vector<std::vector<double>> data_;
  std::vector<double*> pointers_;
};

class RecordingSink final : public ObservableSink {
 public:
  std::map<int, double> values;
  void set(ObservableId id, double value) override { values[id.index] = value; }
};

struct PluginDeleter {
  const Descriptor* d;
  void operator()(Plugin* p) const { d->destroy(p); }
};
using PluginPtr = std::unique_ptr<Plugin, PluginDeleter>;

inline const std::string& library_path() {
  static const std::string path = std::string(GRANULA_TEST_PLUGIN_DIR) + "/liquid_viscous_lubrication.so";
  return path;
}

}  // namespace granula::viscous::testing
