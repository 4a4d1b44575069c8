// SPDX-License-Identifier: MIT
#pragma once
#include "granula/vec3.hpp"

namespace granula::gravity {

// Eq. (2): the body force m g on one particle.
inline Vec3 force(double mass, const Vec3& g) { return mass * g; }

}  // namespace granula::gravity
