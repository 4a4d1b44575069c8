// SPDX-License-Identifier: MIT
#pragma once
// A pipeline entry as the loop sees it: the plugin object, its logger, and the
// wall time and force it accounts for (reported in summary.json, so a user sees
// which models a scene needs).
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "granula/log.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::kernel {

// One spdlog logger per plugin instance, handed to the plugin as a C sink.
class PluginLog {
 public:
  explicit PluginLog(const std::string& name);
  const LogSink* sink() const { return &sink_; }
  spdlog::logger& logger() { return *logger_; }

 private:
  static void write(void* context, int level, const char* message, std::size_t length);
  std::shared_ptr<spdlog::logger> logger_;
  LogSink sink_{};
};

// A file (name, pattern or folder) a plugin declared it writes into the
// output folder (Declarations::output_file), and the params key that chose it.
struct OutputClaim {
  std::string name;
  std::string param;
};

struct PluginSlot {
  std::unique_ptr<PluginInstance> instance;
  std::unique_ptr<PluginLog> log;
  std::vector<OutputClaim> output_files;  // declared in declare()
  bool changes_mass = false;              // declared Declarations::changes_particle_mass()
  double seconds = 0.0;      // wall time inside the plugin's stage calls
  double force_sum = 0.0;    // sum of |force| it added on sample steps
  std::uint64_t calls = 0;

  Plugin& plugin() const { return instance->plugin(); }
  const std::string& name() const { return instance->name(); }
  bool has(std::uint32_t role) const { return (instance->roles() & role) != 0; }
};

// Times one stage call and re-throws a plugin's exception with its name,
// while its library is still loaded.
template <class F>
void call_plugin(PluginSlot& slot, const char* stage, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    f(slot.plugin());
  } catch (const std::exception& e) {
    throw PluginError("plugin " + slot.name() + " (" + stage + "): " + e.what());
  }
  slot.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++slot.calls;
}

}  // namespace granula::kernel
