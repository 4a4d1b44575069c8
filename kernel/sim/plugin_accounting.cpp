// SPDX-License-Identifier: MIT
#include "sim/plugin_accounting.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "sim/simulation.hpp"

namespace granula::kernel {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string percent(double share) { return fmt::format("{:.2f} %", 100.0 * share); }

}  // namespace

void ObservableMeans::add(const std::vector<double>& values) {
  if (sums_.size() < values.size()) {
    sums_.resize(values.size(), 0.0);
    counts_.resize(values.size(), 0);
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] == 0.0) continue;
    sums_[k] += values[k];
    ++counts_[k];
  }
}

double ObservableMeans::mean(std::size_t k) const {
  return k < counts_.size() && counts_[k] > 0 ? sums_[k] / static_cast<double>(counts_[k]) : 0.0;
}

Accounting account(const Simulation& sim, double wall, double min_force_share, const ObservableMeans& means) {
  Accounting a;
  a.wall_time_s = wall;
  a.min_force_share = min_force_share;
  a.force_samples = static_cast<std::size_t>(sim.force_samples());
  double force_total = 0.0;
  for (const auto& slot : sim.plugins()) force_total += slot.force_sum;
  constexpr std::uint32_t kForceRoles = kRolePairForce | kRoleWallForce | kRoleBodyForce;
  for (const auto& slot : sim.plugins()) {
    PluginAccount p;
    p.name = slot.name();
    p.id = slot.instance->library().id();
    p.version = slot.instance->library().descriptor().version;
    p.wall_time_s = slot.seconds;
    p.wall_time_share = wall > 0 ? slot.seconds / wall : 0.0;
    p.exerts_force = slot.has(kForceRoles);
    p.force_share = force_total > 0 ? slot.force_sum / force_total : 0.0;
    // Without any force sampled (a scene with no sample step) nothing is judged.
    p.below_threshold = p.exerts_force && a.force_samples > 0 && p.force_share < min_force_share;
    a.plugins.push_back(std::move(p));
  }
  const auto& st = sim.stage_times();
  a.kernel_stages = {{"sources", st.sources},       {"integration", st.integration}, {"neighbor", st.neighbor},
                     {"pair_geometry", st.pair_geometry}, {"wall_contacts", st.wall_contacts}, {"scatter", st.scatter},
                     {"processes", st.processes}, {"output", st.output},
                     {"stability_guard", st.stability_guard}};
  const ObservableTable& obs = sim.observable_table();
  for (std::size_t k = 0; k < obs.names.size(); ++k)
    if (ends_with(obs.names[k], "_number") && obs.units[k] == "1")
      a.dimensionless.push_back({obs.names[k], means.mean(k), means.rows(k)});
  return a;
}

nlohmann::json plugins_json(const Accounting& a) {
  nlohmann::json plugins = nlohmann::json::object();
  for (const PluginAccount& p : a.plugins) {
    nlohmann::json e = {{"id", p.id},
                        {"version", p.version},
                        {"wall_time_s", p.wall_time_s},
                        {"wall_time_share", p.wall_time_share},
                        {"force_share", p.force_share}};
    if (!p.exerts_force) e["force_share"] = nullptr;  // not a force model: no share to judge
    if (p.below_threshold) e["below_min_force_share"] = true;
    plugins[p.name] = std::move(e);
  }
  return plugins;
}

nlohmann::json accounting_json(const Accounting& a) {
  nlohmann::json j;
  j["min_force_share"] = a.min_force_share;
  j["force_samples"] = a.force_samples;
  nlohmann::json below = nlohmann::json::array();
  for (const PluginAccount& p : a.plugins)
    if (p.below_threshold) below.push_back(p.name);
  j["below_min_force_share"] = below;
  nlohmann::json numbers = nlohmann::json::object();
  for (const auto& n : a.dimensionless) numbers[n.name] = {{"mean", n.mean}, {"rows", n.rows}};
  j["dimensionless_numbers"] = numbers;
  return j;
}

void log_accounting(const Accounting& a) {
  std::size_t width = 13;  // "kernel stage "
  for (const PluginAccount& p : a.plugins) width = std::max(width, p.name.size());
  for (const auto& [name, s] : a.kernel_stages) width = std::max(width, name.size() + 7);
  spdlog::info("accounting (wall time of the time loop, force on {} sample steps):", a.force_samples);
  spdlog::info("  {:<{}}  {:>10}  {:>9}  {:>9}", "plugin", width, "wall s", "wall", "force");
  for (const PluginAccount& p : a.plugins)
    spdlog::info("  {:<{}}  {:>10.3f}  {:>9}  {:>9}", p.name, width, p.wall_time_s, percent(p.wall_time_share),
                 p.exerts_force ? percent(p.force_share) : "-");
  for (const auto& [name, s] : a.kernel_stages)
    spdlog::info("  {:<{}}  {:>10.3f}  {:>9}  {:>9}", "kernel " + name, width, s,
                 percent(a.wall_time_s > 0 ? s / a.wall_time_s : 0.0), "-");
  for (const auto& n : a.dimensionless) {
    if (n.rows == 0)
      spdlog::info("  {}: never non-zero at an output time", n.name);
    else
      spdlog::info("  {}: {:.4g} (mean over {} output times where non-zero)", n.name, n.mean, n.rows);
  }
  for (const PluginAccount& p : a.plugins)
    if (p.below_threshold)
      spdlog::warn("plugin {} ({}) contributed {} of the force, below /run/accounting/min_force_share = {}: "
                   "this scene may not need it",
                   p.name, p.id, percent(p.force_share), percent(a.min_force_share));
}

}  // namespace granula::kernel
