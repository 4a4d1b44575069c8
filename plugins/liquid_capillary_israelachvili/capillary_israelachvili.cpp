// SPDX-License-Identifier: MIT
// liquid.capillary_israelachvili: the capillary force of a pendular liquid
// bridge as in the coating paper, Eqs. 10 to 12 (Israelachvili 2011,
// Intermolecular and Surface Forces, 3rd ed., Academic Press, Ch. 17), with h
// the surface gap and, at a wall, the particle radius (shared/PHYSICS.md).
// Walls use Eq. 11 as printed (default) or the sphere-plate form. Plumbing
// only: the laws are in liquid_common/capillary.hpp, the loops in
// liquid_capillary_common/.
#include <string>

#include "granula/granula.hpp"
#include "liquid_capillary_common/capillary_plugin.hpp"
#include "liquid_common/capillary.hpp"

namespace granula::liquid {

class IsraelachviliCapillaryPlugin final : public CapillaryPluginBase<IsraelachviliPair> {
 public:
  explicit IsraelachviliCapillaryPlugin(const CreateArgs& args) : IsraelachviliCapillaryPlugin(parse_params(args)) {}

  void wall_forces(const StepContext& ctx, WallBatch& contacts) override {
    if (wall_form_ == WallForm::kPaper)
      wall_forces_with<IsraelachviliWallPaper>(ctx, contacts);
    else
      wall_forces_with<SpherePlateWall>(ctx, contacts);
  }

 private:
  explicit IsraelachviliCapillaryPlugin(const nlohmann::json& p)
      : CapillaryPluginBase(read_capillary_params(p)),
        wall_form_(param<std::string>(p, "wall_form") == "sphere_plate" ? WallForm::kSpherePlate : WallForm::kPaper) {}

  WallForm wall_form_;
};

}  // namespace granula::liquid

GRANULA_PLUGIN(granula::liquid::IsraelachviliCapillaryPlugin, "liquid.capillary_israelachvili", "1.0.0",
               granula::kRolePairForce | granula::kRoleWallForce,
               "Capillary force of liquid bridges, Israelachvili form of the coating paper (Eqs. 10-12)")
