// SPDX-License-Identifier: MIT
#pragma once
// The run-time stability guard (docs/stability.md, config /run/stability_guard).
// At the end of every check_every-th step the kernel checks
//   non_finite     position, velocity, angular velocity: the second half kick
//                  of the step sums the velocities as it updates them
//                  (half_kick), so a non-finite force or torque is caught in
//                  the step that made it; where sources or processes may edit
//                  the state between steps, the drift sums the positions too,
//                  before the neighbour search. The particles are scanned
//                  (force and torque too) only when a sum is not finite.
//   overlap        a pair overlap beyond max_overlap_fraction x the smaller
//                  radius, a wall overlap beyond it x the radius (the batches)
//   energy_growth  kinetic energy above its running maximum x (1 + tolerance),
//                  in a scene with no energy input (or when asked for)
// and at every removal of particles outside the domain
//   particles_lost more than max_lost_fraction of the particles at once.
// A trip hands the caller the failure (Simulation::on_stability_trip) to write
// the failing state, then re-runs each force plugin alone to name the one whose
// force was largest there, and throws StabilityError.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "granula/vec3.hpp"

namespace granula::kernel {

class ParticleStore;

enum class EnergyCheck { kAuto, kOn, kOff };

struct StabilityGuardSettings {
  // The floor every run gets (issue 11, item 4): non_finite and
  // particles_lost. A config cannot turn it off: /run/stability_guard/enabled
  // false clears `full` only. Programs that build settings themselves may.
  bool enabled = true;
  // The rest of the guard: overlap and energy_growth (the config's enabled).
  bool full = true;
  std::uint64_t check_every = 1;
  double max_overlap_fraction = 0.1;
  EnergyCheck energy_check = EnergyCheck::kAuto;
  double energy_growth_tolerance = 0.01;
  double max_lost_fraction = 0.1;
};

// What tripped; summary.json's "failure" object (docs/stability.md).
struct StabilityFailure {
  std::string check;  // "non_finite", "overlap", "energy_growth", "particles_lost"
  std::uint64_t step = 0;
  double time = 0.0;
  std::vector<std::uint64_t> particles;  // ids: one particle, or the pair
  std::string wall;                      // the wall's name for a wall overlap, else empty
  std::string plugin;                    // the instance with the largest force there, or empty
  std::string plugin_id;                 // its plugin id
  double plugin_force = 0.0;             // its force there (N; NaN when that is what it gave)
  bool previous_step = false;            // the diagnosis had to go back a step (energy growth)
  double suggested_dt = 0.0;
  double dt = 0.0;
  std::string what;        // the values, in words ("particles 3 and 4 overlap by ...")
  std::string suggestion;  // how suggested_dt was chosen, in words
  // Where, for the diagnosis: store indices of `particles`, and the batch
  // entry of an overlapping pair or wall contact (-1: none).
  std::vector<std::size_t> indices;
  std::int64_t pair_entry = -1, wall_entry = -1;
};

// A run stopped by the guard: exit code 3 on the command line.
class StabilityError : public std::runtime_error {
 public:
  StabilityError(const std::string& message, StabilityFailure failure)
      : std::runtime_error(message), failure_(std::move(failure)) {}
  const StabilityFailure& failure() const { return failure_; }

 private:
  StabilityFailure failure_;
};

// The guard's message: check, step and time, what, plugin, suggested dt.
std::string stability_message(const StabilityFailure& f);

// x rounded down to 2 significant digits (1.57e-6 -> 1.5e-6); never above x.
double round_down_2_digits(double x);

// The sums the energy and overlap checks need, in one pass over the
// particles (threads as the kicks use them); nothing when neither is asked.
struct ParticleScan {
  double kinetic_energy = 0.0;  // translational plus rotational (energy)
  double min_radius = 0.0;      // (radius)
};
ParticleScan scan_particles(const ParticleStore& store, bool energy, bool radius, int threads);

// The first particle with a non-finite core value and the fields that are
// ("velocity, force"), or false if there is none.
bool find_non_finite(const ParticleStore& store, std::size_t* index, std::string* fields);

// The guard's state during a run.
struct GuardState {
  bool armed = false;          // from the end of Simulation::initialize()
  bool energy_active = false;  // the energy check runs
  std::string energy_off_reason;
  double kinetic_energy_max = 0.0;                // running maximum at the checks
  bool energy_baseline_pending = false;           // the first step takes it (the state may be edited before)
  bool pair_forces = false, wall_forces = false;  // a plugin of that role: overlaps matter
  double min_radius = 0.0;                        // of the particles, at the last scan that took it
  std::uint64_t min_radius_next_id = 0;           // the store's next id then (0: never taken)
  // Collected while plugins declare: why the scene may put energy in.
  std::vector<std::string> energy_inputs;
};

}  // namespace granula::kernel
