// SPDX-License-Identifier: MIT
// A library that claims plugin ABI 0 (it exports granula_plugin_abi0 in section
// "granula"). If anything ever loads it, its static initializer writes a marker
// file and aborts the process: a test that survives and finds no marker proves
// the registry refused it from its symbol table alone, before loading.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <boost/dll/alias.hpp>

#include "granula/abi.hpp"

namespace {

struct LoadTrap {
  LoadTrap() {
    if (std::FILE* f = std::fopen(GRANULA_TEST_LOAD_MARKER, "w")) {
      std::fputs("fake_abi0 was loaded\n", f);
      std::fclose(f);
    }
    std::abort();
  }
};
const LoadTrap trap;

const granula::Descriptor old_descriptor = {0, "test.old_abi", "0.0.0", 0, "built for ABI 0", "{}", nullptr, nullptr};

}  // namespace

BOOST_DLL_ALIAS_SECTIONED(old_descriptor, granula_plugin_abi0, granula)
