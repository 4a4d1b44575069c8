// SPDX-License-Identifier: MIT
#include "config/config_base.hpp"

#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/json_text.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

constexpr int kMaxDepth = 16;

json resolve(json doc, const std::filesystem::path& file, std::vector<std::filesystem::path>& chain) {
  if (!doc.is_object() || !doc.contains("base")) {
    if (doc.is_object() && doc.contains("patch"))
      throw ConfigError(file.string(), {{"/patch", "a patch needs a \"base\" config to apply to"}});
    if (doc.is_object() && doc.contains("relative_paths"))
      throw ConfigError(file.string(), {{"/relative_paths", "needs a \"base\" config whose folder to take"}});
    return doc;
  }
  if (doc.contains("relative_paths") && doc["relative_paths"] != "base")
    throw ConfigError(file.string(), {{"/relative_paths", "expected \"base\", got " + short_json(doc["relative_paths"])}});
  const json& base_value = doc["base"];
  if (!base_value.is_string())
    throw ConfigError(file.string(), {{"/base", "expected the path of a config file, got " + short_json(base_value)}});
  std::error_code ec;
  const std::filesystem::path base_file =
      std::filesystem::weakly_canonical(file.parent_path() / base_value.get<std::string>(), ec);
  for (const auto& seen : chain)
    if (seen == base_file)
      throw ConfigError(file.string(), {{"/base", "\"" + base_value.get<std::string>() + "\" leads back to " +
                                                      seen.string() + ": the bases form a cycle"}});
  if (chain.size() >= kMaxDepth)
    throw ConfigError(file.string(), {{"/base", "more than " + std::to_string(kMaxDepth) + " bases deep"}});
  if (!std::filesystem::is_regular_file(base_file))
    throw ConfigError(file.string(), {{"/base", "no config file " + base_file.string()}});
  chain.push_back(base_file);
  json base = resolve(read_json_file(base_file, base_file.string()), base_file, chain);
  chain.pop_back();

  json patch = doc.contains("patch") ? doc["patch"] : json::array();
  doc.erase("base");
  doc.erase("patch");
  doc.erase("relative_paths");
  base.merge_patch(doc);
  if (!patch.is_array())
    throw ConfigError(file.string(), {{"/patch", "expected an array of JSON Patch operations, got " + short_json(patch)}});
  for (std::size_t k = 0; k < patch.size(); ++k) {
    try {
      base = base.patch(json::array({patch[k]}));
    } catch (const json::exception& e) {
      // nlohmann's text after its "[json.exception...] " tag says what failed.
      std::string what = e.what();
      if (const auto close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
      throw ConfigError(file.string(), {{append_pointer("/patch", k), what + " (in " + short_json(patch[k]) + ")"}});
    }
  }
  return base;
}

}  // namespace

std::filesystem::path config_paths_dir(const json& doc, const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::path at = std::filesystem::absolute(file, ec);
  const json* d = &doc;
  json base;
  // Bounded like the chain itself; resolve_config_base has refused cycles and bad values.
  for (int depth = 0; depth < kMaxDepth && d->is_object() && d->value("relative_paths", json()) == "base" &&
                      d->contains("base") && (*d)["base"].is_string();
       ++depth) {
    at = std::filesystem::weakly_canonical(at.parent_path() / (*d)["base"].get<std::string>(), ec);
    base = read_json_file(at, at.string());
    d = &base;
  }
  return at.parent_path();
}

json resolve_config_base(json doc, const std::filesystem::path& file) {
  std::error_code ec;
  std::vector<std::filesystem::path> chain{std::filesystem::weakly_canonical(file, ec)};
  return resolve(std::move(doc), file, chain);
}

}  // namespace granula::kernel
