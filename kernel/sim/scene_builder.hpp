// SPDX-License-Identifier: MIT
#pragma once
// Builds a ready-to-step Simulation from a resolved config: settings, materials,
// species, walls, the pipeline's plugins (declared), then the initial particles
// (whose files may seed plugin fields), then initialize(). Every problem is a
// SceneError raised before anything is written.
#include <memory>

#include "config/config.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

class PluginRegistry;

struct SceneOptions {
  int threads = 0;  // resolved thread count (> 0)
  bool progress = true;
  std::string output_dir;
};

std::unique_ptr<Simulation> build_scene(const LoadedConfig& config, PluginRegistry& registry, const SceneOptions& options);

}  // namespace granula::kernel
