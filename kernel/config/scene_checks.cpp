// SPDX-License-Identifier: MIT
#include "config/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "config/json_text.hpp"
#include "config/suggest.hpp"

namespace granula::kernel {

using nlohmann::json;

namespace {

// "/materials"
std::string section_pointer(const char* section) { return append_pointer(std::string(), section); }

const json* array_at(const json& doc, const char* key) {
  const auto it = doc.find(key);
  return it != doc.end() && it->is_array() ? &*it : nullptr;
}

// Names of a section's entries; duplicates are problems.
std::vector<std::string> unique_names(const json& doc, const char* section, const char* what,
                                      std::vector<ConfigProblem>& problems) {
  std::vector<std::string> names;
  const json* entries = array_at(doc, section);
  if (!entries) return names;
  std::map<std::string, std::string> first;
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const json& e = (*entries)[i];
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) continue;
    const std::string name = e["name"].get<std::string>();
    const std::string pointer = append_pointer(append_pointer(section_pointer(section), i), "name");
    const auto [it, inserted] = first.emplace(name, pointer);
    if (inserted) {
      names.push_back(name);
    } else {
      problems.push_back({pointer, "duplicate " + std::string(what) + " name \"" + name + "\" (also at " + it->second + ")"});
    }
  }
  return names;
}

void check_references(const json& doc, const char* section, const char* key, const char* what,
                      const char* target_section, const std::vector<std::string>& names,
                      std::vector<ConfigProblem>& problems) {
  const json* entries = array_at(doc, section);
  if (!entries) return;
  for (std::size_t i = 0; i < entries->size(); ++i) {
    const json& e = (*entries)[i];
    if (!e.is_object() || !e.contains(key) || !e[key].is_string()) continue;
    const std::string ref = e[key].get<std::string>();
    if (std::find(names.begin(), names.end(), ref) != names.end()) continue;
    std::string text = "unknown " + std::string(what) + " \"" + ref + "\"";
    if (const auto hint = did_you_mean(suggest(ref, names)); !hint.empty()) {
      text += "; " + hint;
    } else if (names.empty()) {
      text += "; " + section_pointer(target_section) + " defines none";
    } else {
      text += "; " + section_pointer(target_section) + " defines " + quoted_list(names);
    }
    problems.push_back({append_pointer(append_pointer(section_pointer(section), i), key), text});
  }
}

bool is_vec3(const json& v) {
  return v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number();
}

// min < max in every component of a box at `pointer`.
void check_box(const json& box, const std::string& pointer, std::vector<ConfigProblem>& problems) {
  if (!box.is_object() || !box.contains("min") || !box.contains("max")) return;
  const json& lo = box["min"];
  const json& hi = box["max"];
  if (!is_vec3(lo) || !is_vec3(hi)) return;
  for (std::size_t k = 0; k < 3; ++k) {
    if (lo[k].get<double>() < hi[k].get<double>()) continue;
    problems.push_back({append_pointer(pointer + "/max", k), "must be greater than " + append_pointer(pointer + "/min", k) +
                                                                 " = " + lo[k].dump() + ", got " + hi[k].dump()});
  }
}

// Steps a duration gives (rounded, as the scene builder counts them): at least
// one, and no more than /time/steps may be (2^53, exact as step x dt).
void check_step_count(const json& time, std::vector<ConfigProblem>& problems) {
  if (!time.is_object() || !time.contains("dt") || !time.contains("duration")) return;
  const json& dt = time["dt"];
  const json& duration = time["duration"];
  if (!dt.is_number() || !duration.is_number() || !(dt.get<double>() > 0.0) || !(duration.get<double>() > 0.0)) return;
  const double steps = std::round(duration.get<double>() / dt.get<double>());
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  if (steps < 1.0) {
    problems.push_back({"/time/duration", "expected at least one time step (/time/dt = " + dt.dump() + " s), got " +
                                              duration.dump() + " s, which rounds to 0 steps"});
  } else if (!(steps <= kMaxSteps)) {
    problems.push_back({"/time/duration", "expected at most 2^53 time steps of /time/dt = " + dt.dump() + " s, got " +
                                              duration.dump() + " s (" + json(steps).dump() + " steps)"});
  }
}

}  // namespace

std::vector<ConfigProblem> check_scene_consistency(const json& doc) {
  std::vector<ConfigProblem> problems;
  if (!doc.is_object()) return problems;
  const auto materials = unique_names(doc, "materials", "material", problems);
  const auto species = unique_names(doc, "species", "species", problems);
  unique_names(doc, "walls", "wall", problems);
  unique_names(doc, "pipeline", "instance", problems);
  check_references(doc, "species", "material", "material", "materials", materials, problems);
  check_references(doc, "walls", "material", "material", "materials", materials, problems);
  check_references(doc, "particles", "species", "species", "species", species, problems);
  // A plugin names a liquid by a string param "liquid" (a convention of the
  // SDK, like "material" in species and walls).
  const auto liquids = unique_names(doc, "liquids", "liquid", problems);
  if (const json* pipeline = array_at(doc, "pipeline")) {
    for (std::size_t i = 0; i < pipeline->size(); ++i) {
      const json& e = (*pipeline)[i];
      if (!e.is_object() || !e.contains("params") || !e["params"].is_object()) continue;
      const json& params = e["params"];
      if (!params.contains("liquid") || !params["liquid"].is_string()) continue;
      const std::string ref = params["liquid"].get<std::string>();
      if (std::find(liquids.begin(), liquids.end(), ref) != liquids.end()) continue;
      std::string text = "unknown liquid \"" + ref + "\"";
      if (const auto hint = did_you_mean(suggest(ref, liquids)); !hint.empty()) text += "; " + hint;
      else if (liquids.empty()) text += "; /liquids defines none";
      else text += "; /liquids defines " + quoted_list(liquids);
      problems.push_back({append_pointer(append_pointer(section_pointer("pipeline"), i), "params") + "/liquid", text});
    }
  }

  if (doc.contains("time")) check_step_count(doc["time"], problems);
  if (doc.contains("domain")) check_box(doc["domain"], "/domain", problems);
  if (const json* blocks = array_at(doc, "particles")) {
    for (std::size_t i = 0; i < blocks->size(); ++i) {
      const json& b = (*blocks)[i];
      if (b.is_object() && b.contains("region") && b["region"].is_object() && b["region"].value("type", "") == "box") {
        check_box(b["region"], append_pointer("/particles", i) + "/region", problems);
      }
    }
  }
  if (const json* list = array_at(doc, "species")) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      const json& s = (*list)[i];
      if (!s.is_object() || !s.contains("radius_range")) continue;
      const json& r = s["radius_range"];
      if (r.is_array() && r.size() == 2 && r[0].is_number() && r[1].is_number() && r[0].get<double>() > r[1].get<double>()) {
        problems.push_back({append_pointer("/species", i) + "/radius_range",
                            "expected [min, max] with min <= max, got " + short_json(r)});
      }
    }
  }
  return problems;
}

void fill_instance_names(json& doc) {
  if (!doc.is_object() || !doc.contains("pipeline") || !doc["pipeline"].is_array()) return;
  for (auto& entry : doc["pipeline"]) {
    if (entry.is_object() && !entry.contains("name") && entry.contains("plugin") && entry["plugin"].is_string()) {
      entry["name"] = entry["plugin"];
    }
  }
}

}  // namespace granula::kernel
