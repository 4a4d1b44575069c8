// SPDX-License-Identifier: MIT
#pragma once
// What the kernel schema cannot say: names are unique within their section,
// references by name resolve, boxes have min < max, ranges are ordered. Each
// check skips values of the wrong type; the schema already reports those.
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.hpp"

namespace granula::kernel {

std::vector<ConfigProblem> check_scene_consistency(const nlohmann::json& doc);

// pipeline[].name defaults to the plugin id (not expressible as a schema default).
void fill_instance_names(nlohmann::json& doc);

}  // namespace granula::kernel
