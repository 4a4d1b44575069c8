// SPDX-License-Identifier: MIT
#pragma once
// `granula check`: the whole set-up a run goes through (the scene, its walls
// and particles, every plugin created, declared and set up, the set-up checks
// of setup_checks.hpp, the first force evaluation), without the time loop and
// without writing into the output folder. Plugins get a temporary output
// folder, removed afterwards, so one that touches its folder in setup() writes
// nowhere that matters.
#include "config/config.hpp"

namespace granula::kernel {

class PluginRegistry;

// Throws what the run's set-up would throw (SceneError, PluginError, ...).
void set_up_without_running(const LoadedConfig& config, PluginRegistry& registry);

}  // namespace granula::kernel
