// SPDX-License-Identifier: MIT
#pragma once
// One simulation: the store, walls, neighbour list, the pipeline's plugins and
// the time loop (DESIGN.md, "One time step"):
//   1. sources (insert / delete particles), particles leaving the domain removed
//   2. kick + drift (velocity Verlet, first half), walls moved to the new time
//   3. neighbour list and wall candidates rebuilt when needed (skin criterion)
//   4. pair geometry once per pair; pair, wall and body forces; deterministic scatter
//   5. processes after forces, second half kick, processes after integration
//   6. observables and writers at output times
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/materials.hpp"
#include "core/particle_store.hpp"
#include "granula/plugin.hpp"
#include "neighbor/neighbor_list.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/contact_log.hpp"
#include "sim/pair_contacts.hpp"
#include "sim/plugin_slot.hpp"
#include "sim/scene_query.hpp"
#include "sim/stability_guard.hpp"
#include "walls/wall_contacts.hpp"
#include "walls/wall_set.hpp"

namespace granula::kernel {

struct CheckpointData;

struct SimulationSettings {
  double dt = 1e-6;
  StabilityGuardSettings guard;  // /run/stability_guard
  std::uint64_t steps = 0;
  double output_interval = 0.0;  // simulated time between outputs (> 0)
  double progress_interval_s = 2.0;
  bool progress = true;
  bool contact_log = true;
  int threads = 1;
  double skin = 1e-3;
  Vec3 domain_min, domain_max;
  int sort_every_rebuilds = 2;
  double inner_skin_fraction = 0.1;  // the inner list's skin, a fraction of `skin`
  double expected_impact_speed = 5.0;
  std::uint64_t sample_every = 100;  // steps between per-plugin force-share samples
  double min_force_share = 1e-3;     // below it a force model is reported as not needed
};

// Names and values of the time-series columns, fixed at setup.
struct ObservableTable {
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<double> values;
  ObservableId add(const std::string& name, const std::string& unit);
};

class Simulation {
 public:
  explicit Simulation(SimulationSettings settings);
  ~Simulation();

  SimulationSettings& settings() { return settings_; }
  const SimulationSettings& settings() const { return settings_; }
  ParticleStore& store() { return store_; }
  WallSet& walls() { return walls_; }
  MaterialTable& materials() { return materials_; }
  NeighborList& neighbors() { return neighbors_; }
  // What plugins get as StepContext::scene.
  const SceneQuery& scene_query() const { return scene_query_; }

  // Pipeline order is call order within each stage.
  void add_plugin(std::unique_ptr<PluginInstance> instance, std::unique_ptr<PluginLog> log);
  const std::vector<PluginSlot>& plugins() const { return plugins_; }

  // Phase 1: every plugin declares its fields, history, material properties and
  // observables. Throws SceneError naming the plugin for an inconsistent need.
  void declare_plugins();
  // Phase 2 (after particles were added): checks needs, lets plugins set up,
  // collects time-step limits, computes initial forces.
  void initialize();

  void step();
  std::uint64_t step_index() const { return step_; }
  double time() const { return time_; }

  // Observables at the current state (core columns, then plugins').
  const ObservableTable& observe();
  // Names, units and the values of the last observe().
  const ObservableTable& observable_table() const { return observables_; }
  // Writer plugins at an output time.
  void write_outputs(std::int32_t frame, bool final);
  // Calls f with an OutputContext of the current state (e.g. particles_final.csv).
  template <class F>
  void with_output_context(std::int32_t frame, bool final, F&& f) {
    OutputView out = output_view(frame, final);
    f(out.context);
  }
  // Contacts that ended since the last call, moved out.
  std::vector<EndedContact> take_ended_contacts();

  struct TimeStepFinding {
    std::string source;  // "kernel" or a plugin instance name
    std::string what;
    double dt_limit = 0.0;  // stability limit, or a resolved time scale
    bool is_limit = true;
  };
  const std::vector<TimeStepFinding>& time_step_findings() const { return time_step_findings_; }

  struct StageTimes {
    double sources = 0, integration = 0, neighbor = 0, pair_geometry = 0, wall_contacts = 0, scatter = 0,
           processes = 0, output = 0, stability_guard = 0;
  };
  const StageTimes& stage_times() const { return stage_times_; }
  std::uint64_t particles_lost() const { return lost_; }
  void set_output_dir(const std::string& dir) { output_dir_ = dir; }
  std::uint64_t particle_steps() const { return particle_steps_; }
  // Pairs and wall contacts closer than `batch` enter the batches; the
  // neighbour list and wall candidates reach `list`, which also covers how far
  // held pairs may open (Plugin::held_range).
  struct Ranges { double batch = 0.0, list = 0.0; };
  Ranges interaction_ranges() const;
  // Batch sizes of the last step (pairs, wall contacts), summed over the run.
  std::uint64_t pair_batch_total() const { return pair_batch_total_; }
  std::uint64_t wall_batch_total() const { return wall_batch_total_; }
  // Force evaluations whose per-plugin shares were measured (plugin_accounting.hpp).
  std::uint64_t force_samples() const { return force_samples_; }

  // Called when the stability guard trips, before it diagnoses (re-running the
  // force plugins may touch their history): the caller writes the failing
  // state. Then step() throws StabilityError; the simulation is not to be
  // stepped further (the diagnosis may have taken it back a step).
  void on_stability_trip(std::function<void(const StabilityFailure&)> write_state) {
    write_failed_state_ = std::move(write_state);
  }
  // Whether the guard checks kinetic energy, and if not why (after initialize()).
  const GuardState& stability_guard() const { return guard_; }

  // Checkpoints (simulation_state.cpp, docs/checkpoints.md), between steps:
  // the kernel's state as the section "kernel", each plugin's own as
  // "plugin:<instance>". restore_state() follows initialize() on a scene built
  // from the same config and throws std::runtime_error naming what differs.
  void save_state(CheckpointData& out) const;
  void restore_state(const CheckpointData& in);

 private:
  class Declarer;
  class Setup;
  class Editor;

  // Storage behind an OutputContext (names and wall surfaces).
  struct OutputView {
    OutputContext context;
    std::vector<const char*> species_names, scalar_names, vec3_names, wall_scalar_names, observable_names;
    std::vector<WallSurfaceView> surfaces;
  };
  OutputView output_view(std::int32_t frame, bool final);

  void apply_edits(Editor& editor);
  void remove_outside_domain();
  void reorder_store(const std::vector<std::int32_t>& new_to_old, std::size_t old_size);
  void update_neighbors(bool force, const Ranges& range);
  void compute_forces(const Ranges& range);
  // Calls one force stage, measuring the plugin's share on sample steps.
  template <class F>
  void call_force_plugin(PluginSlot& slot, const char* stage, bool sample, const Vec3* forces, std::size_t n, F&& call);
  // Edits a process asked for, applied at the start of the next step.
  void defer_edits(Editor&& editor);
  double kick(bool drift, bool probe_finite);  // returns half_kick's probe
  StepContext step_context(bool sample);
  void collect_time_steps();
  void check_needs();
  // The stability guard (stability_guard.cpp).
  void note_energy_input(const PluginSlot& slot, bool changes_mass, bool passive);
  void arm_stability_guard();
  void take_energy_baseline();
  void check_stability();
  void check_non_finite(std::uint64_t step);
  void check_lost(const std::vector<std::int32_t>& keep, std::size_t n);
  [[noreturn]] void stability_trip(StabilityFailure failure);
  void diagnose(StabilityFailure& failure);
  void measure_force_plugins(StabilityFailure& failure);
  void rewind_one_step();

  SimulationSettings settings_;
  ParticleStore store_;
  MaterialTable materials_;
  WallSet walls_;
  NeighborList neighbors_;
  PairContacts pairs_;
  WallContacts wall_contacts_;
  std::vector<PluginSlot> plugins_;
  ObservableTable observables_;
  std::vector<EndedContact> ended_;

  PairHistoryId pair_record_, wall_record_;
  std::vector<std::pair<std::string, std::string>> required_material_props_;  // (property, plugin)
  std::vector<std::pair<std::string, std::string>> required_fields_;  // ("particle:name", plugin)
  std::vector<std::string> provided_fields_;
  std::string output_dir_;
  std::unique_ptr<Editor> deferred_editor_;  // edits processes asked for, applied at the next step's start
  std::uint32_t roles_ = 0;                  // union of the pipeline's roles

  std::vector<TimeStepFinding> time_step_findings_;
  StageTimes stage_times_;
  std::uint64_t step_ = 0;
  double time_ = 0.0;
  std::uint64_t lost_ = 0;
  std::uint64_t particle_steps_ = 0;
  std::uint64_t rebuilds_since_sort_ = 0;
  bool needs_rebuild_ = true;
  // Roles of the plugins that declared they change mass, inertia or radius: the
  // inverse masses are refreshed after those stages only.
  std::uint32_t mass_change_roles_ = 0;
  std::uint64_t pair_batch_total_ = 0, wall_batch_total_ = 0;
  std::uint64_t force_samples_ = 0;  // steps whose force shares were measured
  // History fields that hold their pairs (wall contacts) in the batch.
  std::vector<PairHistoryId> pair_holds_, wall_holds_;
  std::vector<Vec3> snapshot_;
  GuardState guard_;
  std::function<void(const StabilityFailure&)> write_failed_state_;
  KernelSceneQuery scene_query_{store_, neighbors_, walls_};
};

}  // namespace granula::kernel
