// SPDX-License-Identifier: MIT
#pragma once
// How much liquid a spray has delivered by a given time, shared by the droplet
// nozzle and the cheaper stand-ins for it (spray zone, homogeneous wetting), so
// that swapping one for another keeps the liquid rate to round-off.
//
// A spray is either a droplet stream (rate n_dot droplets per second of volume
// V_d = pi d^3 / 6 each) or a plain volume rate Q. Both are switched on over
// [start, stop). The amount delivered by time t is a function of t alone,
//   droplets:  N(t) = floor(n_dot (min(t, stop) - start)),  V(t) = N(t) V_d
//   volume:    V(t) = Q (min(t, stop) - start),
// so a per-step rate that is a fraction (400,000 droplets/s at dt = 2e-6 s is
// 0.8 per step) is never accumulated step by step: nothing is lost or gained
// over any number of steps. A product within 1e-9 of an integer (relative)
// counts as that integer, so that 0.8 x 10^6 steps is 800,000 droplets and not
// 799,999 through the rounding of n_dot and t.
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace granula::spray {

inline double sphere_volume_of_diameter(double d) { return std::numbers::pi / 6.0 * d * d * d; }

class SprayRate {
 public:
  static SprayRate droplets(double droplets_per_second, double droplet_diameter, double start, double stop) {
    SprayRate s(start, stop);
    s.droplet_rate_ = droplets_per_second;
    s.droplet_volume_ = sphere_volume_of_diameter(droplet_diameter);
    return s;
  }
  static SprayRate volume(double volume_per_second, double start, double stop) {
    SprayRate s(start, stop);
    s.volume_rate_ = volume_per_second;
    return s;
  }

  bool in_droplets() const { return droplet_rate_ > 0.0; }
  double droplet_rate() const { return droplet_rate_; }
  double droplet_volume() const { return droplet_volume_; }
  double start() const { return start_; }
  double stop() const { return stop_; }
  // Mean volume per second while the spray is on.
  double volume_rate() const { return in_droplets() ? droplet_rate_ * droplet_volume_ : volume_rate_; }

  // Droplets emitted in [start, t] (0 in volume mode).
  std::uint64_t droplets_by(double t) const {
    if (!in_droplets()) return 0;
    const double x = droplet_rate_ * on_time(t);
    const double nearest = std::nearbyint(x);
    if (std::fabs(x - nearest) <= kIntegerTolerance * std::max(1.0, x)) return static_cast<std::uint64_t>(nearest);
    return static_cast<std::uint64_t>(std::floor(x));
  }
  // Liquid volume delivered in [start, t].
  double volume_by(double t) const {
    if (in_droplets()) return static_cast<double>(droplets_by(t)) * droplet_volume_;
    return volume_rate_ * on_time(t);
  }
  // When droplet j (0-based) leaves the nozzle: droplets_by() counts it from then on.
  double emission_time(std::uint64_t j) const { return start_ + static_cast<double>(j + 1) / droplet_rate_; }

 private:
  static constexpr double kIntegerTolerance = 1e-9;
  SprayRate(double start, double stop) : start_(start), stop_(stop) {
    if (!(stop_ > start_)) throw std::invalid_argument("the spray's stop time must be later than its start");
  }
  double on_time(double t) const { return std::max(0.0, std::min(t, stop_) - start_); }

  double droplet_rate_ = 0.0, droplet_volume_ = 0.0, volume_rate_ = 0.0;
  double start_ = 0.0, stop_ = std::numeric_limits<double>::infinity();
};

// The rate from a plugin's params: `droplet_rate` with `droplet_diameter`
// (droplets_only: the only form allowed), or `volume_rate`; `start`, and
// `stop` if given. Throws naming the keys when neither or both forms are given.
inline SprayRate spray_rate_from_params(const nlohmann::json& p, bool droplets_only) {
  const double start = p.at("start").get<double>();
  const double stop = p.contains("stop") ? p.at("stop").get<double>() : std::numeric_limits<double>::infinity();
  const bool droplets = p.contains("droplet_rate") || p.contains("droplet_diameter");
  const bool volume = p.contains("volume_rate");
  if (droplets && volume)
    throw std::invalid_argument("give either volume_rate or droplet_rate with droplet_diameter, not both");
  if (volume && !droplets_only) return SprayRate::volume(p.at("volume_rate").get<double>(), start, stop);
  if (!p.contains("droplet_rate") || !p.contains("droplet_diameter"))
    throw std::invalid_argument(droplets_only ? "droplet_rate and droplet_diameter are both required"
                                              : "give volume_rate, or droplet_rate with droplet_diameter");
  return SprayRate::droplets(p.at("droplet_rate").get<double>(), p.at("droplet_diameter").get<double>(), start, stop);
}

}  // namespace granula::spray
