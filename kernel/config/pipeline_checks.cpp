// SPDX-License-Identifier: MIT
#include "config/pipeline_checks.hpp"

#include <map>
#include <string>

#include "config/json_text.hpp"
#include "granula/abi.hpp"

namespace granula::kernel {

std::vector<ConfigProblem> check_repeated_force_plugins(const nlohmann::json& doc,
                                                        const std::vector<PipelineEntryInfo>& entries) {
  constexpr std::uint32_t kForceRoles = kRolePairForce | kRoleWallForce | kRoleBodyForce;
  std::vector<ConfigProblem> problems;
  std::map<std::string, std::string> first;  // plugin id -> its first entry's pointer
  for (const PipelineEntryInfo& e : entries) {
    if ((e.roles & kForceRoles) == 0) continue;
    const std::string id = doc["pipeline"][e.index]["plugin"].get<std::string>();
    const std::string at = append_pointer("/pipeline", e.index);
    const auto [it, fresh] = first.emplace(id, at);
    if (fresh) continue;
    problems.push_back({at + "/plugin", "force plugin \"" + id + "\" appears twice (also at " + it->second +
                                            "): each instance adds its force, so the pipeline would count that "
                                            "model twice; expected each force plugin at most once"});
  }
  return problems;
}

}  // namespace granula::kernel
