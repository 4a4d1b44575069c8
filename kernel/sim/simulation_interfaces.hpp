// SPDX-License-Identifier: MIT
#pragma once
// The kernel's implementations of the SDK interfaces a plugin is handed
// (Declarations, SetupContext, ParticleEditor, ObservableSink). Private to
// kernel/sim: they reach into Simulation's members.
#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/simulation.hpp"

namespace granula::kernel {

class Simulation::Declarer final : public Declarations {
 public:
  Declarer(Simulation& sim, const std::string& plugin) : sim_(sim), plugin_(plugin) {}

  ParticleScalarId particle_scalar(const char* name, FieldUse use, double initial, const char* unit) override {
    if (use == FieldUse::kRequire) {
      sim_.required_fields_.emplace_back(std::string("particle:") + name, plugin_);
      const ParticleScalarId existing = sim_.store_.find_scalar(name);
      if (existing.valid()) return existing;
    } else {
      // A plugin that requires the field may have created it first, with its
      // own guess of the initial value: the provider's value is the one that
      // counts (the first provider's, if several provide it).
      const std::string key = std::string("particle:") + name;
      const bool provided_before =
          std::find(sim_.provided_fields_.begin(), sim_.provided_fields_.end(), key) != sim_.provided_fields_.end();
      provided(key);
      const ParticleScalarId existing = sim_.store_.find_scalar(name);
      if (existing.valid() && !provided_before) {
        sim_.store_.set_initial(existing, initial);
        return existing;
      }
    }
    return sim_.store_.add_scalar(name, initial, unit ? unit : "");
  }
  ParticleVec3Id particle_vec3(const char* name, FieldUse use, const char* unit) override {
    if (use == FieldUse::kRequire) sim_.required_fields_.emplace_back(std::string("particle:") + name, plugin_);
    else provided(std::string("particle:") + name);
    return sim_.store_.add_vec3(name, unit ? unit : "");
  }
  WallScalarId wall_scalar(const char* name, FieldUse use, double initial, const char* /*unit*/) override {
    if (use == FieldUse::kRequire) sim_.required_fields_.emplace_back(std::string("wall:") + name, plugin_);
    else provided(std::string("wall:") + name);
    return WallScalarId{sim_.walls_.add_scalar_field(name, initial)};
  }
  PairHistoryId pair_history(const char* name, int width, bool antisymmetric) override {
    return sim_.neighbors_.history().add_field(name, width, antisymmetric);
  }
  PairHistoryId wall_history(const char* name, int width) override {
    return sim_.walls_.history().add_field(name, width, false);
  }
  void material_property(const char* name, const char* /*unit*/) override {
    sim_.required_material_props_.emplace_back(name, plugin_);
  }
  ObservableId observable(const char* name, const char* unit) override {
    return sim_.observables_.add(name, unit ? unit : "");
  }
  void changes_particle_mass() override {
    changes_mass_ = true;
    if (PluginSlot* s = slot()) s->changes_mass = true;
  }
  void hold_pairs(PairHistoryId field) override { hold(sim_.pair_holds_, field, sim_.neighbors_.history().fields().size()); }
  void hold_wall_contacts(PairHistoryId field) override {
    hold(sim_.wall_holds_, field, sim_.walls_.history().fields().size());
  }
  void passive_forces() override { passive_ = true; }
  void output_file(const char* name, const char* param) override {
    // The scene builder checks the claims against the kernel's files and each other's.
    if (PluginSlot* s = slot()) s->output_files.push_back({name ? name : "", param ? param : ""});
  }
  bool changes_mass() const { return changes_mass_; }
  bool passive() const { return passive_; }

 private:
  // This plugin's slot (instance names are unique), where what the scene
  // builder checks after declare() is kept.
  PluginSlot* slot() {
    for (auto& s : sim_.plugins_)
      if (s.name() == plugin_) return &s;
    return nullptr;
  }
  void provided(const std::string& key) { sim_.provided_fields_.push_back(key); }
  void hold(std::vector<PairHistoryId>& holds, PairHistoryId field, std::size_t declared) {
    if (!field.valid() || static_cast<std::size_t>(field.index) >= declared)
      throw std::invalid_argument("plugin " + plugin_ + " asked to hold pairs by a history field it has not declared");
    for (const PairHistoryId& h : holds)
      if (h.index == field.index) return;
    holds.push_back(field);
  }
  Simulation& sim_;
  std::string plugin_;
  bool changes_mass_ = false;
  bool passive_ = false;
};

class Simulation::Setup final : public SetupContext {
 public:
  explicit Setup(Simulation& sim) : sim_(sim) {}
  double dt() const override { return sim_.settings_.dt; }
  int material_count() const override { return static_cast<int>(sim_.materials_.materials.size()); }
  const char* material_name(int m) const override { return sim_.materials_.materials.at(static_cast<std::size_t>(m)).name.c_str(); }
  double material_property(int m, const char* name) const override {
    const Material& mat = sim_.materials_.materials.at(static_cast<std::size_t>(m));
    if (std::strcmp(name, "density") == 0) return mat.density;
    const auto v = mat.property(name);
    if (!v) throw std::runtime_error(fmt::format("material '{}' has no property '{}'", mat.name, name));
    return *v;
  }
  int species_count() const override { return static_cast<int>(sim_.materials_.species.size()); }
  SpeciesInfo species(int s) const override {
    const Species& sp = sim_.materials_.species.at(static_cast<std::size_t>(s));
    const Material& mat = sim_.materials_.materials.at(static_cast<std::size_t>(sp.material));
    return SpeciesInfo{sp.name.c_str(), sp.material, mat.density, sp.min_radius, sp.max_radius};
  }
  ParticleView particles() const override { return sim_.store_.view(); }
  WallElementView wall_elements() const override { return sim_.walls_.element_view(); }
  Plugin* find_plugin(const char* name) const override {
    for (auto& slot : sim_.plugins_)
      if (slot.name() == name) return &slot.plugin();
    return nullptr;
  }
  const char* output_dir() const override { return sim_.output_dir_.c_str(); }
  double expected_impact_speed() const override { return sim_.settings_.expected_impact_speed; }
  bool liquid(const char* name, LiquidProperties* out) const override {
    const Liquid* l = sim_.materials_.liquid(name ? name : "");
    if (!l) return false;
    if (out) *out = l->properties;
    return true;
  }
  void domain(Vec3* lo, Vec3* hi) const override {
    if (lo) *lo = sim_.settings_.domain_min;
    if (hi) *hi = sim_.settings_.domain_max;
  }

 private:
  Simulation& sim_;
};

class Simulation::Editor final : public ParticleEditor {
 public:
  std::int64_t insert(const NewParticle& p) override {
    inserts.push_back(p);
    return static_cast<std::int64_t>(inserts.size() - 1);
  }
  void set_scalar(std::int64_t ticket, ParticleScalarId field, double value) override {
    values.push_back({ticket, field, value});
  }
  void remove(std::size_t index) override { removals.push_back(index); }
  bool empty() const { return inserts.empty() && removals.empty(); }
  // Takes over another editor's edits; its tickets shift past ours.
  void append(Editor&& other) {
    const auto shift = static_cast<std::int64_t>(inserts.size());
    inserts.insert(inserts.end(), other.inserts.begin(), other.inserts.end());
    removals.insert(removals.end(), other.removals.begin(), other.removals.end());
    for (Value v : other.values) {
      v.ticket += shift;
      values.push_back(v);
    }
  }

  struct Value { std::int64_t ticket; ParticleScalarId field; double value; };
  std::vector<NewParticle> inserts;
  std::vector<Value> values;
  std::vector<std::size_t> removals;
};

class ObservableWriter final : public ObservableSink {
 public:
  explicit ObservableWriter(std::vector<double>& values) : values_(values) {}
  void set(ObservableId id, double value) override {
    if (id.valid() && static_cast<std::size_t>(id.index) < values_.size()) values_[static_cast<std::size_t>(id.index)] = value;
  }
  void add(ObservableId id, double value) override {
    if (id.valid() && static_cast<std::size_t>(id.index) < values_.size()) values_[static_cast<std::size_t>(id.index)] += value;
  }

 private:
  std::vector<double>& values_;
};

}  // namespace granula::kernel
