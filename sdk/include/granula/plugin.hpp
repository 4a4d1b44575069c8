// SPDX-License-Identifier: MIT
#pragma once
// The plugin base class and the interfaces the kernel offers it.
//
// Life of a plugin object:
//   create(params)  ->  declare(Declarations&)  ->  setup(SetupContext&)
//   -> report_time_step()  ->  per step: the stage methods of its roles
//   -> finish().
// Every stage method receives a whole batch; a plugin loops over it itself
// (OpenMP inside the plugin is welcome: each pair or particle is written by one
// iteration only, so results stay deterministic for a given thread count).
#include <cstddef>
#include <cstdint>
#include <limits>

#include "granula/abi.hpp"
#include "granula/span.hpp"
#include "granula/vec3.hpp"
#include "granula/views.hpp"

#if defined(__GNUC__)
#define GRANULA_VISIBLE __attribute__((visibility("default")))
#else
#define GRANULA_VISIBLE
#endif

namespace granula {

// How a plugin uses a per-particle or per-wall-element field.
enum class FieldUse : int {
  kProvide = 0,  // the plugin brings the field (created with `initial`; another
                 // plugin may provide the same name with the same meaning)
  kRequire = 1,  // the field must be provided by the kernel or another plugin
};

// Called during declare(): what the plugin needs from the store. Names are
// lower snake case; `unit` is SI ("m^3", "kg", "1").
class GRANULA_VISIBLE Declarations {
 public:
  virtual ParticleScalarId particle_scalar(const char* name, FieldUse use, double initial, const char* unit) = 0;
  virtual ParticleVec3Id particle_vec3(const char* name, FieldUse use, const char* unit) = 0;
  virtual WallScalarId wall_scalar(const char* name, FieldUse use, double initial, const char* unit) = 0;
  // Per-pair state kept while the pair is in range (zeroed when it leaves).
  // `antisymmetric`: the value changes sign when i and j swap (a tangential
  // spring does, a bridge volume does not); the kernel applies it on re-sorts.
  virtual PairHistoryId pair_history(const char* name, int width, bool antisymmetric) = 0;
  virtual PairHistoryId wall_history(const char* name, int width) = 0;
  // A material property (in every material used by particles or walls) the
  // plugin reads, e.g. "youngs_modulus". A config that lacks it is refused.
  virtual void material_property(const char* name, const char* unit) = 0;
  // A scalar the plugin reports at output times, as a column of timeseries.csv.
  virtual ObservableId observable(const char* name, const char* unit) = 0;
  // The plugin changes particles' mass, inertia or radius in place, in a source
  // or process stage (coating growth, say). Only then does the kernel refresh
  // what it derives from them (the inverse masses) after those stages, so
  // scenes without such a plugin pay nothing. Appended at the end of the
  // interface: plugins built before it existed never call it.
  virtual void changes_particle_mass() {}
  // Pairs (wall contacts) whose first value of `field`, one of this plugin's
  // pair_history (wall_history) fields, is non-zero stay in the batch whatever
  // their gap, as far as the plugin's held_range(): a liquid bridge lives until
  // it ruptures, while only pairs about to touch enter by interaction_range().
  // The plugin lets a pair go by zeroing that value. (The kernel implements
  // these; the defaults serve test doubles.)
  virtual void hold_pairs(PairHistoryId /*field*/) {}
  virtual void hold_wall_contacts(PairHistoryId /*field*/) {}
  // The plugin's pair and wall forces are passive: elastic (they store energy
  // and give it back) plus dissipative, never net work on the particles (a
  // contact law is; a capillary bridge, which pulls particles together from
  // rest, is not). When every force plugin says so and nothing else puts
  // energy in, the kernel's stability guard checks that kinetic energy does not
  // grow (docs/stability.md). Appended at the end of the interface: plugins
  // built before it existed never call it, and are taken as not passive.
  virtual void passive_forces() {}
  // A file the plugin writes into the run's output folder, relative to it:
  // a name ("liquid.csv"), a pattern where '*' stands for any characters but
  // '/' ("csv/particles_*.csv"), or a folder it fills, ending in '/' ("vtk/").
  // `param` is the params key that chose it ("file"), for the kernel's
  // message. The kernel refuses at set-up a name that could also be one of its
  // own files (resolved_config.json, summary.json, timeseries.csv,
  // contacts.csv, particles_final.csv, particles_failed.csv, checkpoints/) or
  // another plugin's, naming both (docs/config.md, "Output files"). Declare
  // every name written, temporaries included. Appended at the end of the
  // interface: only the kernel implements Declarations, and plugins built
  // before it existed never call it (their files are then not checked).
  virtual void output_file(const char* /*name_or_pattern*/, const char* /*param*/) {}

 protected:
  ~Declarations() = default;
};

struct SpeciesInfo {
  const char* name;
  std::int32_t material;
  double density;
  double min_radius;
  double max_radius;
};

// The gas at one point, as a gas-field plugin answers it (Plugin::sample_gas).
struct GasSample {
  Vec3 velocity;           // m/s
  Vec3 pressure_gradient;  // Pa/m
  double density;          // kg/m^3
  double viscosity;        // Pa s
};

// One entry of the config's `liquids` section (SetupContext::liquid): the
// properties a liquid's plugins share, so bridges, drying and the spray read
// one definition.
struct LiquidProperties {
  double density = 0.0;          // kg/m^3
  double surface_tension = 0.0;  // N/m
  double viscosity = 0.0;        // Pa s (dynamic)
  double contact_angle = 0.0;    // degrees, on the scene's solids
};

class Plugin;
class StateWriter;  // granula/state.hpp
class StateReader;

// Read-only facts about the run, available from setup() on.
class GRANULA_VISIBLE SetupContext {
 public:
  virtual double dt() const = 0;
  virtual int material_count() const = 0;
  virtual const char* material_name(int material) const = 0;
  // Throws std::runtime_error naming the material if it lacks the property.
  virtual double material_property(int material, const char* name) const = 0;
  virtual int species_count() const = 0;
  virtual SpeciesInfo species(int s) const = 0;
  virtual ParticleView particles() const = 0;
  virtual WallElementView wall_elements() const = 0;
  // Another plugin instance of the pipeline by its name, or nullptr.
  virtual Plugin* find_plugin(const char* name) const = 0;
  virtual const char* output_dir() const = 0;
  // The largest impact speed the user expects (for Hertz contact-time checks).
  virtual double expected_impact_speed() const = 0;
  // The liquid of that name in the config's `liquids` section; false if there
  // is none (the loader has already refused a params `liquid` naming none).
  virtual bool liquid(const char* name, LiquidProperties* out) const = 0;
  // The simulation domain: particles (and a plugin's own droplets) leaving it
  // are lost.
  virtual void domain(Vec3* lo, Vec3* hi) const = 0;

 protected:
  ~SetupContext() = default;
};

// Spatial questions about the current state (StepContext::scene), for plugins
// that move things the kernel does not store, such as droplets, or that place
// new particles. Answers use the particles' current positions and the walls at
// the current time; each call handles a whole batch of query spheres.
class GRANULA_VISIBLE SceneQuery {
 public:
  // For each sphere k (centre x[k], radius r[k]): the particle it touches or
  // overlaps (gap = |x_p - x| - r_p - r <= 0) with the smallest gap, ties to
  // the lowest index, or -1.
  virtual void touching_particles(const Vec3* x, const double* r, std::size_t n, std::int32_t* particle) const = 0;
  // The same for wall elements (a mesh triangle, or an analytic wall as one
  // element), with the wall's gap (distance - r <= 0), or -1.
  virtual void touching_wall_elements(const Vec3* x, const double* r, std::size_t n, std::int32_t* element) const = 0;

 protected:
  ~SceneQuery() = default;
};

// Time-step limits a plugin imposes, collected once at start.
class GRANULA_VISIBLE TimeStepReport {
 public:
  // dt_critical: the largest stable step for this plugin's model; what: why.
  virtual void limit(double dt_critical, const char* what) = 0;
  // A time scale that dt should resolve (e.g. a contact duration); only reported.
  virtual void time_scale(double seconds, const char* what) = 0;

 protected:
  ~TimeStepReport() = default;
};

// A particle a source wants to insert; radius <= 0 takes the species' radius.
struct NewParticle {
  std::int32_t species = 0;
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
  double radius = 0.0;
};

// Insertions and deletions, applied by the kernel after the stage returns.
class GRANULA_VISIBLE ParticleEditor {
 public:
  // Returns a ticket for set_scalar on the same call.
  virtual std::int64_t insert(const NewParticle& particle) = 0;
  virtual void set_scalar(std::int64_t ticket, ParticleScalarId field, double value) = 0;
  virtual void remove(std::size_t index) = 0;

 protected:
  ~ParticleEditor() = default;
};

// Scalars reported at output times (see Declarations::observable).
class GRANULA_VISIBLE ObservableSink {
 public:
  virtual void set(ObservableId id, double value) = 0;
  // Adds to the column instead: for totals that several plugins contribute to
  // under one name (liquid_injected, liquid_lost), each declaring the same
  // observable. Columns start at 0 at every output time.
  virtual void add(ObservableId id, double value) = 0;

 protected:
  ~ObservableSink() = default;
};

// What a writer sees at an output time.
struct OutputContext {
  std::uint64_t step = 0;
  double time = 0.0;
  std::int32_t frame = 0;  // 0, 1, 2, ... per writer
  bool final = false;      // the last call of the run
  const char* output_dir = nullptr;
  ParticleView particles;
  const char* const* species_names = nullptr;  // by species index
  std::int32_t n_species = 0;
  const char* const* particle_scalar_names = nullptr;  // by ParticleScalarId::index
  std::int32_t n_particle_scalars = 0;
  const char* const* particle_vec3_names = nullptr;
  std::int32_t n_particle_vec3 = 0;
  WallElementView wall_elements;
  const char* const* wall_scalar_names = nullptr;
  std::int32_t n_wall_scalars = 0;
  const WallSurfaceView* walls = nullptr;
  std::int32_t n_walls = 0;
  const char* const* observable_names = nullptr;
  const double* observable_values = nullptr;
  std::int32_t n_observables = 0;
};

class GRANULA_VISIBLE Plugin {
 public:
  virtual ~Plugin() = default;

  virtual void declare(Declarations& /*d*/) {}
  virtual void setup(const SetupContext& /*ctx*/) {}
  virtual void report_time_step(const SetupContext& /*ctx*/, TimeStepReport& /*report*/) const {}

  // Largest gap (m, beyond contact) at which this plugin's forces act, or at
  // which a process must see pairs, right now: pairs closer than the largest
  // range of the pipeline enter the batches. Asked of every plugin once per step.
  virtual double interaction_range() const { return 0.0; }
  // Largest gap to which a pair (wall contact) this plugin holds
  // (Declarations::hold_pairs) may open before the plugin lets it go, right
  // now. The neighbour cutoff and wall candidates cover it, so a held pair
  // never drops out of the lists.
  virtual double held_range() const { return 0.0; }

  // Role kRoleSource: before the step.
  virtual void sources(const StepContext& /*ctx*/, ParticleEditor& /*editor*/) {}
  // Role kRolePairForce / kRoleWallForce / kRoleBodyForce.
  virtual void pair_forces(const StepContext& /*ctx*/, PairBatch& /*pairs*/) {}
  virtual void wall_forces(const StepContext& /*ctx*/, WallBatch& /*contacts*/) {}
  virtual void body_forces(const StepContext& /*ctx*/) {}
  // Role kRoleGasField: sample the gas at n positions.
  virtual void sample_gas(const Vec3* /*positions*/, std::size_t /*n*/, GasSample* /*out*/) const {}
  // Role kRoleProcess: after the forces (batches read-only) and after integration.
  virtual void after_forces(const StepContext& /*ctx*/, const PairBatch& /*pairs*/,
                            const WallBatch& /*walls*/, ParticleEditor& /*editor*/) {}
  virtual void after_integration(const StepContext& /*ctx*/, ParticleEditor& /*editor*/) {}
  // Any role: report observables at output times.
  virtual void observe(const StepContext& /*ctx*/, ObservableSink& /*sink*/) {}
  // Role kRoleWriter.
  virtual void write(const OutputContext& /*out*/) {}
  virtual void finish(const OutputContext& /*out*/) {}

  // Checkpoints (granula/state.hpp, docs/checkpoints.md). A plugin that keeps
  // state of its own beyond the store's fields and the contact history (a
  // random generator, droplets in flight, counters, a writer's frame number)
  // returns a version >= 1 and saves it; on a restart the kernel first sets the
  // plugin up as for a new run, then calls restore_state with the version the
  // checkpoint was written with, so a plugin can read older layouts or refuse
  // them (throw std::runtime_error saying which versions it reads). 0: nothing
  // to save. save_state is called between steps, after the outputs of a step.
  virtual int state_version() const { return 0; }
  virtual void save_state(StateWriter& /*out*/) const {}
  virtual void restore_state(StateReader& /*in*/, int /*version*/) {}
};

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

}  // namespace granula
