// SPDX-License-Identifier: MIT
// Saving and restoring a Simulation between steps, for checkpoints
// (docs/checkpoints.md). The continued run must be bitwise identical to an
// uninterrupted one, so everything that lasts from one step to the next and
// decides what a later step computes is saved, not rebuilt: the store with its
// forces (the next half kick reads them), the neighbour list with its
// reference positions, cell binning and inner list (they decide when the next
// rebuild and re-sort happen, which orders the sums), the history pools and
// their free lists (slot order), the wall candidates and their ended contacts,
// the deferred edits, the guard's running maxima and the counters. Scratch
// buffers that every use overwrites are not saved. Each plugin saves its own.
#include <fmt/format.h>

#include "io/checkpoint_file.hpp"
#include "io/state_buffer.hpp"
#include "sim/plugin_accounting.hpp"
#include "sim/simulation.hpp"
#include "sim/simulation_interfaces.hpp"

namespace granula::kernel {

namespace {

// A tag before each part, so a checkpoint that does not match this build's
// layout stops at the first part that differs, with its name.
void tag(StateWriter& w, const char* name) { w.write_string(name); }
void expect(StateReader& r, const char* name) {
  const std::string got = r.read_string();
  if (got != name)
    throw std::runtime_error(fmt::format("the kernel state has \"{}\" where \"{}\" was expected", got, name));
}
template <class T>
void same(const T& saved, const T& now, const std::string& what) {
  if (saved != now) throw std::runtime_error(fmt::format("{}: the checkpoint has {}, this scene {}", what, saved, now));
}

}  // namespace

struct StateAccess {
  static void save(StateWriter& w, const HistoryStore& h) {
    w.write<std::uint64_t>(h.fields_.size());
    for (const auto& f : h.fields_) {
      w.write_string(f.name);
      w.write<std::int32_t>(f.width);
    }
    w.write<std::uint64_t>(h.slots_);
    for (std::size_t k = 0; k < h.fields_.size(); ++k) {
      const std::size_t n = h.slots_ * static_cast<std::size_t>(h.fields_[k].width);
      w.write_bytes(h.data_[k].data(), n * sizeof(double));
    }
    w.write_bytes(h.active_.data(), h.slots_);
  }
  static void restore(StateReader& r, HistoryStore& h, const char* what) {
    same<std::uint64_t>(r.read<std::uint64_t>(), h.fields_.size(), fmt::format("{} history fields", what));
    for (const auto& f : h.fields_) {
      same<std::string>(r.read_string(), f.name, fmt::format("{} history field", what));
      same<std::int32_t>(r.read<std::int32_t>(), f.width, fmt::format("{} history field {} width", what, f.name));
    }
    const auto slots = r.read<std::uint64_t>();
    if (slots > r.remaining()) throw std::runtime_error(fmt::format("{} history: {} slots in a short section", what, slots));
    h.resize(static_cast<std::size_t>(slots));
    for (std::size_t k = 0; k < h.fields_.size(); ++k) {
      const std::size_t n = h.slots_ * static_cast<std::size_t>(h.fields_[k].width);
      r.read_bytes(h.data_[k].data(), n * sizeof(double));
    }
    r.read_bytes(h.active_.data(), h.slots_);
  }

  static void save(StateWriter& w, const HistoryPool& p) {
    save(w, p.store_);
    w.write_vector(p.free_);
  }
  static void restore(StateReader& r, HistoryPool& p) {
    restore(r, p.store_, "pair");
    r.read_vector(p.free_);
  }

  static void save(StateWriter& w, const NeighborList& n) {
    w.write(n.cell_);
    w.write(n.nx_), w.write(n.ny_), w.write(n.nz_);
    w.write(n.inv_cell_);
    w.write_vector(n.cell_of_), w.write_vector(n.cell_start_), w.write_vector(n.cell_items_);
    w.write_vector(n.offsets_), w.write_vector(n.neighbors_), w.write_vector(n.reference_);
    w.write(n.built_range_), w.write(n.rebuilds_);
    w.write_vector(n.inner_offsets_), w.write_vector(n.inner_j_), w.write_vector(n.inner_k_);
    w.write_vector(n.inner_reference_);
    w.write(n.inner_built_range_), w.write(n.inner_rebuilds_);
    w.write_vector(n.slot_of_);
    w.write_vector(n.prev_offsets_), w.write_vector(n.prev_neighbors_), w.write_vector(n.prev_slot_of_);
    w.write(n.prev_is_current_);
    save(w, n.history_);
  }
  static void restore(StateReader& r, NeighborList& n) {
    n.cell_ = r.read<double>();
    n.nx_ = r.read<int>(), n.ny_ = r.read<int>(), n.nz_ = r.read<int>();
    n.inv_cell_ = r.read<Vec3>();
    r.read_vector(n.cell_of_), r.read_vector(n.cell_start_), r.read_vector(n.cell_items_);
    r.read_vector(n.offsets_), r.read_vector(n.neighbors_), r.read_vector(n.reference_);
    n.built_range_ = r.read<double>(), n.rebuilds_ = r.read<std::uint64_t>();
    r.read_vector(n.inner_offsets_), r.read_vector(n.inner_j_), r.read_vector(n.inner_k_);
    r.read_vector(n.inner_reference_);
    n.inner_built_range_ = r.read<double>(), n.inner_rebuilds_ = r.read<std::uint64_t>();
    r.read_vector(n.slot_of_);
    r.read_vector(n.prev_offsets_), r.read_vector(n.prev_neighbors_), r.read_vector(n.prev_slot_of_);
    n.prev_is_current_ = r.read<bool>();
    restore(r, n.history_);
  }

  static void save(StateWriter& w, const WallSet& s) {
    w.write<std::uint64_t>(s.fields_.size());
    for (std::size_t k = 0; k < s.fields_.size(); ++k) {
      w.write_string(s.field_names_[k]);
      w.write_vector(s.fields_[k]);
    }
    w.write(s.time_);
    save(w, s.history_);
    w.write_vector(s.offsets_), w.write_vector(s.elements_), w.write_vector(s.rows_), w.write_vector(s.ended_);
    w.write_vector(s.ref_x_), w.write_vector(s.ref_r_);
    w.write(s.ref_time_), w.write(s.built_range_), w.write(s.built_skin_);
    w.write(s.built_), w.write(s.force_rebuild_), w.write(s.remap_pending_);
    w.write_vector(s.pending_old_of_new_);
    w.write(s.stats_);
  }
  static void restore(StateReader& r, WallSet& s) {
    same<std::uint64_t>(r.read<std::uint64_t>(), s.fields_.size(), "wall fields");
    for (std::size_t k = 0; k < s.fields_.size(); ++k) {
      same<std::string>(r.read_string(), s.field_names_[k], "wall field");
      std::vector<double> v = r.read_vector<double>();
      same<std::size_t>(v.size(), s.fields_[k].size(), "wall field " + s.field_names_[k] + " elements");
      s.fields_[k] = std::move(v);
      s.field_pointers_[k] = s.fields_[k].data();
    }
    const double t = r.read<double>();
    restore(r, s.history_, "wall");
    r.read_vector(s.offsets_), r.read_vector(s.elements_), r.read_vector(s.rows_), r.read_vector(s.ended_);
    r.read_vector(s.ref_x_), r.read_vector(s.ref_r_);
    s.ref_time_ = r.read<double>(), s.built_range_ = r.read<double>(), s.built_skin_ = r.read<double>();
    s.built_ = r.read<bool>(), s.force_rebuild_ = r.read<bool>(), s.remap_pending_ = r.read<bool>();
    r.read_vector(s.pending_old_of_new_);
    s.stats_ = r.read<CandidateStats>();
    s.set_time(t);  // poses are functions of time: recomputed, exactly as saved
  }

  static void save(StateWriter& w, const ParticleStore& p) {
    w.write<std::uint64_t>(p.size());
    w.write_vector(p.id), w.write_vector(p.species), w.write_vector(p.material);
    w.write_vector(p.position), w.write_vector(p.velocity), w.write_vector(p.angular_velocity);
    w.write_vector(p.force), w.write_vector(p.torque);
    w.write_vector(p.radius), w.write_vector(p.mass), w.write_vector(p.inertia);
    w.write_vector(p.inv_mass), w.write_vector(p.inv_inertia);
    w.write<std::uint64_t>(p.scalars_.size());
    for (const auto& f : p.scalars_) w.write_string(f.name), w.write(f.initial), w.write_vector(f.data);
    w.write<std::uint64_t>(p.vec3s_.size());
    for (const auto& f : p.vec3s_) w.write_string(f.name), w.write_vector(f.data);
    w.write(p.next_id_);
  }
  static void restore(StateReader& r, ParticleStore& p) {
    const auto n = r.read<std::uint64_t>();
    r.read_vector(p.id), r.read_vector(p.species), r.read_vector(p.material);
    r.read_vector(p.position), r.read_vector(p.velocity), r.read_vector(p.angular_velocity);
    r.read_vector(p.force), r.read_vector(p.torque);
    r.read_vector(p.radius), r.read_vector(p.mass), r.read_vector(p.inertia);
    r.read_vector(p.inv_mass), r.read_vector(p.inv_inertia);
    for (std::size_t size : {p.species.size(), p.material.size(), p.position.size(), p.velocity.size(),
                             p.angular_velocity.size(), p.force.size(), p.torque.size(), p.radius.size(),
                             p.mass.size(), p.inertia.size(), p.inv_mass.size(), p.inv_inertia.size()})
      same<std::size_t>(size, p.id.size(), "particle arrays' lengths");
    same<std::uint64_t>(n, p.id.size(), "particles");
    same<std::uint64_t>(r.read<std::uint64_t>(), p.scalars_.size(), "particle scalar fields");
    for (auto& f : p.scalars_) {
      same<std::string>(r.read_string(), f.name, "particle scalar field");
      f.initial = r.read<double>();
      r.read_vector(f.data);
      same<std::size_t>(f.data.size(), p.id.size(), "particle field " + f.name + " values");
    }
    same<std::uint64_t>(r.read<std::uint64_t>(), p.vec3s_.size(), "particle vector fields");
    for (auto& f : p.vec3s_) {
      same<std::string>(r.read_string(), f.name, "particle vector field");
      r.read_vector(f.data);
      same<std::size_t>(f.data.size(), p.id.size(), "particle field " + f.name + " values");
    }
    p.next_id_ = r.read<std::uint64_t>();
    p.view();  // refreshes the field pointers plugins are handed
  }

  static void save(StateWriter& w, const ObservableMeans& m) { w.write_vector(m.sums_), w.write_vector(m.counts_); }
  static void restore(StateReader& r, ObservableMeans& m) { r.read_vector(m.sums_), r.read_vector(m.counts_); }
};

void save_means(StateWriter& w, const ObservableMeans& m) { StateAccess::save(w, m); }
void restore_means(StateReader& r, ObservableMeans& m) { StateAccess::restore(r, m); }

void Simulation::save_state(CheckpointData& out) const {
  BufferWriter w;
  tag(w, "counters");
  w.write(step_), w.write(time_), w.write(lost_), w.write(particle_steps_), w.write(rebuilds_since_sort_);
  w.write(needs_rebuild_), w.write(pair_batch_total_), w.write(wall_batch_total_), w.write(force_samples_);
  w.write(stage_times_);
  tag(w, "guard");
  w.write(guard_.kinetic_energy_max), w.write(guard_.energy_baseline_pending), w.write(guard_.min_radius);
  w.write(guard_.min_radius_next_id);
  tag(w, "accounting");
  w.write<std::uint64_t>(plugins_.size());
  for (const auto& slot : plugins_) w.write_string(slot.name()), w.write(slot.seconds), w.write(slot.force_sum), w.write(slot.calls);
  tag(w, "store");
  StateAccess::save(w, store_);
  tag(w, "neighbors");
  StateAccess::save(w, neighbors_);
  tag(w, "walls");
  StateAccess::save(w, walls_);
  tag(w, "ended_contacts");
  w.write_vector(ended_);
  tag(w, "deferred_edits");
  const bool edits = deferred_editor_ != nullptr;
  w.write(edits);
  if (edits) {
    w.write_vector(deferred_editor_->inserts);
    w.write_vector(deferred_editor_->values);
    w.write_vector(deferred_editor_->removals);
  }
  tag(w, "end");
  out.sections.push_back({"kernel", 1, std::move(w.bytes())});
  for (const auto& slot : plugins_) {
    const Plugin& p = slot.plugin();
    const int version = p.state_version();
    if (version <= 0) continue;
    BufferWriter pw;
    try {
      p.save_state(pw);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("plugin {} (save_state): {}", slot.name(), e.what()));
    }
    out.sections.push_back({"plugin:" + slot.name(), version, std::move(pw.bytes())});
  }
}

void Simulation::restore_state(const CheckpointData& in) {
  const CheckpointSection* kernel = in.find("kernel");
  if (!kernel) throw std::runtime_error("the checkpoint has no kernel state");
  if (kernel->version != 1)
    throw std::runtime_error(fmt::format("kernel state version {}, this granula reads version 1", kernel->version));
  BufferReader r(kernel->payload, "kernel");
  expect(r, "counters");
  step_ = r.read<std::uint64_t>(), time_ = r.read<double>(), lost_ = r.read<std::uint64_t>();
  particle_steps_ = r.read<std::uint64_t>(), rebuilds_since_sort_ = r.read<std::uint64_t>();
  needs_rebuild_ = r.read<bool>(), pair_batch_total_ = r.read<std::uint64_t>();
  wall_batch_total_ = r.read<std::uint64_t>(), force_samples_ = r.read<std::uint64_t>();
  stage_times_ = r.read<StageTimes>();
  expect(r, "guard");
  guard_.kinetic_energy_max = r.read<double>(), guard_.energy_baseline_pending = r.read<bool>();
  guard_.min_radius = r.read<double>(), guard_.min_radius_next_id = r.read<std::uint64_t>();
  expect(r, "accounting");
  same<std::uint64_t>(r.read<std::uint64_t>(), plugins_.size(), "pipeline plugins");
  for (auto& slot : plugins_) {
    same<std::string>(r.read_string(), slot.name(), "pipeline plugin");
    slot.seconds = r.read<double>(), slot.force_sum = r.read<double>(), slot.calls = r.read<std::uint64_t>();
  }
  expect(r, "store");
  StateAccess::restore(r, store_);
  expect(r, "neighbors");
  StateAccess::restore(r, neighbors_);
  expect(r, "walls");
  StateAccess::restore(r, walls_);
  expect(r, "ended_contacts");
  r.read_vector(ended_);
  expect(r, "deferred_edits");
  deferred_editor_.reset();
  if (r.read<bool>()) {
    deferred_editor_ = std::make_unique<Editor>();
    r.read_vector(deferred_editor_->inserts);
    r.read_vector(deferred_editor_->values);
    r.read_vector(deferred_editor_->removals);
  }
  expect(r, "end");
  if (r.remaining() != 0) throw std::runtime_error(fmt::format("{} bytes after the kernel state", r.remaining()));

  for (auto& slot : plugins_) {
    const std::string name = "plugin:" + slot.name();
    const CheckpointSection* s = in.find(name);
    const int version = slot.plugin().state_version();
    if (version <= 0) {
      if (s) throw std::runtime_error(fmt::format("the checkpoint has state for plugin {}, which keeps none in this build", slot.name()));
      continue;
    }
    if (!s) throw std::runtime_error(fmt::format("the checkpoint has no state for plugin {}", slot.name()));
    BufferReader pr(s->payload, name);
    call_plugin(slot, "restore_state", [&](Plugin& p) { p.restore_state(pr, s->version); });
    if (pr.remaining() != 0)
      throw std::runtime_error(fmt::format("plugin {} (restore_state, version {}) left {} of {} bytes unread", slot.name(),
                                           s->version, pr.remaining(), s->payload.size()));
  }
  for (const auto& s : in.sections) {
    if (s.name == "kernel" || s.name.rfind("plugin:", 0) != 0) continue;
    bool known = false;
    for (const auto& slot : plugins_) known = known || s.name == "plugin:" + slot.name();
    if (!known) throw std::runtime_error(fmt::format("the checkpoint has state for {}, which is not in this pipeline", s.name));
  }
  // The batches are rebuilt by the next step before anything reads them; the
  // pair batch's hold fields and the guard's arming came from initialize().
}

}  // namespace granula::kernel
