// SPDX-License-Identifier: MIT
// example.body.constant_force: the smallest useful plugin, to copy from.
#include <granula/granula.hpp>

namespace {

class ConstantForce final : public granula::Plugin {
 public:
  explicit ConstantForce(const granula::CreateArgs& args) : log_(args.log) {
    const auto f = granula::param<std::vector<double>>(granula::parse_params(args), "force");
    force_ = granula::Vec3{f.at(0), f.at(1), f.at(2)};
  }
  void setup(const granula::SetupContext& /*ctx*/) override {
    log_.info("adding ({}, {}, {}) N to every particle", force_.x, force_.y, force_.z);
  }
  void body_forces(const granula::StepContext& ctx) override {
    const auto& p = ctx.particles;
    for (std::size_t i = 0; i < p.size; ++i) p.force[i] += force_;
  }

 private:
  granula::Log log_;
  granula::Vec3 force_;
};

}  // namespace

GRANULA_PLUGIN(ConstantForce, "example.body.constant_force", "1.0.0", granula::kRoleBodyForce,
               "A constant force on every particle (SDK template)")
