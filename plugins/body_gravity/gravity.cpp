// SPDX-License-Identifier: MIT
// body.gravity: m g on every particle (Eq. 2).
#include <granula/granula.hpp>

#include "gravity_physics.hpp"

namespace {

class Gravity final : public granula::Plugin {
 public:
  explicit Gravity(const granula::CreateArgs& args) {
    const auto params = granula::parse_params(args);
    const auto g = granula::param<std::vector<double>>(params, "g");
    g_ = granula::Vec3{g.at(0), g.at(1), g.at(2)};
  }

  void body_forces(const granula::StepContext& ctx) override {
    const auto& p = ctx.particles;
    const granula::Vec3 g = g_;
    const int team = granula::team_size(ctx.threads, p.size, 4 * granula::kMinItemsPerThread);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (std::size_t i = 0; i < p.size; ++i) p.force[i] += granula::gravity::force(p.mass[i], g);
  }

 private:
  granula::Vec3 g_;
};

}  // namespace

GRANULA_PLUGIN(Gravity, "body.gravity", "1.0.0", granula::kRoleBodyForce, "Uniform gravity, F = m g")
