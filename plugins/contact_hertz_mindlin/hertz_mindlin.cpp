// SPDX-License-Identifier: MIT
// contact.hertz_mindlin: Hertz normal force with Tsuji damping, Mindlin no-slip
// tangential spring with Coulomb friction, optional rolling resistance
// (paper Eqs. 6 to 9). Plumbing only; the physics is in hertz_mindlin_physics.hpp,
// tsuji_restitution.hpp and contact_common/.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "contact_common/contact_cases.hpp"
#include "contact_common/contact_loops.hpp"
#include "contact_common/contact_params.hpp"
#include "granula/granula.hpp"
#include "hertz_mindlin_physics.hpp"
#include "tsuji_restitution.hpp"

namespace granula::hertz {

class HertzMindlinPlugin final : public Plugin {
 public:
  explicit HertzMindlinPlugin(const CreateArgs& args)
      : log_(args.log),
        who_(std::string("contact.hertz_mindlin '") + (args.instance_name ? args.instance_name : "") + "'") {
    const nlohmann::json p = parse_params(args);
    damping_ = param<std::string>(p, "damping") == "liggghts" ? Damping::kLiggghts : Damping::kTsuji;
    const bool peer = damping_ == Damping::kLiggghts;
    // Defaults that follow the variant: LIGGGHTS neither clips nor restores
    // the spring length; the default model does both.
    common_ = contact::read_common_params(
        p, peer ? contact::SpringRotation::kProject : contact::SpringRotation::kRotate);
    const auto clip = p.find("clip_normal_force");
    clipped_ = clip == p.end() ? !peer : clip->get<bool>();
    options_.rotation = common_.rotation;
    options_.sliding = peer ? contact::SlidingRule::kSpringOnly : contact::SlidingRule::kTotalForce;
    options_.rolling_damping = common_.rolling_damping;
    wall_options_.rolling_at_contact_radius = peer;
  }

  void declare(Declarations& d) override {
    // Elastic plus dissipative: no net work (the stability guard's energy check).
    d.passive_forces();
    d.material_property("youngs_modulus", "Pa");
    d.material_property("poisson_ratio", "1");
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
    const auto elastic = contact::read_elastic_properties(ctx, who_);
    const auto values = contact::resolve_pair_values(common_, ctx, who_);
    std::map<double, double> alpha_of_e;  // one ODE solve per distinct e
    table_.assign(values.size(), HertzCoefficients{});
    for (int a = 0; a < n_materials_; ++a) {
      for (int b = 0; b < n_materials_; ++b) {
        const auto& ea = elastic[a];
        const auto& eb = elastic[b];
        const auto& v = values[static_cast<std::size_t>(a) * n_materials_ + b];
        const double e_star = contact::effective_youngs_modulus(ea.youngs_modulus, ea.poisson_ratio,
                                                                eb.youngs_modulus, eb.poisson_ratio);
        const double g_star = contact::effective_shear_modulus(ea.youngs_modulus, ea.poisson_ratio,
                                                               eb.youngs_modulus, eb.poisson_ratio);
        double damping_parameter = 0.0;
        if (damping_ == Damping::kTsuji) {
          auto it = alpha_of_e.find(v.restitution);
          if (it == alpha_of_e.end()) {
            it = alpha_of_e.emplace(v.restitution, tsuji_alpha(v.restitution, clipped_)).first;
            log_.info("restitution {} -> Tsuji alpha {:.10f} ({} normal force)", v.restitution,
                      it->second, clipped_ ? "clipped" : "unclipped");
          }
          damping_parameter = it->second;
        } else {
          damping_parameter = contact::liggghts_beta(v.restitution);
        }
        table_[static_cast<std::size_t>(a) * n_materials_ + b] = hertz_coefficients(
            e_star, g_star, damping_, damping_parameter, clipped_, v.friction, v.rolling_friction);
      }
    }
  }

  void report_time_step(const SetupContext& ctx, TimeStepReport& report) const override {
    const double v = ctx.expected_impact_speed();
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
      const HertzCoefficients& c = table_[static_cast<std::size_t>(k.material_i) * n_materials_ + k.material_j];
      if (!std::isfinite(c.kn_factor) || !(v > 0.0)) continue;
      const StepLimits l = hertz_step_limits(c, k.m_eff, k.r_eff, v);
      normal.take(l.normal, k.label);
      tangential.take(l.tangential, k.label);
      duration.take(l.duration, k.label);
      if (common_.rolling_model == contact::RollingModel::kEpsd && c.mu_r > 0.0) {
        const double delta = hertz_max_overlap(k.m_eff, k.r_eff, 0.75 * c.kn_factor, v);
        const double k_r = contact::epsd_stiffness(1.5 * c.kn_factor * std::sqrt(k.r_eff * delta), c.mu_r, k.r_eff);
        rolling.take(contact::explicit_step_limit(std::sqrt(k_r / k.rolling_inertia), common_.rolling_damping), k.label);
      }
    }
    const std::string at = " at " + fmt::format("{:g}", v) + " m/s impact, ";
    if (std::isfinite(normal.value)) {
      report.limit(normal.value, ("Hertz normal stiffness" + at + normal.label).c_str());
      report.limit(tangential.value, ("Mindlin tangential stiffness" + at + tangential.label).c_str());
      report.time_scale(duration.value, ("Hertz contact duration" + at + duration.label).c_str());
    }
    if (std::isfinite(rolling.value)) {
      report.limit(rolling.value, ("EPSD rolling stiffness" + at + rolling.label).c_str());
    }
  }

  void pair_forces(const StepContext& ctx, PairBatch& pairs) override {
    contact::run_pair_batch<HertzLaw>(common_.rolling_model, table_.data(), n_materials_, options_,
                                      ctx, pairs, pair_history_);
  }

  void wall_forces(const StepContext& ctx, WallBatch& contacts) override {
    contact::run_wall_batch<HertzLaw>(common_.rolling_model, table_.data(), n_materials_, options_,
                                      wall_options_, ctx, contacts, wall_history_);
  }

 private:
  Log log_;
  std::string who_;
  Damping damping_ = Damping::kTsuji;
  bool clipped_ = true;
  contact::CommonParams common_;
  contact::ContactOptions options_;
  contact::WallOptions wall_options_;
  contact::ContactHistory pair_history_;
  contact::ContactHistory wall_history_;
  int n_materials_ = 0;
  std::vector<HertzCoefficients> table_;  // n_materials_^2, row-major
};

}  // namespace granula::hertz

GRANULA_PLUGIN(granula::hertz::HertzMindlinPlugin, "contact.hertz_mindlin", "1.0.0",
               granula::kRolePairForce | granula::kRoleWallForce,
               "Hertz-Mindlin contact with Tsuji damping (exact restitution), Coulomb friction, rolling resistance")
