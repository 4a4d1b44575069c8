// SPDX-License-Identifier: MIT
// process.spray_zone: the spray as a region instead of droplets (Fries et al.
// 2011, Suzzi et al. 2012, as the paper's introduction describes them): every
// step, the particles whose centres are inside the zone share the liquid the
// nozzle would have delivered in that step (spray_rate.hpp: the same rate to
// round-off as source.droplet_nozzle with the same droplet_rate and
// droplet_diameter). Liquid due while no particle is inside waits in the zone
// (reported as liquid_in_flight) and goes to the next particles that enter.
// It costs one pass over the particles per step and no droplets.
#include <granula/granula.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "process_spray_zone/spray_zone_geometry.hpp"
#include "spray_common/spray_liquid.hpp"
#include "spray_common/spray_rate.hpp"

namespace {

using namespace granula;

Vec3 vec3_at(const nlohmann::json& p, const char* key) {
  const auto v = p.at(key).get<std::vector<double>>();
  return {v.at(0), v.at(1), v.at(2)};
}

class SprayZone final : public Plugin {
 public:
  explicit SprayZone(const CreateArgs& args) : rate_(spray::spray_rate_from_params(parse_params(args), false)) {
    const auto p = parse_params(args);
    const auto& zone = p.at("zone");
    is_cone_ = zone.at("type").get<std::string>() == "cone";
    if (is_cone_) {
      const Vec3 axis = vec3_at(zone, "axis");
      if (!(norm(axis) > 0.0)) throw std::invalid_argument("zone/axis must not be the zero vector");
      cone_ = spray::make_zone_cone(vec3_at(zone, "apex"), axis, zone.at("angle").get<double>(),
                                    zone.at("length").get<double>());
    } else {
      box_ = {vec3_at(zone, "min"), vec3_at(zone, "max")};
      if (!(box_.lo.x < box_.hi.x && box_.lo.y < box_.hi.y && box_.lo.z < box_.hi.z))
        throw std::invalid_argument("zone/max must exceed zone/min in every coordinate");
    }
    by_area_ = param<std::string>(p, "share") == "projected_area";
  }

  void declare(Declarations& d) override {
    liquid_.declare(d, /*walls=*/false);
    obs_inside_ = d.observable("spray_zone_particles", "1");
  }

  void after_integration(const StepContext& ctx, ParticleEditor& /*editor*/) override {
    const double due = rate_.volume_by(ctx.time);
    pending_ += due - released_;
    released_ = due;
    if (!(pending_ > 0.0)) return;
    const ParticleView& p = ctx.particles;
    // The particles inside, and their weights (1, or r^2 for a share by
    // projected area, the cross-section a spray of droplets would hit).
    inside_.clear();
    double total_weight = 0.0;
    for (std::size_t i = 0; i < p.size; ++i) {
      if (!(is_cone_ ? spray::inside(cone_, p.position[i]) : spray::inside(box_, p.position[i]))) continue;
      inside_.push_back(static_cast<std::int32_t>(i));
      total_weight += by_area_ ? p.radius[i] * p.radius[i] : 1.0;
    }
    n_inside_ = inside_.size();
    if (inside_.empty()) return;  // the liquid waits for particles
    // Each share is computed from the total, and the last particle gets the
    // rest, so the zone keeps nothing back (to the round-off of the sums).
    double given = 0.0;
    for (std::size_t m = 0; m + 1 < inside_.size(); ++m) {
      const auto i = static_cast<std::size_t>(inside_[m]);
      const double share = pending_ * (by_area_ ? p.radius[i] * p.radius[i] : 1.0) / total_weight;
      liquid_.to_particle(p, i, share);
      given += share;
    }
    liquid_.to_particle(p, static_cast<std::size_t>(inside_.back()), pending_ - given);
    pending_ = 0.0;
  }

  void observe(const StepContext& /*ctx*/, ObservableSink& sink) override {
    sink.add(liquid_.injected, released_);
    sink.add(liquid_.in_flight, pending_);
    sink.add(obs_inside_, static_cast<double>(n_inside_));
  }

  // Checkpoints: the liquid released so far, what no particle took yet, and
  // the particle count inside at the last step (an observable).
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    out.write(released_), out.write(pending_), out.write<std::uint64_t>(n_inside_);
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    released_ = in.read<double>(), pending_ = in.read<double>();
    n_inside_ = static_cast<std::size_t>(in.read<std::uint64_t>());
  }

 private:
  spray::SprayRate rate_;
  bool is_cone_ = true;
  spray::ZoneCone cone_;
  spray::ZoneBox box_;
  bool by_area_ = false;
  spray::SprayLiquid liquid_;
  ObservableId obs_inside_;
  double released_ = 0.0;  // liquid the rate has put into the zone so far
  double pending_ = 0.0;   // of it, what no particle has taken yet
  std::size_t n_inside_ = 0;
  std::vector<std::int32_t> inside_;  // scratch
};

}  // namespace

GRANULA_PLUGIN(SprayZone, "process.spray_zone", "1.0.0", granula::kRoleProcess,
               "Spray zone: particles inside a cone or box share the nozzle's liquid rate each step")
