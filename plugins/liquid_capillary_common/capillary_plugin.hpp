// SPDX-License-Identifier: MIT
#pragma once
// What the capillary plugins have in common: their declarations (the bridge
// history, the liquid field they require, the observable), the liquid read in
// setup() when the params name one, the pair loop with the plugin's pair law,
// and the observable. Each plugin adds its wall law.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granula/plugin.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_capillary_common/capillary_batches.hpp"
#include "liquid_capillary_common/capillary_params.hpp"
#include "liquid_common/liquid_params.hpp"

namespace granula::liquid {

// The observable's name. Both capillary plugins report under this name: they
// are alternative laws, one per pipeline. (The kernel does not refuse a second
// declaration of a name; it hands out the same column, so with both plugins
// loaded the column would show whichever observed last.)
inline constexpr const char* kMeanCapillaryForce = "mean_capillary_force";

template <class PairLaw>
class CapillaryPluginBase : public Plugin {
 public:
  explicit CapillaryPluginBase(const CapillaryConfig& config) : params_(config.params), liquid_(config.liquid) {}

  void declare(Declarations& d) override {
    // Written by liquid.bridges (bridge_state.hpp); the volume is the same for
    // (i, j) and (j, i), so the history is not antisymmetric.
    pair_bridge_ = d.pair_history(kBridgeHistory, BridgeLayout::kWidth, false);
    wall_bridge_ = d.wall_history(kBridgeHistory, BridgeLayout::kWidth);
    // Not read: required so that a pipeline without liquid.bridges (which
    // provides it and alone creates bridges) is refused with a clear error.
    d.particle_scalar(kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
    mean_force_ = d.observable(kMeanCapillaryForce, "N");
  }

  // gamma and theta of the liquid the params name, if they name one.
  void setup(const SetupContext& ctx) override {
    if (!liquid_) return;
    const LiquidProperties l = named_liquid(ctx, *liquid_);
    set_liquid_properties(params_, l.surface_tension, l.contact_angle);
  }

  // liquid.bridges widens the range to the rupture distance while bridges exist.
  double interaction_range() const override { return 0.0; }

  void pair_forces(const StepContext& ctx, PairBatch& pairs) override {
    tally_.record_pairs(ctx.step, add_pair_capillary_forces<PairLaw>(params_, pair_bridge_, ctx, pairs, scratch_));
  }

  void observe(const StepContext& ctx, ObservableSink& sink) override { sink.set(mean_force_, tally_.mean(ctx.step)); }

 protected:
  template <class WallLaw>
  void wall_forces_with(const StepContext& ctx, WallBatch& contacts) {
    tally_.record_walls(ctx.step, add_wall_capillary_forces<WallLaw>(params_, wall_bridge_, ctx, contacts, scratch_));
  }

  CapillaryParams params_;

 private:
  std::optional<std::string> liquid_;  // the /liquids entry, if the params name one
  PairHistoryId pair_bridge_, wall_bridge_;
  ObservableId mean_force_;
  CapillaryTally tally_;
  CapillaryScratch scratch_;  // of the batch loops
};

}  // namespace granula::liquid
