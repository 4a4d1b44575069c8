// SPDX-License-Identifier: MIT
#pragma once
// The particle-wall contacts of one step, structure of arrays, reused from step
// to step: once its capacity has grown, filling it allocates nothing.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granula/vec3.hpp"
#include "granula/views.hpp"

namespace granula::kernel {

// Entries [0, size()) are this step's contacts. The arrays themselves keep the
// largest length ever needed, so they may be longer than size(): loop to
// size(), or use batch().
struct WallContacts {
  std::vector<std::int32_t> particle;
  std::vector<std::int32_t> element;  // global wall element
  std::vector<std::int32_t> slot;     // history slot (WallSet::history())
  std::vector<Vec3> normal;           // unit, particle centre -> contact point
  std::vector<Vec3> point;            // contact point on the wall (lab frame)
  std::vector<double> gap;            // distance - r (< 0: overlap)
  std::vector<Vec3> v_rel;            // v_i + w_i x (c n) - v_wall, c = r + gap/2
  std::vector<Vec3> wall_angular_velocity;
  std::vector<Vec3> force;            // outputs of the wall-force plugins (+=)
  std::vector<Vec3> torque;
  std::size_t count = 0;

  std::size_t size() const { return count; }
  void clear() { count = 0; }
  // Makes every array at least n long (never shorter); size() is unchanged.
  void reserve(std::size_t n);
  // Writes the geometry of entry k (k < the arrays' length).
  void set(std::size_t k, std::int32_t p, std::int32_t e, std::int32_t s, const Vec3& n, const Vec3& pt, double g,
           const Vec3& vr, const Vec3& ww) {
    particle[k] = p, element[k] = e, slot[k] = s, normal[k] = n, point[k] = pt, gap[k] = g, v_rel[k] = vr,
    wall_angular_velocity[k] = ww;
  }
  // Moves the geometry of entries [from, from + n) down to [to, to + n), to <= from.
  void move_down(std::size_t from, std::size_t to, std::size_t n);
  // A batch over entries [0, size()) for the wall-force plugins.
  WallBatch batch(const HistoryArrays& history);
};

}  // namespace granula::kernel
