// SPDX-License-Identifier: MIT
// liquid.bridges: the liquid state of a wet scene and the life of its liquid
// bridges (Sections 2.3.1 and 2.4 of the paper; shared/PHYSICS.md). It owns the
// particle and wall-cell liquid, seeds it, forms a bridge when the gap falls
// below the sum of the film thicknesses (Eqs. 13, 14), ruptures it at the Lian
// distance (Eq. 15), and moves liquid with the conserving rules of
// liquid_common/volume_rules.hpp. Forces come from the capillary and viscous
// plugins, which read the bridge volumes this plugin keeps.
#include <granula/granula.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "liquid_bridges/bridge_lifecycle.hpp"
#include "liquid_bridges/bridge_state.hpp"
#include "liquid_common/film.hpp"
#include "liquid_common/liquid_params.hpp"

namespace {

using namespace granula;
using namespace granula::liquid;

// A bridged pair is held in the batch by its bridge volume (hold_pairs) until
// its gap passes h_rup; the kernel's lists must still hold it then, or it drops
// the history (and the liquid) with the pair. The held range therefore exceeds
// the largest rupture distance by this fraction, plus what the fastest particle
// can travel in a few steps (a wall moving faster than every particle is
// covered by the fraction for bridges of sub-millimetre rupture distance at the
// rotor's speeds; a bridge lost anyway is reported as liquid_lost).
constexpr double kRuptureMargin = 0.1;
constexpr double kMotionSteps = 4.0;

class LiquidBridges final : public Plugin {
 public:
  explicit LiquidBridges(const CreateArgs& args) : log_(args.log) {
    const auto p = parse_params(args);
    // The contact angle: params "liquid" names a /liquids entry (read in
    // setup()), or params "contact_angle" gives it; exactly one of the two.
    liquid_name_ = liquid_name(p, {"contact_angle"});
    if (!liquid_name_) contact_angle_degrees_ = param<double>(p, "contact_angle");
    initial_liquid_ = param<double>(p, "initial_liquid_volume");
    wall_film_ = param<double>(p, "initial_wall_film_thickness");
  }

  void declare(Declarations& d) override {
    // Particles without their own value (a CSV column `liquid_volume`) start
    // with initial_liquid_volume.
    liquid_ = d.particle_scalar(kLiquidVolumeField, FieldUse::kProvide, initial_liquid_, "m^3");
    received_ = d.particle_scalar(kLiquidReceivedField, FieldUse::kProvide, 0.0, "m^3");
    cell_liquid_ = d.wall_scalar(kLiquidVolumeField, FieldUse::kProvide, 0.0, "m^3");
    cell_received_ = d.wall_scalar(kLiquidReceivedField, FieldUse::kProvide, 0.0, "m^3");
    pair_bridge_ = d.pair_history(kBridgeHistory, BridgeLayout::kWidth, /*antisymmetric=*/false);
    wall_bridge_ = d.wall_history(kBridgeHistory, BridgeLayout::kWidth);
    // The bridge volume holds its pair: zero after a rupture, non-zero while it lives.
    static_assert(BridgeLayout::kVolume == 0, "the hold reads the first value of the bridge history");
    d.hold_pairs(pair_bridge_);
    d.hold_wall_contacts(wall_bridge_);
    obs_bridges_ = d.observable("n_bridges", "1");
    obs_particles_ = d.observable("liquid_on_particles", "m^3");
    obs_in_bridges_ = d.observable("liquid_in_bridges", "m^3");
    obs_walls_ = d.observable("liquid_on_walls", "m^3");
    // The balance columns: sources (droplet nozzle, spray zone, homogeneous
    // wetting) add what they injected, what is in flight and what they lost;
    // this plugin adds the liquid of bridges that vanished without rupture.
    // Declared here too, so every wet run has the whole balance.
    obs_initial_ = d.observable("liquid_initial", "m^3");
    d.observable("liquid_injected", "m^3");
    d.observable("liquid_in_flight", "m^3");
    obs_lost_ = d.observable("liquid_lost", "m^3");
    obs_film_ = d.observable("mean_film_thickness", "m");
    obs_formed_ = d.observable("bridges_formed", "1");  // cumulative
    obs_ruptured_ = d.observable("bridges_ruptured", "1");
  }

  void setup(const SetupContext& ctx) override {
    if (liquid_name_) contact_angle_degrees_ = named_liquid(ctx, *liquid_name_).contact_angle;
    theta_ = contact_angle_degrees_ * std::numbers::pi / 180.0;
    lifecycle_ = BridgeLifecycle(theta_);
    const ParticleView p = ctx.particles();
    const double* liquid = p.scalar(liquid_);
    for (std::size_t i = 0; i < p.size; ++i)
      if (!(liquid[i] >= 0.0) || !std::isfinite(liquid[i]))
        throw std::runtime_error("particle id " + std::to_string(p.id[i]) + " has liquid_volume " +
                                 std::to_string(liquid[i]) + ": expected a finite volume >= 0 (m^3)");
    const WallElementView walls = ctx.wall_elements();
    if (walls.size > 0) {
      double* cell = walls.scalar(cell_liquid_);
      for (std::size_t e = 0; e < walls.size; ++e) cell[e] = wall_liquid_volume_for_film(wall_film_, walls.area[e]);
    }
    initial_total_ = 0.0;
    for (std::size_t i = 0; i < p.size; ++i) initial_total_ += liquid[i];
    if (walls.size > 0)
      for (std::size_t e = 0; e < walls.size; ++e) initial_total_ += walls.scalar(cell_liquid_)[e];
    update_range(p, walls);
  }

  // Pairs that may form a bridge enter the batch by range; bridges stay in it
  // by their hold, so unbridged pairs within rupture distance stay out.
  double interaction_range() const override { return range_; }
  double held_range() const override { return held_range_; }

  void after_forces(const StepContext& ctx, const PairBatch& pairs, const WallBatch& walls,
                    ParticleEditor& /*editor*/) override {
    const ParticleView& p = ctx.particles;
    const WallElementView& we = ctx.wall_elements;
    // A dry scene stops here: no liquid anywhere and no bridge.
    if (!update_range(p, we) && bridges_ == 0) return;
    LiquidArrays a;
    a.particle_liquid = p.scalar(liquid_);
    a.radius = p.radius;
    a.n_particles = p.size;
    if (we.size > 0) {
      a.cell_liquid = we.scalar(cell_liquid_);
      a.cell_area = we.area;
      a.n_cells = we.size;
    }
    const LifecycleResult r = lifecycle_.step(pairs, pair_bridge_, walls, wall_bridge_, a);
    // Bridges present at the end of the last step but missing from the batches
    // now were dropped by the kernel (a partner left the domain, or the pair
    // jumped beyond the held range in one step): their liquid is gone. Account it.
    if (r.bridges_seen < bridges_) {
      lost_ += std::max(0.0, bridge_volume_ - r.volume_seen);
      if (!warned_lost_) {
        log_.warn("liquid bridges vanished without rupture (a partner left the domain, or a pair moved beyond the "
                 "held range within one step); their liquid is counted in liquid_lost");
        warned_lost_ = true;
      }
    }
    formed_ += r.formed;
    ruptured_ += r.ruptured;
    bridges_ = r.bridges;
    bridge_volume_ = r.bridge_volume;
    held_range_ = bridges_ > 0
                      ? (1.0 + kRuptureMargin) * r.max_rupture_distance + kMotionSteps * ctx.dt * max_speed(p)
                      : 0.0;
  }

  void observe(const StepContext& ctx, ObservableSink& sink) override {
    const ParticleView& p = ctx.particles;
    const WallElementView& we = ctx.wall_elements;
    const double* liquid = p.scalar(liquid_);
    double on_particles = 0.0, film = 0.0, on_walls = 0.0;
    for (std::size_t i = 0; i < p.size; ++i) {
      on_particles += liquid[i];
      film += particle_film_thickness(liquid[i], p.radius[i]);
    }
    if (we.size > 0) {
      const double* cell = we.scalar(cell_liquid_);
      for (std::size_t e = 0; e < we.size; ++e) on_walls += cell[e];
    }
    sink.set(obs_bridges_, static_cast<double>(bridges_));
    sink.set(obs_particles_, on_particles);
    sink.set(obs_in_bridges_, bridge_volume_);
    sink.set(obs_walls_, on_walls);
    sink.set(obs_initial_, initial_total_);
    sink.add(obs_lost_, lost_);
    sink.set(obs_film_, p.size > 0 ? film / static_cast<double>(p.size) : 0.0);
    sink.set(obs_formed_, static_cast<double>(formed_));
    sink.set(obs_ruptured_, static_cast<double>(ruptured_));
  }

  // Checkpoints: the ranges the next step's lists are sized by, the bridge
  // count and volume the next step compares with, and the balance counters.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    out.write(initial_total_), out.write(range_), out.write(held_range_);
    out.write<std::uint64_t>(bridges_), out.write<std::uint64_t>(formed_), out.write<std::uint64_t>(ruptured_);
    out.write(bridge_volume_), out.write(lost_), out.write(warned_lost_);
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    initial_total_ = in.read<double>(), range_ = in.read<double>(), held_range_ = in.read<double>();
    bridges_ = static_cast<std::size_t>(in.read<std::uint64_t>());
    formed_ = static_cast<std::size_t>(in.read<std::uint64_t>());
    ruptured_ = static_cast<std::size_t>(in.read<std::uint64_t>());
    bridge_volume_ = in.read<double>(), lost_ = in.read<double>(), warned_lost_ = in.read<bool>();
  }

 private:
  // The range for the next step: pairs that could form a bridge (gap below the
  // largest possible sum of two films). Returns whether any liquid exists.
  bool update_range(const ParticleView& p, const WallElementView& we) {
    const double* liquid = p.scalar(liquid_);
    // One pass over the liquid alone while the particles are dry (the cost of
    // an idle liquid model); the radii only matter once there is liquid.
    double max_liquid = 0.0, min_radius = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size; ++i) max_liquid = std::max(max_liquid, liquid[i]);
    if (max_liquid > 0.0)
      for (std::size_t i = 0; i < p.size; ++i) min_radius = std::min(min_radius, p.radius[i]);
    double max_cell_film = 0.0, cell_total = 0.0;
    if (we.size > 0) {
      const double* cell = we.scalar(cell_liquid_);
      for (std::size_t e = 0; e < we.size; ++e) {
        cell_total += cell[e];
        max_cell_film = std::max(max_cell_film, wall_film_thickness(cell[e], we.area[e]));
      }
    }
    // Eq. 13 grows with the liquid and shrinks with the radius: h0(max V, min r)
    // bounds every particle's film.
    const double max_film = max_liquid > 0.0 ? particle_film_thickness(max_liquid, min_radius) : 0.0;
    range_ = max_film + std::max(max_film, max_cell_film);
    return max_liquid > 0.0 || cell_total > 0.0;
  }

  // The fastest particle's speed, for the rupture margin (only while bridges exist).
  static double max_speed(const ParticleView& p) {
    double max_v2 = 0.0;
    for (std::size_t i = 0; i < p.size; ++i) max_v2 = std::max(max_v2, norm2(p.velocity[i]));
    return std::sqrt(max_v2);
  }

  Log log_;
  std::optional<std::string> liquid_name_;  // the /liquids entry, if params name one
  double contact_angle_degrees_ = 0.0;      // from params or that entry
  double theta_ = 0.0;                      // rad, from setup() on
  double initial_liquid_ = 0.0;
  double wall_film_ = 0.0;
  BridgeLifecycle lifecycle_{0.0};
  ParticleScalarId liquid_, received_;
  WallScalarId cell_liquid_, cell_received_;
  PairHistoryId pair_bridge_, wall_bridge_;
  ObservableId obs_bridges_, obs_particles_, obs_in_bridges_, obs_walls_, obs_initial_, obs_lost_, obs_film_, obs_formed_, obs_ruptured_;
  double initial_total_ = 0.0;  // particles and walls at set-up
  double range_ = 0.0;
  double held_range_ = 0.0;  // existing bridges up to their rupture distance
  std::size_t bridges_ = 0, formed_ = 0, ruptured_ = 0;
  double bridge_volume_ = 0.0;
  double lost_ = 0.0;
  bool warned_lost_ = false;
};

}  // namespace

GRANULA_PLUGIN(LiquidBridges, "liquid.bridges", "1.0.0", granula::kRoleProcess,
               "Liquid on particles and wall cells; liquid bridges form, lend and return liquid, conserving volume")
