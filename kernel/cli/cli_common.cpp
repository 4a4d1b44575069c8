// SPDX-License-Identifier: MIT
#include "cli/cli_common.hpp"

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include <spdlog/sinks/stdout_color_sinks.h>

namespace granula::cli {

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

kernel::PluginRegistry make_registry(const po::variables_map& vars) {
  std::vector<std::filesystem::path> extra;
  if (vars.count("plugin-path")) {
    for (const auto& d : vars["plugin-path"].as<std::vector<std::string>>()) {
      // A folder named on the command line is meant to hold plugins: a typo
      // must not fall back silently to the built-in folder's plugins.
      std::error_code ec;
      if (!std::filesystem::exists(d, ec))
        throw std::runtime_error("--plugin-path " + d + ": no such folder");
      if (!std::filesystem::is_directory(d, ec))
        throw std::runtime_error("--plugin-path " + d + ": is a file, expected a folder of plugin libraries");
      extra.emplace_back(d);
    }
  }
  return kernel::PluginRegistry(kernel::PluginRegistry::default_search_path(extra));
}

std::vector<kernel::ConfigOverride> overrides_of(const po::variables_map& vars) {
  std::vector<kernel::ConfigOverride> out;
  if (!vars.count("set")) return out;
  for (const auto& text : vars["set"].as<std::vector<std::string>>()) {
    try {
      out.push_back(kernel::parse_override(text));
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

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : separator) + w;
  return text;
}

}  // namespace granula::cli
