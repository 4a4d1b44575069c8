// SPDX-License-Identifier: MIT
#pragma once
// What every liquid source (droplet nozzle, spray zone, homogeneous wetting)
// declares: the liquid fields liquid.bridges provides, which it adds to, and
// its share of the liquid balance every wet run reports,
//   initial + liquid_injected = on particles + in bridges + on walls
//                               + liquid_in_flight + liquid_dried + liquid_lost.
// Sources add (ObservableSink::add) to the balance columns, so several
// sources in one pipeline, and liquid.bridges' own losses, sum up.
#include <granula/granula.hpp>

#include "liquid_bridges/bridge_state.hpp"

namespace granula::spray {

struct SprayLiquid {
  ParticleScalarId liquid, received;
  WallScalarId cell_liquid, cell_received;
  ObservableId injected, in_flight, lost;

  void declare(Declarations& d, bool walls) {
    liquid = d.particle_scalar(liquid::kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
    received = d.particle_scalar(liquid::kLiquidReceivedField, FieldUse::kRequire, 0.0, "m^3");
    if (walls) {
      cell_liquid = d.wall_scalar(liquid::kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
      cell_received = d.wall_scalar(liquid::kLiquidReceivedField, FieldUse::kRequire, 0.0, "m^3");
    }
    injected = d.observable("liquid_injected", "m^3");
    in_flight = d.observable("liquid_in_flight", "m^3");
    lost = d.observable("liquid_lost", "m^3");
  }

  // Liquid v lands on particle i's film (Eq. 20).
  void to_particle(const ParticleView& p, std::size_t i, double v) const {
    p.scalar(liquid)[i] += v;
    p.scalar(received)[i] += v;
  }
  // Liquid v lands on wall cell e (Eq. 21).
  void to_wall(const WallElementView& w, std::size_t e, double v) const {
    w.scalar(cell_liquid)[e] += v;
    w.scalar(cell_received)[e] += v;
  }
};

}  // namespace granula::spray
