// SPDX-License-Identifier: MIT
#include "sim/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "sim/integrator.hpp"
#include "sim/plugin_accounting.hpp"
#include "sim/run.hpp"
#include "sim/simulation_interfaces.hpp"
#include "sim/wall_forces.hpp"

namespace granula::kernel {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

ObservableId ObservableTable::add(const std::string& name, const std::string& unit) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return ObservableId{static_cast<std::int32_t>(k)};
  names.push_back(name);
  units.push_back(unit);
  values.push_back(0.0);
  return ObservableId{static_cast<std::int32_t>(names.size() - 1)};
}

// ---- set-up -----------------------------------------------------------------

Simulation::Simulation(SimulationSettings settings) : settings_(std::move(settings)) {
  neighbors_.configure(settings_.domain_min, settings_.domain_max, settings_.skin,
                       settings_.inner_skin_fraction * settings_.skin);
  walls_.set_threads(settings_.threads);
  static const char* kCore[][2] = {{"n_particles", "1"},       {"kinetic_energy", "J"}, {"rotational_energy", "J"},
                                   {"mean_speed", "m/s"},      {"mean_contact_force", "N"}, {"n_contacts", "1"},
                                   {"n_wall_contacts", "1"},   {"mean_wall_contact_force", "N"},
                                   {"particles_lost", "1"}};
  for (const auto& c : kCore) observables_.add(c[0], c[1]);
  if (settings_.contact_log) {
    pair_record_ = neighbors_.history().add_field("contact_record", ContactRecordLayout::kWidth, false);
    wall_record_ = walls_.history().add_field("contact_record", ContactRecordLayout::kWidth, false);
    pairs_.set_contact_record(pair_record_);
  }
}

Simulation::~Simulation() = default;

void Simulation::add_plugin(std::unique_ptr<PluginInstance> instance, std::unique_ptr<PluginLog> log) {
  PluginSlot slot;
  slot.instance = std::move(instance);
  slot.log = std::move(log);
  roles_ |= slot.instance->roles();
  plugins_.push_back(std::move(slot));
}

void Simulation::declare_plugins() {
  for (auto& slot : plugins_) {
    Declarer d(*this, slot.name());
    call_plugin(slot, "declare", [&](Plugin& p) { p.declare(d); });
    if (d.changes_mass()) mass_change_roles_ |= slot.instance->roles();
    note_energy_input(slot, d.changes_mass(), d.passive());
  }
}

void Simulation::check_needs() {
  std::vector<std::string> problems;
  for (const auto& [field, plugin] : required_fields_) {
    if (std::find(provided_fields_.begin(), provided_fields_.end(), field) == provided_fields_.end()) {
      const auto colon = field.find(':');
      problems.push_back(fmt::format("plugin {} needs the per-{} field '{}', which no plugin in the pipeline provides",
                                     plugin, field.substr(0, colon), field.substr(colon + 1)));
    }
  }
  for (const auto& [prop, plugin] : required_material_props_) {
    for (std::size_t m = 0; m < materials_.materials.size(); ++m) {
      const Material& mat = materials_.materials[m];
      if (!mat.property(prop))
        problems.push_back(fmt::format("/materials/{}: material '{}' lacks '{}', which plugin {} requires; set /materials/{}/{}",
                                       m, mat.name, prop, plugin, m,
                                       (prop == "youngs_modulus" || prop == "poisson_ratio") ? prop : "properties/" + prop));
    }
  }
  if (!problems.empty()) {
    std::string text = fmt::format("{} problem{} with the pipeline's needs:", problems.size(), problems.size() == 1 ? "" : "s");
    for (const auto& p : problems) text += "\n  " + p;
    throw SceneError(text);
  }
}

void Simulation::initialize() {
  check_needs();
  Setup ctx(*this);
  for (auto& slot : plugins_) call_plugin(slot, "setup", [&](Plugin& p) { p.setup(ctx); });
  store_.refresh_inverse_mass(settings_.threads);  // set-up may have set masses (wet particles)
  collect_time_steps();
  walls_.set_time(time_);
  pairs_.set_hold_fields(pair_holds_);
  walls_.set_hold_fields(wall_holds_);
  const Ranges range = interaction_ranges();
  update_neighbors(true, range);
  compute_forces(range);
  arm_stability_guard();
}

// ---- the step -----------------------------------------------------------------

StepContext Simulation::step_context(bool sample) {
  StepContext ctx;
  ctx.step = step_;
  ctx.time = time_;
  ctx.dt = settings_.dt;
  ctx.threads = settings_.threads;
  ctx.particles = store_.view();
  ctx.wall_elements = walls_.element_view();
  ctx.sample_step = sample;
  ctx.scene = &scene_query_;
  return ctx;
}

Simulation::Ranges Simulation::interaction_ranges() const {
  Ranges r;
  // Every plugin is asked: a process that manages pair state (liquid bridges)
  // needs its pairs in the batch too.
  for (const auto& slot : plugins_) {
    r.batch = std::max(r.batch, slot.plugin().interaction_range());
    r.list = std::max(r.list, slot.plugin().held_range());
  }
  r.list = std::max(r.list, r.batch);
  return r;
}

void Simulation::reorder_store(const std::vector<std::int32_t>& new_to_old, std::size_t old_size) {
  std::vector<std::int32_t> old_to_new(old_size, -1);
  for (std::size_t k = 0; k < new_to_old.size(); ++k) old_to_new[static_cast<std::size_t>(new_to_old[k])] = static_cast<std::int32_t>(k);
  store_.reorder(new_to_old);
  neighbors_.remap_particles(old_to_new);
  walls_.remap_particles(old_to_new, new_to_old.size());
  needs_rebuild_ = true;
}

void Simulation::apply_edits(Editor& editor) {
  if (editor.empty()) return;
  const std::size_t old_n = store_.size();
  if (!editor.removals.empty()) {
    std::vector<std::uint8_t> dead(old_n, 0);
    for (std::size_t i : editor.removals)
      if (i < old_n) dead[i] = 1;
    std::vector<std::int32_t> keep;
    keep.reserve(old_n);
    for (std::size_t i = 0; i < old_n; ++i)
      if (!dead[i]) keep.push_back(static_cast<std::int32_t>(i));
    reorder_store(keep, old_n);
  }
  const std::size_t first_new = store_.size();
  for (const NewParticle& p : editor.inserts) {
    if (p.species < 0 || static_cast<std::size_t>(p.species) >= materials_.species.size())
      throw SceneError(fmt::format("a source inserted a particle of unknown species {}", p.species));
    const Species& sp = materials_.species[static_cast<std::size_t>(p.species)];
    const double r = p.radius > 0.0 ? p.radius : sp.max_radius;
    const double m = materials_.materials[static_cast<std::size_t>(sp.material)].density * 4.0 / 3.0 * M_PI * r * r * r;
    store_.append(store_.next_id(), p.species, sp.material, p.position, p.velocity, p.angular_velocity, r, m, 0.4 * m * r * r);
  }
  for (const auto& v : editor.values) {
    const std::size_t idx = first_new + static_cast<std::size_t>(v.ticket);
    if (idx < store_.size() && v.field.valid()) store_.scalar(v.field)[idx] = v.value;
  }
  if (!editor.inserts.empty()) {
    std::vector<std::int32_t> identity(store_.size() - editor.inserts.size());
    for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<std::int32_t>(i);
    neighbors_.remap_particles(identity);
    walls_.remap_particles(identity, store_.size());
  }
  needs_rebuild_ = true;
}

void Simulation::remove_outside_domain() {
  const Vec3 lo = settings_.domain_min, hi = settings_.domain_max;
  auto inside = [&](const Vec3& x) {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  };
  const std::size_t n = store_.size();
  if (std::all_of(store_.position.begin(), store_.position.end(), inside)) return;
  std::vector<std::int32_t> keep;
  keep.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (inside(store_.position[i])) keep.push_back(static_cast<std::int32_t>(i));
  check_lost(keep, n);
  lost_ += n - keep.size();
  reorder_store(keep, n);
}

void Simulation::update_neighbors(bool force, const Ranges& ranges) {
  const auto t0 = Clock::now();
  const std::size_t n = store_.size();
  const double range = ranges.list;
  NeighborList::RebuildNeed need;
  if (force || needs_rebuild_) need.list = need.inner = true;
  else need = neighbors_.check(store_.position.data(), n, range, ranges.batch, settings_.threads);
  const bool rebuild = need.list;
  if (rebuild) {
    remove_outside_domain();
    if (settings_.sort_every_rebuilds > 0 && ++rebuilds_since_sort_ >= static_cast<std::uint64_t>(settings_.sort_every_rebuilds) &&
        neighbors_.cell_order().size() == store_.size()) {
      rebuilds_since_sort_ = 0;
      const std::vector<std::int32_t> order = neighbors_.cell_order();
      reorder_store(order, store_.size());
    }
    neighbors_.build(store_.position.data(), store_.radius.data(), store_.size(), range, settings_.threads, ranges.batch);
    needs_rebuild_ = false;
  } else if (need.inner) {
    neighbors_.build_inner(store_.position.data(), store_.radius.data(), ranges.batch, settings_.threads);
  }
  walls_.update_candidates(store_.position.data(), store_.radius.data(), store_.size(), range, settings_.skin, rebuild);
  stage_times_.neighbor += seconds_since(t0);
}

void Simulation::compute_forces(const Ranges& ranges) {
  const double range = ranges.batch;
  const std::size_t n = store_.size();
  Vec3* f = store_.force.data();
  Vec3* t = store_.torque.data();
  zero_forces(store_, settings_.threads);
  const bool sample = is_accounting_sample(step_, settings_.sample_every);
  force_samples_ += sample ? 1 : 0;
  StepContext ctx = step_context(sample);

  auto t0 = Clock::now();
  pairs_.build(neighbors_, ctx.particles, range, time_, settings_.threads, ended_);
  stage_times_.pair_geometry += seconds_since(t0);
  t0 = Clock::now();
  walls_.find_contacts(store_.position.data(), store_.velocity.data(), store_.angular_velocity.data(), store_.radius.data(),
                       n, range, wall_contacts_, ranges.list);
  stage_times_.wall_contacts += seconds_since(t0);
  pair_batch_total_ += pairs_.size();
  wall_batch_total_ += wall_contacts_.size();

  PairBatch pb = pairs_.batch(neighbors_);
  WallBatch wb = wall_contacts_.batch(walls_.history().arrays());
  for (auto& slot : plugins_) {
    if (slot.has(kRolePairForce) && pb.size > 0)
      call_force_plugin(slot, "pair_forces", sample, pb.force, pb.size, [&](Plugin& p) { p.pair_forces(ctx, pb); });
    if (slot.has(kRoleWallForce) && wb.size > 0)
      call_force_plugin(slot, "wall_forces", sample, wb.force, wb.size, [&](Plugin& p) { p.wall_forces(ctx, wb); });
  }
  t0 = Clock::now();
  pairs_.scatter(f, t, n);
  scatter_wall_forces(wall_contacts_, f, t, settings_.threads);
  pairs_.update_records(neighbors_);
  track_wall_contacts(wall_contacts_, walls_.history(), wall_record_, walls_, store_.id.data(), time_, ended_);
  stage_times_.scatter += seconds_since(t0);
  // Body forces last, straight into the particle arrays.
  for (auto& slot : plugins_)
    if (slot.has(kRoleBodyForce))
      call_force_plugin(slot, "body_forces", sample, f, n, [&](Plugin& p) { p.body_forces(ctx); });
  if (roles_ & kRoleProcess) {
    t0 = Clock::now();
    Editor editor;
    for (auto& slot : plugins_)
      if (slot.has(kRoleProcess)) call_plugin(slot, "after_forces", [&](Plugin& p) { p.after_forces(ctx, pb, wb, editor); });
    defer_edits(std::move(editor));
    if (mass_change_roles_ & kRoleProcess) store_.refresh_inverse_mass(settings_.threads);
    stage_times_.processes += seconds_since(t0);
  }
}

template <class F>
void Simulation::call_force_plugin(PluginSlot& slot, const char* stage, bool sample, const Vec3* forces, std::size_t n,
                                  F&& call) {
  // On sample steps, the plugin's share of force is what it added to the array.
  if (sample) snapshot_.assign(forces, forces + n);
  call_plugin(slot, stage, std::forward<F>(call));
  if (sample)
    for (std::size_t k = 0; k < n; ++k) slot.force_sum += norm(forces[k] - snapshot_[k]);
}

void Simulation::defer_edits(Editor&& editor) {
  if (editor.empty()) return;
  if (!deferred_editor_) deferred_editor_ = std::make_unique<Editor>();
  deferred_editor_->append(std::move(editor));
}

double Simulation::kick(bool drift, bool probe_finite) {
  const auto t0 = Clock::now();
  const double probe = half_kick(store_, settings_.dt, drift, settings_.threads, probe_finite);
  stage_times_.integration += seconds_since(t0);
  return probe;
}

void Simulation::step() {
  if (guard_.energy_baseline_pending) take_energy_baseline();
  // 1. sources and sinks (and edits processes asked for last step)
  auto t0 = Clock::now();
  {
    Editor editor;
    StepContext ctx = step_context(false);
    for (auto& slot : plugins_)
      if (slot.has(kRoleSource)) call_plugin(slot, "sources", [&](Plugin& p) { p.sources(ctx, editor); });
    if (deferred_editor_) {
      apply_edits(*deferred_editor_);
      deferred_editor_.reset();
    }
    apply_edits(editor);
    // Appended particles got their inverses on insertion; in-place changes of
    // mass need a refresh (declared by the plugin that makes them).
    if (mass_change_roles_ & kRoleSource) store_.refresh_inverse_mass(settings_.threads);
  }
  stage_times_.sources += seconds_since(t0);
  // 2. first half kick and drift; walls follow their motion exactly.
  // The guard checks at the end of every check_every-th step; the kicks sum
  // what they update for its non-finite check. Sources and processes may have
  // edited the state since the last check: it sees that before the neighbour
  // search does.
  const bool check = settings_.guard.enabled && (step_ + 1) % settings_.guard.check_every == 0;
  const bool edited = (roles_ & (kRoleSource | kRoleProcess)) != 0;
  const double drifted = kick(/*drift=*/true, check && edited);
  if (!std::isfinite(drifted)) check_non_finite(step_ + 1);
  // Time from the step count, not by accumulation, so it does not drift.
  time_ = static_cast<double>(step_ + 1) * settings_.dt;
  walls_.set_time(time_);
  // 3.-4. neighbours, geometry, forces
  const Ranges range = interaction_ranges();
  update_neighbors(false, range);
  ++step_;
  compute_forces(range);
  // 5. second half kick, then processes after integration
  const double kicked = kick(/*drift=*/false, check);
  if (roles_ & kRoleProcess) {
    t0 = Clock::now();
    Editor editor;
    StepContext ctx = step_context(false);
    for (auto& slot : plugins_)
      if (slot.has(kRoleProcess)) call_plugin(slot, "after_integration", [&](Plugin& p) { p.after_integration(ctx, editor); });
    defer_edits(std::move(editor));
    if (mass_change_roles_ & kRoleProcess) store_.refresh_inverse_mass(settings_.threads);
    stage_times_.processes += seconds_since(t0);
  }
  particle_steps_ += store_.size();
  if (check) {
    t0 = Clock::now();
    if (!std::isfinite(kicked)) check_non_finite(step_);
    check_stability();
    stage_times_.stability_guard += seconds_since(t0);
  }
}

// ---- observation and output -------------------------------------------------------

const ObservableTable& Simulation::observe() {
  const std::size_t n = store_.size();
  double ke = 0.0, ker = 0.0, speed = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v2 = norm2(store_.velocity[i]);
    ke += 0.5 * store_.mass[i] * v2;
    ker += 0.5 * store_.inertia[i] * norm2(store_.angular_velocity[i]);
    speed += std::sqrt(v2);
  }
  const auto pt = pairs_.totals();
  const auto wt = wall_totals(wall_contacts_);
  auto& val = observables_.values;
  std::fill(val.begin(), val.end(), 0.0);
  val[0] = static_cast<double>(n);
  val[1] = ke;
  val[2] = ker;
  val[3] = n ? speed / static_cast<double>(n) : 0.0;
  val[4] = pt.contacts ? pt.force_sum / static_cast<double>(pt.contacts) : 0.0;
  val[5] = static_cast<double>(pt.contacts);
  val[6] = static_cast<double>(wt.contacts);
  val[7] = wt.contacts ? wt.force_sum / static_cast<double>(wt.contacts) : 0.0;
  val[8] = static_cast<double>(lost_);
  ObservableWriter sink(val);
  StepContext ctx = step_context(false);
  for (auto& slot : plugins_) call_plugin(slot, "observe", [&](Plugin& p) { p.observe(ctx, sink); });
  return observables_;
}

void Simulation::write_outputs(std::int32_t frame, bool final) {
  const auto t0 = Clock::now();
  if (!(roles_ & kRoleWriter)) return;
  OutputView out = output_view(frame, final);
  for (auto& slot : plugins_) {
    if (!slot.has(kRoleWriter)) continue;
    call_plugin(slot, final ? "finish" : "write", [&](Plugin& p) {
      if (final) p.finish(out.context);
      else p.write(out.context);
    });
  }
  stage_times_.output += seconds_since(t0);
}

Simulation::OutputView Simulation::output_view(std::int32_t frame, bool final) {
  OutputView out;
  for (const auto& sp : materials_.species) out.species_names.push_back(sp.name.c_str());
  for (const auto& f : store_.scalar_fields()) out.scalar_names.push_back(f.name.c_str());
  for (const auto& f : store_.vec3_fields()) out.vec3_names.push_back(f.name.c_str());
  for (const auto& name : walls_.scalar_field_names()) out.wall_scalar_names.push_back(name.c_str());
  for (const auto& name : observables_.names) out.observable_names.push_back(name.c_str());
  out.surfaces = walls_.surfaces(settings_.domain_min, settings_.domain_max);
  OutputContext& c = out.context;
  c.step = step_;
  c.time = time_;
  c.frame = frame;
  c.final = final;
  c.output_dir = output_dir_.c_str();
  c.particles = store_.view();
  c.species_names = out.species_names.data();
  c.n_species = static_cast<std::int32_t>(out.species_names.size());
  c.particle_scalar_names = out.scalar_names.data();
  c.n_particle_scalars = static_cast<std::int32_t>(out.scalar_names.size());
  c.particle_vec3_names = out.vec3_names.data();
  c.n_particle_vec3 = static_cast<std::int32_t>(out.vec3_names.size());
  c.wall_elements = walls_.element_view();
  c.wall_scalar_names = out.wall_scalar_names.data();
  c.n_wall_scalars = static_cast<std::int32_t>(out.wall_scalar_names.size());
  c.walls = out.surfaces.data();
  c.n_walls = static_cast<std::int32_t>(out.surfaces.size());
  c.observable_names = out.observable_names.data();
  c.observable_values = observables_.values.data();
  c.n_observables = static_cast<std::int32_t>(observables_.values.size());
  return out;
}

std::vector<EndedContact> Simulation::take_ended_contacts() {
  std::vector<EndedContact> out;
  out.swap(ended_);
  return out;
}

}  // namespace granula::kernel
