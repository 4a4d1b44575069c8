// SPDX-License-Identifier: MIT
// `granula check CONFIG`: validate a config and set it up exactly as run does
// (plugins' set-up included), run no step, write nothing.
#include "cli/command_check.hpp"

#include <iostream>

#include "cli/cli_common.hpp"
#include "config/config.hpp"
#include "sim/setup_only.hpp"

namespace granula::cli {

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
  kernel::PluginRegistry registry = make_registry(p.vars);
  const kernel::LoadedConfig config = kernel::load_config(p.positional[0], overrides_of(p.vars), registry);
  kernel::set_up_without_running(config, registry);
  std::cout << "ok: " << p.positional[0] << "\n";
  return 0;
}

}  // namespace granula::cli
