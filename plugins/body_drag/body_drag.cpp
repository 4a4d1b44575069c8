// SPDX-License-Identifier: MIT
// body.drag: the gas's force on every particle, one-way coupled (Eq. 3 as
// corrected in shared/PHYSICS.md): drag F_D = 0.5 C_D rho_g pi r^2 |u_rel| u_rel
// with C_D from Table 1 (gas_common/drag.hpp) plus, optionally, the
// pressure-gradient force F_p = -V_p grad p. The gas comes from a gas-field
// plugin of the pipeline, sampled at the particles' positions once per step.
// Plumbing only; the law is in gas_common/drag.hpp.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <granula/granula.hpp>

#include "gas_common/drag.hpp"

namespace {

namespace gas = granula::gas;
using granula::Vec3;

// Particles per thread below which one more thread is not worth its fork: a
// gas sample and a drag evaluation cost about as much as a contact.
constexpr std::size_t kMinParticlesPerThread = granula::kMinItemsPerThread;

class BodyDrag final : public granula::Plugin {
 public:
  explicit BodyDrag(const granula::CreateArgs& args)
      : log_(args.log), name_(args.instance_name ? args.instance_name : "body.drag") {
    const auto params = granula::parse_params(args);
    gas_name_ = granula::param<std::string>(params, "gas");
    const auto correlation = granula::param<std::string>(params, "correlation");
    if (!gas::parse_drag_correlation(correlation, &correlation_))
      throw std::invalid_argument("params/correlation: expected \"schiller_naumann\", got \"" + correlation + "\"");
    pressure_gradient_ = granula::param<bool>(params, "pressure_gradient");
    if (params.contains("species")) species_names_ = params.at("species").get<std::vector<std::string>>();
  }

  void declare(granula::Declarations& d) override { mean_force_id_ = d.observable("mean_drag_force", "N"); }

  void setup(const granula::SetupContext& ctx) override {
    gas_ = ctx.find_plugin(gas_name_.c_str());
    if (!gas_)
      throw std::invalid_argument("params/gas: no pipeline entry is named \"" + gas_name_ +
                                  "\" (expected the name of a gas-field entry: its \"name\", or its plugin id, e.g. "
                                  "\"gas.uniform\", when it has none)");
    if (gas_ == this)
      throw std::invalid_argument("params/gas: \"" + gas_name_ + "\" is this body.drag entry, not a gas field");
    acts_on_.assign(static_cast<std::size_t>(ctx.species_count()), species_names_.empty() ? 1 : 0);
    for (const auto& s : species_names_) {
      bool found = false;
      std::string known;
      for (int k = 0; k < ctx.species_count(); ++k) {
        const std::string name = ctx.species(k).name;
        known += (known.empty() ? "\"" : ", \"") + name + "\"";
        if (name == s) {
          acts_on_[static_cast<std::size_t>(k)] = 1;
          found = true;
        }
      }
      if (!found)
        throw std::invalid_argument("params/species: no species \"" + s + "\" in the scene (its species: " + known +
                                    ")");
    }
  }

  void body_forces(const granula::StepContext& ctx) override {
    const granula::ParticleView& p = ctx.particles;
    // The particles acted on, and where to sample the gas.
    const Vec3* x = p.position;
    std::size_t n = p.size;
    const bool all = species_names_.empty();
    if (!all) {
      if (index_.size() < p.size) {
        index_.resize(p.size);
        positions_.resize(p.size);
      }
      n = 0;
      for (std::size_t i = 0; i < p.size; ++i)
        if (acts_on_[static_cast<std::size_t>(p.species[i])]) {
          index_[n] = static_cast<std::int32_t>(i);
          positions_[n] = p.position[i];
          ++n;
        }
      x = positions_.data();
    }
    last_mean_ = 0.0;
    if (n == 0) return;
    if (samples_.size() < n) samples_.resize(n);  // grows only: no allocation in the step loop
    const int team = granula::team_size(ctx.threads, n, kMinParticlesPerThread);
    if (partial_.size() < static_cast<std::size_t>(team)) partial_.resize(static_cast<std::size_t>(team));
    granula::GasSample* samples = samples_.data();
    Partial* partial = partial_.data();
    const std::int32_t* index = index_.data();
    const granula::Plugin* gas_field = gas_;
    const gas::DragCorrelation correlation = correlation_;
    const bool pressure = pressure_gradient_;
    const double dt = ctx.dt;
#pragma omp parallel num_threads(team) if (team > 1)
    {
      int t = 0, nt = 1;
#ifdef _OPENMP
      t = omp_get_thread_num();
      nt = omp_get_num_threads();
#endif
      // Each thread samples its own contiguous block in one call (sample_gas
      // is const and thread-safe) and writes only its own particles.
      const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
      const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
      Partial sums;
      if (end > begin) {
        samples[begin].density = std::numeric_limits<double>::quiet_NaN();  // a plugin that is no gas field leaves it
        gas_field->sample_gas(x + begin, end - begin, samples + begin);
        if (!(samples[begin].density > 0.0)) {
          sums.no_gas = true;
        } else {
          for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = all ? k : static_cast<std::size_t>(index[k]);
            const granula::GasSample& s = samples[k];
            const Vec3 u_rel = s.velocity - p.velocity[i];  // u_gas - v_p
            const double u = granula::norm(u_rel);
            const double r = p.radius[i];
            const double kd = gas::drag_factor(u, r, s.density, s.viscosity, correlation);  // F_D = kd u_rel
            Vec3 f = kd * u_rel;
            if (pressure) f += gas::pressure_gradient_force(gas::sphere_volume(r), s.pressure_gradient);
            p.force[i] += f;
            sums.drag += kd * u;
            // Velocity Verlet with half-step velocities integrates the drag
            // like explicit Euler: stable while dt kd / m < 1 (quadratic drag),
            // accurate while it is small.
            if (2.0 * dt * kd > p.mass[i]) ++sums.fast;
          }
        }
      }
      partial[t] = sums;
    }
    double drag = 0.0;
    for (int t = 0; t < team; ++t) {
      if (partial[t].no_gas)
        throw std::runtime_error(
            "params/gas: \"" + gas_name_ +
            "\" answered no gas sample (no density > 0): it is not a gas-field plugin (role gas_field)");
      drag += partial[t].drag;
      fast_ += partial[t].fast;
    }
    last_mean_ = drag / static_cast<double>(n);
  }

  void observe(const granula::StepContext& ctx, granula::ObservableSink& sink) override {
    sink.set(mean_force_id_, last_mean_);
    if (fast_ > 0 && !warned_) {
      warned_ = true;
      log_.warn(
          "{}: the drag relaxation time m/k fell below 2 dt = {} s ({} particle-steps so far): the explicit "
          "drag is inaccurate there and unstable once dt k/m > 1; reduce time.dt",
          name_, 2.0 * ctx.dt, fast_);
    }
  }

  // Checkpoints: the last mean (an observable), the count behind the warning.
  int state_version() const override { return 1; }
  void save_state(granula::StateWriter& out) const override { out.write(last_mean_), out.write(fast_), out.write(warned_); }
  void restore_state(granula::StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    last_mean_ = in.read<double>(), fast_ = in.read<std::uint64_t>(), warned_ = in.read<bool>();
  }

 private:
  struct Partial {
    double drag = 0.0;       // sum of |F_D| (N)
    std::uint64_t fast = 0;  // particles with dt k/m > 0.5
    bool no_gas = false;
  };

  granula::Log log_;
  std::string name_;
  std::string gas_name_;
  gas::DragCorrelation correlation_ = gas::DragCorrelation::kSchillerNaumann;
  bool pressure_gradient_ = true;
  std::vector<std::string> species_names_;  // empty: all species
  std::vector<char> acts_on_;               // by species index
  const granula::Plugin* gas_ = nullptr;
  granula::ObservableId mean_force_id_;
  // Scratch, grown only when the particle count grows.
  std::vector<granula::GasSample> samples_;
  std::vector<std::int32_t> index_;
  std::vector<Vec3> positions_;
  std::vector<Partial> partial_;
  double last_mean_ = 0.0;
  std::uint64_t fast_ = 0;
  bool warned_ = false;
};

}  // namespace

GRANULA_PLUGIN(BodyDrag, "body.drag", "1.0.0", granula::kRoleBodyForce,
               "Gas drag (Table 1, Schiller-Naumann) and pressure-gradient force from a gas-field plugin, one-way")
