// SPDX-License-Identifier: MIT
// Set-ups that cannot be meant, refused while the scene is built (setup_checks.hpp).
#include "sim/setup_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "core/materials.hpp"
#include "sim/run.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

namespace {

using nlohmann::json;

// How many offenders a message lists; the count says how many there are.
constexpr std::size_t kListed = 5;

std::string vec(const Vec3& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }

bool inside(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
}

std::string entry_pointer(std::size_t entry) { return fmt::format("/particles/{}", entry); }

const json& entry_json(const LoadedConfig& config, std::size_t entry) { return config.doc.at("particles").at(entry); }

std::string entry_file(const LoadedConfig& config, std::size_t entry) {
  const json& e = entry_json(config, entry);
  return e.contains("file") ? (config.base_dir / e.at("file").get<std::string>()).string() : std::string();
}

// "particle 7 (line 8)" or "particle 7".
std::string particle(const ParticleRecords& r, std::size_t p) {
  return p < r.line.size() ? fmt::format("particle {} (line {})", r.id[p], r.line[p]) : fmt::format("particle {}", r.id[p]);
}

[[noreturn]] void refuse(const LoadedConfig& config, const std::string& pointer, const std::string& message) {
  throw SceneError(fmt::format("{}: {}: {}", config.source_name, pointer, message));
}

void check_inside_domain(const EntryContext& c, std::size_t entry, const ParticleRecords& r) {
  std::vector<std::size_t> outside;
  for (std::size_t p = 0; p < r.size(); ++p)
    if (!inside(r.position[p], c.domain_min, c.domain_max)) outside.push_back(p);
  if (outside.empty()) return;
  std::string listed;
  for (std::size_t k = 0; k < std::min(outside.size(), kListed); ++k)
    listed += (k ? ", " : "") + particle(r, outside[k]) + " at " + vec(r.position[outside[k]]);
  const std::string file = entry_file(*c.config, entry);
  refuse(*c.config, entry_pointer(entry),
         fmt::format("{} of its {} particles{} lie outside the domain {} .. {} (/domain): {}{}; the kernel would drop "
                     "them at the first step: move them inside, or enlarge /domain",
                     outside.size(), r.size(), file.empty() ? "" : " (" + file + ")", vec(c.domain_min),
                     vec(c.domain_max), listed, outside.size() > kListed ? ", ..." : ""));
}

// m = rho 4/3 pi r^3 and I = 0.4 m r^2 as the scene builder computes them: a
// radius small enough for either to underflow to 0 (or to a denormal whose
// inverse is infinite) makes the integrator divide by zero at the first step.
void check_masses(const EntryContext& c, std::size_t entry, const ParticleRecords& r) {
  for (std::size_t p = 0; p < r.size(); ++p) {
    const Species& sp = c.table->species.at(static_cast<std::size_t>(r.species[p]));
    const double rho = c.table->materials.at(static_cast<std::size_t>(sp.material)).density;
    const double radius = r.radius[p];
    const double m = rho * 4.0 / 3.0 * M_PI * radius * radius * radius;
    const double inertia = 0.4 * m * radius * radius;
    if (m > 0.0 && inertia > 0.0 && std::isfinite(1.0 / m) && std::isfinite(1.0 / inertia) && std::isfinite(inertia))
      continue;
    const std::string file = entry_file(*c.config, entry);
    refuse(*c.config, entry_pointer(entry),
           fmt::format("{}{} of species '{}' has radius {:.6g} m and density {:.6g} kg/m3 (material '{}'), which give "
                       "mass {:.6g} kg and moment of inertia {:.6g} kg m2: expected both positive and finite, with "
                       "finite inverses",
                       particle(r, p), file.empty() ? "" : " in " + file, sp.name, radius, rho,
                       c.table->materials.at(static_cast<std::size_t>(sp.material)).name, m, inertia));
  }
}

bool has_role(const Simulation& sim, std::uint32_t role) {
  return std::any_of(sim.plugins().begin(), sim.plugins().end(), [role](const PluginSlot& s) { return s.has(role); });
}

// ---- overlaps at the start -------------------------------------------------------

struct Overlap {
  double fraction = 0.0;  // overlap / (smaller) radius
  std::size_t a = 0, b = 0;  // store indices (b unused for a wall)
  std::int32_t element = -1;  // wall element, or -1 for a pair
};

// Pairs overlapping by more than `limit` of the smaller radius: a cell grid of
// edge 2 r_max, the particles sorted by cell, each cell's 27 neighbours found
// by binary search. O(n log n), no allocation per particle.
std::vector<Overlap> pair_overlaps(const ParticleStore& store, const Vec3& lo, const Vec3& hi, double limit) {
  const std::size_t n = store.size();
  std::vector<Overlap> found;
  if (n < 2) return found;
  const double r_max = *std::max_element(store.radius.begin(), store.radius.end());
  // 21 bits per axis in the key; a cell no smaller than the domain / 2^20.
  const Vec3 extent = hi - lo;
  const double largest = std::max({extent.x, extent.y, extent.z});
  const double cell = std::max(2.0 * r_max, largest / static_cast<double>(1 << 20));
  const auto coordinate = [&](double x, double origin) {
    return static_cast<std::int64_t>(std::clamp(std::floor((x - origin) / cell), 0.0, static_cast<double>((1 << 21) - 1)));
  };
  const auto key_of = [](std::int64_t i, std::int64_t j, std::int64_t k) { return (i << 42) | (j << 21) | k; };
  std::vector<std::pair<std::int64_t, std::size_t>> sorted(n);
  for (std::size_t p = 0; p < n; ++p) {
    const Vec3& x = store.position[p];
    sorted[p] = {key_of(coordinate(x.x, lo.x), coordinate(x.y, lo.y), coordinate(x.z, lo.z)), p};
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t p = 0; p < n; ++p) {
    const Vec3& x = store.position[p];
    const std::int64_t ci = coordinate(x.x, lo.x), cj = coordinate(x.y, lo.y), ck = coordinate(x.z, lo.z);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          const std::int64_t i = ci + di, j = cj + dj, k = ck + dk;
          if (i < 0 || j < 0 || k < 0) continue;
          const std::int64_t key = key_of(i, j, k);
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key, std::size_t{0}));
          for (; it != sorted.end() && it->first == key; ++it) {
            const std::size_t q = it->second;
            if (q <= p) continue;  // each pair once
            const double reach = store.radius[p] + store.radius[q];
            const double d2 = norm2(store.position[q] - x);
            if (d2 >= reach * reach) continue;
            const double fraction = (reach - std::sqrt(d2)) / std::min(store.radius[p], store.radius[q]);
            if (fraction > limit) found.push_back({fraction, p, q, -1});
          }
        }
  }
  return found;
}

// Particles overlapping a wall by more than `limit` of their radius (the
// deepest wall element each touches).
std::vector<Overlap> wall_overlaps(ParticleStore& store, const WallSet& walls, double limit) {
  const std::size_t n = store.size();
  std::vector<Overlap> found;
  if (n == 0 || walls.wall_count() == 0) return found;
  std::vector<std::int32_t> element(n, -1);
  walls.touching_elements(store.position.data(), store.radius.data(), n, element.data());
  for (std::size_t p = 0; p < n; ++p) {
    if (element[p] < 0) continue;
    const WallPoint w = walls.closest_point(element[p], store.position[p]);
    if (!w.valid) continue;
    const double fraction = (store.radius[p] - w.distance) / store.radius[p];
    if (fraction > limit) found.push_back({fraction, p, 0, element[p]});
  }
  return found;
}

void check_overlaps(const LoadedConfig& config, Simulation& sim, const std::vector<ParticleOrigin>& origins) {
  const double limit = config.doc.at("run").at("initial_overlap_limit").get<double>();
  const SimulationSettings& s = sim.settings();
  ParticleStore& store = sim.store();
  // Without a force law of that kind an overlap means nothing (and the
  // contact-law check has spoken for pairs already).
  std::vector<Overlap> found;
  if (has_role(sim, kRolePairForce)) found = pair_overlaps(store, s.domain_min, s.domain_max, limit);
  if (has_role(sim, kRoleWallForce)) {
    const auto walls = wall_overlaps(store, sim.walls(), limit);
    found.insert(found.end(), walls.begin(), walls.end());
  }
  if (found.empty()) return;
  std::sort(found.begin(), found.end(), [](const Overlap& x, const Overlap& y) { return x.fraction > y.fraction; });
  const auto origin = [&](std::size_t p) {
    return p < origins.size() ? describe_origin(config, origins[p]) : std::string("a source");
  };
  std::string listed;
  for (std::size_t k = 0; k < std::min(found.size(), kListed); ++k) {
    const Overlap& o = found[k];
    listed += k ? "; " : "";
    if (o.element < 0)
      listed += fmt::format("particles {} ({}) and {} ({}) by {:.3g} % of the smaller radius", store.id[o.a],
                            origin(o.a), store.id[o.b], origin(o.b), 100.0 * o.fraction);
    else
      listed += fmt::format("particle {} ({}) and wall {} by {:.3g} % of its radius", store.id[o.a], origin(o.a),
                            sim.walls().name(sim.walls().element_wall(o.element)), 100.0 * o.fraction);
  }
  refuse(config, "/run/initial_overlap_limit",
         fmt::format("{} contact{} overlap at the start by more than {:.3g} % of the radius (this limit): {}{}; the "
                     "contact law would throw them apart at the first step: move them apart, or raise "
                     "/run/initial_overlap_limit",
                     found.size(), found.size() == 1 ? "" : "s", 100.0 * limit, listed,
                     found.size() > kListed ? "; ..." : ""));
}

}  // namespace

std::string describe_origin(const LoadedConfig& config, const ParticleOrigin& origin) {
  const std::string file = entry_file(config, origin.entry);
  if (file.empty()) return fmt::format("{}, a fill", entry_pointer(origin.entry));
  return fmt::format("{}, {} line {}", entry_pointer(origin.entry), file, origin.line);
}

void check_particle_entry(const EntryContext& c, std::size_t entry, const ParticleRecords& records) {
  const std::string type = entry_json(*c.config, entry).at("type").get<std::string>();
  if (records.empty() && type != "fill" && !c.has_source)
    refuse(*c.config, entry_pointer(entry),
           fmt::format("the {} file {} holds no particles (a header only), and no source plugin in the pipeline "
                       "inserts any: expected at least one particle row",
                       type == "csv" ? "particle CSV" : "LAMMPS data", entry_file(*c.config, entry)));
  check_inside_domain(c, entry, records);
  check_masses(c, entry, records);
}

void check_scene(const LoadedConfig& config, Simulation& sim, const std::vector<ParticleOrigin>& origins) {
  // A scene without particle entries is built to start empty (a gas field
  // sampled, walls moved, a source); only a particle file that turns out
  // empty is a mistake (check_particle_entry).
  const std::size_t n = sim.store().size();
  const bool source = has_role(sim, kRoleSource);
  const bool contact_law = has_role(sim, kRolePairForce);
  if (!contact_law && (n >= 2 || source) && config.doc.at("run").at("require_contact_law").get<bool>()) {
    refuse(config, "/pipeline",
           fmt::format("{} but no contact law: no plugin in the pipeline has the pair-force role (such as "
                       "contact.hertz_mindlin or contact.linear_spring_dashpot), so particles would pass through each "
                       "other; add one, or set /run/require_contact_law to false if that is meant",
                       source ? fmt::format("the scene has {} particles and a source plugin", n)
                              : fmt::format("the scene has {} particles", n)));
  }
  check_overlaps(config, sim, origins);
}

}  // namespace granula::kernel
