// SPDX-License-Identifier: MIT
// process.homogeneous_wetting through the real loop: the nozzle's rate, and
// every particle the same share.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <gtest/gtest.h>

#include "spray_common/testing/spray_scene.hpp"

namespace {
using nlohmann::json;
namespace st = granula::spray::testing;
constexpr double kDt = 2e-6;
json wetting(json params) { return {{"plugin", "process.homogeneous_wetting"}, {"params", params}}; }
}  // namespace

TEST(HomogeneousWetting, DeliversTheNozzlesRateToRoundOff) {
  // As for the spray zone: the same droplet_rate and droplet_diameter give the
  // nozzle's injected volume to 1e-12 relative, balance closed at every 100th step.
  const auto dir = granula::test::scratch_dir("rate");
  json with_nozzle = st::resting_bed(dir, 4, 0.05, 0.06, kDt, 2500);
  with_nozzle["pipeline"].push_back(st::reference_nozzle(4e5, 2.52e-4));
  json with_wetting = st::resting_bed(dir, 4, 0.05, 0.06, kDt, 2500);
  with_wetting["pipeline"].push_back(wetting({{"droplet_rate", 4e5}, {"droplet_diameter", 2.52e-4}}));
  const double nozzle = st::injected_after(with_nozzle, dir, 2500);
  const double wet = st::injected_after(with_wetting, dir, 2500);
  ASSERT_GT(nozzle, 0.0);
  EXPECT_NEAR(wet, nozzle, 1e-12 * nozzle);
}

TEST(HomogeneousWetting, EveryParticleGetsTheSameShare) {
  // 16 pellets, 1e-6 m^3/s from t = 0.2 ms: each receives Q (t - start) / 16
  // (to 1e-12: equal shares but the last, which takes the rounding rest).
  const auto dir = granula::test::scratch_dir("share");
  json doc = st::resting_bed(dir, 4, 0.05, 0.06, kDt, 400);
  doc["pipeline"].push_back(wetting({{"volume_rate", 1e-6}, {"start", 2e-4}}));
  auto sim = granula::test::build(doc, dir);
  while (sim->step_index() < 400) sim->step();
  const double each = 1e-6 * (sim->time() - 2e-4) / 16.0;
  for (std::size_t i = 0; i < sim->store().size(); ++i) EXPECT_NEAR(st::received(*sim, i), each, 1e-12 * each) << i;
}
