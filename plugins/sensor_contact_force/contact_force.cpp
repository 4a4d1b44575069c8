// SPDX-License-Identifier: MIT
// sensor.contact_force: the paper's "average contact force acting on the
// particle" (contact_force_sample.hpp), in both readings of PHYSICS.md: over
// all particles and over the particles in contact. A process (after_forces):
// the kernel calls it after the pair and wall forces, their scatter and the
// body forces (kernel/sim/simulation.cpp, compute_forces), so the batches'
// force arrays are complete. The pass over the batches runs every `every`
// steps; observe() reports the last sample.
#include <granula/granula.hpp>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sensor_common/sensor_output.hpp"
#include "sensor_contact_force/contact_force_sample.hpp"

namespace {

using namespace granula;

constexpr const char* kId = "sensor.contact_force";

class ContactForceSensor final : public Plugin {
 public:
  explicit ContactForceSensor(const CreateArgs& args) : suffix_(sensor::instance_suffix(args.instance_name, kId)) {
    const auto p = parse_params(args);
    every_ = param<std::int64_t>(p, "every");
    if (every_ < 1) throw std::invalid_argument(fmt::format("params/every: expected an integer >= 1, got {}", every_));
  }

  void declare(Declarations& d) override {
    obs_all_ = d.observable(("mean_particle_contact_force" + suffix_).c_str(), "N");
    obs_in_contact_ = d.observable(("mean_particle_contact_force_in_contact" + suffix_).c_str(), "N");
    obs_count_ = d.observable(("particles_in_contact" + suffix_).c_str(), "1");
  }

  void after_forces(const StepContext& ctx, const PairBatch& pairs, const WallBatch& walls,
                    ParticleEditor& /*editor*/) override {
    if (ctx.step % static_cast<std::uint64_t>(every_) != 0) return;
    const std::size_t n = ctx.particles.size;
    // Grown when the store grows, never shrunk: no allocation in steady state.
    if (sum_.size() < n) {
      sum_.resize(n);
      touched_.resize(n);
    }
    last_ = sensor::sample_contact_forces(pairs, walls, n, sum_.data(), touched_.data());
  }

  void observe(const StepContext& /*ctx*/, ObservableSink& sink) override {
    sink.set(obs_all_, last_.mean_all);
    sink.set(obs_in_contact_, last_.mean_in_contact);
    sink.set(obs_count_, static_cast<double>(last_.in_contact));
  }

  // Checkpoints: the last sample, which output times between samples report.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override { out.write(last_); }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    last_ = in.read<sensor::ContactForceSample>();
  }

 private:
  std::string suffix_;  // of the observables (sensor_output.hpp)
  std::int64_t every_ = 100;
  ObservableId obs_all_, obs_in_contact_, obs_count_;
  std::vector<Vec3> sum_;
  std::vector<std::uint8_t> touched_;
  sensor::ContactForceSample last_;
};

}  // namespace

GRANULA_PLUGIN(ContactForceSensor, kId, "1.0.0", granula::kRoleProcess,
               "Mean magnitude of the total contact force per particle, over all particles and over those in contact")
