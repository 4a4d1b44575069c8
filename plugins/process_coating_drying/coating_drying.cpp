// SPDX-License-Identifier: MIT
// process.coating_drying: the free liquid film on particles and wall cells
// dries at a constant rate (Eqs. 24, 29); a fraction alpha of the dried liquid
// becomes dry coating (Eq. 26), which grows the particle's radius (Eq. 28),
// and the mass follows Eq. 19. Plumbing only; the physics is in
// coating_drying_physics.hpp and liquid_common/.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "coating_drying_physics.hpp"
#include "granula/granula.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_common/liquid_params.hpp"

namespace granula::coating {

// A dry particle's mass is rewritten only when it differs from Eq. 19's by
// more than this (relative): the kernel's own m = rho 4/3 pi r^3 and ours
// differ by a few roundings (~1e-16), and leaving them alone keeps a dry scene
// bitwise the scene without this plugin. Liquid that left the film (to a
// bridge) is counted out of the mass as soon as it exceeds 1e-14 of it.
constexpr double kMassTolerance = 1e-14;

class CoatingDrying final : public Plugin {
 public:
  explicit CoatingDrying(const CreateArgs& args) {
    const nlohmann::json p = parse_params(args);
    drying_rate_ = param<double>(p, "drying_rate");
    wall_drying_rate_ = param<double>(p, "wall_drying_rate");
    alpha_ = param<double>(p, "loading_coefficient");
    // The liquid density: params "liquid" names a /liquids entry (read in
    // setup()), or params "liquid_density" gives it; exactly one of the two.
    liquid_name_ = liquid::liquid_name(p, {"liquid_density"});
    if (!liquid_name_) liquid_density_ = param<double>(p, "liquid_density");
    const nlohmann::json& coat = p.at("coating_density");
    coating_from_core_ = coat.is_string();  // "core": each species' own density (PHYSICS.md)
    if (!coating_from_core_) coating_density_ = coat.get<double>();
  }

  void declare(Declarations& d) override {
    using namespace granula::liquid;
    liquid_ = d.particle_scalar(kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
    cell_liquid_ = d.wall_scalar(kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
    initial_ = d.particle_scalar(kInitialVolumeField, FieldUse::kProvide, 0.0, "m^3");
    dried_ = d.particle_scalar(kDriedVolumeField, FieldUse::kProvide, 0.0, "m^3");
    liquid_dried_ = d.particle_scalar(kLiquidDriedField, FieldUse::kProvide, 0.0, "m^3");
    cell_liquid_dried_ = d.wall_scalar(kLiquidDriedField, FieldUse::kProvide, 0.0, "m^3");
    obs_dried_ = d.observable("liquid_dried", "m^3");
    obs_layer_ = d.observable("mean_dry_layer_thickness", "m");
    d.changes_particle_mass();  // Eqs. 19 and 28, every step
  }

  void setup(const SetupContext& ctx) override {
    if (liquid_name_) liquid_density_ = liquid::named_liquid(ctx, *liquid_name_).density;
    core_density_.clear();
    coat_density_.clear();
    for (int s = 0; s < ctx.species_count(); ++s) {
      const double rho = ctx.species(s).density;
      core_density_.push_back(rho);
      coat_density_.push_back(coating_from_core_ ? rho : coating_density_);
    }
    // V_ini from each particle's radius now (a value already there, from a
    // particle file, is kept), and the mass of wet particles from the start.
    const ParticleView p = ctx.particles();
    double* initial = p.scalar(initial_);
    for (std::size_t i = 0; i < p.size; ++i)
      if (!(initial[i] > 0.0)) initial[i] = liquid::sphere_volume(p.radius[i]);
    update_particles(p, 0.0, 1);
  }

  void after_integration(const StepContext& ctx, ParticleEditor& /*editor*/) override {
    update_particles(ctx.particles, particle_drying_request(drying_rate_, ctx.dt, liquid_density_), ctx.threads);
    dry_wall_cells(ctx.wall_elements, ctx.dt, ctx.threads);
  }

  void observe(const StepContext& ctx, ObservableSink& sink) override {
    const ParticleView& p = ctx.particles;
    const double* initial = p.scalar(initial_);
    const double* dried = p.scalar(dried_);
    const double* liquid_dried = p.scalar(liquid_dried_);
    double total = 0.0, layer = 0.0;
    for (std::size_t i = 0; i < p.size; ++i) {
      total += liquid_dried[i];
      layer += dry_layer_thickness(initial[i], dried[i]);
    }
    const WallElementView& w = ctx.wall_elements;
    if (w.size > 0) {
      const double* cell_dried = w.scalar(cell_liquid_dried_);
      for (std::size_t e = 0; e < w.size; ++e) total += cell_dried[e];
    }
    sink.set(obs_dried_, total);
    sink.set(obs_layer_, p.size > 0 ? layer / static_cast<double>(p.size) : 0.0);
  }

 private:
  // Drying (Eqs. 24, 26) with `request` per particle, then radius (Eq. 28),
  // mass (Eq. 19) and inertia. Each iteration writes only particle i.
  void update_particles(const ParticleView& p, double request, int threads) const {
    double* liquid = p.scalar(liquid_);
    double* initial = p.scalar(initial_);
    double* dried = p.scalar(dried_);
    double* liquid_dried = p.scalar(liquid_dried_);
    const double* rho_core = core_density_.data();
    const double* rho_coat = coat_density_.data();
    const double rho_l = liquid_density_, alpha = alpha_;
    const int team = team_size(threads, p.size, 4 * kMinItemsPerThread);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (std::size_t i = 0; i < p.size; ++i) {
      // A particle a source inserted since the last step has no V_ini yet.
      if (!(initial[i] > 0.0)) initial[i] = liquid::sphere_volume(p.radius[i]);
      const std::int32_t s = p.species[i];
      if (!(liquid[i] > 0.0)) {
        // Dry: nothing to do unless the mass still counts liquid that left
        // the film (lent to a bridge) since the last step.
        const double m = liquid::particle_mass(initial[i], initial[i] + dried[i], 0.0, rho_core[s], rho_coat[s], rho_l);
        if (std::fabs(p.mass[i] - m) > kMassTolerance * m) {
          p.mass[i] = m;
          p.inertia[i] = inertia_of_sphere(m, p.radius[i]);
        }
        continue;
      }
      FilmState film{liquid[i], liquid_dried[i], dried[i]};
      const double r = dry_film(film, request, alpha);
      liquid[i] = film.liquid;
      liquid_dried[i] = film.liquid_dried;
      dried[i] = film.dried_volume;
      // The radius (Eq. 28, a cube root) changes only when coating formed:
      // with alpha = 0 (or nothing dried) the particle keeps its radius bit for
      // bit, and the step costs no root.
      if (r > 0.0 && alpha > 0.0) {
        const CoatedBody b = coated_body(initial[i], film.dried_volume, film.liquid, rho_core[s], rho_coat[s], rho_l);
        p.radius[i] = b.radius;
        p.mass[i] = b.mass;
        p.inertia[i] = b.inertia;
      } else {
        const double m = liquid::particle_mass(initial[i], initial[i] + film.dried_volume, film.liquid, rho_core[s],
                                               rho_coat[s], rho_l);
        p.mass[i] = m;
        p.inertia[i] = inertia_of_sphere(m, p.radius[i]);
      }
    }
  }

  // Eq. 29 on every wall cell holding liquid; cells never grow.
  void dry_wall_cells(const WallElementView& w, double dt, int threads) const {
    if (w.size == 0 || !(wall_drying_rate_ > 0.0)) return;
    double* cell = w.scalar(cell_liquid_);
    double* cell_dried = w.scalar(cell_liquid_dried_);
    const double* area = w.area;
    const double flux = wall_drying_rate_, rho_l = liquid_density_;
    const int team = team_size(threads, w.size, 4 * kMinItemsPerThread);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (std::size_t e = 0; e < w.size; ++e) {
      if (!(cell[e] > 0.0)) continue;
      const double r = dried_this_step(cell[e], cell_dried[e], wall_drying_request(flux, area[e], dt, rho_l));
      cell[e] -= r;
      cell_dried[e] += r;
    }
  }

  double drying_rate_ = 0.0;       // phi_R, kg/s per particle
  double wall_drying_rate_ = 0.0;  // kg/(s m^2) of wall cell
  double alpha_ = 0.0;
  double liquid_density_ = 0.0;             // rho_l, from params or (from setup() on) the liquid
  std::optional<std::string> liquid_name_;  // the /liquids entry, if the params name one
  bool coating_from_core_ = true;
  double coating_density_ = 0.0;
  std::vector<double> core_density_;  // by species
  std::vector<double> coat_density_;  // by species
  ParticleScalarId liquid_, initial_, dried_, liquid_dried_;
  WallScalarId cell_liquid_, cell_liquid_dried_;
  ObservableId obs_dried_, obs_layer_;
};

}  // namespace granula::coating

GRANULA_PLUGIN(granula::coating::CoatingDrying, "process.coating_drying", "1.0.0", granula::kRoleProcess,
               "Drying of the liquid film on particles and walls, coating growth of radius and mass (Eqs. 19, 24-29)")
