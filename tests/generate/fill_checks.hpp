// SPDX-License-Identifier: MIT
#pragma once
// Brute-force checks of a fill, written independently of the fill code: every
// pair is compared (O(N^2), fine for the few thousand particles of a test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "generate/particle_records.hpp"
#include "granula/vec3.hpp"

namespace granula::kernel::test {

// Each sphere wholly inside the box. No tolerance: the box test is the same
// four comparisons whatever the formula, so a placed sphere must pass exactly.
inline ::testing::AssertionResult all_inside_box(const ParticleRecords& p, const Vec3& lo, const Vec3& hi) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& c = p.position[i];
    const double r = p.radius[i];
    for (int k = 0; k < 3; ++k) {
      if (c[k] - r < lo[k] || c[k] + r > hi[k]) {
        return ::testing::AssertionFailure() << "particle " << i << " sticks out of the box in coordinate " << k;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Each sphere wholly inside the cylinder. The radial distance is computed here
// as |d x axis| (the fill uses |d - (d.a) a|): the two agree to a few ulps of
// the radius, hence the tolerance of 1e-12 R.
inline ::testing::AssertionResult all_inside_cylinder(const ParticleRecords& p, const Vec3& base, Vec3 axis,
                                                      double radius, double length) {
  axis = axis / norm(axis);
  const double tol = 1e-12 * radius;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 d = p.position[i] - base;
    const double r = p.radius[i];
    const double t = dot(d, axis);
    const double rho = norm(cross(d, axis));
    if (t - r < -tol || t + r > length + tol || rho + r > radius + tol) {
      return ::testing::AssertionFailure() << "particle " << i << " sticks out of the cylinder: t = " << t
                                           << ", rho = " << rho << ", r = " << r;
    }
  }
  return ::testing::AssertionSuccess();
}

// No two spheres overlap (touching is allowed). Exact: the fills promise
// |x_i - x_j|^2 >= (r_i + r_j)^2 in floating point.
inline ::testing::AssertionResult no_overlaps(const std::vector<Vec3>& x, const std::vector<double>& r) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double reach = r[i] + r[j];
      if (norm2(x[i] - x[j]) < reach * reach) {
        return ::testing::AssertionFailure() << "particles " << i << " and " << j << " overlap: distance "
                                             << norm(x[i] - x[j]) << " < " << reach;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult no_overlaps(const ParticleRecords& p) { return no_overlaps(p.position, p.radius); }

// The fresh particles overlap neither each other nor the fixed ones (which
// may overlap among themselves: they are the caller's business).
inline ::testing::AssertionResult no_overlaps_with(const ParticleRecords& fixed, const ParticleRecords& fresh) {
  if (auto among = no_overlaps(fresh); !among) return among;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    for (std::size_t j = 0; j < fixed.size(); ++j) {
      const double reach = fresh.radius[i] + fixed.radius[j];
      if (norm2(fresh.position[i] - fixed.position[j]) < reach * reach) {
        return ::testing::AssertionFailure() << "new particle " << i << " overlaps earlier particle " << j;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace granula::kernel::test
