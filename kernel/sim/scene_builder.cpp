// SPDX-License-Identifier: MIT
#include "sim/scene_builder.hpp"

#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "generate/particle_files.hpp"
#include "generate/region_fill.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/output_claims.hpp"
#include "sim/run.hpp"
#include "sim/setup_checks.hpp"
#include "walls/stl_reader.hpp"
#include "walls/wall_set.hpp"

namespace granula::kernel {

namespace {

using nlohmann::json;

Vec3 vec3(const json& a) { return Vec3{a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }

std::string where(const LoadedConfig& c, const std::string& pointer) { return fmt::format("{}: {}", c.source_name, pointer); }

SimulationSettings read_settings(const LoadedConfig& config, const SceneOptions& options) {
  const json& d = config.doc;
  SimulationSettings s;
  const json& time = d.at("time");
  s.dt = time.at("dt").get<double>();
  if (time.contains("steps")) {
    s.steps = time.at("steps").get<std::uint64_t>();
  } else {
    const double duration = time.at("duration").get<double>();
    s.steps = static_cast<std::uint64_t>(std::llround(duration / s.dt));
  }
  s.expected_impact_speed = time.at("expected_impact_speed").get<double>();
  const json& guard = d.at("run").at("stability_guard");
  // A config turns off the full guard only; its floor (non-finite state,
  // particles lost at once) holds for every run (docs/stability.md).
  s.guard.enabled = true;
  s.guard.full = guard.at("enabled").get<bool>();
  s.guard.check_every = guard.at("check_every").get<std::uint64_t>();
  s.guard.max_overlap_fraction = guard.at("max_overlap_fraction").get<double>();
  const std::string energy = guard.at("energy_check").get<std::string>();
  s.guard.energy_check = energy == "on" ? EnergyCheck::kOn : energy == "off" ? EnergyCheck::kOff : EnergyCheck::kAuto;
  s.guard.energy_growth_tolerance = guard.at("energy_growth_tolerance").get<double>();
  s.guard.max_lost_fraction = guard.at("max_lost_fraction").get<double>();
  s.domain_min = vec3(d.at("domain").at("min"));
  s.domain_max = vec3(d.at("domain").at("max"));
  if (!(s.domain_min.x < s.domain_max.x && s.domain_min.y < s.domain_max.y && s.domain_min.z < s.domain_max.z))
    throw SceneError(where(config, "/domain") + ": max must exceed min in every coordinate");
  s.skin = d.at("neighbor").at("skin").get<double>();
  s.sort_every_rebuilds = d.at("neighbor").at("sort_every_rebuilds").get<int>();
  s.inner_skin_fraction = d.at("neighbor").at("inner_skin_fraction").get<double>();
  const json& out = d.at("output");
  s.output_interval = out.at("interval").get<double>();
  s.progress_interval_s = out.at("progress_interval_s").get<double>();
  s.contact_log = out.at("contacts").get<bool>();
  s.progress = options.progress;
  s.threads = options.threads;
  const json& accounting = d.at("run").at("accounting");
  s.sample_every = accounting.at("sample_every").get<std::uint64_t>();
  s.min_force_share = accounting.at("min_force_share").get<double>();
  return s;
}

void add_materials(const LoadedConfig& config, MaterialTable& table) {
  for (const json& m : config.doc.at("materials")) {
    Material mat;
    mat.name = m.at("name").get<std::string>();
    mat.density = m.at("density").get<double>();
    for (const char* key : {"youngs_modulus", "poisson_ratio"})
      if (m.contains(key)) mat.properties[key] = m.at(key).get<double>();
    if (m.contains("properties"))
      for (const auto& [k, v] : m.at("properties").items()) mat.properties[k] = v.get<double>();
    table.materials.push_back(std::move(mat));
  }
  for (const json& l : config.doc.at("liquids")) {
    Liquid liquid;
    liquid.name = l.at("name").get<std::string>();
    liquid.properties.density = l.at("density").get<double>();
    liquid.properties.surface_tension = l.at("surface_tension").get<double>();
    liquid.properties.viscosity = l.at("viscosity").get<double>();
    liquid.properties.contact_angle = l.at("contact_angle").get<double>();
    table.liquids.push_back(std::move(liquid));
  }
  const json& species = config.doc.at("species");
  for (std::size_t s = 0; s < species.size(); ++s) {
    const json& e = species[s];
    Species sp;
    sp.name = e.at("name").get<std::string>();
    sp.material = table.material_index(e.at("material").get<std::string>());
    if (e.contains("radius")) {
      sp.min_radius = sp.max_radius = e.at("radius").get<double>();
    } else {
      sp.min_radius = e.at("radius_range").at(0).get<double>();
      sp.max_radius = e.at("radius_range").at(1).get<double>();
      if (sp.min_radius > sp.max_radius)
        throw SceneError(where(config, fmt::format("/species/{}/radius_range", s)) + ": min exceeds max");
    }
    table.species.push_back(sp);
  }
}

RigidMotion read_motion(const json& w) {
  RigidMotion motion;
  if (!w.contains("motion")) return motion;
  const json& m = w.at("motion");
  if (m.contains("rotation")) {
    const json& r = m.at("rotation");
    motion = RigidMotion::rotation(vec3(r.at("axis_point")), vec3(r.at("axis")), r.at("rpm").get<double>());
  }
  if (m.contains("translation")) motion.with_translation(vec3(m.at("translation").at("velocity")));
  return motion;
}

void add_walls(const LoadedConfig& config, const MaterialTable& table, WallSet& walls) {
  const json& list = config.doc.at("walls");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& w = list[k];
    const std::string ptr = fmt::format("/walls/{}", k);
    const std::string name = w.at("name").get<std::string>();
    const std::string type = w.at("type").get<std::string>();
    const std::int32_t material = table.material_index(w.at("material").get<std::string>());
    const RigidMotion motion = read_motion(w);
    try {
      if (type == "plane") {
        walls.add_plane(name, vec3(w.at("point")), vec3(w.at("normal")), material, motion);
      } else if (type == "disc") {
        walls.add_disc(name, vec3(w.at("center")), vec3(w.at("normal")), w.at("radius").get<double>(), material, motion);
      } else if (type == "cylinder") {
        walls.add_cylinder(name, vec3(w.at("base")), vec3(w.at("axis")), w.at("radius").get<double>(),
                           w.at("length").get<double>(), w.at("side").get<std::string>() == "inside" ? CylinderSide::kInside : CylinderSide::kOutside, material,
                           motion);
      } else if (type == "mesh") {
        const std::filesystem::path file = config.base_dir / w.at("file").get<std::string>();
        StlReport report;
        walls.add_mesh(name, read_stl(file, w.at("scale").get<double>(), &report), material, motion);
        if (report.skipped_degenerate > 0)
          spdlog::warn("{}: {} skipped {} degenerate (zero-area) triangles", where(config, ptr), file.string(),
                       report.skipped_degenerate);
      } else {
        throw SceneError(fmt::format("unknown wall type '{}'", type));
      }
    } catch (const SceneError&) {
      throw;
    } catch (const std::exception& e) {
      throw SceneError(where(config, ptr) + ": " + e.what());
    }
  }
}

void add_pipeline(const LoadedConfig& config, PluginRegistry& registry, Simulation& sim) {
  const json& pipeline = config.doc.at("pipeline");
  for (std::size_t k = 0; k < pipeline.size(); ++k) {
    const json& e = pipeline[k];
    const std::string id = e.at("plugin").get<std::string>();
    // Validation gave every entry a unique name (the id by default).
    const std::string name = e.at("name").get<std::string>();
    auto log = std::make_unique<PluginLog>(name);
    try {
      auto instance = registry.instantiate(id, name, e.at("params").dump(), log->sink());
      sim.add_plugin(std::move(instance), std::move(log));
    } catch (const std::exception& ex) {
      throw SceneError(where(config, fmt::format("/pipeline/{}/params", k)) + ": " + ex.what());
    }
  }
}

// The per-particle fields the pipeline declared, which a particle file may set.
struct DeclaredFields {
  std::vector<std::string> scalars, vec3s;
  bool mass_changes = false;  // a plugin changes mass (and re-derives it at set-up)
};

ParticleRecords read_particle_file(const LoadedConfig& config, std::size_t k, const MaterialTable& table,
                                   const ParticleRecords& so_far, const DeclaredFields& fields);

ParticleRecords read_particle_entry(const LoadedConfig& config, std::size_t k, const MaterialTable& table,
                                    const ParticleRecords& so_far, const DeclaredFields& fields, std::uint64_t seed) {
  const json& e = config.doc.at("particles")[k];
  const std::string ptr = fmt::format("/particles/{}", k);
  const std::string type = e.at("type").get<std::string>();
  const std::int32_t species = e.contains("species") ? table.species_index(e.at("species").get<std::string>()) : 0;
  const Species& sp = table.species.at(static_cast<std::size_t>(std::max(species, 0)));
  if (type == "fill") {
    FillSpec spec;
    const json& region = e.at("region");
    if (region.at("type") == "box") {
      spec.region = BoxRegion{vec3(region.at("min")), vec3(region.at("max"))};
    } else {
      spec.region = CylinderRegion{vec3(region.at("base")), vec3(region.at("axis")), region.at("radius").get<double>(),
                                   region.at("length").get<double>()};
    }
    spec.count = e.at("count").get<std::size_t>();
    spec.arrangement = e.at("arrangement").get<std::string>() == "lattice" ? Arrangement::kLattice : Arrangement::kRandom;
    spec.species = species;
    spec.radius_min = sp.min_radius;
    spec.radius_max = sp.max_radius;
    if (e.contains("velocity")) spec.velocity = vec3(e.at("velocity"));
    spec.seed = e.contains("seed") ? e.at("seed").get<std::uint64_t>() : seed + k;
    spec.lattice = e.at("lattice").get<std::string>() == "simple_cubic" ? LatticeType::kSimpleCubic
                                                                        : LatticeType::kHexagonalClosePacked;
    spec.gap = e.at("gap").get<double>();
    spec.jitter = e.at("jitter").get<double>();
    spec.max_attempts = e.at("max_attempts").get<std::size_t>();
    spec.first_id = so_far.next_id();
    spec.where = where(config, ptr);
    return fill_region(spec, ExistingSpheres{so_far.position, so_far.radius});
  }
  // A file's own messages name the file and line; the entry's pointer goes in front.
  try {
    return read_particle_file(config, k, table, so_far, fields);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& ex) {
    throw SceneError(where(config, ptr) + ": " + ex.what());
  }
}

ParticleRecords read_particle_file(const LoadedConfig& config, std::size_t k, const MaterialTable& table,
                                   const ParticleRecords& so_far, const DeclaredFields& fields) {
  const json& e = config.doc.at("particles")[k];
  const std::string ptr = fmt::format("/particles/{}", k);
  const std::string type = e.at("type").get<std::string>();
  std::vector<std::string> species_names;
  for (const auto& s : table.species) species_names.push_back(s.name);
  const std::int32_t species = e.contains("species") ? table.species_index(e.at("species").get<std::string>()) : 0;
  const Species& sp = table.species.at(static_cast<std::size_t>(std::max(species, 0)));
  const std::filesystem::path file = config.base_dir / e.at("file").get<std::string>();
  if (type == "csv") {
    CsvReadOptions opt;
    opt.species_names = species_names;
    opt.default_species = species;
    if (sp.min_radius == sp.max_radius) opt.default_radius = sp.max_radius;
    opt.allowed_fields = fields.scalars;
    opt.allowed_vec3_fields = fields.vec3s;
    // particles_final.csv carries the mass; where no plugin changes mass it
    // must be the kernel's own (add_particles), else the plugins re-derive it.
    if (!fields.mass_changes)
      opt.expected_mass = [&table](std::int32_t s, double r) {
        const Species& of = table.species.at(static_cast<std::size_t>(s));
        return table.materials[static_cast<std::size_t>(of.material)].density * 4.0 / 3.0 * M_PI * r * r * r;
      };
    opt.first_id = so_far.next_id();
    return read_particle_csv(file, opt);
  }
  LammpsReadOptions opt;
  opt.species = species;
  opt.first_id = so_far.next_id();
  LammpsData data = read_lammps_data(file, opt);
  // The file carries a density per atom; the mass comes from the species'
  // material, so the two must agree rather than one silently winning.
  const double rho = table.materials[static_cast<std::size_t>(sp.material)].density;
  for (std::size_t p = 0; p < data.density.size(); ++p)
    if (std::abs(data.density[p] - rho) > 1e-9 * rho)
      throw SceneError(fmt::format("{}: atom {} of {} has density {} but species '{}' uses material density {}",
                                   where(config, ptr), data.particles.id[p], file.string(), data.density[p], sp.name, rho));
  if (e.contains("velocity")) {
    const Vec3 v = vec3(e.at("velocity"));
    for (auto& vel : data.particles.velocity) vel = v;
  }
  return std::move(data.particles);
}

// Adds the initial particles; returns where each came from (by store index).
std::vector<ParticleOrigin> add_particles(const LoadedConfig& config, Simulation& sim) {
  const MaterialTable& table = sim.materials();
  ParticleStore& store = sim.store();
  DeclaredFields fields;
  for (const auto& f : store.scalar_fields()) fields.scalars.push_back(f.name);
  for (const auto& f : store.vec3_fields()) fields.vec3s.push_back(f.name);
  EntryContext checks;
  checks.config = &config;
  checks.table = &table;
  checks.domain_min = sim.settings().domain_min;
  checks.domain_max = sim.settings().domain_max;
  for (const PluginSlot& slot : sim.plugins()) {
    fields.mass_changes = fields.mass_changes || slot.changes_mass;
    checks.has_source = checks.has_source || slot.has(kRoleSource);
  }
  const std::uint64_t seed = config.doc.at("run").at("seed").get<std::uint64_t>();
  ParticleRecords all;
  std::vector<ParticleOrigin> origins;
  const std::size_t entries = config.doc.at("particles").size();
  for (std::size_t k = 0; k < entries; ++k) {
    ParticleRecords entry;
    try {
      entry = read_particle_entry(config, k, table, all, fields, seed);
    } catch (const std::exception& e) {
      throw SceneError(e.what());
    }
    check_particle_entry(checks, k, entry);
    if (all.size() + entry.size() > kMaxParticles)
      throw SceneError(fmt::format("{}: the scene would hold {} particles, more than the {} the particle store "
                                   "can index",
                                   where(config, fmt::format("/particles/{}", k)), all.size() + entry.size(),
                                   kMaxParticles));
    for (std::size_t p = 0; p < entry.size(); ++p) origins.push_back({k, p < entry.line.size() ? entry.line[p] : 0});
    all.append(entry);
  }
  if (const auto dup = all.find_duplicate_id())
    throw SceneError(fmt::format("{}: particle id {} appears twice", config.source_name, all.id[*dup]));
  store.reserve(all.size());
  for (std::size_t p = 0; p < all.size(); ++p) {
    const std::int32_t s = all.species[p];
    const Species& sp = table.species.at(static_cast<std::size_t>(s));
    const double r = all.radius[p];
    const double m = table.materials[static_cast<std::size_t>(sp.material)].density * 4.0 / 3.0 * M_PI * r * r * r;
    store.append(all.id[p], s, sp.material, all.position[p], all.velocity[p], all.angular_velocity[p], r, m, 0.4 * m * r * r);
  }
  for (std::size_t f = 0; f < all.field_names.size(); ++f) {
    const ParticleScalarId id = store.find_scalar(all.field_names[f]);
    if (!id.valid()) throw SceneError(fmt::format("{}: particle field '{}' is not provided by any plugin", config.source_name, all.field_names[f]));
    store.scalar(id) = all.field_values[f];
  }
  for (std::size_t f = 0; f < all.vec3_names.size(); ++f) {
    const ParticleVec3Id id = store.find_vec3(all.vec3_names[f]);
    if (!id.valid()) throw SceneError(fmt::format("{}: particle field '{}' is not provided by any plugin", config.source_name, all.vec3_names[f]));
    store.vec3(id) = all.vec3_values[f];
  }
  return origins;
}

}  // namespace

std::unique_ptr<Simulation> build_scene(const LoadedConfig& config, PluginRegistry& registry, const SceneOptions& options) {
  auto sim = std::make_unique<Simulation>(read_settings(config, options));
  sim->set_output_dir(options.output_dir);
  add_materials(config, sim->materials());
  add_walls(config, sim->materials(), sim->walls());
  add_pipeline(config, registry, *sim);
  // The simulation does not know the config's file: name it here.
  try {
    sim->declare_plugins();
    check_output_claims(config, sim->plugins());
    const std::vector<ParticleOrigin> origins = add_particles(config, *sim);
    check_scene(config, *sim, origins);
    sim->initialize();
  } catch (const SceneError& e) {
    const std::string what = e.what();
    if (what.rfind(config.source_name, 0) == 0) throw;
    throw SceneError(config.source_name + ": " + what);
  } catch (const PluginError& e) {
    // A plugin's declare() or setup() failed ("plugin <name> (setup): ..."):
    // a set-up error of this config, as check reports it too.
    throw SceneError(config.source_name + ": " + e.what());
  }
  return sim;
}

}  // namespace granula::kernel
