// SPDX-License-Identifier: MIT
// `granula plugins [--json]` and `granula plugins show ID`.
#include "cli/command_plugins.hpp"

#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/cli_common.hpp"
#include "config/schema_table.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::cli {

namespace {

using kernel::PluginError;
using kernel::PluginRegistry;
using nlohmann::json;

// Text: the path, then a table. --json: an array with one object per plugin
// library (id, version, roles, summary, file, abi, schema; or id, file, error
// for one that cannot be loaded). Exit 1 if any cannot be loaded.
int list_plugins(PluginRegistry& registry, bool as_json) {
  json list = json::array();
  std::vector<std::string> errors;
  std::vector<std::vector<std::string>> table{{"ID", "VERSION", "ROLES", "FILE"}};
  for (const auto& file : registry.files()) {
    const std::string id = file.id;  // load() refines file.id
    try {
      const auto plugin = registry.load(id);
      const auto& d = plugin->descriptor();
      const auto roles = kernel::role_names(d.roles);
      list.push_back({{"id", d.id}, {"version", d.version ? d.version : ""}, {"roles", roles},
                      {"summary", d.summary ? d.summary : ""}, {"file", plugin->path().string()},
                      {"abi", d.abi_version}, {"schema", plugin->schema()}});
      table.push_back({d.id, d.version ? d.version : "", joined(roles, ","), plugin->path().string()});
    } catch (const PluginError& e) {
      list.push_back({{"id", id}, {"file", file.path.string()}, {"error", e.what()}});
      table.push_back({id, "-", "-", file.path.string() + "  (cannot be loaded, see below)"});
      errors.emplace_back(e.what());
    }
  }
  if (as_json) {
    std::cout << list.dump(2) << "\n";
  } else {
    std::vector<std::string> dirs;
    for (const auto& d : registry.search_path()) dirs.push_back(d.string());
    std::cout << "plugin path: " << (dirs.empty() ? "(empty)" : joined(dirs, ":")) << "\n";
    std::cout << (table.size() == 1 ? "no plugins found\n" : kernel::text_table(table));
  }
  for (const auto& e : errors) std::cerr << "error: " << e << "\n";
  return errors.empty() ? 0 : 1;
}

int show_plugin(PluginRegistry& registry, const std::string& id) {
  const auto plugin = registry.load(id);
  const auto& d = plugin->descriptor();
  std::cout << d.id << " " << (d.version ? d.version : "") << "\n"
            << "  " << (d.summary ? d.summary : "") << "\n"
            << "roles: " << joined(kernel::role_names(d.roles), ", ") << "\n"
            << "file:  " << plugin->path().string() << "\n\nparameters:\n";
  std::vector<std::vector<std::string>> table{{"KEY", "TYPE", "UNIT", "DEFAULT", "RANGE", "DESCRIPTION"}};
  for (const auto& r : kernel::parameter_rows(plugin->schema_resolver())) {
    table.push_back({r.key, r.type, r.unit, r.default_text, r.range, r.description});
  }
  if (table.size() == 1) {
    std::cout << "  (none)\n";
  } else {
    std::cout << kernel::text_table(table);
  }
  std::cout << "\nschema:\n" << plugin->schema().dump(2) << "\n";
  return 0;
}

}  // namespace

int command_plugins(const std::vector<std::string>& args) {
  po::options_description options = command_options("plugins options");
  options.add_options()("json", "machine-readable list, schemas included");
  add_plugin_path_option(options);
  const Parsed p = parse(args, options, 2);
  if (p.vars.count("help")) {
    print_command_help("granula plugins [--json] | granula plugins show ID", options);
    return 0;
  }
  setup_logging(spdlog::level::warn);
  PluginRegistry registry = make_registry(p.vars);
  if (p.positional.empty()) return list_plugins(registry, p.vars.count("json") > 0);
  if (p.positional[0] != "show") throw UsageError("unknown plugins subcommand \"" + p.positional[0] + "\" (expected show ID)");
  if (p.positional.size() < 2) throw UsageError("plugins show needs a plugin ID");
  return show_plugin(registry, p.positional[1]);
}

}  // namespace granula::cli
