// SPDX-License-Identifier: MIT
// The granula command line: dispatches to one command_<name>.cpp per command
// (run, check, plugins, plot). See docs/cli.md.
// Exit codes: 0 ok, 1 a config, scene or plugin error, 2 a usage error,
// 3 a run stopped by the stability guard.
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_common.hpp"
#include "cli/command_check.hpp"
#include "cli/command_plot.hpp"
#include "cli/command_plugins.hpp"
#include "cli/command_run.hpp"
#include "cli/command_study.hpp"
#include "config/config.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/run.hpp"
#include "sim/stability_guard.hpp"

namespace {

using granula::cli::UsageError;

constexpr const char* kUsage =
    "usage: granula run [CONFIG] [--out DIR] [--set /ptr=value ...] [--threads N] [--plugin-path DIR ...] [--quiet]\n"
    "       granula check CONFIG [--set /ptr=value ...] [--plugin-path DIR ...]\n"
    "       granula plugins [--json] [--plugin-path DIR ...]\n"
    "       granula plugins show ID [--plugin-path DIR ...]\n"
    "       granula plot OUT_DIR [OUT_DIR ...] [--out DIR] [--python PATH]\n"
    "       granula study STUDY.json [--out DIR] [--jobs N] [--threads T] [--rerun] [--python PATH] [--dry-run]\n"
    "       granula --help | --version\n";

constexpr const char* kHelp =
    "granula: discrete element simulation of wet particle processes\n\n"
    "commands:\n"
    "  run [CONFIG]         run a config (no CONFIG: the built-in default scene)\n"
    "  check CONFIG         validate and set up a config as run does, run no step\n"
    "  plugins              list the plugins on the plugin path\n"
    "  plugins show ID      one plugin: summary, roles, parameters, schema\n"
    "  plot OUT_DIR ...     PNG figures of runs' output folders (needs matplotlib)\n"
    "  study STUDY.json     run a study's variants, compare their metrics, chart them\n\n"
    "'granula COMMAND --help' lists a command's options. Plugins are searched in\n"
    "--plugin-path folders, then GRANULA_PLUGIN_PATH (':'-separated), then\n"
    "<granula's folder>/../lib/granula/plugins.\n"
    "exit codes: 0 ok, 1 config/scene/plugin error, 2 usage error,\n"
    "  3 run stopped by the stability guard (summary.json says why; docs/stability.md),\n"
    "  4 run interrupted by SIGINT/SIGTERM (continue it with --restart; docs/checkpoints.md)\n";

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
  if (command == "run") return granula::cli::command_run(args);
  if (command == "check") return granula::cli::command_check(args);
  if (command == "plugins") return granula::cli::command_plugins(args);
  if (command == "plot") return granula::cli::command_plot(args);
  if (command == "study") return granula::cli::command_study(args);
  throw UsageError("unknown command \"" + command + "\"");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const granula::kernel::StabilityError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const granula::kernel::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const granula::kernel::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const granula::kernel::PluginError& e) {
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
