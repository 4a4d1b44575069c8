// SPDX-License-Identifier: MIT
#include "sim/setup_only.hpp"

#include <omp.h>
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "plugin_host/plugin_registry.hpp"
#include "sim/scene_builder.hpp"

namespace granula::kernel {

namespace {

// A fresh folder under the system's temporary folder, removed on the way out.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "granula-check-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a temporary folder " + pattern + ": " + std::strerror(errno));
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

void set_up_without_running(const LoadedConfig& config, PluginRegistry& registry) {
  // The thread count a run would use: set-up sizes its loops by it.
  const int configured = config.doc.at("run").at("threads").get<int>();
  const int threads = configured > 0 ? configured : omp_get_num_procs();
  omp_set_num_threads(threads);
  const TemporaryFolder out;
  SceneOptions scene;
  scene.threads = threads;
  scene.progress = false;
  scene.output_dir = out.path().string();
  build_scene(config, registry, scene);
}

}  // namespace granula::kernel
