// SPDX-License-Identifier: MIT
#pragma once
// Per-plugin accounting of a run (issue 10): each plugin's share of the wall
// time and of the force, the kernel's own stages beside them, a warning for a
// force model that contributes (almost) nothing, and the time means of the
// scene's dimensionless numbers (the bridges' capillary and Stokes numbers), so
// a user sees which models the scene needs. Written to summary.json and logged
// as a table at the end of the run.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granula::kernel {

class Simulation;
struct ObservableTable;

// Whether the force evaluation of `step` measures each force plugin's share:
// step 0 and, after it, one step in `every` on average, picked by a fixed hash
// of the step number. Not every `every`-th step: motion with a period near a
// multiple of it (a lattice of particles bouncing in step, a rotor turning)
// would alias, and short impacts could be missed by every sample.
// Deterministic, so shares repeat for any thread count.
inline bool is_accounting_sample(std::uint64_t step, std::uint64_t every) {
  if (every == 0) return false;
  if (step == 0 || every == 1) return true;
  std::uint64_t z = step + 0x9e3779b97f4a7c15ull;  // splitmix64's finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z % every == 0;
}

// Time means of the observables over the output rows of a run. Only rows where
// a value is non-zero count towards that value's mean: a bridge's Stokes number
// means something while bridges exist, not averaged with the dry start.
struct StateAccess;  // checkpoints: sim/simulation_state.cpp

class ObservableMeans {
  friend struct StateAccess;

 public:
  void add(const std::vector<double>& values);
  // Mean of observable k over its non-zero rows (0 if it never was non-zero).
  double mean(std::size_t k) const;
  std::size_t rows(std::size_t k) const { return k < counts_.size() ? counts_[k] : 0; }

 private:
  std::vector<double> sums_;
  std::vector<std::size_t> counts_;
};

struct PluginAccount {
  std::string name, id, version;
  double wall_time_s = 0.0, wall_time_share = 0.0;
  bool exerts_force = false;  // a pair, wall or body force role
  double force_share = 0.0;   // of the summed |force| on sample steps
  bool below_threshold = false;
};

struct Accounting {
  std::vector<PluginAccount> plugins;
  std::vector<std::pair<std::string, double>> kernel_stages;  // name, wall time
  double wall_time_s = 0.0;
  double min_force_share = 0.0;
  std::size_t force_samples = 0;  // sample steps the force shares came from
  // Observables whose name ends in "_number" and whose unit is "1".
  struct Number { std::string name; double mean = 0.0; std::size_t rows = 0; };
  std::vector<Number> dimensionless;
};

// `wall` is the time loop's wall time; min_force_share the warning threshold.
Accounting account(const Simulation& sim, double wall, double min_force_share, const ObservableMeans& means);

// summary.json's "plugins" object (by instance name) and its "accounting" section.
nlohmann::json plugins_json(const Accounting& a);
nlohmann::json accounting_json(const Accounting& a);

// The end-of-run table (info) and a warning per force model below the threshold.
void log_accounting(const Accounting& a);

}  // namespace granula::kernel
