// SPDX-License-Identifier: MIT
// SprayRate: the liquid a spray has delivered by a time, exact over any number
// of steps (spray_rate.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "spray_common/spray_rate.hpp"

using granula::spray::SprayRate;

namespace {

// Droplets emitted over `steps` steps of dt, counted step by step as a plugin
// does (the count by the step's time minus the count by the previous one),
// with t_k = k dt computed as the kernel does.
std::uint64_t emitted_step_by_step(const SprayRate& s, double dt, std::uint64_t steps, std::uint64_t* max_step) {
  std::uint64_t total = 0, before = 0;
  *max_step = 0;
  for (std::uint64_t k = 1; k <= steps; ++k) {
    const std::uint64_t now = s.droplets_by(static_cast<double>(k) * dt);
    *max_step = std::max(*max_step, now - before);
    total += now - before;
    before = now;
  }
  return total;
}

}  // namespace

TEST(SprayRate, AFractionalPerStepRateLosesNothingOverAMillionSteps) {
  // The paper's 400,000 droplets/s at dt = 2e-6 s are 0.8 droplets per step:
  // after 10^6 steps (2 s) exactly 800,000 droplets, never two in one step.
  const SprayRate paper = SprayRate::droplets(4e5, 2e-4, 0.0, 1e9);
  std::uint64_t max_step = 0;
  EXPECT_EQ(emitted_step_by_step(paper, 2e-6, 1000000, &max_step), 800000u);
  EXPECT_EQ(max_step, 1u);
  // An awkward rate: 333,333 /s at 1.7e-6 s is 0.5666661 per step; over 10^6
  // steps floor(566,666.1) = 566,666.
  const SprayRate odd = SprayRate::droplets(333333.0, 2e-4, 0.0, 1e9);
  EXPECT_EQ(emitted_step_by_step(odd, 1.7e-6, 1000000, &max_step), 566666u);
}

TEST(SprayRate, CountsWholeDropletsBetweenStartAndStop) {
  const SprayRate s = SprayRate::droplets(1000.0, 2e-4, 0.5, 1.5);
  EXPECT_EQ(s.droplets_by(0.4), 0u);
  EXPECT_EQ(s.droplets_by(0.5), 0u);
  EXPECT_EQ(s.droplets_by(0.5015), 1u);   // 1.5 droplets due: one whole one
  EXPECT_EQ(s.droplets_by(1.0), 500u);
  EXPECT_EQ(s.droplets_by(7.0), 1000u);   // stopped at 1.5 s
  // Droplet j leaves when the count first includes it.
  EXPECT_DOUBLE_EQ(s.emission_time(0), 0.501);
  EXPECT_EQ(s.droplets_by(s.emission_time(41)), 42u);
  // V = pi d^3 / 6 per droplet; the mean rate is n_dot V.
  const double v = std::numbers::pi / 6.0 * 8e-12;
  EXPECT_DOUBLE_EQ(s.droplet_volume(), v);
  EXPECT_DOUBLE_EQ(s.volume_by(1.0), 500.0 * v);
  EXPECT_DOUBLE_EQ(s.volume_rate(), 1000.0 * v);
}

TEST(SprayRate, TheTablesWaterRatesAreTheirVolumeFlows) {
  // Table 4: 400,000 droplets/s of 0.2 mm are 100 mL/min, of 0.252 mm 200 mL/min
  // (the paper rounds: 100.5 and 201.1 mL/min; 1 % covers it).
  const double ml_per_min = 1e-6 / 60.0;
  EXPECT_NEAR(SprayRate::droplets(4e5, 0.2e-3, 0, 1).volume_rate() / ml_per_min, 100.0, 1.0);
  EXPECT_NEAR(SprayRate::droplets(4e5, 0.252e-3, 0, 1).volume_rate() / ml_per_min, 200.0, 2.0);
}

TEST(SprayRate, AVolumeRateIsLinearInTime) {
  const SprayRate s = SprayRate::volume(3e-6, 0.25, 2.0);
  EXPECT_EQ(s.volume_by(0.1), 0.0);
  EXPECT_DOUBLE_EQ(s.volume_by(1.25), 3e-6);
  EXPECT_DOUBLE_EQ(s.volume_by(9.0), 3e-6 * 1.75);
  EXPECT_FALSE(s.in_droplets());
}

TEST(SprayRate, ParamsNeedExactlyOneForm) {
  using nlohmann::json;
  EXPECT_THROW(granula::spray::spray_rate_from_params(json{{"start", 0.0}}, false), std::invalid_argument);
  EXPECT_THROW(granula::spray::spray_rate_from_params(
                   json{{"start", 0.0}, {"volume_rate", 1e-6}, {"droplet_rate", 10.0}, {"droplet_diameter", 1e-4}}, false),
               std::invalid_argument);
  EXPECT_THROW(granula::spray::spray_rate_from_params(json{{"start", 0.0}, {"droplet_rate", 10.0}}, true),
               std::invalid_argument);
  EXPECT_THROW(granula::spray::spray_rate_from_params(json{{"start", 1.0}, {"stop", 1.0}, {"volume_rate", 1e-6}}, false),
               std::invalid_argument);
  const SprayRate s = granula::spray::spray_rate_from_params(json{{"start", 0.0}, {"volume_rate", 1e-6}}, false);
  EXPECT_DOUBLE_EQ(s.volume_rate(), 1e-6);
}
