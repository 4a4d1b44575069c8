// SPDX-License-Identifier: MIT
// process.homogeneous_wetting: the spray as a uniform gain of liquid (Antonyuk
// et al. 2012, as the paper's introduction describes it): every step, every
// particle gains the same share of the liquid the nozzle would have delivered
// in that step (spray_rate.hpp: the same rate to round-off as
// source.droplet_nozzle with the same droplet_rate and droplet_diameter). It
// ignores where the spray is; it costs one pass over the particles per step.
#include <granula/granula.hpp>

#include "spray_common/spray_liquid.hpp"
#include "spray_common/spray_rate.hpp"

namespace {

using namespace granula;

class HomogeneousWetting final : public Plugin {
 public:
  explicit HomogeneousWetting(const CreateArgs& args) : rate_(spray::spray_rate_from_params(parse_params(args), false)) {}

  void declare(Declarations& d) override { liquid_.declare(d, /*walls=*/false); }

  void after_integration(const StepContext& ctx, ParticleEditor& /*editor*/) override {
    const double due = rate_.volume_by(ctx.time);
    pending_ += due - released_;
    released_ = due;
    const ParticleView& p = ctx.particles;
    if (!(pending_ > 0.0) || p.size == 0) return;  // with no particles the liquid waits
    // Equal shares, the last particle taking the rest: nothing kept back.
    const double share = pending_ / static_cast<double>(p.size);
    for (std::size_t i = 0; i + 1 < p.size; ++i) liquid_.to_particle(p, i, share);
    liquid_.to_particle(p, p.size - 1, pending_ - share * static_cast<double>(p.size - 1));
    pending_ = 0.0;
  }

  void observe(const StepContext& /*ctx*/, ObservableSink& sink) override {
    sink.add(liquid_.injected, released_);
    sink.add(liquid_.in_flight, pending_);
  }

  // Checkpoints: the liquid released so far and what no particle took yet.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override { out.write(released_), out.write(pending_); }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    released_ = in.read<double>(), pending_ = in.read<double>();
  }

 private:
  spray::SprayRate rate_;
  spray::SprayLiquid liquid_;
  double released_ = 0.0, pending_ = 0.0;
};

}  // namespace

GRANULA_PLUGIN(HomogeneousWetting, "process.homogeneous_wetting", "1.0.0", granula::kRoleProcess,
               "Homogeneous wetting: every particle gains the same share of the nozzle's liquid rate each step")
