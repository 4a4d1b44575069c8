// SPDX-License-Identifier: MIT
#pragma once
// The built plugin for the viscous tests; the fake kernel pieces (declarations,
// history, observable sink, owning pointer) are contact_common/testing's.
#include <string>

#include "contact_common/testing/fake_host.hpp"

namespace granula::viscous::testing {

inline const std::string& library_path() {
  static const std::string path = std::string(GRANULA_TEST_PLUGIN_DIR) + "/liquid_viscous_lubrication.so";
  return path;
}

}  // namespace granula::viscous::testing
