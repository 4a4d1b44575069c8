// SPDX-License-Identifier: MIT
#pragma once
// Finds plugin libraries on the plugin path and loads them on demand.
//
// Search order: --plugin-path directories, then GRANULA_PLUGIN_PATH (':'-separated),
// then <dir of the executable>/../lib/granula/plugins. A library file is named
// after its plugin id with '.' replaced by '_' (contact.hertz_mindlin ->
// contact_hertz_mindlin.so), so ids are known without loading anything and a
// plugin not in the pipeline is never loaded. Before loading, a library's
// exported symbols are listed (boost::dll::library_info) and a library built
// for another ABI is refused; after loading, the descriptor's ABI number and id
// are checked again.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granula/abi.hpp"
#include "granula/log.hpp"
#include "granula/plugin.hpp"

namespace boost::dll { class shared_library; }

namespace granula::kernel {

class SchemaResolver;

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A library found on the path (not necessarily loaded).
struct PluginFile {
  // The plugin id. The file name (id with '.' -> '_') cannot say which '_' was
  // a '.', so until the library is loaded this is a guess that is right for
  // every "<role>.<name>" id (the stem's first '_' read as '.'); after loading
  // it is the descriptor's id. Look plugins up with has()/load(), which compare
  // file names, not with this field.
  std::string id;
  std::filesystem::path path;
  std::string stem;              // the file name without ".so"
  int abi_version = -1;          // N of its granula_plugin_abi<N> symbol
};

// A .so on the path that is not a granula plugin (no granula_plugin_abi<N> in
// section "granula", or not a readable library); skipped, kept for messages.
struct IgnoredFile {
  std::filesystem::path path;
  std::string reason;
};

// "contact.hertz_mindlin" -> "contact_hertz_mindlin" (the library's file stem).
std::string plugin_file_stem(const std::string& id);
// Role bits as names: {"pair_force", "wall_force"}.
std::vector<std::string> role_names(std::uint32_t roles);

// A loaded library. Owned through shared_ptr so that every plugin object keeps
// its library loaded for as long as the object lives.
class LoadedPlugin {
 public:
  LoadedPlugin(std::filesystem::path path, std::shared_ptr<boost::dll::shared_library> library,
               const Descriptor* descriptor);
  ~LoadedPlugin();
  const Descriptor& descriptor() const { return *descriptor_; }
  const std::filesystem::path& path() const { return path_; }
  const nlohmann::json& schema() const { return schema_; }
  // The schema compiled once, for validating params and filling their defaults.
  const SchemaResolver& schema_resolver() const { return *resolver_; }
  std::string id() const { return descriptor_->id; }

 private:
  std::filesystem::path path_;
  std::shared_ptr<boost::dll::shared_library> library_;
  const Descriptor* descriptor_;
  nlohmann::json schema_;
  std::unique_ptr<const SchemaResolver> resolver_;
};

// One plugin object; destroys it through its own library's destroy function
// before the library may be unloaded.
class PluginInstance {
 public:
  PluginInstance(std::shared_ptr<const LoadedPlugin> library, Plugin* plugin, std::string name);
  ~PluginInstance();
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;
  Plugin& plugin() const { return *plugin_; }
  const std::string& name() const { return name_; }
  const LoadedPlugin& library() const { return *library_; }
  std::uint32_t roles() const { return library_->descriptor().roles; }

 private:
  std::shared_ptr<const LoadedPlugin> library_;
  Plugin* plugin_;
  std::string name_;
};

class PluginRegistry {
 public:
  // Scans the directories (in order). Throws PluginError for a duplicate id
  // (naming both files). Missing directories are skipped.
  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);

  // The default search path for this executable and environment.
  static std::vector<std::filesystem::path> default_search_path(const std::vector<std::filesystem::path>& extra);

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }
  // Plugin libraries on the path, in search order (wrong-ABI ones included:
  // loading those fails with the rebuild message).
  const std::vector<PluginFile>& files() const { return files_; }
  const std::vector<IgnoredFile>& ignored_files() const { return ignored_; }
  bool has(const std::string& id) const;
  // Up to three known ids close to `id` (edit distance), best first.
  std::vector<std::string> suggestions(const std::string& id) const;

  // Loads (once) and checks the library for `id`. Throws PluginError with a
  // message naming the file and saying how to fix it.
  std::shared_ptr<const LoadedPlugin> load(const std::string& id);

  // Creates a plugin object; params_json must already be validated.
  std::unique_ptr<PluginInstance> instantiate(const std::string& id, const std::string& instance_name,
                                              const std::string& params_json, const LogSink* log);

 private:
  // Index in files_ of the library for `id`, or files_.size().
  std::size_t index_of(const std::string& id) const;

  std::vector<std::filesystem::path> search_path_;
  std::vector<PluginFile> files_;
  std::vector<IgnoredFile> ignored_;
  std::vector<std::shared_ptr<const LoadedPlugin>> loaded_;
};

}  // namespace granula::kernel
