// SPDX-License-Identifier: MIT
// contact.linear_spring_dashpot: linear normal spring-dashpot with exact
// restitution, linear tangential spring with Coulomb friction, optional rolling
// resistance. Plumbing only; the physics is in linear_spring_dashpot_physics.hpp
// and contact_common/.
#include <cmath>
#include <string>
#include <vector>

#include "contact_common/contact_cases.hpp"
#include "contact_common/contact_loops.hpp"
#include "contact_common/contact_params.hpp"
#include "granula/granula.hpp"
#include "linear_spring_dashpot_physics.hpp"

namespace granula::lsd {

class LinearSpringDashpotPlugin final : public Plugin {
 public:
  explicit LinearSpringDashpotPlugin(const CreateArgs& args)
      : who_(std::string("contact.linear_spring_dashpot '") + (args.instance_name ? args.instance_name : "") + "'") {
    const nlohmann::json p = parse_params(args);
    common_ = contact::read_common_params(p, contact::SpringRotation::kRotate);
    normal_stiffness_ = param<double>(p, "normal_stiffness");
    tangential_ratio_ = param<double>(p, "tangential_stiffness_ratio");
    options_.rotation = common_.rotation;
    options_.sliding = contact::SlidingRule::kTotalForce;
    options_.rolling_damping = common_.rolling_damping;
  }

  void declare(Declarations& d) override {
    // Elastic plus dissipative: no net work (the stability guard's energy check).
    d.passive_forces();
    // The spring is i's displacement relative to j: it flips when i and j swap.
    pair_history_.spring = d.pair_history("tangential_spring", 3, true);
    wall_history_.spring = d.wall_history("tangential_spring", 3);
    if (common_.rolling_model == contact::RollingModel::kEpsd) {
      pair_history_.rolling = d.pair_history("rolling_spring", 3, true);
      wall_history_.rolling = d.wall_history("rolling_spring", 3);
    }
  }

  void setup(const SetupContext& ctx) override {
    n_materials_ = ctx.material_count();
    const auto values = contact::resolve_pair_values(common_, ctx, who_);
    table_.clear();
    for (const contact::PairValues& v : values) {
      table_.push_back(linear_coefficients(normal_stiffness_, tangential_ratio_, v.restitution, v.friction,
                                           v.rolling_friction));
    }
  }

  void report_time_step(const SetupContext& ctx, TimeStepReport& report) const override {
    struct Worst {
      double value = INFINITY;
      std::string label;
      void take(double x, const std::string& l) {
        if (x < value) {
          value = x;
          label = l;
        }
      }
    } normal, tangential, duration, rolling;
    for (const contact::ContactCase& k : contact::contact_cases(ctx)) {
      const LinearCoefficients& c = table_[static_cast<std::size_t>(k.material_i) * n_materials_ + k.material_j];
      const StepLimits l = linear_step_limits(c, k.m_eff);
      normal.take(l.normal, k.label);
      tangential.take(l.tangential, k.label);
      duration.take(l.duration, k.label);
      if (common_.rolling_model == contact::RollingModel::kEpsd && c.mu_r > 0.0) {
        const double k_r = contact::epsd_stiffness(c.k_n, c.mu_r, k.r_eff);
        rolling.take(contact::explicit_step_limit(std::sqrt(k_r / k.rolling_inertia), common_.rolling_damping),
                     k.label);
      }
    }
    if (std::isfinite(normal.value)) {
      report.limit(normal.value, ("linear normal spring, " + normal.label).c_str());
      report.limit(tangential.value, ("linear tangential spring, " + tangential.label).c_str());
      report.time_scale(duration.value, ("linear contact duration, " + duration.label).c_str());
    }
    if (std::isfinite(rolling.value)) {
      report.limit(rolling.value, ("EPSD rolling stiffness, " + rolling.label).c_str());
    }
  }

  void pair_forces(const StepContext& ctx, PairBatch& pairs) override {
    contact::run_pair_batch<LinearLaw>(common_.rolling_model, table_.data(), n_materials_, options_, ctx, pairs,
                                       pair_history_);
  }

  void wall_forces(const StepContext& ctx, WallBatch& contacts) override {
    contact::run_wall_batch<LinearLaw>(common_.rolling_model, table_.data(), n_materials_, options_,
                                       wall_options_, ctx, contacts, wall_history_);
  }

 private:
  std::string who_;
  double normal_stiffness_ = 0.0;
  double tangential_ratio_ = 0.0;
  contact::CommonParams common_;
  contact::ContactOptions options_;
  contact::WallOptions wall_options_;
  contact::ContactHistory pair_history_;
  contact::ContactHistory wall_history_;
  int n_materials_ = 0;
  std::vector<LinearCoefficients> table_;  // n_materials_^2, row-major
};

}  // namespace granula::lsd

GRANULA_PLUGIN(granula::lsd::LinearSpringDashpotPlugin, "contact.linear_spring_dashpot", "1.0.0",
               granula::kRolePairForce | granula::kRoleWallForce,
               "Linear spring-dashpot contact with exact restitution, Coulomb friction, rolling resistance")
