// SPDX-License-Identifier: MIT
#pragma once
// A normal "law" with fixed outputs, so that tests of the shared tangential and
// rolling code control every input of evaluate_contact.
#include "contact_common/contact_evaluate.hpp"

namespace granula::contact::testing {

struct ConstantLaw {
  struct Coefficients {
    double force = 1.0;     // N, also the elastic part
    double k_normal = 1e5;  // N/m
    double k_t = 1e5;       // N/m
    double eta_t = 0.0;     // kg/s
    double mu = 0.5;
    double mu_r = 0.0;
  };
  static NormalResult normal(const Coefficients& c, double, double, double, double) {
    return {c.force, c.force, c.k_normal, c.k_t, c.eta_t};
  }
};

}  // namespace granula::contact::testing
