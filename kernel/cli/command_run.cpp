// SPDX-License-Identifier: MIT
// `granula run [CONFIG]`: validate a config (or the default scene) and run it.
#include "cli/command_run.hpp"

#include "cli/cli_common.hpp"
#include "config/config.hpp"
#include "sim/run.hpp"

namespace granula::cli {

int command_run(const std::vector<std::string>& args) {
  po::options_description options = command_options("run options");
  options.add_options()("out,o", po::value<std::string>(), "output folder (overrides /output/dir)");
  add_set_option(options);
  options.add_options()("threads,t", po::value<int>(), "OpenMP threads, 0 = all cores (overrides /run/threads)");
  add_plugin_path_option(options);
  options.add_options()("restart", po::value<std::string>(),
                        "continue the run in this output folder from its newest valid checkpoint");
  options.add_options()("overwrite", "replace an earlier run in the output folder (deletes granula's own files there)");
  options.add_options()("quiet,q", "no progress lines, warnings and errors only");
  options.add_options()("verbose,v", "debug messages too");
  const Parsed p = parse(args, options, 1);
  if (p.vars.count("help")) {
    print_command_help("granula run [CONFIG] [options]", options);
    return 0;
  }
  const bool quiet = p.vars.count("quiet") > 0;
  setup_logging(quiet ? spdlog::level::warn : p.vars.count("verbose") ? spdlog::level::debug : spdlog::level::info);
  kernel::RunOptions run_options;
  if (p.vars.count("out")) run_options.out_dir = p.vars["out"].as<std::string>();
  if (p.vars.count("threads")) {
    run_options.threads = p.vars["threads"].as<int>();
    if (run_options.threads < 0) throw UsageError("--threads must be >= 0, got " + std::to_string(run_options.threads));
  }
  if (p.vars.count("restart")) run_options.restart_dir = p.vars["restart"].as<std::string>();
  run_options.overwrite = p.vars.count("overwrite") > 0;
  if (run_options.overwrite && !run_options.restart_dir.empty())
    throw UsageError("--overwrite and --restart exclude each other: one replaces the earlier run, the other continues it");
  if (!p.positional.empty()) run_options.config_name = p.positional[0];
  run_options.progress = !quiet;
  const auto overrides = overrides_of(p.vars);
  kernel::PluginRegistry registry = make_registry(p.vars);
  const auto config = p.positional.empty() ? kernel::load_default_config(overrides, registry)
                                           : kernel::load_config(p.positional[0], overrides, registry);
  // The default scene writes where the user is, not into the source tree.
  if (p.positional.empty() && run_options.out_dir.empty() && run_options.restart_dir.empty())
    run_options.out_dir = "granula-out";
  return kernel::run_simulation(config, run_options, registry);
}

}  // namespace granula::cli
