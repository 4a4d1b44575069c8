// SPDX-License-Identifier: MIT
#pragma once
// A stand-in for the kernel, for layer-1 tests of a built capillary plugin: it
// records what the plugin declares (pair and wall histories kept apart, as the
// kernel keeps them), owns the bridge histories, builds pair and wall batches
// by hand, and collects observables.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contact_common/testing/fake_host.hpp"
#include "granula/granula.hpp"
#include "liquid_bridges/bridge_state.hpp"

namespace granula::liquid::testing {

class RecordingDeclarations final : public Declarations {
 public:
  struct History {
    std::string name;
    int width;
    bool antisymmetric;
  };
  std::vector<History> pair_histories, wall_histories;
  std::vector<std::string> required_particle_fields, provided_particle_fields, observables;

  ParticleScalarId particle_scalar(const char* name, FieldUse use, double, const char*) override {
    (use == FieldUse::kRequire ? required_particle_fields : provided_particle_fields).push_back(name);
    return {};
  }
  ParticleVec3Id particle_vec3(const char* name, FieldUse use, const char*) override {
    (use == FieldUse::kRequire ? required_particle_fields : provided_particle_fields).push_back(name);
    return {};
  }
  WallScalarId wall_scalar(const char*, FieldUse, double, const char*) override { return {}; }
  PairHistoryId pair_history(const char* name, int width, bool antisymmetric) override {
    pair_histories.push_back({name, width, antisymmetric});
    return {static_cast<std::int32_t>(pair_histories.size() - 1), width};
  }
  PairHistoryId wall_history(const char* name, int width) override {
    wall_histories.push_back({name, width, false});
    return {static_cast<std::int32_t>(wall_histories.size() - 1), width};
  }
  void material_property(const char*, const char*) override {}
  ObservableId observable(const char* name, const char*) override {
    observables.push_back(name);
    return {static_cast<std::int32_t>(observables.size() - 1)};
  }
};

using RecordingSink = contact::testing::FakeSink;

// History arrays for `slots` slots of each declared field.
class HistoryTable {
 public:
  HistoryTable(const std::vector<RecordingDeclarations::History>& fields, std::size_t slots) {
    for (const auto& h : fields) data_.emplace_back(slots * static_cast<std::size_t>(h.width), 0.0);
    for (auto& v : data_) pointers_.push_back(v.data());
  }
  HistoryArrays arrays() { return {pointers_.data()}; }
  std::vector<double>& field(std::size_t index) { return data_.at(index); }

 private:
  std::vector<std::vector<double>> data_;
  std::vector<double*> pointers_;
};

// A pair or wall entry as a test states it.
struct Entry {
  double r_i;         // radius of i (or of the particle at a wall), m
  double r_j;         // radius of j (unused at a wall), m
  double gap;         // surface gap, m
  double volume;      // bridge volume in the history, m^3 (0: no bridge)
  Vec3 normal;        // unit, from i to j (or to the wall)
  Vec3 force_before;  // what the batch's force already holds (plugins accumulate)
};

// Pair and wall batches over fresh particles: pair k is particles (2k, 2k+1),
// wall contact k is particle k; slot k is entry k.
struct Batches {
  std::vector<double> radius, mass, inertia;
  std::vector<Vec3> zero3;
  std::vector<std::int32_t> i, j, particle, element, slot;
  std::vector<double> gap;
  std::vector<Vec3> normal, v_rel, force, torque_i, torque_j, wall_w;
  std::unique_ptr<HistoryTable> history;
  PairBatch pairs;
  WallBatch walls;
  StepContext ctx;

  ParticleView view() {
    ParticleView v;
    v.size = radius.size();
    v.radius = radius.data();
    v.mass = mass.data();
    v.inertia = inertia.data();
    zero3.assign(radius.size(), Vec3{});
    v.position = v.velocity = v.angular_velocity = v.force = v.torque = zero3.data();
    return v;
  }

  void fill(const std::vector<Entry>& entries, bool wall) {
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const Entry& e = entries[k];
      if (wall) {
        particle.push_back(static_cast<std::int32_t>(radius.size()));
        element.push_back(0);
        radius.push_back(e.r_i);
      } else {
        i.push_back(static_cast<std::int32_t>(radius.size()));
        j.push_back(static_cast<std::int32_t>(radius.size() + 1));
        radius.push_back(e.r_i);
        radius.push_back(e.r_j);
      }
      slot.push_back(static_cast<std::int32_t>(k));
      gap.push_back(e.gap);
      normal.push_back(e.normal);
      force.push_back(e.force_before);
    }
    mass.assign(radius.size(), 1.0);
    inertia.assign(radius.size(), 1.0);
    const std::size_t n = entries.size();
    v_rel.assign(n, Vec3{});
    torque_i.assign(n, Vec3{});
    torque_j.assign(n, Vec3{});
    wall_w.assign(n, Vec3{});
  }
};

// Pair entries in a pair batch, with their volumes in the bridge history of
// `d` (the plugin's declarations; the bridge is its first pair history).
inline std::unique_ptr<Batches> make_pair_batch(const RecordingDeclarations& d, const std::vector<Entry>& entries) {
  auto b = std::make_unique<Batches>();
  b->fill(entries, false);
  b->history = std::make_unique<HistoryTable>(d.pair_histories, entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) b->history->field(0)[k * BridgeLayout::kWidth + BridgeLayout::kVolume] = entries[k].volume;
  PairBatch& p = b->pairs;
  p.size = entries.size();
  p.i = b->i.data();
  p.j = b->j.data();
  p.slot = b->slot.data();
  p.normal = b->normal.data();
  p.gap = b->gap.data();
  p.v_rel = b->v_rel.data();
  p.force = b->force.data();
  p.torque_i = b->torque_i.data();
  p.torque_j = b->torque_j.data();
  p.history = b->history->arrays();
  b->ctx.particles = b->view();
  b->ctx.dt = 1e-6;
  return b;
}

inline std::unique_ptr<Batches> make_wall_batch(const RecordingDeclarations& d, const std::vector<Entry>& entries) {
  auto b = std::make_unique<Batches>();
  b->fill(entries, true);
  b->history = std::make_unique<HistoryTable>(d.wall_histories, entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) b->history->field(0)[k * BridgeLayout::kWidth + BridgeLayout::kVolume] = entries[k].volume;
  WallBatch& w = b->walls;
  w.size = entries.size();
  w.particle = b->particle.data();
  w.element = b->element.data();
  w.slot = b->slot.data();
  w.normal = b->normal.data();
  w.gap = b->gap.data();
  w.v_rel = b->v_rel.data();
  w.wall_angular_velocity = b->wall_w.data();
  w.force = b->force.data();
  w.torque = b->torque_i.data();
  w.history = b->history->arrays();
  b->ctx.particles = b->view();
  b->ctx.dt = 1e-6;
  return b;
}

// A deterministic unit vector for entry k (normals in every direction).
inline Vec3 unit_vector(std::size_t k) {
  const double a = 0.7 + 2.399963 * static_cast<double>(k);  // golden-angle spiral
  const double z = 1.0 - 2.0 * (static_cast<double>(k % 97) + 0.5) / 97.0;
  const double s = std::sqrt(1.0 - z * z);
  return {s * std::cos(a), s * std::sin(a), z};
}

using contact::testing::PluginDeleter;
using contact::testing::PluginPtr;

}  // namespace granula::liquid::testing
