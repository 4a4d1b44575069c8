// SPDX-License-Identifier: MIT
// source.droplet_nozzle: the spray as a second particle phase (Section 2.4;
// shared/PHYSICS.md, "Droplets"; DESIGN.md, "Droplets are a phase of their
// own"). The droplets live in this plugin's own small store, not in the
// kernel's: they have no contacts, are two orders of magnitude smaller than the
// pellets and live milliseconds, so the pellets' cell grid and pair stages
// never see them. Each step, after the integration (the process stage: the
// pellets have just moved to the step's end time, where the droplets go too):
//   1. droplets in flight move one step (droplet_physics.hpp), with gravity,
//      the gas field's pressure gradient and drag sampled in one batch;
//   2. the droplets due since the last step leave the tip (spray_rate.hpp:
//      the count is a function of time, so fractional per-step rates are exact),
//      each placed where it has flown since its emission instant;
//   3. every droplet is tested against the particles, then the walls, through
//      the kernel's SceneQuery: a droplet touching a particle gives its volume
//      to that particle's film (Eq. 20), one touching a wall to that wall
//      cell (Eq. 21), and is deleted; one outside the domain is lost.
// Droplet momentum is not passed on (a 0.2 mm droplet carries 1e-5 of a 4.2 mm
// pellet's mass). Droplets touching each other are ignored, as in the paper.
#include <granula/granula.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gas_common/drag.hpp"
#include "source_droplet_nozzle/droplet_physics.hpp"
#include "spray_common/spray_liquid.hpp"
#include "spray_common/spray_rate.hpp"

namespace {

using namespace granula;

Vec3 vec3_param(const nlohmann::json& p, const char* key) {
  const auto v = param<std::vector<double>>(p, key);
  return {v.at(0), v.at(1), v.at(2)};
}

// The droplets in flight, one array per field; deletion keeps their order.
struct DropletStore {
  std::vector<Vec3> x, v;
  std::vector<std::int32_t> particle, element;  // query answers, per droplet
  std::size_t size() const { return x.size(); }
  void push(const Vec3& xi, const Vec3& vi) {
    x.push_back(xi);
    v.push_back(vi);
  }
  // Keeps the droplets whose keep[k] is set, in order.
  void compact(const std::vector<std::uint8_t>& keep) {
    std::size_t out = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!keep[k]) continue;
      x[out] = x[k];
      v[out] = v[k];
      ++out;
    }
    x.resize(out);
    v.resize(out);
  }
};

class DropletNozzle final : public Plugin {
 public:
  explicit DropletNozzle(const CreateArgs& args)
      : log_(args.log), params_(parse_params(args)), rate_(spray::spray_rate_from_params(params_, true)) {
    tip_ = vec3_param(params_, "position");
    const Vec3 axis = vec3_param(params_, "axis");
    if (!(norm(axis) > 0.0)) throw std::invalid_argument("axis must not be the zero vector");
    cone_ = droplets::make_cone(axis, param<double>(params_, "cone_angle"));
    speed_ = param<double>(params_, "speed");
    radius_ = 0.5 * param<double>(params_, "droplet_diameter");
    seed_ = param<std::uint64_t>(params_, "seed");
    liquid_name_ = param<std::string>(params_, "liquid");
    gravity_ = vec3_param(params_, "gravity");
    drag_ = param<bool>(params_, "drag");
    pressure_gradient_ = param<bool>(params_, "pressure_gradient");
    if (params_.contains("gas")) gas_name_ = param<std::string>(params_, "gas");
    if ((drag_ || pressure_gradient_) && gas_name_.empty())
      throw std::invalid_argument("drag and pressure_gradient need a gas field: name its pipeline instance in "
                                  "\"gas\", or set both to false");
  }

  void declare(Declarations& d) override {
    liquid_.declare(d, /*walls=*/true);
    obs_droplets_ = d.observable("n_droplets", "1");
    obs_hits_particles_ = d.observable("droplet_hits_particles", "1");
    obs_hits_walls_ = d.observable("droplet_hits_walls", "1");
    obs_droplets_lost_ = d.observable("droplets_lost", "1");
  }

  void setup(const SetupContext& ctx) override {
    LiquidProperties l;
    if (!ctx.liquid(liquid_name_.c_str(), &l))
      throw std::runtime_error("params/liquid: no liquid \"" + liquid_name_ + "\" in /liquids");
    liquid_density_ = l.density;
    ctx.domain(&domain_lo_, &domain_hi_);
    if (!gas_name_.empty()) {
      gas_ = ctx.find_plugin(gas_name_.c_str());
      if (!gas_) throw std::runtime_error("params/gas: no pipeline instance named \"" + gas_name_ + "\"");
    }
  }

  void report_time_step(const SetupContext& ctx, TimeStepReport& report) const override {
    // A droplet that moves more than its diameter in one step can pass
    // through a thin wall (a mesh triangle) or the rim of a particle unseen.
    report.limit(2.0 * radius_ / speed_, "droplets move less than their diameter per step (no tunnelling)");
    (void)ctx;
  }

  void after_integration(const StepContext& ctx, ParticleEditor& /*editor*/) override {
    if (ctx.dt <= 0.0) return;
    if (store_.size() > 0) advance(ctx);
    emit(ctx.time);
    if (store_.size() > 0) deliver(ctx);
  }

  void observe(const StepContext& /*ctx*/, ObservableSink& sink) override {
    const double v = rate_.droplet_volume();
    sink.add(obs_droplets_, static_cast<double>(store_.size()));
    sink.add(liquid_.in_flight, static_cast<double>(store_.size()) * v);
    sink.add(liquid_.injected, static_cast<double>(emitted_) * v);
    sink.add(liquid_.lost, static_cast<double>(lost_) * v);
    sink.add(obs_hits_particles_, static_cast<double>(hits_particles_));
    sink.add(obs_hits_walls_, static_cast<double>(hits_walls_));
    sink.add(obs_droplets_lost_, static_cast<double>(lost_));
  }

  // Checkpoints: the droplets in flight and the counters. The emission
  // directions are a function of (seed, droplet number), so emitted_ is the
  // whole random state.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    out.write_vector(store_.x);
    out.write_vector(store_.v);
    out.write(emitted_), out.write(hits_particles_), out.write(hits_walls_), out.write(lost_);
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    in.read_vector(store_.x);
    in.read_vector(store_.v);
    if (store_.x.size() != store_.v.size()) throw std::runtime_error("droplet positions and velocities differ in count");
    emitted_ = in.read<std::uint64_t>(), hits_particles_ = in.read<std::uint64_t>();
    hits_walls_ = in.read<std::uint64_t>(), lost_ = in.read<std::uint64_t>();
  }

 private:
  // 1. Droplets already in flight move from the previous step's end to this one's.
  void advance(const StepContext& ctx) {
    const std::size_t n = store_.size();
    const double dt = ctx.dt;
    const bool gas = gas_ && (drag_ || pressure_gradient_);
    if (gas) {
      gas_samples_.resize(n);
      gas_->sample_gas(store_.x.data(), n, gas_samples_.data());
    }
    for (std::size_t k = 0; k < n; ++k) {
      Vec3 a = gravity_, u{0.0, 0.0, 0.0};
      double beta = 0.0;
      if (gas) {
        const GasSample& g = gas_samples_[k];
        if (pressure_gradient_) a -= g.pressure_gradient / liquid_density_;
        if (drag_) {
          u = g.velocity;
          beta = gas::drag_rate(norm(u - store_.v[k]), radius_, liquid_density_, g.density, g.viscosity);
        }
      }
      const droplets::DropletState s = droplets::advance({store_.x[k], store_.v[k]}, a, u, beta, dt);
      store_.x[k] = s.x;
      store_.v[k] = s.v;
    }
  }

  // 2. New droplets, each where it has flown (straight, at its exit speed)
  // since its emission instant within the last step.
  void emit(double now) {
    const std::uint64_t due = rate_.droplets_by(now);
    for (std::uint64_t j = emitted_; j < due; ++j) {
      const Vec3 dir = droplets::cone_direction(cone_, seed_, j);
      const double flown = std::max(0.0, now - rate_.emission_time(j));
      store_.push(tip_ + (speed_ * flown) * dir, speed_ * dir);
    }
    emitted_ = due;
  }

  // 3. Captures by particles, then walls; losses out of the domain.
  void deliver(const StepContext& ctx) {
    const std::size_t n = store_.size();
    radii_.assign(n, radius_);
    store_.particle.resize(n);
    store_.element.resize(n);
    ctx.scene->touching_particles(store_.x.data(), radii_.data(), n, store_.particle.data());
    // Walls only for the droplets no particle caught.
    free_x_.clear();
    free_k_.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (store_.particle[k] < 0) {
        free_x_.push_back(store_.x[k]);
        free_k_.push_back(k);
      }
    free_element_.resize(free_x_.size());
    if (!free_x_.empty())
      ctx.scene->touching_wall_elements(free_x_.data(), radii_.data(), free_x_.size(), free_element_.data());
    for (std::size_t m = 0; m < free_k_.size(); ++m) store_.element[free_k_[m]] = free_element_[m];

    const double v = rate_.droplet_volume();
    keep_.assign(n, 1);
    for (std::size_t k = 0; k < n; ++k) {
      if (store_.particle[k] >= 0) {
        liquid_.to_particle(ctx.particles, static_cast<std::size_t>(store_.particle[k]), v);
        ++hits_particles_;
        keep_[k] = 0;
      } else if (store_.element[k] >= 0) {
        liquid_.to_wall(ctx.wall_elements, static_cast<std::size_t>(store_.element[k]), v);
        ++hits_walls_;
        keep_[k] = 0;
      } else if (!inside_domain(store_.x[k])) {
        ++lost_;
        keep_[k] = 0;
      }
    }
    store_.compact(keep_);
  }

  bool inside_domain(const Vec3& x) const {
    return x.x >= domain_lo_.x && x.x <= domain_hi_.x && x.y >= domain_lo_.y && x.y <= domain_hi_.y &&
           x.z >= domain_lo_.z && x.z <= domain_hi_.z;
  }

  Log log_;
  nlohmann::json params_;
  spray::SprayRate rate_;
  Vec3 tip_, gravity_;
  droplets::ConeFrame cone_;
  double speed_ = 0.0, radius_ = 0.0, liquid_density_ = 0.0;
  std::uint64_t seed_ = 0;
  std::string liquid_name_, gas_name_;
  bool drag_ = true, pressure_gradient_ = true;
  const Plugin* gas_ = nullptr;
  Vec3 domain_lo_, domain_hi_;

  spray::SprayLiquid liquid_;
  ObservableId obs_droplets_, obs_hits_particles_, obs_hits_walls_, obs_droplets_lost_;

  DropletStore store_;
  std::uint64_t emitted_ = 0, hits_particles_ = 0, hits_walls_ = 0, lost_ = 0;
  // Scratch, grown once to the largest droplet count (no allocation per step after).
  std::vector<GasSample> gas_samples_;
  std::vector<double> radii_;
  std::vector<Vec3> free_x_;
  std::vector<std::size_t> free_k_;
  std::vector<std::int32_t> free_element_;
  std::vector<std::uint8_t> keep_;
};

}  // namespace

// A source of liquid by its id; by role a process, so that it works after the
// integration, on the same instant as process.spray_zone and
// process.homogeneous_wetting, and a scene swaps one for another exactly.
GRANULA_PLUGIN(DropletNozzle, "source.droplet_nozzle", "1.0.0", granula::kRoleProcess,
               "Spray nozzle: droplets as a second phase with drag and gravity, captured by particles and wall cells")
