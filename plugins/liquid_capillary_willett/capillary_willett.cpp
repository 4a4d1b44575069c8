// SPDX-License-Identifier: MIT
// liquid.capillary_willett: the capillary force of a pendular liquid bridge by
// the closed form of Willett, Adams, Johnson & Seville (2000), Langmuir 16,
// 9396, an alternative to the coating paper's Israelachvili form for
// comparison. Willett et al. fitted it for two spheres; at a wall it is taken
// in its sphere-plate limit (the partner's radius to infinity), which is
// liquid_common's documented wall use of the law: effective radius = the
// particle radius r, Derjaguin radius R_W = 2r. Plumbing only: the law is in
// liquid_common/capillary.hpp, the loops in liquid_capillary_common/.
#include "granula/granula.hpp"
#include "liquid_capillary_common/capillary_plugin.hpp"
#include "liquid_common/capillary.hpp"

namespace granula::liquid {

class WillettCapillaryPlugin final : public CapillaryPluginBase<Willett2000> {
 public:
  explicit WillettCapillaryPlugin(const CreateArgs& args)
      : CapillaryPluginBase(read_capillary_params(parse_params(args))) {}

  void wall_forces(const StepContext& ctx, WallBatch& contacts) override {
    wall_forces_with<Willett2000>(ctx, contacts);
  }
};

}  // namespace granula::liquid

GRANULA_PLUGIN(granula::liquid::WillettCapillaryPlugin, "liquid.capillary_willett", "1.0.0",
               granula::kRolePairForce | granula::kRoleWallForce,
               "Capillary force of liquid bridges, closed form of Willett et al. 2000")
