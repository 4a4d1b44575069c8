// SPDX-License-Identifier: MIT
// The plugin path: finding libraries, checking their ABI before loading them,
// loading on demand and creating plugin objects.
#include "plugin_host/plugin_registry.hpp"

// boost/dll/library_info.hpp (1.74) uses these without including them.
#include <string>
#include <vector>

#include <algorithm>
#include <cstdlib>
#include <set>

#include <boost/dll/library_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "config/suggest.hpp"

namespace granula::kernel {

namespace fs = std::filesystem;

namespace {

constexpr const char* kSection = GRANULA_PP_STR(GRANULA_DESCRIPTOR_SECTION);
const std::string kSymbolPrefix = GRANULA_DESCRIPTOR_SYMBOL_PREFIX;
const std::string kSymbol = GRANULA_PP_STR(GRANULA_DESCRIPTOR_SYMBOL);

// The N of granula_plugin_abi<N> among a library's symbols in section
// "granula", read without loading it; this ABI's number if present, else the
// highest, -1 if none. Throws what library_info throws for a non-library.
int exported_abi(const fs::path& file) {
  boost::dll::library_info info(file);
  int best = -1;
  for (const auto& symbol : info.symbols(kSection)) {
    if (symbol.rfind(kSymbolPrefix, 0) != 0) continue;
    const std::string digits = symbol.substr(kSymbolPrefix.size());
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const int n = std::stoi(digits);
    if (n == GRANULA_ABI_VERSION) return n;
    best = std::max(best, n);
  }
  return best;
}

// The stem read as an id: its first '_' is the '.' of "<role>.<name>".
std::string guess_id(const std::string& stem) {
  std::string id = stem;
  if (const auto u = id.find('_'); u != std::string::npos) id[u] = '.';
  return id;
}

std::string path_list(const std::vector<fs::path>& dirs) {
  std::string text;
  for (const auto& d : dirs) text += (text.empty() ? "" : ", ") + d.string();
  return text.empty() ? "empty" : text;
}

}  // namespace

std::vector<fs::path> PluginRegistry::default_search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> dirs = extra;
  if (const char* env = std::getenv("GRANULA_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const auto colon = std::min(list.find(':', start), list.size());
      if (colon > start) dirs.emplace_back(list.substr(start, colon - start));
      start = colon + 1;
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path() / ".." / "lib" / "granula" / "plugins").lexically_normal());
  return dirs;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {
  std::set<fs::path> scanned;  // a folder named twice is scanned once
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    const fs::path canonical = fs::weakly_canonical(dir, ec);
    if (!scanned.insert(ec ? dir : canonical).second) continue;
    std::vector<fs::path> libraries;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".so" && entry.is_regular_file(ec)) libraries.push_back(entry.path());
    }
    std::sort(libraries.begin(), libraries.end());
    for (const auto& file : libraries) {
      int abi = -1;
      try {
        abi = exported_abi(file);
      } catch (const std::exception& e) {
        ignored_.push_back({file, std::string("not a readable shared library: ") + e.what()});
        continue;
      }
      if (abi < 0) {
        ignored_.push_back({file, "it exports no " + kSymbolPrefix + "<N> symbol in section \"" + kSection +
                                      "\" (GRANULA_PLUGIN(...) missing?)"});
        continue;
      }
      const std::string stem = file.stem().string();
      const auto twin = std::find_if(files_.begin(), files_.end(), [&](const PluginFile& f) { return f.stem == stem; });
      if (twin != files_.end()) {
        if (fs::equivalent(twin->path, file, ec)) continue;  // the same file through a link
        throw PluginError("plugin \"" + twin->id + "\" is on the plugin path twice: " + twin->path.string() +
                          " and " + file.string() + "; remove one or drop its folder from the path");
      }
      files_.push_back({guess_id(stem), file, stem, abi});
    }
  }
}

std::size_t PluginRegistry::index_of(const std::string& id) const {
  const std::string stem = plugin_file_stem(id);
  const auto it = std::find_if(files_.begin(), files_.end(), [&](const PluginFile& f) { return f.stem == stem; });
  return static_cast<std::size_t>(it - files_.begin());
}

bool PluginRegistry::has(const std::string& id) const { return index_of(id) < files_.size(); }

std::vector<std::string> PluginRegistry::suggestions(const std::string& id) const {
  std::vector<std::string> ids;
  for (const auto& f : files_) ids.push_back(f.id);
  return suggest(id, ids);
}

std::shared_ptr<const LoadedPlugin> PluginRegistry::load(const std::string& id) {
  const std::size_t index = index_of(id);
  if (index == files_.size()) {
    const std::string name = plugin_file_stem(id) + ".so";
    for (const auto& ignored : ignored_) {
      if (ignored.path.filename() == name) {
        throw PluginError(ignored.path.string() + " is not a granula plugin: " + ignored.reason);
      }
    }
    std::string text = "no plugin \"" + id + "\" (file " + name + ") on the plugin path (" + path_list(search_path_) + ")";
    if (const auto hint = did_you_mean(suggestions(id)); !hint.empty()) text += "; " + hint;
    throw PluginError(text);
  }
  PluginFile* file = &files_[index];
  for (const auto& loaded : loaded_) {
    if (loaded->path() == file->path) return loaded;
  }
  if (file->abi_version != GRANULA_ABI_VERSION) {
    throw PluginError(file->path.string() + ": built for plugin ABI " + std::to_string(file->abi_version) +
                      ", this granula has ABI " + std::to_string(GRANULA_ABI_VERSION) +
                      ": rebuild it against this SDK (find_package(granula) and granula_add_plugin(...))");
  }
  std::shared_ptr<boost::dll::shared_library> library;
  try {
    library = std::make_shared<boost::dll::shared_library>(
        file->path, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError("cannot load " + file->path.string() + ": " + e.what());
  }
  if (!library->has(kSymbol)) {
    throw PluginError(file->path.string() + ": " + kSymbol + " is listed but cannot be found after loading");
  }
  const Descriptor& d = library->get_alias<const Descriptor>(kSymbol);
  const std::string where = file->path.string();
  if (d.abi_version != GRANULA_ABI_VERSION) {
    throw PluginError(where + ": its descriptor says plugin ABI " + std::to_string(d.abi_version) +
                      ", this granula has ABI " + std::to_string(GRANULA_ABI_VERSION) + ": rebuild it against this SDK");
  }
  if (!d.id || plugin_file_stem(d.id) != file->stem) {
    const std::string real = d.id ? d.id : "";
    throw PluginError(where + " holds plugin \"" + real + "\", which does not match its file name " +
                      file->path.filename().string() + ": a plugin's file is named after its id with '.' -> '_' (" +
                      plugin_file_stem(real) + ".so)");
  }
  if (!d.create || !d.destroy) throw PluginError(where + ": plugin " + d.id + " has no create or destroy function");
  auto loaded = std::make_shared<const LoadedPlugin>(file->path, library, &d);
  file->id = d.id;
  loaded_.push_back(loaded);
  return loaded;
}

std::unique_ptr<PluginInstance> PluginRegistry::instantiate(const std::string& id, const std::string& instance_name,
                                                            const std::string& params_json, const LogSink* log) {
  auto library = load(id);
  const std::string who = instance_name == library->id() ? instance_name : instance_name + " (" + library->id() + ")";
  const CreateArgs args{GRANULA_ABI_VERSION, instance_name.c_str(), params_json.c_str(), log};
  char error[2048] = {};
  Plugin* plugin = nullptr;
  try {
    plugin = library->descriptor().create(&args, error, sizeof error);
  } catch (const std::exception& e) {  // a create() not made by GRANULA_PLUGIN may let one through
    throw PluginError("plugin " + who + ": " + e.what());
  } catch (...) {
    throw PluginError("plugin " + who + ": create() threw an unknown exception");
  }
  if (!plugin) {
    throw PluginError("plugin " + who + ": " + (error[0] ? std::string(error) : std::string("create() failed without a message")));
  }
  return std::make_unique<PluginInstance>(std::move(library), plugin, instance_name);
}

}  // namespace granula::kernel
