// SPDX-License-Identifier: MIT
#pragma once
// The liquid state shared by granula's liquid plugins: field and history names,
// and the bridge history layout. One plugin owns each piece of state:
//
//   liquid.bridges       provides the particle field `liquid_volume` (free film
//                        liquid, m^3), the wall-element field `liquid_volume`
//                        (liquid on a wall cell, Eq. 21), the particle and wall
//                        field `liquid_received` (liquid a source added, m^3), and
//                        the pair and wall history `liquid_bridge`. It forms and
//                        ruptures bridges (process stage after the forces), lending
//                        and returning liquid so that the total is conserved.
//   liquid.capillary_*   require `liquid_volume`, read `liquid_bridge`, add forces.
//   liquid.viscous_lubrication  the same.
//   process.coating_drying      requires `liquid_volume` (particles and walls),
//                        provides `initial_volume`, `dried_volume`, `liquid_dried`.
//
// A bridge exists while its volume is > 0. Force plugins read the volume only;
// they never change liquid state, so their order in the pipeline does not matter.
// The bridge state they see at step n was set by liquid.bridges at step n-1
// (a lag of one step, far below a bridge's lifetime).
namespace granula::liquid {

inline constexpr const char* kLiquidVolumeField = "liquid_volume";      // particle and wall element, m^3
inline constexpr const char* kLiquidReceivedField = "liquid_received";  // particle and wall element, m^3
inline constexpr const char* kInitialVolumeField = "initial_volume";    // particle, m^3 (V_p,ini, Eq. 25)
inline constexpr const char* kDriedVolumeField = "dried_volume";        // particle, m^3 (V_dry,i, Eq. 26)
inline constexpr const char* kLiquidDriedField = "liquid_dried";        // particle and wall element, m^3
inline constexpr const char* kBridgeHistory = "liquid_bridge";          // pair and wall history

// Bridge history: two doubles per pair (or particle-wall contact) slot. The
// volume is fixed from formation to rupture, so its rupture distance (a cube
// root) is computed once, at formation, and kept beside it.
struct BridgeLayout {
  static constexpr int kWidth = 2;
  static constexpr int kVolume = 0;           // m^3; > 0 while the bridge exists
  static constexpr int kRuptureDistance = 1;  // m; h_rup of Eq. 15 for that volume
};

}  // namespace granula::liquid
