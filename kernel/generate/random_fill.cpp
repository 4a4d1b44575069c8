// SPDX-License-Identifier: MIT
// Random sequential addition (RSA) of spheres into a box or a cylinder.
#include <fmt/format.h>

#include "generate/fill_internal.hpp"

namespace granula::kernel::fill_detail {

namespace {

// Draws a centre where a sphere of radius r lies inside the region (up to
// rounding, which the caller's exact sphere_inside() check settles); false if
// the region is too small for the sphere at all.
class CentreSampler {
 public:
  explicit CentreSampler(const Region& region) : region_(region), frame_(region_frame(region)) {}

  bool fits(double r) const {
    if (const auto* b = std::get_if<BoxRegion>(&region_)) {
      return b->max.x - b->min.x >= 2 * r && b->max.y - b->min.y >= 2 * r && b->max.z - b->min.z >= 2 * r;
    }
    const auto& c = std::get<CylinderRegion>(region_);
    return c.radius >= r && c.length >= 2 * r;
  }

  Vec3 draw(Rng& rng, double r) const {
    if (const auto* b = std::get_if<BoxRegion>(&region_)) {
      const Vec3 lo = b->min + Vec3{r, r, r}, hi = b->max - Vec3{r, r, r};
      const double x = uniform_double(rng, lo.x, hi.x);
      const double y = uniform_double(rng, lo.y, hi.y);
      const double z = uniform_double(rng, lo.z, hi.z);
      return {x, y, z};
    }
    // Uniform in the disc by rejection from its square (no sin/cos, whose
    // last bits differ between libm versions), then uniform along the axis.
    const auto& c = std::get<CylinderRegion>(region_);
    const double rho = c.radius - r;
    double u, v;
    do {
      u = uniform_double(rng, -rho, rho);
      v = uniform_double(rng, -rho, rho);
    } while (u * u + v * v > rho * rho);
    const double t = uniform_double(rng, r, c.length - r);
    return frame_.origin + u * frame_.u + v * frame_.v + t * frame_.t;
  }

 private:
  const Region& region_;
  RegionFrame frame_;
};

}  // namespace

ParticleRecords fill_random(const FillSpec& spec, ExistingSpheres existing) {
  Rng rng(spec.seed);
  SphereGrid grid = make_grid(spec.region, spec.radius_max, existing, spec.count);
  const CentreSampler sampler(spec.region);
  ParticleRecords out;
  out.reserve(spec.count);
  for (std::size_t p = 0; p < spec.count; ++p) {
    const double r = draw_radius(rng, spec);
    if (!sampler.fits(r)) {
      throw_overfill(spec, p, fmt::format("a sphere of radius {:.6g} m does not fit in the region", r));
    }
    bool placed = false;
    for (std::size_t attempt = 0; attempt < spec.max_attempts && !placed; ++attempt) {
      const Vec3 c = sampler.draw(rng, r);
      if (!sphere_inside(spec.region, c, r) || grid.overlaps(c, r)) continue;
      grid.insert(c, r);
      out.add(spec.first_id + p, spec.species, c, r, spec.velocity);
      placed = true;
    }
    if (!placed) {
      throw_overfill(spec, p,
                     fmt::format("random sequential addition found no free place for particle {} in {} tries", p + 1,
                                 spec.max_attempts));
    }
  }
  return out;
}

}  // namespace granula::kernel::fill_detail
