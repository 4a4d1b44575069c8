// SPDX-License-Identifier: MIT
// A loaded plugin library and the plugin objects created from it.
#include <fmt/format.h>

#include <boost/dll/shared_library.hpp>

#include "config/schema_resolver.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::kernel {

std::string plugin_file_stem(const std::string& id) {
  std::string stem = id;
  for (char& c : stem) {
    if (c == '.') c = '_';
  }
  return stem;
}

std::vector<std::string> role_names(std::uint32_t roles) {
  static const std::pair<std::uint32_t, const char*> kNames[] = {
      {kRolePairForce, "pair_force"}, {kRoleWallForce, "wall_force"}, {kRoleBodyForce, "body_force"},
      {kRoleGasField, "gas_field"},   {kRoleSource, "source"},        {kRoleProcess, "process"},
      {kRoleWriter, "writer"},
  };
  std::vector<std::string> names;
  std::uint32_t known = 0;
  for (const auto& [bit, name] : kNames) {
    known |= bit;
    if (roles & bit) names.emplace_back(name);
  }
  if (roles & ~known) names.push_back("unknown(0x" + fmt::format("{:x}", roles & ~known) + ")");
  return names;
}

LoadedPlugin::LoadedPlugin(std::filesystem::path path, std::shared_ptr<boost::dll::shared_library> library,
                           const Descriptor* descriptor)
    : path_(std::move(path)), library_(std::move(library)), descriptor_(descriptor) {
  const std::string who = "plugin " + std::string(descriptor_->id) + " (" + path_.string() + ")";
  if (!descriptor_->schema_json) throw PluginError(who + " has no schema");
  try {
    schema_ = nlohmann::json::parse(descriptor_->schema_json);
  } catch (const nlohmann::json::parse_error& e) {
    throw PluginError(who + ": its schema is not valid JSON: " + e.what());
  }
  // Compiled here, so that a broken schema is the plugin's error, not a
  // confusing problem in the user's config.
  try {
    resolver_ = std::make_unique<const SchemaResolver>(schema_);
  } catch (const std::exception& e) {
    throw PluginError(who + ": its schema is unusable: " + e.what());
  }
}

LoadedPlugin::~LoadedPlugin() = default;

PluginInstance::PluginInstance(std::shared_ptr<const LoadedPlugin> library, Plugin* plugin, std::string name)
    : library_(std::move(library)), plugin_(plugin), name_(std::move(name)) {}

PluginInstance::~PluginInstance() {
  // The object was made by the library's new; its own destroy deletes it,
  // while library_ still keeps the code loaded.
  if (plugin_) library_->descriptor().destroy(plugin_);
}

}  // namespace granula::kernel
