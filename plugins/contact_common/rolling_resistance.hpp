// SPDX-License-Identifier: MIT
#pragma once
// Rolling resistance (the paper's M_r in Eq. 5, for which it gives only a
// coefficient, mu_r = 0.065). Two models:
//   CDT  - constant directional torque (EDEM, LIGGGHTS `rolling_friction cdt`;
//          Zhou et al. 1999): M_r = -mu_r F_n,el R* w_r/|w_r|.
//   EPSD - elastic-plastic spring-dashpot (Ai, Chen, Rotter & Ooi 2011, Powder
//          Technol. 206:269, "model type C"): an incremental rolling spring with
//          stiffness k_r = 2.25 k_n mu_r^2 R*^2, capped at mu_r R* F_n, plus an
//          optional viscous part while the spring is below its cap.
// w_r is the relative angular velocity w_i - w_j (for a wall w_i - w_wall)
// without its component along the normal (that part is twisting, not rolling).
// Every function returns the torque on i; j receives its negative.
#include <cmath>

#include "contact_common/tangential_spring.hpp"
#include "granula/vec3.hpp"

namespace granula::contact {

enum class RollingModel { kNone, kCdt, kEpsd };

// CDT torque on i. It switches sign with w_r, so a nearly resting contact
// chatters between +-M_r from step to step (Ai et al. 2011 discuss it): use EPSD
// where static packings matter.
inline Vec3 cdt_torque(const Vec3& w_rel, const Vec3& n, double mu_r, double f_elastic,
                       double r_eff) {
  const Vec3 w_r = tangential_part(w_rel, n);
  const double w2 = norm2(w_r);
  if (w2 <= 0.0) return {};
  return (-mu_r * f_elastic * r_eff / std::sqrt(w2)) * w_r;
}

// Ai et al. 2011 (model C): k_r = 2.25 k_n mu_r^2 R*^2, with k_n the normal
// stiffness dF_n/d delta (for Hertz, the tangent stiffness 1.5 k delta^1/2).
inline double epsd_stiffness(double k_normal, double mu_r, double r_eff) {
  return 2.25 * k_normal * mu_r * mu_r * r_eff * r_eff;
}

// Ai et al. 2011 (model C): C_r = eta_r 2 sqrt(I_r k_r), with the rolling
// inertia 1/I_r = 1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2) (a wall: I + m r^2).
inline double epsd_damping(double eta_r, double rolling_inertia, double k_r) {
  return eta_r * 2.0 * std::sqrt(rolling_inertia * k_r);
}

struct EpsdResult {
  Vec3 torque;  // on i: spring plus viscous part
  bool at_limit = false;
};

// One EPSD step. `spring_torque` (N m, torque on i) is the stored spring,
// updated in place: carried into the current tangent plane like the tangential
// spring, incremented by -k_r w_r dt, capped at m_max = mu_r R* |F_n|. At the
// cap the rolling is fully mobilised and the viscous part is off (Ai's f = 0).
inline EpsdResult epsd_torque(Vec3& spring_torque, const Vec3& w_rel, const Vec3& n, double k_r,
                              double m_max, double c_r, double dt, SpringRotation rotation) {
  const Vec3 w_r = tangential_part(w_rel, n);
  spring_torque = rotate_spring(spring_torque, n, rotation) - (k_r * dt) * w_r;
  const double m2 = norm2(spring_torque);
  if (m2 > m_max * m_max) {
    spring_torque = (m_max / std::sqrt(m2)) * spring_torque;
    return {spring_torque, true};
  }
  return {spring_torque - c_r * w_r, false};
}

}  // namespace granula::contact
