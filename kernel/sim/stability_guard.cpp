// SPDX-License-Identifier: MIT
// The run-time stability guard: the checks at the end of a step, the
// lost-particles check at a removal, and on a trip the diagnosis (which force
// plugin dominates there) and the suggested time step. docs/stability.md.
#include "sim/stability_guard.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "sim/integrator.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Fewer particles than this lost in one removal never trip the guard.
constexpr std::size_t kMinLostToTrip = 10;

std::string vec(const Vec3& v) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", v.x, v.y, v.z); }

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The suggestion: half the failing dt, and no more than any time-step limit
// the kernel and the plugins reported at start, nor a twentieth of any time
// scale they reported (a contact resolved with 20 steps: the usual DEM rule,
// about what the shipped rotor configs use; the start check warns below 10).
void suggest_time_step(const std::vector<Simulation::TimeStepFinding>& findings, StabilityFailure& f) {
  double best = 0.5 * f.dt;
  std::string why = "half the failing dt";
  for (const auto& t : findings) {
    const double candidate = t.is_limit ? t.dt_limit : t.dt_limit / 20.0;
    if (!(candidate > 0.0) || !std::isfinite(candidate) || candidate >= best) continue;
    best = candidate;
    why = t.is_limit ? fmt::format("the limit {:.3g} s of {} ({})", t.dt_limit, t.source, t.what)
                     : fmt::format("a twentieth of {} ({:.3g} s, {})", t.what, t.dt_limit, t.source);
  }
  f.suggested_dt = round_down_2_digits(best);
  f.suggestion = why + ", rounded down to 2 digits";
}

}  // namespace

std::string stability_message(const StabilityFailure& f) {
  std::string text = fmt::format("stability guard: {} at step {} (t = {:.6g} s): {}", f.check, f.step, f.time, f.what);
  if (f.plugin.empty())
    text += "; no force plugin acts there now";
  else
    text += fmt::format("; largest force there{} from plugin {}{}: {:.4g} N",
                        f.previous_step ? " (at the previous step)" : "", f.plugin,
                        f.plugin_id == f.plugin ? std::string() : " (" + f.plugin_id + ")", f.plugin_force);
  text += fmt::format("; suggested dt = {:.2g} s ({}; dt was {:.4g} s)", f.suggested_dt, f.suggestion, f.dt);
  return text;
}

double round_down_2_digits(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return x;
  const int e = static_cast<int>(std::floor(std::log10(x))) - 1;  // 10^e is the second digit's unit
  // Powers of ten up to 1e22 are exact doubles: dividing by one rounds once.
  const double scale = std::pow(10.0, std::abs(e));
  auto value = [&](double m) { return e < 0 ? m / scale : m * scale; };
  double m = std::floor((e < 0 ? x * scale : x / scale) * (1.0 + 1e-12));
  if (value(m) > x) m -= 1.0;
  return value(m);
}

ParticleScan scan_particles(const ParticleStore& s, bool energy, bool radius, int threads) {
  const std::size_t n = s.size();
  ParticleScan out;
  if (n == 0 || (!energy && !radius)) return out;
  struct Partial {
    double ke = 0.0, r_min = kInf;
    char pad[64 - 2 * sizeof(double)];  // one cache line per thread
  };
  std::array<Partial, 64> part{};  // no allocation in the step
  // A sum or minimum costs a fraction of a kick per particle: a thread is
  // worth its fork (and, on a loaded machine, its barrier) only in bulk.
  const int team = std::min(team_size(threads, n, 32 * kMinItemsPerThread), static_cast<int>(part.size()));
  const Vec3* v = s.velocity.data();
  const Vec3* w = s.angular_velocity.data();
  const double* m = s.mass.data();
  const double* inertia = s.inertia.data();
  const double* r = s.radius.data();
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t i0 = n * t / nt, i1 = n * (t + 1) / nt;
    double r_min = kInf;
    if (radius) {
#pragma omp simd reduction(min : r_min)
      for (std::size_t i = i0; i < i1; ++i) r_min = std::min(r_min, r[i]);
    }
    double ke = 0.0;
    if (energy) {
#pragma omp simd reduction(+ : ke)
      for (std::size_t i = i0; i < i1; ++i) ke += m[i] * norm2(v[i]) + inertia[i] * norm2(w[i]);
    }
    part[t].ke = 0.5 * ke;
    part[t].r_min = r_min;
  }
  out.min_radius = kInf;
  for (int t = 0; t < team; ++t) {  // in thread order: repeatable
    const Partial& p = part[static_cast<std::size_t>(t)];
    out.kinetic_energy += p.ke;
    out.min_radius = std::min(out.min_radius, p.r_min);
  }
  return out;
}

bool find_non_finite(const ParticleStore& s, std::size_t* index, std::string* fields) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::string which;
    const std::pair<const char*, const Vec3*> named[] = {{"position", &s.position[i]},
                                                         {"velocity", &s.velocity[i]},
                                                         {"angular velocity", &s.angular_velocity[i]},
                                                         {"force", &s.force[i]},
                                                         {"torque", &s.torque[i]}};
    for (const auto& [name, v] : named)
      if (!finite(*v)) which += (which.empty() ? "" : ", ") + std::string(name);
    if (which.empty()) continue;
    *index = i;
    *fields = which;
    return true;
  }
  return false;
}

// ---- Simulation's part ------------------------------------------------------------

void Simulation::note_energy_input(const PluginSlot& slot, bool changes_mass, bool passive) {
  auto& in = guard_.energy_inputs;
  guard_.pair_forces = guard_.pair_forces || slot.has(kRolePairForce);
  guard_.wall_forces = guard_.wall_forces || slot.has(kRoleWallForce);
  if (slot.has(kRoleBodyForce)) in.push_back(fmt::format("body-force plugin {}", slot.name()));
  if (slot.has(kRoleSource)) in.push_back(fmt::format("source plugin {}", slot.name()));
  if (changes_mass) in.push_back(fmt::format("plugin {} changes particle mass", slot.name()));
  if ((slot.has(kRolePairForce) || slot.has(kRoleWallForce)) && !passive)
    in.push_back(fmt::format("force plugin {} does not declare its forces passive", slot.name()));
}

void Simulation::arm_stability_guard() {
  const StabilityGuardSettings& g = settings_.guard;
  guard_.armed = g.enabled;
  guard_.energy_active = false;
  if (!g.enabled) {
    guard_.energy_off_reason = "the guard is off";
    spdlog::info("stability guard: off");
    return;
  }
  if (!g.full) {
    // The floor: what no run may pass silently, whatever the config says.
    guard_.energy_off_reason = "/run/stability_guard/enabled is false";
    spdlog::info(
        "stability guard: floor only (/run/stability_guard/enabled is false): a non-finite state, checked every {} "
        "step{}, and more than {:.3g} of the particles lost at once still stop the run",
        g.check_every, g.check_every == 1 ? "" : "s", g.max_lost_fraction);
    return;
  }
  std::vector<std::string> reasons;
  if (g.energy_check == EnergyCheck::kOff) {
    reasons.push_back("energy_check is off");
  } else if (g.energy_check == EnergyCheck::kAuto) {
    reasons = guard_.energy_inputs;
    // Without contact forces kinetic energy changes only where a plugin
    // puts it in: nothing can blow up.
    if (!guard_.pair_forces && !guard_.wall_forces) reasons.push_back("no pair or wall force plugin");
    for (std::size_t w = 0; w < walls_.wall_count(); ++w)
      if (walls_.motion(static_cast<int>(w)).moves())
        reasons.push_back(fmt::format("wall {} moves", walls_.name(static_cast<int>(w))));
    // Contacts overlapping at the start hold elastic energy that may turn
    // into kinetic energy: growth would not mean instability.
    std::size_t overlapping = 0;
    if (const PairColumns* cols = pairs_.geometry())
      for (std::size_t k = 0; k < cols->size; ++k) overlapping += cols->gap[k] < 0.0;
    for (std::size_t k = 0; k < wall_contacts_.size(); ++k) overlapping += wall_contacts_.gap[k] < 0.0;
    if (overlapping > 0) reasons.push_back(fmt::format("{} contacts overlap at the start", overlapping));
  }
  guard_.energy_active = reasons.empty();
  guard_.energy_off_reason.clear();
  for (const auto& r : reasons) guard_.energy_off_reason += (guard_.energy_off_reason.empty() ? "" : "; ") + r;
  guard_.kinetic_energy_max = 0.0;
  guard_.energy_baseline_pending = guard_.energy_active;
  spdlog::info(
      "stability guard: on, every {} step{}; overlaps up to {:.3g} of the radius; at most {:.3g} of the "
      "particles lost at once; energy check {}",
      g.check_every, g.check_every == 1 ? "" : "s", g.max_overlap_fraction, g.max_lost_fraction,
      guard_.energy_active ? fmt::format("on (growth up to {:.3g})", g.energy_growth_tolerance)
                           : "off (" + guard_.energy_off_reason + ")");
}

void Simulation::take_energy_baseline() {
  guard_.energy_baseline_pending = false;
  guard_.kinetic_energy_max = scan_particles(store_, true, false, settings_.threads).kinetic_energy;
}

void Simulation::check_non_finite(std::uint64_t step) {
  std::size_t i = 0;
  std::string fields;
  if (!find_non_finite(store_, &i, &fields)) return;  // a sum that overflowed
  StabilityFailure f;
  f.check = "non_finite";
  f.step = step;
  f.indices = {i};
  f.what = fmt::format(
      "particle {} has a non-finite {}: position {} m, velocity {} m/s, angular velocity {} 1/s, force {} N, "
      "torque {} N m",
      store_.id[i], fields, vec(store_.position[i]), vec(store_.velocity[i]), vec(store_.angular_velocity[i]),
      vec(store_.force[i]), vec(store_.torque[i]));
  stability_trip(std::move(f));
}

void Simulation::check_stability() {
  const StabilityGuardSettings& g = settings_.guard;
  if (!g.full) return;  // the floor: its non-finite check ran in the step
  // The smallest radius changes only where particles are inserted or a
  // plugin changes radii: otherwise it is the last one found.
  const bool radius = mass_change_roles_ != 0 || store_.next_id() != guard_.min_radius_next_id;
  const ParticleScan scan = scan_particles(store_, guard_.energy_active, radius, settings_.threads);
  if (radius) {
    guard_.min_radius = scan.min_radius;
    guard_.min_radius_next_id = store_.next_id();
  }
  StabilityFailure f;
  // Overlaps: no entry can pass the limit while its gap is above this.
  const double limit = g.max_overlap_fraction;
  const double threshold = -limit * guard_.min_radius;
  const double* r = store_.radius.data();
  double worst = limit;
  std::int64_t worst_pair = -1, worst_wall = -1;
  if (const PairColumns* cols = guard_.pair_forces ? pairs_.geometry() : nullptr) {
    const double* gap = cols->gap.get();
    const std::size_t m = cols->size;
    double min_gap = kInf;
#pragma omp simd reduction(min : min_gap)
    for (std::size_t k = 0; k < m; ++k) min_gap = std::min(min_gap, gap[k]);
    if (min_gap < threshold)
      for (std::size_t k = 0; k < m; ++k) {
        if (!(gap[k] < threshold)) continue;
        const double fraction = -gap[k] / std::min(r[cols->i[k]], r[cols->j[k]]);
        if (fraction > worst) worst = fraction, worst_pair = static_cast<std::int64_t>(k);
      }
  }
  const std::size_t n_walls = guard_.wall_forces ? wall_contacts_.size() : 0;
  double min_wall_gap = kInf;
  const double* wall_gap = wall_contacts_.gap.data();
#pragma omp simd reduction(min : min_wall_gap)
  for (std::size_t k = 0; k < n_walls; ++k) min_wall_gap = std::min(min_wall_gap, wall_gap[k]);
  for (std::size_t k = 0; min_wall_gap < threshold && k < n_walls; ++k) {
    const double gap = wall_gap[k];
    if (!(gap < threshold)) continue;
    const double fraction = -gap / r[wall_contacts_.particle[k]];
    if (fraction > worst) worst = fraction, worst_wall = static_cast<std::int64_t>(k), worst_pair = -1;
  }
  if (worst_pair >= 0 || worst_wall >= 0) {
    f.check = "overlap";
    if (worst_wall >= 0) {
      const auto k = static_cast<std::size_t>(worst_wall);
      const std::size_t p = static_cast<std::size_t>(wall_contacts_.particle[k]);
      f.wall = walls_.name(walls_.element_wall(wall_contacts_.element[k]));
      f.indices = {p};
      f.wall_entry = worst_wall;
      f.what = fmt::format("particle {} overlaps wall {} by {:.3g} % of its radius (limit {:.3g} %)", store_.id[p],
                           f.wall, 100.0 * worst, 100.0 * limit);
    } else {
      const PairColumns* cols = pairs_.geometry();
      const auto k = static_cast<std::size_t>(worst_pair);
      const auto a = static_cast<std::size_t>(cols->i[k]), b = static_cast<std::size_t>(cols->j[k]);
      f.indices = {a, b};
      f.pair_entry = worst_pair;
      f.what = fmt::format("particles {} and {} overlap by {:.3g} % of the smaller radius (limit {:.3g} %)",
                           store_.id[a], store_.id[b], 100.0 * worst, 100.0 * limit);
    }
    stability_trip(std::move(f));
  }
  if (!guard_.energy_active) return;
  const double ke = scan.kinetic_energy;
  if (ke > (1.0 + g.energy_growth_tolerance) * guard_.kinetic_energy_max && ke > 0.0) {
    // The particle holding most kinetic energy: where the growth shows.
    std::size_t top = 0;
    double top_ke = -1.0;
    for (std::size_t p = 0; p < store_.size(); ++p) {
      const double e =
          0.5 * (store_.mass[p] * norm2(store_.velocity[p]) + store_.inertia[p] * norm2(store_.angular_velocity[p]));
      if (e > top_ke) top_ke = e, top = p;
    }
    f.check = "energy_growth";
    f.indices = {top};
    // A contact of that particle that opened this step is where the energy
    // came from: name its partner too.
    std::string partner;
    for (const EndedContact& e : ended_) {
      if (e.t_end != time_ || (e.i != store_.id[top] && (e.wall || static_cast<std::uint64_t>(e.j) != store_.id[top])))
        continue;
      if (e.wall) {
        f.wall = walls_.name(static_cast<int>(e.j));
        partner = fmt::format("; its contact with wall {} opened this step", f.wall);
      } else {
        const std::uint64_t other = e.i == store_.id[top] ? static_cast<std::uint64_t>(e.j) : e.i;
        const auto it = std::find(store_.id.begin(), store_.id.end(), other);
        if (it == store_.id.end()) continue;
        f.indices.push_back(static_cast<std::size_t>(it - store_.id.begin()));
        partner = fmt::format("; its contact with particle {} opened this step", other);
      }
      break;
    }
    // Else its deepest current contact.
    if (partner.empty()) {
      double deepest = 0.0;
      const PairColumns* cols = pairs_.geometry();
      for (std::size_t k = 0; cols && k < cols->size; ++k) {
        const auto a = static_cast<std::size_t>(cols->i[k]), b = static_cast<std::size_t>(cols->j[k]);
        if ((a == top || b == top) && cols->gap[k] < deepest) {
          deepest = cols->gap[k];
          f.indices = {top, a == top ? b : a};
          partner = fmt::format("; it overlaps particle {}", store_.id[a == top ? b : a]);
        }
      }
      for (std::size_t k = 0; k < wall_contacts_.size(); ++k)
        if (static_cast<std::size_t>(wall_contacts_.particle[k]) == top && wall_contacts_.gap[k] < deepest) {
          deepest = wall_contacts_.gap[k];
          f.indices = {top};
          f.wall = walls_.name(walls_.element_wall(wall_contacts_.element[k]));
          partner = fmt::format("; it overlaps wall {}", f.wall);
        }
    }
    f.what = fmt::format(
                 "kinetic energy {:.4g} J is {:.4g} times its running maximum {:.4g} J (allowed {:.4g}) in a "
                 "scene without energy input; particle {} holds the most ({:.3g} J, speed {:.3g} m/s)",
                 ke, ke / guard_.kinetic_energy_max, guard_.kinetic_energy_max, 1.0 + g.energy_growth_tolerance,
                 store_.id[top], top_ke, norm(store_.velocity[top])) +
             partner;
    stability_trip(std::move(f));
  }
  guard_.kinetic_energy_max = std::max(guard_.kinetic_energy_max, ke);
}

void Simulation::check_lost(const std::vector<std::int32_t>& keep, std::size_t n) {
  if (!guard_.armed) return;
  // A non-finite position is "outside" too: not lost, but a failure (between
  // checks, with check_every > 1, it would otherwise vanish unseen).
  for (std::size_t i = 0, q = 0; i < n; ++i) {
    if (q < keep.size() && static_cast<std::size_t>(keep[q]) == i) {
      ++q;
      continue;
    }
    if (!finite(store_.position[i])) {
      check_non_finite(step_ + 1);
      break;
    }
  }
  const std::size_t lost = n - keep.size();
  const double limit = settings_.guard.max_lost_fraction;
  // In a scene without energy input no particle can carry more kinetic
  // energy than the whole scene ever had: one that leaves with more was
  // thrown out by a blown-up force within a step, before the end-of-step
  // energy check could see it (an explicit damper far past its limit).
  if (guard_.energy_active && lost > 0 && guard_.kinetic_energy_max > 0.0) {
    const double allowed = (1.0 + settings_.guard.energy_growth_tolerance) * guard_.kinetic_energy_max;
    std::size_t q = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (q < keep.size() && static_cast<std::size_t>(keep[q]) == i) {
        ++q;
        continue;
      }
      const double ke = 0.5 * store_.mass[i] * norm2(store_.velocity[i]) +
                        0.5 * store_.inertia[i] * norm2(store_.angular_velocity[i]);
      if (!(ke > allowed)) continue;  // NaN trips too
      StabilityFailure f;
      f.check = "energy_growth";
      f.step = step_ + 1;  // the step in progress: the particle has drifted out
      f.indices = {i};
      f.what = fmt::format(
          "particle {} left the domain at {} m with kinetic energy {:.4g} J, {:.4g} times the scene's running "
          "maximum {:.4g} J (allowed {:.3g}) in a scene without energy input; it is kept in the failing state",
          store_.id[i], vec(store_.position[i]), ke, ke / guard_.kinetic_energy_max, guard_.kinetic_energy_max,
          1.0 + settings_.guard.energy_growth_tolerance);
      stability_trip(std::move(f));
      return;
    }
  }
  // A few particles leaving together is common in a small scene (a binary
  // impact's pair, flying apart); the other checks catch those blow-ups.
  if (lost < kMinLostToTrip || static_cast<double>(lost) <= limit * static_cast<double>(n)) return;
  // The fastest of the lost particles (keep is ascending).
  std::size_t fastest = 0, q = 0;
  double speed = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (q < keep.size() && static_cast<std::size_t>(keep[q]) == i) {
      ++q;
      continue;
    }
    const double s = norm(store_.velocity[i]);
    if (s > speed || !std::isfinite(s)) speed = s, fastest = i;
    if (!std::isfinite(s)) break;
  }
  StabilityFailure f;
  f.check = "particles_lost";
  f.step = step_ + 1;  // the step in progress: the particles have drifted out
  f.indices = {fastest};
  f.what = fmt::format(
      "{} of {} particles ({:.3g} %) left the domain in one removal (limit {:.3g} %), among them particle {} "
      "at {} m moving at {:.3g} m/s; they are kept in the failing state",
      lost, n, 100.0 * static_cast<double>(lost) / static_cast<double>(n), 100.0 * limit, store_.id[fastest],
      vec(store_.position[fastest]), speed);
  stability_trip(std::move(f));
}

void Simulation::stability_trip(StabilityFailure f) {
  if (f.step == 0) f.step = step_;
  f.time = time_;
  f.dt = settings_.dt;
  for (std::size_t i : f.indices) f.particles.push_back(store_.id[i]);
  suggest_time_step(time_step_findings_, f);
  // The state first: the diagnosis re-runs the force plugins, which may
  // update their history.
  if (write_failed_state_) {
    try {
      write_failed_state_(f);
    } catch (const std::exception& e) {
      spdlog::error("stability guard: writing the failing state failed: {}", e.what());
    }
  }
  diagnose(f);
  const std::string message = stability_message(f);
  throw StabilityError(message, std::move(f));
}

void Simulation::diagnose(StabilityFailure& f) {
  measure_force_plugins(f);
  // Kinetic energy often shows its growth at the step a blown-up contact
  // opened: no force acts there any more. Then the previous step is
  // reconstructed (x - dt v_half, exactly the drift undone; the velocities
  // those of the drift) and measured again.
  if (!f.plugin.empty() || f.check != "energy_growth") return;
  rewind_one_step();
  f.indices.clear();
  for (std::uint64_t id : f.particles) {
    const auto it = std::find(store_.id.begin(), store_.id.end(), id);
    if (it != store_.id.end()) f.indices.push_back(static_cast<std::size_t>(it - store_.id.begin()));
  }
  if (f.indices.size() != f.particles.size() || f.indices.empty()) return;
  if (f.indices.size() == 2) {
    const PairColumns* cols = pairs_.geometry();
    for (std::size_t k = 0; cols && k < cols->size; ++k) {
      const auto a = static_cast<std::size_t>(cols->i[k]), b = static_cast<std::size_t>(cols->j[k]);
      if ((a == f.indices[0] && b == f.indices[1]) || (a == f.indices[1] && b == f.indices[0]))
        f.pair_entry = static_cast<std::int64_t>(k);
    }
  }
  measure_force_plugins(f);
  f.previous_step = !f.plugin.empty();
}

void Simulation::rewind_one_step() {
  guard_.armed = false;  // no lost-particles trip inside the diagnosis
  const double dt = settings_.dt, h = 0.5 * dt;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const Vec3 v_half = store_.velocity[i] - (h * store_.inv_mass[i]) * store_.force[i];
    store_.position[i] -= dt * v_half;
    store_.velocity[i] = v_half;
    store_.angular_velocity[i] -= (h * store_.inv_inertia[i]) * store_.torque[i];
  }
  time_ -= dt;
  walls_.set_time(time_);
  const Ranges range = interaction_ranges();
  update_neighbors(true, range);
  std::vector<EndedContact> ended;
  pairs_.build(neighbors_, store_.view(), range.batch, time_, settings_.threads, ended);
  walls_.find_contacts(store_.position.data(), store_.velocity.data(), store_.angular_velocity.data(),
                       store_.radius.data(), store_.size(), range.batch, wall_contacts_, range.list);
}

void Simulation::measure_force_plugins(StabilityFailure& f) {
  // Each force plugin alone into zeroed outputs, measured where the guard
  // tripped: the overlapping pair or wall contact, else the particle's
  // contacts and body force (sums of magnitudes: a squeezed particle's net
  // force may be small). A non-finite contribution wins outright.
  const std::size_t p = f.indices.empty() ? 0 : f.indices.front();
  const bool at_particle = f.pair_entry < 0 && f.wall_entry < 0 && !f.indices.empty();
  StepContext ctx = step_context(false);
  const PairColumns* cols = pairs_.geometry();
  const std::size_t n_pairs = cols ? cols->size : 0, n_walls = wall_contacts_.size();
  double best = 0.0;
  bool best_finite = true;
  f.plugin.clear();
  f.plugin_id.clear();
  std::vector<Vec3> saved_f, saved_t;
  for (auto& slot : plugins_) {
    double value = 0.0;
    try {
      if (slot.has(kRolePairForce) && n_pairs > 0 && (at_particle || f.pair_entry >= 0)) {
        PairBatch pb = pairs_.batch(neighbors_);  // outputs zeroed
        slot.plugin().pair_forces(ctx, pb);
        if (f.pair_entry >= 0) {
          value += norm(pb.force[f.pair_entry]);
        } else {
          for (std::size_t k = 0; k < n_pairs; ++k)
            if (static_cast<std::size_t>(cols->i[k]) == p || static_cast<std::size_t>(cols->j[k]) == p)
              value += norm(pb.force[k]);
        }
      }
      if (slot.has(kRoleWallForce) && n_walls > 0 && (at_particle || f.wall_entry >= 0)) {
        const auto used = static_cast<std::ptrdiff_t>(n_walls);
        std::fill(wall_contacts_.force.begin(), wall_contacts_.force.begin() + used, Vec3{});
        std::fill(wall_contacts_.torque.begin(), wall_contacts_.torque.begin() + used, Vec3{});
        WallBatch wb = wall_contacts_.batch(walls_.history().arrays());
        slot.plugin().wall_forces(ctx, wb);
        if (f.wall_entry >= 0) {
          value += norm(wb.force[f.wall_entry]);
        } else {
          for (std::size_t k = 0; k < n_walls; ++k)
            if (static_cast<std::size_t>(wall_contacts_.particle[k]) == p) value += norm(wb.force[k]);
        }
      }
      if (slot.has(kRoleBodyForce) && at_particle) {
        if (saved_f.empty()) saved_f = store_.force, saved_t = store_.torque;
        zero_forces(store_, settings_.threads);
        slot.plugin().body_forces(ctx);
        value += norm(store_.force[p]);
      }
    } catch (const std::exception& e) {
      spdlog::warn("stability guard: plugin {} failed in the diagnosis: {}", slot.name(), e.what());
      continue;
    }
    if (value == 0.0 || !best_finite) continue;  // no force there, or an earlier plugin gave a non-finite one
    if (!std::isfinite(value) || value > best) {
      best = value;
      best_finite = std::isfinite(value);
      f.plugin = slot.name();
      f.plugin_id = slot.instance->library().id();
    }
  }
  if (!saved_f.empty()) store_.force = std::move(saved_f), store_.torque = std::move(saved_t);
  f.plugin_force = f.plugin.empty() ? 0.0 : best;
}

}  // namespace granula::kernel
