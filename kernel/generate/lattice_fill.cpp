// SPDX-License-Identifier: MIT
// Lattice fills: simple cubic or hexagonal close packed (ABAB stacking) sites,
// layer by layer from the region's bottom.
#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "generate/fill_internal.hpp"

namespace granula::kernel::fill_detail {

namespace {

struct LatticeGeometry {
  double a = 0.0;         // nearest-site distance 2 r_max (1 + gap)
  double layer_dz = 0.0;  // SC: a;  HCP: a sqrt(2/3)
  bool hcp = false;
};

// Sites are this much (relative) farther apart than 2 r_max (1 + gap), so that
// spheres that would just touch (gap = 0, or full jitter) never overlap by the
// rounding of the frame transform (a few ulps of coordinates up to ~10^4 a).
constexpr double kSpacingMargin = 1e-10;

LatticeGeometry make_geometry(const FillSpec& spec) {
  LatticeGeometry g;
  g.a = 2.0 * spec.radius_max * (1.0 + spec.gap) * (1.0 + kSpacingMargin);
  g.hcp = spec.lattice == LatticeType::kHexagonalClosePacked;
  g.layer_dz = g.hcp ? g.a * std::sqrt(2.0 / 3.0) : g.a;
  return g;
}

// In-plane sites (u, v) of one layer, relative to a lattice origin, for
// layer parity `odd`. SC: a square grid. HCP: a triangular grid (rows a sqrt(3)/2
// apart, odd rows shifted a/2); B layers shifted by (a/2, a sqrt(3)/6) so each
// B site sits over a hollow of the A layer, at distance a from three A sites.
// Indices run over [-k, k] (rows) and [-k - 1, k] (columns).
void layer_pattern(const LatticeGeometry& g, bool odd, int k, std::vector<Vec3>& out) {
  out.clear();
  const double row = g.hcp ? g.a * std::sqrt(3.0) / 2.0 : g.a;
  const double du = (g.hcp && odd) ? g.a / 2.0 : 0.0;
  const double dv = (g.hcp && odd) ? g.a * std::sqrt(3.0) / 6.0 : 0.0;
  for (int j = -k; j <= k; ++j) {
    const double shift = (g.hcp && (j & 1)) ? g.a / 2.0 : 0.0;
    for (int i = -k - 1; i <= k; ++i) out.push_back({i * g.a + shift + du, j * row + dv, 0.0});
  }
}

// Enumerates the sites of the region layer by layer: sites(layer) fills `out`
// with the global site centres of that layer (empty past the top).
class SiteLayers {
 public:
  explicit SiteLayers(const FillSpec& spec) : spec_(spec), g_(make_geometry(spec)), frame_(region_frame(spec.region)) {
    if (const auto* b = std::get_if<BoxRegion>(&spec.region)) {
      const Vec3 extent = b->max - b->min;
      height_ = extent.z;
      k_ = pattern_reach(std::max(extent.x, extent.y));
      // Lattice origin at (a/2, a/2) from the min corner, then shifted so the
      // sites of both layer types are centred in x and y.
      std::vector<Vec3> pattern;
      double max_u = -1e300, max_v = -1e300;
      for (int parity = 0; parity < 2; ++parity) {
        layer_pattern(g_, parity == 1, k_, pattern);
        for (const Vec3& s : pattern) {
          const double u = s.x + g_.a / 2, v = s.y + g_.a / 2;
          if (u < g_.a / 2 || v < g_.a / 2 || u > extent.x - g_.a / 2 || v > extent.y - g_.a / 2) continue;
          max_u = std::max(max_u, u);
          max_v = std::max(max_v, v);
        }
      }
      if (max_u > -1e300) {
        offset_u_ = g_.a / 2 + (extent.x - g_.a / 2 - max_u) / 2;
        offset_v_ = g_.a / 2 + (extent.y - g_.a / 2 - max_v) / 2;
      }
    } else {
      const auto& c = std::get<CylinderRegion>(spec.region);
      height_ = c.length;
      k_ = pattern_reach(c.radius);
    }
  }

  const LatticeGeometry& geometry() const { return g_; }

  // A site is kept when its a/2 sphere is inside the region in the lattice's
  // own coordinates (exact for the lattice numbers, so the counts are the
  // closed forms) and its r_max sphere passes the global sphere_inside() test
  // (which settles rounding when gap = 0 makes spheres touch the faces).
  bool sites(int layer, std::vector<Vec3>& out) {
    out.clear();
    const double half = g_.a / 2;
    const double t = half + layer * g_.layer_dz;
    if (t + half > height_) return false;
    layer_pattern(g_, (layer & 1) != 0, k_, pattern_);
    const auto* box = std::get_if<BoxRegion>(&spec_.region);
    const double rho_max = box ? 0.0 : std::get<CylinderRegion>(spec_.region).radius - half;
    for (const Vec3& s : pattern_) {
      Vec3 c;
      if (box) {
        const double u = s.x + offset_u_, v = s.y + offset_v_;
        if (u < half || v < half || u + half > box->max.x - box->min.x || v + half > box->max.y - box->min.y) continue;
        c = frame_.origin + Vec3{u, v, t};
      } else {
        if (rho_max < 0.0 || s.x * s.x + s.y * s.y > rho_max * rho_max) continue;
        c = frame_.origin + s.x * frame_.u + s.y * frame_.v + t * frame_.t;
      }
      if (sphere_inside(spec_.region, c, spec_.radius_max)) out.push_back(c);
    }
    return true;
  }

 private:
  const FillSpec& spec_;
  LatticeGeometry g_;
  RegionFrame frame_;
  int k_ = 0;
  double height_ = 0.0;
  double offset_u_ = 0.0, offset_v_ = 0.0;
  std::vector<Vec3> pattern_;

  // Pattern index range that covers a lateral distance `span` from the origin.
  int pattern_reach(double span) const { return static_cast<int>(std::min(std::ceil(span / g_.a) + 1.0, 1e5)); }
};

// A random vector of length <= max_length, uniform in the ball (rejection from
// the cube: no libm calls, so bit-identical everywhere).
Vec3 draw_in_ball(Rng& rng, double max_length) {
  Vec3 d;
  do {
    d = {uniform_double(rng, -1.0, 1.0), uniform_double(rng, -1.0, 1.0), uniform_double(rng, -1.0, 1.0)};
  } while (norm2(d) > 1.0);
  return max_length * d;
}

}  // namespace

std::size_t count_lattice_sites(const FillSpec& spec) {
  SiteLayers layers(spec);
  std::vector<Vec3> sites;
  std::size_t total = 0;
  for (int layer = 0; layers.sites(layer, sites); ++layer) total += sites.size();
  return total;
}

ParticleRecords fill_lattice(const FillSpec& spec, ExistingSpheres existing) {
  Rng rng(spec.seed);
  SiteLayers layers(spec);
  const LatticeGeometry& g = layers.geometry();
  // Pairs keep a - 2 d >= 2 r_max and faces a/2 - d >= r_max, with
  // kSpacingMargin to spare for the rounding of c + d.
  const double max_jitter = spec.jitter * spec.gap * spec.radius_max;
  SphereGrid grid = make_grid(spec.region, g.a / 2, existing, spec.count);

  ParticleRecords out;
  out.reserve(spec.count);
  std::vector<Vec3> sites, free_sites;
  std::vector<std::size_t> pick;
  std::size_t total_sites = 0, total_free = 0;
  for (int layer = 0; out.size() < spec.count && layers.sites(layer, sites); ++layer) {
    total_sites += sites.size();
    free_sites.clear();
    for (const Vec3& c : sites) {
      if (!grid.overlaps(c, spec.radius_max + max_jitter)) free_sites.push_back(c);
    }
    total_free += free_sites.size();
    const std::size_t want = std::min(spec.count - out.size(), free_sites.size());
    pick.resize(free_sites.size());
    for (std::size_t i = 0; i < pick.size(); ++i) pick[i] = i;
    if (want < free_sites.size()) {
      // Partial Fisher-Yates: a uniform random subset of `want` sites, then
      // back into site order for memory locality.
      for (std::size_t i = 0; i < want; ++i) std::swap(pick[i], pick[i + uniform_index(rng, pick.size() - i)]);
      pick.resize(want);
      std::sort(pick.begin(), pick.end());
    }
    for (const std::size_t s : pick) {
      const double r = draw_radius(rng, spec);
      Vec3 c = free_sites[s];
      if (max_jitter > 0.0) {
        const Vec3 moved = c + draw_in_ball(rng, max_jitter);
        if (sphere_inside(spec.region, moved, r)) c = moved;  // else only rounding failed: keep the site
      }
      out.add(spec.first_id + out.size(), spec.species, c, r, spec.velocity);
    }
  }
  if (out.size() < spec.count) {
    throw_overfill(spec, out.size(),
                   fmt::format("the {} lattice with spacing {:.6g} m has {} free sites of {} in the region",
                               g.hcp ? "hcp" : "simple cubic", g.a, total_free, total_sites));
  }
  return out;
}

}  // namespace granula::kernel::fill_detail
