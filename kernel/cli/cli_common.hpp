// SPDX-License-Identifier: MIT
#pragma once
// What every `granula` command shares: the usage error (exit code 2), option
// parsing with Boost.program_options, the plugin registry and the logger. Each
// command lives in its own command_<name>.cpp; main.cpp only dispatches.
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <spdlog/spdlog.h>

#include "config/config.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::cli {

namespace po = boost::program_options;

// Bad command line: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Parsed {
  po::variables_map vars;
  std::vector<std::string> positional;
};

// A command's visible options, --help first.
po::options_description command_options(const char* caption);

// Parses `args` against `visible` plus up to `max_positional` positional words
// (-1: any number). Throws UsageError for a bad command line.
Parsed parse(const std::vector<std::string>& args, const po::options_description& visible, int max_positional);

void print_command_help(const std::string& synopsis, const po::options_description& options);

void add_plugin_path_option(po::options_description& options);
void add_set_option(po::options_description& options);

// The registry over --plugin-path folders, GRANULA_PLUGIN_PATH and the built-in folder.
// A --plugin-path that is no folder is a std::runtime_error (exit code 1).
kernel::PluginRegistry make_registry(const po::variables_map& vars);

// The --set overrides in order. Throws UsageError for a malformed one.
std::vector<kernel::ConfigOverride> overrides_of(const po::variables_map& vars);

// The "granula" logger on stderr as "[level] message", made the default.
void setup_logging(spdlog::level::level_enum level);

std::string joined(const std::vector<std::string>& words, const char* separator);

}  // namespace granula::cli
