// SPDX-License-Identifier: MIT
#pragma once
// The batch loops of a dry contact plugin: read the kernel's batch, look up the
// material pair's precomputed coefficients, call evaluate_contact, accumulate.
// One OpenMP loop per batch; each iteration writes only its own outputs and its
// own history slot, so results do not depend on scheduling. Nothing here
// allocates; the rolling model is a template parameter so that the inner loop
// has no per-contact model switch.
#include <cstddef>
#include <cstdint>

#include "contact_common/contact_evaluate.hpp"
#include "contact_common/effective_properties.hpp"
#include "granula/parallel.hpp"
#include "granula/views.hpp"

namespace granula::contact {

struct ContactHistory {
  PairHistoryId spring;   // 3 doubles: tangential spring (m)
  PairHistoryId rolling;  // 3 doubles: EPSD spring torque (N m); unused otherwise
};

struct WallOptions {
  // LIGGGHTS uses the contact radius r - delta/2 rather than R* = r in the CDT
  // torque against a wall; the peer-exact mode reproduces that.
  bool rolling_at_contact_radius = false;
};

inline void zero3(double* v) { v[0] = v[1] = v[2] = 0.0; }

template <class Law, RollingModel kRolling>
void run_pair_batch(const typename Law::Coefficients* table, int n_materials,
                    const ContactOptions& o, const StepContext& ctx, PairBatch& b,
                    const ContactHistory& h) {
  constexpr bool kEpsd = kRolling == RollingModel::kEpsd;
  const ParticleView& p = ctx.particles;
  const double dt = ctx.dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(b.size);
  const int team = team_size(ctx.threads, b.size);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    double* spring = b.history.slot(h.spring, b.slot[k]);
    double* rolling = kEpsd ? b.history.slot(h.rolling, b.slot[k]) : nullptr;
    const double gap = b.gap[k];
    if (gap >= 0.0) {  // in range for another plugin, not touching: no contact state
      zero3(spring);
      if constexpr (kEpsd) zero3(rolling);
      continue;
    }
    const std::int32_t i = b.i[k];
    const std::int32_t j = b.j[k];
    const double r_i = p.radius[i];
    const double r_j = p.radius[j];
    ContactState s;
    s.n = b.normal[k];
    s.delta = -gap;
    s.v_rel = b.v_rel[k];
    s.r_eff = reduced(r_i, r_j);
    s.m_eff = reduced(p.mass[i], p.mass[j]);
    s.c_i = r_i + 0.5 * gap;
    s.c_j = r_j + 0.5 * gap;
    s.r_roll = s.r_eff;
    if constexpr (kRolling != RollingModel::kNone) {
      s.w_rel = p.angular_velocity[i] - p.angular_velocity[j];
    }
    if constexpr (kEpsd) {
      if (o.rolling_damping > 0.0) {
        s.rolling_inertia = reduced(p.inertia[i] + p.mass[i] * r_i * r_i,
                                    p.inertia[j] + p.mass[j] * r_j * r_j);
      }
    }
    const auto& c = table[p.material[i] * n_materials + p.material[j]];
    const ContactForces f = evaluate_contact<Law, kRolling>(c, o, s, dt, spring, rolling);
    b.force[k] += f.force;
    b.torque_i[k] += f.torque_i;
    b.torque_j[k] += f.torque_j;
  }
}

template <class Law, RollingModel kRolling>
void run_wall_batch(const typename Law::Coefficients* table, int n_materials,
                    const ContactOptions& o, const WallOptions& w, const StepContext& ctx,
                    WallBatch& b, const ContactHistory& h) {
  constexpr bool kEpsd = kRolling == RollingModel::kEpsd;
  const ParticleView& p = ctx.particles;
  const std::int32_t* wall_material = ctx.wall_elements.material;
  const double dt = ctx.dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(b.size);
  const int team = team_size(ctx.threads, b.size);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    double* spring = b.history.slot(h.spring, b.slot[k]);
    double* rolling = kEpsd ? b.history.slot(h.rolling, b.slot[k]) : nullptr;
    const double gap = b.gap[k];
    if (gap >= 0.0) {
      zero3(spring);
      if constexpr (kEpsd) zero3(rolling);
      continue;
    }
    const std::int32_t i = b.particle[k];
    const double r = p.radius[i];
    ContactState s;
    s.n = b.normal[k];
    s.delta = -gap;
    s.v_rel = b.v_rel[k];
    s.r_eff = r;  // a wall is a sphere of infinite radius and mass
    s.m_eff = p.mass[i];
    s.c_i = r + 0.5 * gap;
    s.c_j = 0.0;
    s.r_roll = w.rolling_at_contact_radius ? s.c_i : r;
    if constexpr (kRolling != RollingModel::kNone) {
      s.w_rel = p.angular_velocity[i] - b.wall_angular_velocity[k];
    }
    if constexpr (kEpsd) {
      if (o.rolling_damping > 0.0) s.rolling_inertia = p.inertia[i] + p.mass[i] * r * r;
    }
    const auto& c = table[p.material[i] * n_materials + wall_material[b.element[k]]];
    const ContactForces f = evaluate_contact<Law, kRolling>(c, o, s, dt, spring, rolling);
    b.force[k] += f.force;
    b.torque[k] += f.torque_i;
  }
}

// Run-time dispatch on the rolling model, once per batch.
template <class Law>
void run_pair_batch(RollingModel rolling, const typename Law::Coefficients* table,
                    int n_materials, const ContactOptions& o, const StepContext& ctx,
                    PairBatch& b, const ContactHistory& h) {
  switch (rolling) {
    case RollingModel::kNone:
      return run_pair_batch<Law, RollingModel::kNone>(table, n_materials, o, ctx, b, h);
    case RollingModel::kCdt:
      return run_pair_batch<Law, RollingModel::kCdt>(table, n_materials, o, ctx, b, h);
    case RollingModel::kEpsd:
      return run_pair_batch<Law, RollingModel::kEpsd>(table, n_materials, o, ctx, b, h);
  }
}

template <class Law>
void run_wall_batch(RollingModel rolling, const typename Law::Coefficients* table,
                    int n_materials, const ContactOptions& o, const WallOptions& w,
                    const StepContext& ctx, WallBatch& b, const ContactHistory& h) {
  switch (rolling) {
    case RollingModel::kNone:
      return run_wall_batch<Law, RollingModel::kNone>(table, n_materials, o, w, ctx, b, h);
    case RollingModel::kCdt:
      return run_wall_batch<Law, RollingModel::kCdt>(table, n_materials, o, w, ctx, b, h);
    case RollingModel::kEpsd:
      return run_wall_batch<Law, RollingModel::kEpsd>(table, n_materials, o, w, ctx, b, h);
  }
}

}  // namespace granula::contact
