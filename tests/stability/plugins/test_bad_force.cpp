// SPDX-License-Identifier: MIT
// test.bad_force: from step `from_step` on, gives the batch's first pair a NaN
// force (mode "nan") or throws (mode "throw"): a broken pair-force plugin for
// the stability guard's tests.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <granula/granula.hpp>

namespace {

class BadForce final : public granula::Plugin {
 public:
  explicit BadForce(const granula::CreateArgs& args) {
    const auto p = granula::parse_params(args);
    from_step_ = p.at("from_step").get<std::uint64_t>();
    throws_ = p.at("mode").get<std::string>() == "throw";
  }
  void pair_forces(const granula::StepContext& ctx, granula::PairBatch& pairs) override {
    if (ctx.step < from_step_ || pairs.size == 0) return;
    if (throws_) throw std::runtime_error("test.bad_force: asked to fail at step " + std::to_string(ctx.step));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    pairs.force[0] += granula::Vec3{nan, 0.0, 0.0};
  }

 private:
  std::uint64_t from_step_ = 1;
  bool throws_ = false;
};

}  // namespace

GRANULA_PLUGIN(BadForce, "test.bad_force", "1.0.0", granula::kRolePairForce, "test: a NaN pair force, or a throw")
