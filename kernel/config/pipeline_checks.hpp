// SPDX-License-Identifier: MIT
#pragma once
// Pipelines that cannot be meant, found from the config and the plugins'
// roles alone (issue 11, item 5): the same force plugin twice adds its force
// twice, whatever the two instances' params.
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.hpp"
#include "config/param_references.hpp"

namespace granula::kernel {

// A pair-, wall- or body-force plugin id that appears again: a problem at the
// later entry's /pipeline/K/plugin naming the first.
std::vector<ConfigProblem> check_repeated_force_plugins(const nlohmann::json& doc,
                                                        const std::vector<PipelineEntryInfo>& entries);

}  // namespace granula::kernel
