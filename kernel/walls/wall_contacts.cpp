// SPDX-License-Identifier: MIT
// WallSet::find_contacts: contact geometry of every candidate, mesh
// de-duplication, history activity, and the reusable contact buffer.
#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "walls/wall_internal.hpp"

namespace granula::kernel {

void WallContacts::reserve(std::size_t n) {
  if (particle.size() >= n) return;
  particle.resize(n); element.resize(n); slot.resize(n); normal.resize(n); point.resize(n); gap.resize(n);
  v_rel.resize(n); wall_angular_velocity.resize(n); force.resize(n); torque.resize(n);
}

void WallContacts::move_down(std::size_t from, std::size_t to, std::size_t n) {
  if (from == to || n == 0) return;
  const auto f = static_cast<std::ptrdiff_t>(from), t = static_cast<std::ptrdiff_t>(to),
             c = static_cast<std::ptrdiff_t>(n);
  auto move = [&](auto& v) { std::copy(v.begin() + f, v.begin() + f + c, v.begin() + t); };  // to <= from: safe
  move(particle), move(element), move(slot), move(normal), move(point), move(gap), move(v_rel);
  move(wall_angular_velocity);
}

WallBatch WallContacts::batch(const HistoryArrays& history) {
  WallBatch b;
  b.size = size();
  b.particle = particle.data();
  b.element = element.data();
  b.slot = slot.data();
  b.normal = normal.data();
  b.gap = gap.data();
  b.v_rel = v_rel.data();
  b.wall_angular_velocity = wall_angular_velocity.data();
  b.force = force.data();
  b.torque = torque.data();
  b.history = history;
  return b;
}

double WallSet::Reach::of(std::int32_t slot, bool active) const {
  if (!active || holds->empty()) return range;
  for (const PairHistoryId& h : *holds)
    if (history->field_data(h)[static_cast<std::ptrdiff_t>(slot) * h.width] != 0.0) return held;
  return range;
}

void WallSet::find_contacts(const Vec3* x, const Vec3* v, const Vec3* w, const double* r, std::size_t n,
                            double range, WallContacts& out, double held_range) {
  if (!built_ || remap_pending_ || n + 1 != offsets_.size())
    throw std::logic_error("find_contacts: the candidate list was built for " + std::to_string(offsets_.size() - 1) +
                           " particles, called with " + std::to_string(n) +
                           "; call update_candidates after particles change");
  flush_ended();
  const std::int32_t total = offsets_[n];
  const int team = team_size(threads_, static_cast<std::size_t>(total), kMinParticlesPerThread);
  ensure_scratch(team);
  int used_threads = 1;
  // Blocks of about equal candidate counts (wall contacts cluster in space, and
  // the store is sorted spatially), contiguous so output stays in particle order.
  // A block has at most as many contacts as candidates, so each thread writes
  // straight into `out` from its first candidate's index; the blocks are then
  // moved together.
  const std::size_t n_rows = rows_.size();  // particles with candidates
  auto split = [&](int t, int nt) -> std::size_t {  // an index into rows_
    if (t >= nt) return n_rows;
    const std::int64_t target = static_cast<std::int64_t>(total) * t / nt;
    return static_cast<std::size_t>(std::lower_bound(rows_.begin(), rows_.end(), target, [&](std::int32_t row, std::int64_t value) {
                                      return offsets_[static_cast<std::size_t>(row)] < value;
                                    }) - rows_.begin());
  };
  auto first_entry = [&](std::size_t k) {
    return k < n_rows ? static_cast<std::size_t>(offsets_[static_cast<std::size_t>(rows_[k])]) : static_cast<std::size_t>(total);
  };
  out.reserve(static_cast<std::size_t>(total));
  const Reach reach{range, std::max(range, held_range), &history_, &hold_fields_};
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
    used_threads = nt;
    ThreadScratch& s = *scratch_[static_cast<std::size_t>(t)];
    const std::size_t begin = split(t, nt), end = split(t + 1, nt);
    s.out = &out;
    s.cursor = first_entry(begin);
    s.ended.clear();
    for (std::size_t k = begin; k < end; ++k) {
      const auto i = static_cast<std::size_t>(rows_[k]);
      contacts_of_particle(i, x[i], v[i], w[i], r[i], reach, s);
    }
  }
  std::size_t count = 0;
  for (int t = 0; t < used_threads; ++t) {
    const std::size_t first = first_entry(split(t, used_threads));
    const std::size_t written = scratch_[static_cast<std::size_t>(t)]->cursor - first;
    out.move_down(first, count, written);
    count += written;
    const auto& e = scratch_[static_cast<std::size_t>(t)]->ended;
    ended_.insert(ended_.end(), e.begin(), e.end());
  }
  out.count = count;
  std::fill_n(out.force.begin(), count, Vec3{});
  std::fill_n(out.torque.begin(), count, Vec3{});
}

void WallSet::contacts_of_particle(std::size_t i, const Vec3& x, const Vec3& v, const Vec3& w, double r,
                                   const Reach& reach, ThreadScratch& scratch) {
  std::uint8_t* active = history_.active();
  const std::size_t end = static_cast<std::size_t>(offsets_[i + 1]);
  for (std::size_t s = static_cast<std::size_t>(offsets_[i]); s < end;) {
    const std::int32_t e = elements_[s];
    const Wall& wall = *walls_[static_cast<std::size_t>(element_wall_[static_cast<std::size_t>(e)])];
    if (wall.kind == WallKind::kMesh) {
      std::size_t g = s + 1;
      const std::int32_t last = wall.first_element + wall.n_elements;
      while (g < end && elements_[g] < last) ++g;
      mesh_group(i, wall, s, g, x, v, w, r, reach, scratch);
      s = g;
      continue;
    }
    WallPoint p;
    if (wall.kind == WallKind::kPlane) p = plane_point(x, wall.point, wall.dir);
    else if (wall.kind == WallKind::kDisc) p = disc_point(x, wall.point, wall.dir, wall.radius);
    else p = cylinder_point(x, wall.point, wall.dir, wall.radius, wall.length, wall.inside);
    const double gap = p.distance - r;
    const auto slot = static_cast<std::int32_t>(s);
    if (p.valid && gap < reach.of(slot, active[s] != 0)) {
      active[s] = 1;
      emit(scratch, i, e, slot, wall, p.point, p.normal, gap, v, w, r);
    } else if (active[s]) {
      active[s] = 0;
      scratch.ended.push_back({static_cast<std::int32_t>(i), e, slot});
    }
    ++s;
  }
}

void WallSet::mesh_group(std::size_t i, const Wall& wall, std::size_t begin, std::size_t end, const Vec3& x,
                         const Vec3& v, const Vec3& w, double r, const Reach& reach, ThreadScratch& scratch) {
  std::uint8_t* active = history_.active();
  const TriangleMesh& mesh = *wall.mesh;
  const Vec3 xb = wall.pose.to_body(x);
  const double tol = kSamePointTolerance * std::max(r, 1e-12);
  auto& group = scratch.group;
  const std::size_t m = end - begin;
  if (group.size() < m) group.resize(m);
  int kept = 0;
  bool has_face = false, has_other = false;
  // A held contact may move on to a neighbouring triangle (and take its
  // history along, below): the whole group is searched as far as it reaches.
  double group_reach = reach.range;
  for (std::size_t j = 0; j < m; ++j) {
    const auto slot = static_cast<std::int32_t>(begin + j);
    group_reach = std::max(group_reach, reach.of(slot, active[slot] != 0));
  }
  for (std::size_t j = 0; j < m; ++j) {
    ThreadScratch::Eval& ev = group[j];
    ev.slot = static_cast<std::int32_t>(begin + j);
    ev.element = elements_[begin + j];
    WallPoint p;
    ev.keep = mesh.closest_within(static_cast<std::size_t>(ev.element - wall.first_element), xb, r + group_reach, p,
                                  &ev.feature);
    if (!ev.keep) continue;
    ev.point = p.point;
    ev.normal = p.normal;
    ev.gap = p.distance - r;
    ++kept;
    (ev.feature == TriangleFeature::kFace ? has_face : has_other) = true;
  }
  auto held = [&](std::int32_t slot) { return active[slot] && reach.of(slot, true) > reach.range; };
  // Edge and vertex points count only where they are local minima of the
  // distance over the surface (see wall_set.hpp).
  if (has_other)
    for (std::size_t j = 0; j < m; ++j) {
      ThreadScratch::Eval& ev = group[j];
      if (!ev.keep || ev.feature == TriangleFeature::kFace) continue;
      // A held contact (a liquid bridge) lives until its plugin lets it go:
      // where a particle crosses a concave edge its old triangle's closest
      // point stops being a minimum while another triangle's contact is
      // already active, and dropping it would drop the bridge and its liquid.
      if (held(ev.slot)) continue;
      const auto k = static_cast<std::size_t>(ev.element - wall.first_element);
      ev.keep = mesh.is_local_minimum(k, ev.feature, xb, ev.point, tol) && !(has_face && mesh.on_boundary(k, ev.feature));
    }
  // One contact per point: prefer the slot that was active (its history goes
  // on); two held contacts that meet at one point both go on (each holds a
  // bridge of its own).
  if (kept > 1)
    for (std::size_t b = 1; b < m; ++b) {
      for (std::size_t a = 0; a < b && group[b].keep; ++a) {
        if (!group[a].keep || norm2(group[a].point - group[b].point) > tol * tol) continue;
        if (held(group[a].slot) && held(group[b].slot)) continue;
        if (!active[group[a].slot] && active[group[b].slot])
          group[a].keep = false;
        else
          group[b].keep = false;
      }
    }
  int fresh = 0, lost = 0;
  std::int32_t fresh_slot = -1, lost_slot = -1;
  for (std::size_t j = 0; j < m; ++j) {
    const ThreadScratch::Eval& ev = group[j];
    const bool was = active[ev.slot] != 0;
    if (ev.keep) {
      if (!was) ++fresh, fresh_slot = ev.slot;
      active[ev.slot] = 1;
      emit(scratch, i, ev.element, ev.slot, wall, wall.pose.to_lab(ev.point), wall.pose.direction_to_lab(ev.normal),
           ev.gap, v, w, r);
    } else if (was) {
      ++lost, lost_slot = ev.slot;
    }
  }
  if (lost == 0) return;
  // A single contact that moved to a neighbouring triangle takes its history
  // along (and has not ended); other contacts that ended restart from zero.
  if (fresh == 1 && lost == 1) {
    move_history(lost_slot, fresh_slot);
    active[lost_slot] = 0;
    return;
  }
  for (std::size_t j = 0; j < m; ++j)
    if (!group[j].keep && active[group[j].slot]) {
      active[group[j].slot] = 0;
      scratch.ended.push_back({static_cast<std::int32_t>(i), group[j].element, group[j].slot});
    }
}

void WallSet::emit(ThreadScratch& scratch, std::size_t i, std::int32_t element, std::int32_t slot, const Wall& wall,
                   const Vec3& point, const Vec3& normal, double gap, const Vec3& v, const Vec3& w, double r) {
  // omega x (p - c(t)) + v, with omega and c(t) fixed at set_time.
  const Vec3 v_wall = wall.moves ? cross(wall.omega, point - wall.axis_point) + wall.motion.velocity() : Vec3{};
  const double c = r + 0.5 * gap;  // contact radius, r - delta/2 in overlap
  scratch.out->set(scratch.cursor++, static_cast<std::int32_t>(i), element, slot, normal, point, gap,
                   v + cross(w, c * normal) - v_wall, wall.omega);
}

void WallSet::flush_ended() {
  for (const EndedWallContact& e : ended_) history_.clear_slot(e.slot);
  ended_.clear();
}

void WallSet::move_history(std::int32_t from, std::int32_t to) {
  const HistoryArrays arrays = history_.arrays();
  const auto& fields = history_.fields();
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto width = static_cast<std::ptrdiff_t>(fields[k].width);
    const double* src = arrays.data[k] + from * width;
    std::copy(src, src + width, arrays.data[k] + to * width);
  }
  history_.clear_slot(from);
}

}  // namespace granula::kernel
