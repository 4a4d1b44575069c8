// SPDX-License-Identifier: MIT
// A plugin whose only job is to carry test_contact_schema.json, so that the
// config tests validate plugin params without depending on the real plugins.
#include "granula/granula.hpp"

namespace {
class TestContact : public granula::Plugin {
 public:
  explicit TestContact(const granula::CreateArgs&) {}
};
}  // namespace

GRANULA_PLUGIN(TestContact, "test.contact", "0.0.1", granula::kRolePairForce | granula::kRoleWallForce,
               "Test stand-in for a contact law (config tests)")
