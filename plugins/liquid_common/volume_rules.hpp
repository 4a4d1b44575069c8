// SPDX-License-Identifier: MIT
#pragma once
// Liquid moved between partners and their bridge at bridge formation and
// rupture, conserving volume exactly (shared/PHYSICS.md, replacing the
// paper's Eqs. 22 and 23, which double-count: the same V_liq,i enters every
// bridge of particle i). Pure functions, no allocation, no exceptions.
//
// Rule (the default of the liquid plugins; document any other):
// - Formation: each partner lends the new bridge the share
//     lent = V_free / (1 + n)
//   of its free liquid V_free, n being the number of bridges it already holds
//   (the caller passes it). A partner with no bridge lends all its liquid, so a
//   single bridge is the paper's Eq. 22, V_b = V_liq,i + V_liq,j; a partner
//   with n bridges keeps n/(n+1) of its free liquid for later ones. The wall
//   cell of a wall bridge is a partner like a particle (its own count).
// - Rupture: the bridge returns half its volume to each partner (Eq. 23; for
//   a wall bridge, half to the particle and half to the wall cell).
//
// Exactness. A transfer "a -= t; b += t" rounds unless both results are
// representable, and every rounding creates or destroys up to half an ulp of
// liquid. Here:
// - Formation is exact: when the plain shares would round, the lent amounts
//   are rounded down to a multiple of a power of two q (about 2^-51 of the
//   larger share, and no finer than the ulp of either partner's volume), which
//   makes V_i - lent_i, V_j - lent_j and lent_i + lent_j all representable.
//   The total is unchanged, bit for bit.
// - Rupture splits the bridge exactly (returned_to_j = V_b - returned_to_i),
//   but adding a half to a partner's volume rounds whenever the sum needs more
//   than 53 bits (a partner holding 1e-15 m^3 receiving 1e-10 m^3 cannot keep
//   its low bits), and no choice of the split avoids that in plain doubles.
//   apply_rupture therefore returns the exact rounding residue of each
//   addition (Knuth's TwoSum): particles + bridges + wall cells + the
//   residues is conserved exactly, and the residue of one rupture is at most
//   half an ulp of each receiver (2^-53 of its volume). A plugin may keep a
//   running sum of residues as a diagnostic or ignore them.
// The caller must compute each transaction from the partners' current
// volumes and apply it (apply_formation / apply_rupture) before computing the
// next transaction that touches the same partners; a parallel batch collects
// formation/rupture events and applies them in one serial pass.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

namespace granula::liquid {

// Unit in the last place of a finite v >= 0: 2^(ilogb(v) - 52), or the
// smallest subnormal for v = 0 and subnormal v. Read off the exponent bits:
// these run once per particle and step in the drying, where ilogb and ldexp
// (library calls) would cost more than the rest of the update.
inline double ulp_of(double v) {
  constexpr double kFinest = std::numeric_limits<double>::denorm_min();
  if (!(v > 0.0)) return kFinest;
  const std::uint64_t biased = (std::bit_cast<std::uint64_t>(v) >> 52) & 0x7ff;  // v finite: < 0x7ff
  if (biased <= 53) return biased <= 1 ? kFinest : std::bit_cast<double>(std::uint64_t{1} << (biased - 1));
  return std::bit_cast<double>((biased - 52) << 52);
}

// The grid step q of a formation lending up to `largest_share` from partners
// holding `liquid_i`, `liquid_j`: q = max(2 ulp(largest_share), ulp(V_i), ulp(V_j)).
// A multiple t of q with 0 <= t <= V is a multiple of ulp(V), so V - t lies
// in [0, V] on V's grid: representable. Two multiples of q >= 2^(e-51),
// e = ilogb(largest_share), add up to less than 2^(e+2) = 2^53 * 2^(e-51):
// representable too.
inline double formation_quantum(double largest_share, double liquid_i, double liquid_j) {
  return std::max({2.0 * ulp_of(largest_share), ulp_of(liquid_i), ulp_of(liquid_j)});
}

// x >= 0 rounded down to a multiple of the power of two q: floor(x / q) q,
// done by clearing the mantissa bits of x below q (no division, no library
// floor). x below q gives 0.
inline double round_down_to_quantum(double x, double q) {
  if (!(x >= q)) return 0.0;
  const auto exponent = [](double v) {  // of a normal or subnormal v > 0, as 2^e of its leading bit
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    if (biased > 0) return biased - 1075 + 52;
    return static_cast<int>(std::bit_width(bits & ((std::uint64_t{1} << 52) - 1))) - 1 - 1074;
  };
  const int keep = exponent(x) - exponent(q);  // mantissa bits of x at or above q, below the leading one
  const int frac = std::bit_cast<std::uint64_t>(x) >> 52 & 0x7ff ? 52 : exponent(x) + 1074;  // bits below the leading one
  if (keep >= frac) return x;  // q is at or below x's ulp: x is on the grid
  const std::uint64_t drop = static_cast<std::uint64_t>(frac - keep);
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & ~((std::uint64_t{1} << drop) - 1));
}

// A volume a partner can lend: finite and positive, else 0.
inline constexpr double free_liquid(double volume) {
  return volume > 0.0 && volume <= std::numeric_limits<double>::max() ? volume : 0.0;
}

// The share of its free liquid a partner lends a new bridge: 1 / (1 + n).
inline constexpr double lending_share(int existing_bridges) {
  return 1.0 / (1.0 + static_cast<double>(existing_bridges > 0 ? existing_bridges : 0));
}

// Knuth's TwoSum: the exact error a + b - fl(a + b) (representable). Needs
// IEEE arithmetic without -ffast-math or reassociation, as the project builds.
inline double two_sum_error(double a, double b) {
  const double s = a + b;
  const double b_virtual = s - a;
  return (a - (s - b_virtual)) + (b - b_virtual);
}

// What a formation moves. lent_by_i + lent_by_j == bridge_volume exactly.
struct BridgeFormation {
  double lent_by_i = 0.0;      // subtract from partner i's free liquid
  double lent_by_j = 0.0;      // subtract from partner j's (particle or wall cell)
  double bridge_volume = 0.0;  // the new bridge's volume V_b
};

// liquid_i, liquid_j: the partners' free liquid now (m^3); bridges_i,
// bridges_j: the number of bridges each holds before this one.
inline BridgeFormation form_bridge(double liquid_i, int bridges_i, double liquid_j, int bridges_j) {
  const double free_i = free_liquid(liquid_i), free_j = free_liquid(liquid_j);
  const double share_i = free_i * lending_share(bridges_i);
  const double share_j = free_j * lending_share(bridges_j);
  BridgeFormation f;
  f.lent_by_i = share_i;
  f.lent_by_j = share_j;
  f.bridge_volume = share_i + share_j;
  // Most shares move as they are: free - share is exact (share <= free, so
  // free - fl(free - share) is computed exactly and equals share iff the
  // subtraction was exact), and so is their sum (TwoSum error zero).
  if (free_i - (free_i - share_i) == share_i && free_j - (free_j - share_j) == share_j &&
      two_sum_error(share_i, share_j) == 0.0) {
    return f;
  }
  // Otherwise round down on the grid: 0 <= lent <= share <= free, free - lent
  // and lent_i + lent_j exact. The shortfall (< q, at most about 2^-51 of the
  // larger share) stays with the partner: a partner's first bridge may leave
  // the last bit or two of its liquid behind.
  const double q = formation_quantum(std::max(share_i, share_j), free_i, free_j);
  f.lent_by_i = round_down_to_quantum(share_i, q);
  f.lent_by_j = round_down_to_quantum(share_j, q);
  f.bridge_volume = f.lent_by_i + f.lent_by_j;  // exact: multiples of q below 2^53 q
  return f;
}

// Applies a formation computed from these same liquid_i, liquid_j.
inline void apply_formation(const BridgeFormation& f, double& liquid_i, double& liquid_j,
                            double& bridge_volume) {
  liquid_i -= f.lent_by_i;
  liquid_j -= f.lent_by_j;
  bridge_volume = f.bridge_volume;
}

// What a rupture moves. returned_to_i + returned_to_j == the bridge volume exactly.
struct BridgeRupture {
  double returned_to_i = 0.0;  // add to partner i's free liquid
  double returned_to_j = 0.0;  // add to partner j's (the wall cell for a wall bridge)
};

// bridge_volume: V_b of the breaking bridge. Half to each partner: V_b / 2
// is exact (a power-of-two scaling; for a subnormal V_b the rest goes to j).
inline BridgeRupture rupture_bridge(double bridge_volume) {
  const double v = free_liquid(bridge_volume);
  BridgeRupture r;
  r.returned_to_i = 0.5 * v;
  r.returned_to_j = v - r.returned_to_i;  // exact (Sterbenz): the halves sum to V_b
  return r;
}

// The exact rounding errors of the two additions of a rupture:
// (old + returned) - new for each partner.
struct RuptureResidue {
  double at_i = 0.0;
  double at_j = 0.0;
};

// sum += b, returning the exact rounding error (old sum + b) - new sum.
inline double add_with_residue(double& sum, double b) {
  const double error = two_sum_error(sum, b);
  sum += b;
  return error;
}

// Applies a rupture; the bridge is emptied. Returns the rounding residues,
// so that old_i + old_j + V_b == new_i + new_j + at_i + at_j exactly.
inline RuptureResidue apply_rupture(const BridgeRupture& r, double& bridge_volume, double& liquid_i,
                                    double& liquid_j) {
  RuptureResidue e;
  e.at_i = add_with_residue(liquid_i, r.returned_to_i);
  e.at_j = add_with_residue(liquid_j, r.returned_to_j);
  bridge_volume = 0.0;
  return e;
}

}  // namespace granula::liquid
