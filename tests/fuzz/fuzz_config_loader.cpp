// SPDX-License-Identifier: MIT
// Fuzz target config_loader: any bytes as a run config through the kernel's
// loading path, as `granula run FILE --set ...` and `granula check` take it
// (kernel/config/config.hpp): the JSON syntax and duplicate-key checks
// (parse_json_text), the base chain ("base", "patch", "relative_paths":
// resolve_config_base, config_paths_dir), --set overrides (parse_override,
// apply_overrides), the kernel's and every real plugin's schema with their
// defaults, x-path and x-instance-role params, and the scene consistency
// checks (load_config_json). The plugin registry is the one a run would use:
// the built plugins' folder (only their schemas are loaded; no plugin object
// is created).
//
// Input: up to 4 leading lines "--set /pointer=value", then the config text.
// The config stands as a file in configs/rotor_granulator/, so a "base" such
// as "base.json" or "case_II_water_quick.json" resolves to a shipped config
// (bases are read, never written).
//
// Documents nested deeper than kMaxJsonNesting are the kernel's to refuse
// (issue 11 item 6; a 50,000-level one used to overflow the stack in the
// schema resolver): no depth filter here, so the fuzzer checks that limit too.
//
// A load either returns a resolved config or refuses it with a ConfigError
// listing its problems; an override that is not /pointer=value is a usage
// error (std::invalid_argument, as the CLI reports it). Anything else
// escaping is a finding (fuzz_support.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/config_base.hpp"
#include "fuzz_support.hpp"
#include "plugin_host/plugin_registry.hpp"

using namespace granula::kernel;

namespace {

PluginRegistry& registry() {
  static PluginRegistry r({std::filesystem::path(GRANULA_FUZZ_PLUGIN_DIR)});
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> set_lines;
  constexpr std::string_view kSet = "--set ";
  while (set_lines.size() < 4 && input.substr(0, kSet.size()) == kSet) {
    const std::size_t end = input.find('\n');
    set_lines.emplace_back(input.substr(kSet.size(), end == std::string_view::npos ? end : end - kSet.size()));
    input = end == std::string_view::npos ? std::string_view() : input.substr(end + 1);
  }

  std::vector<ConfigOverride> overrides;
  for (const auto& line : set_lines) {
    try {
      overrides.push_back(parse_override(line));
    } catch (const std::invalid_argument& e) {
      granula::fuzz::check(*e.what() != '\0', "a --set usage error without a message");
      return 0;  // the CLI stops here with exit code 2
    }
  }
  static const std::filesystem::path file =
      std::filesystem::path(GRANULA_SOURCE_DIR) / "configs" / "rotor_granulator" / "fuzz_input.json";
  const std::string text(input);
  granula::fuzz::refuses_or_returns([&] {
    // load_config's steps, on text instead of a file.
    const nlohmann::json raw = parse_json_text(text, file.string());
    nlohmann::json doc = resolve_config_base(raw, file);
    const LoadedConfig loaded =
        load_config_json(std::move(doc), file.string(), config_paths_dir(raw, file), overrides, registry());
    granula::fuzz::check(loaded.doc.is_object(), "a loaded config that is not a JSON object");
    // What run and check do next with a loaded config: write it out.
    (void)loaded.doc.dump(2);
  });
  return 0;
}
