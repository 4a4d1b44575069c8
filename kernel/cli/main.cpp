// SPDX-License-Identifier: MIT
// The granula command line: run, check, plugins. See docs/cli.md.
// Exit codes: 0 ok, 1 a config, scene or plugin error, 2 a usage error.
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "config/config.hpp"
#include "config/schema_table.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/run.hpp"

namespace po = boost::program_options;
using granula::kernel::ConfigError;
using granula::kernel::PluginError;
using granula::kernel::PluginRegistry;
using nlohmann::json;

namespace {

// Bad command line: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* kUsage =
    "usage: granula run [CONFIG] [--out DIR] [--set /ptr=value ...] [--threads N] [--plugin-path DIR ...] [--quiet]\n"
    "       granula check CONFIG [--set /ptr=value ...] [--plugin-path DIR ...]\n"
    "       granula plugins [--json] [--plugin-path DIR ...]\n"
    "       granula plugins show ID [--plugin-path DIR ...]\n"
    "       granula --help | --version\n";

constexpr const char* kHelp =
    "granula: discrete element simulation of wet particle processes\n\n"
    "commands:\n"
    "  run [CONFIG]         run a config (no CONFIG: the built-in default scene)\n"
    "  check CONFIG         validate a config and its plugins' params, run nothing\n"
    "  plugins              list the plugins on the plugin path\n"
    "  plugins show ID      one plugin: summary, roles, parameters, schema\n\n"
    "'granula COMMAND --help' lists a command's options. Plugins are searched in\n"
    "--plugin-path folders, then GRANULA_PLUGIN_PATH (':'-separated), then\n"
    "<granula's folder>/../lib/granula/plugins.\n"
    "exit codes: 0 ok, 1 config/scene/plugin error, 2 usage error\n";

struct Parsed {
  po::variables_map vars;
  std::vector<std::string> positional;
};

// A command's visible options, --help first.
po::options_description command_options(const char* caption) {
  po::options_description options(caption);
  options.add_options()("help,h", "show this help");
  return options;
}

Parsed parse(const std::vector<std::string>& args, const po::options_description& visible, int max_positional) {
  po::options_description options;
  options.add(visible);
  options.add_options()("positional", po::value<std::vector<std::string>>(), "");
  po::positional_options_description pos;
  pos.add("positional", max_positional);
  Parsed parsed;
  try {
    po::store(po::command_line_parser(args).options(options).positional(pos).run(), parsed.vars);
    po::notify(parsed.vars);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  if (parsed.vars.count("positional")) parsed.positional = parsed.vars["positional"].as<std::vector<std::string>>();
  return parsed;
}

void print_command_help(const std::string& synopsis, const po::options_description& options) {
  std::cout << "usage: " << synopsis << "\n\n" << options << "\nSee docs/cli.md.\n";
}

void add_plugin_path_option(po::options_description& options) {
  options.add_options()("plugin-path,p", po::value<std::vector<std::string>>()->composing(),
                        "folder searched for plugins first (repeatable)");
}

void add_set_option(po::options_description& options) {
  options.add_options()("set,s", po::value<std::vector<std::string>>()->composing(),
                        "override a config value: /json/pointer=value (value is JSON, else a string; repeatable)");
}

PluginRegistry make_registry(const po::variables_map& vars) {
  std::vector<std::filesystem::path> extra;
  if (vars.count("plugin-path")) {
    for (const auto& d : vars["plugin-path"].as<std::vector<std::string>>()) extra.emplace_back(d);
  }
  return PluginRegistry(PluginRegistry::default_search_path(extra));
}

std::vector<granula::kernel::ConfigOverride> overrides_of(const po::variables_map& vars) {
  std::vector<granula::kernel::ConfigOverride> out;
  if (!vars.count("set")) return out;
  for (const auto& text : vars["set"].as<std::vector<std::string>>()) {
    try {
      out.push_back(granula::kernel::parse_override(text));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return out;
}

void setup_logging(spdlog::level::level_enum level) {
  auto logger = spdlog::get("granula");
  if (!logger) logger = spdlog::stderr_color_mt("granula");
  logger->set_pattern("[%l] %v");
  logger->set_level(level);
  spdlog::set_default_logger(logger);
}

int command_run(const std::vector<std::string>& args) {
  po::options_description options = command_options("run options");
  options.add_options()("out,o", po::value<std::string>(), "output folder (overrides /output/dir)");
  add_set_option(options);
  options.add_options()("threads,t", po::value<int>(), "OpenMP threads, 0 = all cores (overrides /run/threads)");
  add_plugin_path_option(options);
  options.add_options()("quiet,q", "no progress lines, warnings and errors only");
  options.add_options()("verbose,v", "debug messages too");
  const Parsed p = parse(args, options, 1);
  if (p.vars.count("help")) {
    print_command_help("granula run [CONFIG] [options]", options);
    return 0;
  }
  const bool quiet = p.vars.count("quiet") > 0;
  setup_logging(quiet ? spdlog::level::warn : p.vars.count("verbose") ? spdlog::level::debug : spdlog::level::info);
  granula::kernel::RunOptions run_options;
  if (p.vars.count("out")) run_options.out_dir = p.vars["out"].as<std::string>();
  if (p.vars.count("threads")) {
    run_options.threads = p.vars["threads"].as<int>();
    if (run_options.threads < 0) throw UsageError("--threads must be >= 0, got " + std::to_string(run_options.threads));
  }
  run_options.progress = !quiet;
  const auto overrides = overrides_of(p.vars);
  PluginRegistry registry = make_registry(p.vars);
  const auto config = p.positional.empty() ? granula::kernel::load_default_config(overrides, registry)
                                           : granula::kernel::load_config(p.positional[0], overrides, registry);
  return granula::kernel::run_simulation(config, run_options, registry);
}

int command_check(const std::vector<std::string>& args) {
  po::options_description options = command_options("check options");
  add_set_option(options);
  add_plugin_path_option(options);
  const Parsed p = parse(args, options, 1);
  if (p.vars.count("help")) {
    print_command_help("granula check CONFIG [options]", options);
    return 0;
  }
  if (p.positional.empty()) throw UsageError("check needs a CONFIG file");
  setup_logging(spdlog::level::warn);
  PluginRegistry registry = make_registry(p.vars);
  granula::kernel::load_config(p.positional[0], overrides_of(p.vars), registry);
  std::cout << "ok: " << p.positional[0] << "\n";
  return 0;
}

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : separator) + w;
  return text;
}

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
      const auto roles = granula::kernel::role_names(d.roles);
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
    std::cout << (table.size() == 1 ? "no plugins found\n" : granula::kernel::text_table(table));
  }
  for (const auto& e : errors) std::cerr << "error: " << e << "\n";
  return errors.empty() ? 0 : 1;
}

int show_plugin(PluginRegistry& registry, const std::string& id) {
  const auto plugin = registry.load(id);
  const auto& d = plugin->descriptor();
  std::cout << d.id << " " << (d.version ? d.version : "") << "\n"
            << "  " << (d.summary ? d.summary : "") << "\n"
            << "roles: " << joined(granula::kernel::role_names(d.roles), ", ") << "\n"
            << "file:  " << plugin->path().string() << "\n\nparameters:\n";
  std::vector<std::vector<std::string>> table{{"KEY", "TYPE", "UNIT", "DEFAULT", "RANGE", "DESCRIPTION"}};
  for (const auto& r : granula::kernel::parameter_rows(plugin->schema_resolver())) {
    table.push_back({r.key, r.type, r.unit, r.default_text, r.range, r.description});
  }
  if (table.size() == 1) {
    std::cout << "  (none)\n";
  } else {
    std::cout << granula::kernel::text_table(table);
  }
  std::cout << "\nschema:\n" << plugin->schema().dump(2) << "\n";
  return 0;
}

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

int dispatch(int argc, char** argv) {
  if (argc < 2) throw UsageError("no command given");
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kHelp << "\n" << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "granula " << GRANULA_VERSION_STRING << " (plugin ABI " << GRANULA_ABI_VERSION << ")\n";
    return 0;
  }
  if (command == "run") return command_run(args);
  if (command == "check") return command_check(args);
  if (command == "plugins") return command_plugins(args);
  throw UsageError("unknown command \"" + command + "\"");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const granula::kernel::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "error: unknown exception\n";
    return 1;
  }
}
