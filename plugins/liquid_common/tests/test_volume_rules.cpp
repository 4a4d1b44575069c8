// SPDX-License-Identifier: MIT
// The conserving lending rule that replaces Eqs. 22 and 23: shares at
// formation, halves at rupture, and exact conservation of the total over a
// long random sequence of formations and ruptures with particles and wall
// cells holding several bridges at once.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "liquid_common/volume_rules.hpp"

namespace gl = granula::liquid;

// Relative size of the grid step of one transaction: q = 2^(e-51) <= 2^-51
// times the largest volume involved (volume_rules.hpp).
constexpr double kGrid = 0x1p-51;

// Exact sum of doubles, kept as a list of non-overlapping partials (Shewchuk
// 1997, Discrete Comput. Geom. 18, 305; the algorithm behind Python's
// math.fsum). The represented value is the exact real sum of everything
// added, so two states have exactly the same total iff adding one and the
// negation of the other leaves only zero partials.
// True when a + b is representable (the sum did not round).
static bool two_sum_is_exact(double a, double b) { return gl::two_sum_error(a, b) == 0.0; }

class ExactSum {
 public:
  void add(double x) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < partials_.size(); ++k) {
      double y = partials_[k];
      if (std::fabs(x) < std::fabs(y)) std::swap(x, y);
      const double hi = x + y;
      const double lo = y - (hi - x);
      if (lo != 0.0) partials_[kept++] = lo;
      x = hi;
    }
    partials_.resize(kept);
    partials_.push_back(x);
  }
  // Adds sign * (this sum) to another one, exactly.
  void add_to(ExactSum& other, double sign) const {
    for (const double p : partials_) other.add(sign * p);
  }
  // The value, rounded (for reporting; is_zero is the exact test).
  double value() const {
    double v = 0.0;
    for (const double p : partials_) v += p;
    return v;
  }
  bool is_zero() const {
    return std::all_of(partials_.begin(), partials_.end(), [](double p) { return p == 0.0; });
  }

 private:
  std::vector<double> partials_;
};

TEST(VolumeRules, TheExactSumDetectsOneUlp) {
  // The checker itself: 1 + 2^-60 - 1 - 2^-60 is zero, 1 + 2^-60 - 1 is not
  // (a plain double sum says both are 0).
  ExactSum a;
  for (const double v : {1.0, 0x1p-60, -1.0, -0x1p-60}) a.add(v);
  EXPECT_TRUE(a.is_zero());
  ExactSum b;
  for (const double v : {1.0, 0x1p-60, -1.0}) b.add(v);
  EXPECT_FALSE(b.is_zero());
}

TEST(VolumeRules, SharesAtFormation) {
  // No bridge yet: all the free liquid (the paper's Eq. 22 for one bridge).
  // 3 * 2^-40 + 2^-40 is representable: everything moves.
  const double a = 3.0 * 0x1p-40, b = 0x1p-40;
  const auto exact = gl::form_bridge(a, 0, b, 0);
  EXPECT_EQ(exact.lent_by_i, a);
  EXPECT_EQ(exact.lent_by_j, b);
  EXPECT_EQ(exact.bridge_volume, 4.0 * 0x1p-40);
  // In general the sum needs rounding; then at most the grid step q
  // (<= 2 ulp of the larger share, 2^-51 of it) stays behind, and the
  // identities hold exactly.
  const double vi = 3.1e-12, vj = 7.7e-13;
  const auto first = gl::form_bridge(vi, 0, vj, 0);
  EXPECT_NEAR(first.lent_by_i, vi, 2.0 * kGrid * vi);
  EXPECT_NEAR(first.lent_by_j, vj, 2.0 * kGrid * vi);
  EXPECT_EQ(first.bridge_volume, first.lent_by_i + first.lent_by_j);
  EXPECT_EQ(two_sum_is_exact(first.lent_by_i, first.lent_by_j), true);
  // n bridges already: 1/(1 + n) of the free liquid, to within the grid step.
  for (const int n : {1, 2, 3, 7}) {
    const auto f = gl::form_bridge(vi, n, vj, 0);
    EXPECT_NEAR(f.lent_by_i, vi / (1 + n), 2.0 * kGrid * vi) << n;
    EXPECT_LE(f.lent_by_i, vi / (1 + n));
    EXPECT_NEAR(f.lent_by_j, vj, 2.0 * kGrid * vi);
    EXPECT_EQ(vi - (vi - f.lent_by_i), f.lent_by_i);  // vi - lent was exact
    EXPECT_EQ(vj - (vj - f.lent_by_j), f.lent_by_j);
    EXPECT_TRUE(two_sum_is_exact(f.lent_by_i, f.lent_by_j));
  }
  // A dry partner lends nothing; negative counts count as none.
  const auto dry = gl::form_bridge(0.0, 2, vj, -3);
  EXPECT_EQ(dry.lent_by_i, 0.0);
  EXPECT_EQ(dry.bridge_volume, vj);
  EXPECT_DOUBLE_EQ(gl::lending_share(3), 0.25);
}

TEST(VolumeRules, HalvesAtRuptureWithTheResidueReported) {
  // Half to each partner (to the wall cell for a wall bridge), exactly; the
  // additions to the partners round, and the residues are their exact errors.
  const double vb = 5.3e-12, vi = 1.1e-15, vwall = 4.0e-9;
  const auto r = gl::rupture_bridge(vb);
  EXPECT_EQ(r.returned_to_i, 0.5 * vb);
  EXPECT_EQ(r.returned_to_i + r.returned_to_j, vb);
  EXPECT_EQ(r.returned_to_j, 0.5 * vb);
  double bridge = vb, li = vi, lw = vwall;
  const auto e = gl::apply_rupture(r, bridge, li, lw);
  EXPECT_EQ(bridge, 0.0);
  // old + returned == new + residue, exactly, for each partner.
  ExactSum check;
  for (const double v : {vi, r.returned_to_i, -li, -e.at_i, vwall, r.returned_to_j, -lw, -e.at_j}) {
    check.add(v);
  }
  EXPECT_TRUE(check.is_zero());
  EXPECT_LE(std::fabs(e.at_i), 0x1p-53 * li);
  EXPECT_LE(std::fabs(e.at_j), 0x1p-53 * lw);
}

// A small system: particles and wall cells (partners), and bridges between
// a particle and a partner. Liquid volumes span 6 decades, so that
// transactions mix very different exponents (the case where a plain
// "a -= t; b += t" rounds).
struct Ledger {
  std::vector<double> liquid;          // free liquid per partner (particles first)
  std::vector<int> bridges;            // bridges per partner
  std::map<std::pair<int, int>, double> bridge_volume;
  ExactSum residues;                   // exact sum of the residues reported by ruptures
  double residue_bound = 0.0;          // sum of 2^-53 (new_i + new_j) over ruptures

  void add_to(ExactSum& s, double sign, bool with_residues) const {
    for (const double v : liquid) s.add(sign * v);
    for (const auto& [key, v] : bridge_volume) s.add(sign * v);
    if (with_residues) {
      residues.add_to(s, sign);
    }
  }
};

struct ConservingRule {
  static void form(Ledger& l, int i, int j) {
    const auto f = gl::form_bridge(l.liquid[i], l.bridges[i], l.liquid[j], l.bridges[j]);
    // What the bridge receives is exactly what the partners gave.
    EXPECT_EQ(f.lent_by_i + f.lent_by_j, f.bridge_volume);
    EXPECT_LE(f.lent_by_i, l.liquid[i]);
    EXPECT_LE(f.lent_by_j, l.liquid[j]);
    const double before_i = l.liquid[i], before_j = l.liquid[j];
    double v = 0.0;
    gl::apply_formation(f, l.liquid[i], l.liquid[j], v);
    EXPECT_EQ(l.liquid[i] + f.lent_by_i, before_i);
    EXPECT_EQ(l.liquid[j] + f.lent_by_j, before_j);
    l.bridge_volume[{i, j}] = v;
  }
  static void rupture(Ledger& l, int i, int j) {
    double& v = l.bridge_volume.at({i, j});
    const auto r = gl::rupture_bridge(v);
    EXPECT_EQ(r.returned_to_i + r.returned_to_j, v);
    const auto e = gl::apply_rupture(r, v, l.liquid[i], l.liquid[j]);
    l.residues.add(e.at_i);
    l.residues.add(e.at_j);
    l.residue_bound += 0x1p-53 * (l.liquid[i] + l.liquid[j]);
    l.bridge_volume.erase({i, j});
  }
};

// The paper's Eqs. 22/23 made single-counting but without the exactness
// care: the straightforward shares and halves. Used to show that the exact
// check below is sensitive (it must catch this rule drifting).
struct PlainRule {
  static void form(Ledger& l, int i, int j) {
    const double ti = l.liquid[i] / (1 + l.bridges[i]), tj = l.liquid[j] / (1 + l.bridges[j]);
    l.liquid[i] -= ti;
    l.liquid[j] -= tj;
    l.bridge_volume[{i, j}] = ti + tj;
  }
  static void rupture(Ledger& l, int i, int j) {
    const double v = l.bridge_volume.at({i, j});
    l.liquid[i] += 0.5 * v;
    l.liquid[j] += 0.5 * v;
    l.bridge_volume.erase({i, j});
  }
};

struct RunStats {
  int events = 0, drifting_events = 0, max_bridges = 0, formations = 0, ruptures = 0;
  int formations_changing_total = 0;  // formations that moved the total at all
  double max_relative_drift = 0.0;    // without residues, relative to the total
  bool drift_within_bound = true;     // |drift| <= sum of 2^-53 (new_i + new_j)
};

// 20000 random formations (60 %) and ruptures (40 %) among 12 particles and
// 3 wall cells (partners 12..14); after each one the exact total is compared
// with the initial one.
template <class Rule>
static RunStats run_random_sequence(std::uint64_t seed) {
  constexpr int kParticles = 12, kWalls = 3, kPartners = kParticles + kWalls;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> log_volume(std::log(1e-15), std::log(1e-9));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick_particle(0, kParticles - 1), pick_partner(0, kPartners - 1);

  Ledger l;
  l.liquid.resize(kPartners);
  l.bridges.assign(kPartners, 0);
  for (int k = 0; k < kPartners; ++k) l.liquid[k] = k % 5 == 4 ? 0.0 : std::exp(log_volume(rng));
  ExactSum initial_negated;
  l.add_to(initial_negated, -1.0, true);
  double total = 0.0;
  for (const double v : l.liquid) total += v;

  RunStats stats;
  for (int event = 0; event < 20000; ++event) {
    if (unit(rng) < 0.6 || l.bridge_volume.empty()) {
      const int i = pick_particle(rng), j = pick_partner(rng);
      if (i >= j || l.bridge_volume.count({i, j}) != 0) continue;  // pairs ordered, one bridge each
      if (l.liquid[i] == 0.0 && l.liquid[j] == 0.0) continue;      // bridge_forms() says no
      ExactSum before;
      l.add_to(before, -1.0, false);
      Rule::form(l, i, j);
      l.add_to(before, 1.0, false);
      if (!before.is_zero()) ++stats.formations_changing_total;
      ++l.bridges[i];
      ++l.bridges[j];
      ++stats.formations;
    } else {
      auto it = l.bridge_volume.begin();
      std::advance(it, std::uniform_int_distribution<std::size_t>(0, l.bridge_volume.size() - 1)(rng));
      const auto [i, j] = it->first;
      Rule::rupture(l, i, j);
      --l.bridges[i];
      --l.bridges[j];
      ++stats.ruptures;
    }
    ++stats.events;
    stats.max_bridges = std::max(stats.max_bridges, *std::max_element(l.bridges.begin(), l.bridges.end()));
    ExactSum difference = initial_negated;
    l.add_to(difference, 1.0, true);
    if (!difference.is_zero()) ++stats.drifting_events;
    // Without the residues: the drift the residues account for.
    ExactSum drift = initial_negated;
    l.add_to(drift, 1.0, false);
    const double d = drift.value();
    stats.max_relative_drift = std::max(stats.max_relative_drift, std::fabs(d) / total);
    if (std::fabs(d) > l.residue_bound) stats.drift_within_bound = false;
  }
  return stats;
}

TEST(VolumeRules, TotalLiquidIsConservedExactlyOverRandomFormationsAndRuptures) {
  // Exactly, not to a tolerance: after every event the real-number total of
  // particles, wall cells, bridges and reported rupture residues equals the
  // initial total (the exact sum has no rounding of its own). Formations alone
  // never change the total of particles, walls and bridges.
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const RunStats s = run_random_sequence<ConservingRule>(seed);
    EXPECT_EQ(s.drifting_events, 0) << "seed " << seed;
    EXPECT_EQ(s.formations_changing_total, 0) << "seed " << seed;
    EXPECT_GT(s.formations, 2000);
    EXPECT_GT(s.ruptures, 2000);
    EXPECT_GE(s.max_bridges, 4) << "particles must hold several bridges at once";
    // Ignoring the residues, the ledger drifts by at most half an ulp of each
    // receiving volume per rupture (TwoSum bound), summed over the run
    // (observed: below 1e-15 of the total after ~7000 ruptures).
    EXPECT_TRUE(s.drift_within_bound) << "seed " << seed;
    std::printf("seed %d: %d formations, %d ruptures, max %d bridges on one partner, "
                "max drift without residues %.2e of the total\n",
                static_cast<int>(seed), s.formations, s.ruptures, s.max_bridges, s.max_relative_drift);
  }
}

TEST(VolumeRules, ThePlainRuleDriftsAndTheCheckSeesIt) {
  // Same sequence with the straightforward arithmetic (no grid, no residues):
  // formations and ruptures change the exact total by a few ulps. This is
  // what the exact check above guards against; if this test fails, the check
  // has lost its teeth.
  const RunStats s = run_random_sequence<PlainRule>(1u);
  EXPECT_GT(s.drifting_events, 0);
  EXPECT_GT(s.formations_changing_total, 0);
}
