// SPDX-License-Identifier: MIT
// liquid.viscous_lubrication: the viscous force of a liquid bridge (coating
// paper Eqs. 17 and 18), normal and tangential dampers integrated with an
// exponential, implicit or explicit scheme, for particle pairs and particle-wall
// contacts while a bridge exists. Plumbing only; the physics is in
// viscous_lubrication_physics.hpp and liquid_common/lubrication.hpp. Bridges are
// formed and ruptured by liquid.bridges; this plugin only reads their volume.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "contact_common/contact_cases.hpp"
#include "contact_common/effective_properties.hpp"
#include "granula/granula.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_bridges/bridged_entries.hpp"
#include "liquid_common/liquid_params.hpp"
#include "viscous_lubrication_physics.hpp"

namespace granula::viscous {

namespace {

liquid::DamperScheme parse_scheme(const std::string& s) {
  if (s == "exponential") return liquid::DamperScheme::kExponential;
  if (s == "implicit") return liquid::DamperScheme::kImplicit;
  if (s == "explicit") return liquid::DamperScheme::kExplicit;
  throw std::runtime_error("params/scheme: expected \"exponential\", \"implicit\" or \"explicit\", found \"" + s + "\"");
}

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

// Sum and count of the per-contact magnitudes of one batch, kept as |F|^2; a
// negative entry marks a contact without a bridge. Serial, so the observable
// is the same for every thread count.
void add_magnitudes(const std::vector<double>& squared_magnitudes, double& sum, std::size_t& count) {
  for (const double m2 : squared_magnitudes) {
    if (m2 < 0.0) continue;
    sum += std::sqrt(m2);
    ++count;
  }
}

// Entries [begin, end) of part c when n entries are cut into `parts` parts.
std::size_t part_begin(std::size_t n, int parts, int c) {
  return n / static_cast<std::size_t>(parts) * static_cast<std::size_t>(c) +
         std::min(n % static_cast<std::size_t>(parts), static_cast<std::size_t>(c));
}

}  // namespace

class ViscousLubricationPlugin final : public Plugin {
 public:
  explicit ViscousLubricationPlugin(const CreateArgs& args) {
    const nlohmann::json p = parse_params(args);
    // The viscosity: params "liquid" names a /liquids entry (read in setup()),
    // or params "viscosity" gives it; exactly one of the two.
    liquid_name_ = liquid::liquid_name(p, {"viscosity"});
    if (!liquid_name_) params_.viscosity = param<double>(p, "viscosity");
    params_.min_gap_fraction = param<double>(p, "min_gap_fraction");
    params_.scheme = parse_scheme(param<std::string>(p, "scheme"));
  }

  void declare(Declarations& d) override {
    // A damper: it only ever takes energy out (the stability guard's energy check).
    d.passive_forces();
    // Required, not provided: without liquid.bridges in the pipeline the scene
    // is refused with a message naming the missing field.
    d.particle_scalar(liquid::kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
    pair_bridge_ = d.pair_history(liquid::kBridgeHistory, liquid::BridgeLayout::kWidth, false);
    wall_bridge_ = d.wall_history(liquid::kBridgeHistory, liquid::BridgeLayout::kWidth);
    mean_force_ = d.observable("mean_viscous_force", "N");
    // The bridges' dimensionless numbers (issue 10's accounting lists them):
    // the viscous Stokes number m* |u_n| / (6 pi eta R^2) and, when the liquid
    // is named (its surface tension known), the capillary number of Eq. 16.
    relative_speed_ = d.observable("bridge_relative_speed", "m/s");
    stokes_ = d.observable("bridge_stokes_number", "1");
    if (liquid_name_) capillary_ = d.observable("capillary_number", "1");
  }

  void setup(const SetupContext& ctx) override {
    if (!liquid_name_) return;
    const LiquidProperties liquid = liquid::named_liquid(ctx, *liquid_name_);
    params_.viscosity = liquid.viscosity;
    surface_tension_ = liquid.surface_tension;
  }

  // The explicit limit 2 m*/c_n at h_min for the lightest, most damped case
  // (every species pair at its extreme radii, every species at every wall
  // material): a hard limit for the explicit scheme; for the stable schemes,
  // which have no limit, the same number (twice the damper's relaxation time
  // m*/c_n) as a time scale: a dt above it is stable but damps in one step.
  void report_time_step(const SetupContext& ctx, TimeStepReport& report) const override {
    double worst = INFINITY;
    std::string label;
    for (const contact::ContactCase& k : contact::contact_cases(ctx)) {
      const double limit = explicit_normal_step_limit(params_, k.r_eff, k.m_eff);
      if (limit < worst) {
        worst = limit;
        label = k.label;
      }
    }
    if (!std::isfinite(worst)) return;
    const std::string what = fmt::format("lubrication damper 2 m*/c_n at h_min = {:g} R (Eq. 17), {}",
                                         params_.min_gap_fraction, label);
    if (params_.scheme == liquid::DamperScheme::kExplicit) {
      report.limit(worst, ("explicit " + what).c_str());
    } else {
      report.time_scale(worst, what.c_str());
    }
  }

  // Each of the `team` threads takes a contiguous part of the batch, lists its
  // bridged entries (liquid_bridges/bridged_entries.hpp) and evaluates those only.
  void pair_forces(const StepContext& ctx, PairBatch& b) override {
    const ParticleView& p = ctx.particles;
    const double dt = ctx.dt;
    const ViscousParams params = params_;
    const PairHistoryId bridge = pair_bridge_;
    pair_magnitude_.resize(b.size);
    pair_speed2_.resize(b.size);
    pair_stokes_.resize(b.size);
    bridged_.resize(b.size);
    double* magnitude = pair_magnitude_.data();
    double* speed2 = pair_speed2_.data();
    double* stokes = pair_stokes_.data();
    std::int32_t* bridged = bridged_.data();
    const int team = team_size(ctx.threads, b.size);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (int part = 0; part < team; ++part) {
      const std::size_t begin = part_begin(b.size, team, part), end = part_begin(b.size, team, part + 1);
      std::fill(magnitude + begin, magnitude + end, -1.0);  // no bridge
      const std::size_t n = liquid::list_bridged(b.history, bridge, b.slot, begin, end, bridged + begin);
      for (std::size_t t = 0; t < n; ++t) {
        const std::size_t k = static_cast<std::size_t>(bridged[begin + t]);
        const std::int32_t i = b.i[k];
        const std::int32_t j = b.j[k];
        const double gap = b.gap[k];
        const double inv_m_i = 1.0 / p.mass[i], inv_m_j = 1.0 / p.mass[j];
        ViscousContact s;
        s.n = b.normal[k];
        s.gap = gap;
        s.v_rel = b.v_rel[k];
        s.r_eff = contact::reduced(p.radius[i], p.radius[j]);  // Eq. 12
        s.normal_mobility = inv_m_i + inv_m_j;
        s.c_i = p.radius[i] + 0.5 * gap;
        s.c_j = p.radius[j] + 0.5 * gap;
        s.tangential_mobility = tangential_mobility(inv_m_i, 1.0 / p.inertia[i], s.c_i, inv_m_j, 1.0 / p.inertia[j], s.c_j);
        const ViscousForces f = viscous_force(params, s, dt);
        b.force[k] += f.force;
        b.torque_i[k] += f.torque_i;
        b.torque_j[k] += f.torque_j;
        magnitude[k] = norm2(f.force);  // its square root only when observed
        speed2[k] = norm2(s.v_rel);
        stokes[k] = std::abs(dot(s.v_rel, s.n)) / (s.normal_mobility * 6.0 * M_PI * params.viscosity * s.r_eff * s.r_eff);
      }
    }
    pair_step_ = ctx.step;
  }

  void wall_forces(const StepContext& ctx, WallBatch& b) override {
    const ParticleView& p = ctx.particles;
    const double dt = ctx.dt;
    const ViscousParams params = params_;
    const PairHistoryId bridge = wall_bridge_;
    wall_magnitude_.resize(b.size);
    bridged_.resize(b.size);
    double* magnitude = wall_magnitude_.data();
    std::int32_t* bridged = bridged_.data();
    const int team = team_size(ctx.threads, b.size);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (int part = 0; part < team; ++part) {
      const std::size_t begin = part_begin(b.size, team, part), end = part_begin(b.size, team, part + 1);
      std::fill(magnitude + begin, magnitude + end, -1.0);
      const std::size_t n = liquid::list_bridged(b.history, bridge, b.slot, begin, end, bridged + begin);
      for (std::size_t t = 0; t < n; ++t) {
        const std::size_t k = static_cast<std::size_t>(bridged[begin + t]);
        const std::int32_t i = b.particle[k];
        const double r = p.radius[i];
        const double gap = b.gap[k];
        const double inv_m = 1.0 / p.mass[i];
        ViscousContact s;
        s.n = b.normal[k];
        s.gap = gap;
        s.v_rel = b.v_rel[k];
        s.r_eff = r;  // a wall is a sphere of infinite radius and mass (Eq. 12)
        s.normal_mobility = inv_m;
        s.c_i = r + 0.5 * gap;
        s.tangential_mobility = wall_tangential_mobility(inv_m, 1.0 / p.inertia[i], s.c_i);
        const ViscousForces f = viscous_force(params, s, dt);
        b.force[k] += f.force;
        b.torque[k] += f.torque_i;
        magnitude[k] = norm2(f.force);
      }
    }
    wall_step_ = ctx.step;
  }

  // Mean |F| over the pair and wall contacts that had a bridge at the last
  // force evaluation (0 when there were none).
  void observe(const StepContext& ctx, ObservableSink& sink) override {
    double sum = 0.0;
    std::size_t count = 0;
    if (pair_step_ == ctx.step) add_magnitudes(pair_magnitude_, sum, count);
    if (wall_step_ == ctx.step) add_magnitudes(wall_magnitude_, sum, count);
    sink.set(mean_force_, count ? sum / static_cast<double>(count) : 0.0);
    // Means over the bridged particle pairs of the last force evaluation; the
    // capillary number uses their mean relative speed (PHYSICS.md on Eq. 16).
    double speed = 0.0, stokes = 0.0;
    std::size_t bridged = 0;
    if (pair_step_ == ctx.step)
      for (std::size_t k = 0; k < pair_magnitude_.size(); ++k) {
        if (pair_magnitude_[k] < 0.0) continue;
        speed += std::sqrt(pair_speed2_[k]);
        stokes += pair_stokes_[k];
        ++bridged;
      }
    const double n = bridged ? static_cast<double>(bridged) : 1.0;
    sink.set(relative_speed_, speed / n);
    sink.set(stokes_, stokes / n);
    if (liquid_name_) sink.set(capillary_, params_.viscosity * (speed / n) / surface_tension_);
  }

 private:
  ViscousParams params_;
  std::optional<std::string> liquid_name_;  // the /liquids entry, if the params name one
  PairHistoryId pair_bridge_;
  PairHistoryId wall_bridge_;
  ObservableId mean_force_;
  ObservableId relative_speed_, stokes_, capillary_;
  double surface_tension_ = 0.0;  // known when the liquid is named
  // |F|^2 per batch entry of the last call, -1 without a bridge; the step of that
  // call (the kernel skips a plugin whose batch is empty, leaving these stale).
  std::vector<double> pair_magnitude_;
  std::vector<double> wall_magnitude_;
  std::vector<double> pair_speed2_, pair_stokes_;  // |v_rel|^2 and Stokes number per bridged pair entry
  std::vector<std::int32_t> bridged_;  // scratch: the bridged entries of a batch
  std::uint64_t pair_step_ = kNever;
  std::uint64_t wall_step_ = kNever;
};

}  // namespace granula::viscous

GRANULA_PLUGIN(granula::viscous::ViscousLubricationPlugin, "liquid.viscous_lubrication", "1.0.0",
               granula::kRolePairForce | granula::kRoleWallForce,
               "Viscous lubrication force of liquid bridges (Eqs. 17, 18) with exponential, implicit or explicit damper schemes")
