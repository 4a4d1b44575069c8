// SPDX-License-Identifier: MIT
#include "io/run_output.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "granula/particle_csv.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
    out << text;
    if (!out) throw std::runtime_error(fmt::format("failed writing {}", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

namespace {
std::FILE* open_or_throw(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot create {}", p.string()));
  return f;
}
}  // namespace

RunOutput::RunOutput(const std::filesystem::path& dir, const nlohmann::json& resolved_config, bool contact_log) : dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output folder {}: {}", dir_.string(), ec.message()));
  write_file_atomically(dir_ / "resolved_config.json", resolved_config.dump(2) + "\n");
  timeseries_ = open_or_throw(dir_ / "timeseries.csv");
  if (contact_log) {
    contacts_ = open_or_throw(dir_ / "contacts.csv");
    std::fputs("i,j,partner,t_start,t_end,duration,max_overlap,max_normal_force\n", contacts_);
  }
}

RunOutput::~RunOutput() {
  if (timeseries_) std::fclose(timeseries_);
  if (contacts_) std::fclose(contacts_);
}

void RunOutput::write_timeseries_header(const std::vector<std::string>& names) {
  std::fputs("step,time", timeseries_);
  for (const auto& n : names) fmt::print(timeseries_, ",{}", n);
  std::fputc('\n', timeseries_);
}

void RunOutput::write_timeseries_row(std::uint64_t step, double time, const std::vector<double>& values) {
  last_row_step_ = static_cast<std::int64_t>(step);
  fmt::print(timeseries_, "{},{:.17g}", step, time);
  for (double v : values) fmt::print(timeseries_, ",{:.17g}", v);
  std::fputc('\n', timeseries_);
}

void RunOutput::write_contacts(const std::vector<EndedContact>& contacts) {
  if (!contacts_) return;
  for (const auto& c : contacts)
    fmt::print(contacts_, "{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c.i, c.j, c.wall ? "wall" : "particle",
               c.t_start, c.t_end, c.t_end - c.t_start, c.max_overlap, c.max_normal_force);
}

void RunOutput::write_particles_final(Simulation& sim) { write_particles(sim, "particles_final.csv"); }

void RunOutput::write_particles_failed(Simulation& sim) { write_particles(sim, "particles_failed.csv"); }

void RunOutput::write_particles(Simulation& sim, const char* name) {
  const std::filesystem::path path = dir_ / name;
  const std::filesystem::path tmp = path.string() + ".tmp";
  std::FILE* f = open_or_throw(tmp);
  sim.with_output_context(0, true, [&](const OutputContext& ctx) { write_particle_csv(f, ctx); });
  std::fclose(f);
  std::filesystem::rename(tmp, path);
}

void RunOutput::set_failure(const std::string& message, const nlohmann::json& failure, std::uint64_t steps, double time) {
  const bool first = failure_.is_null();
  failure_ = {{"error", message}, {"failure", failure}};
  if (first) write_summary({{"steps", steps}, {"simulated_time", time}});
}

void RunOutput::write_summary(const nlohmann::json& summary) {
  if (failure_.is_null()) {
    write_file_atomically(dir_ / "summary.json", summary.dump(2) + "\n");
    return;
  }
  nlohmann::json s = summary;
  s["status"] = "failed";
  s["error"] = failure_.at("error");
  s["failure"] = failure_.at("failure");
  write_file_atomically(dir_ / "summary.json", s.dump(2) + "\n");
}

nlohmann::json failure_record(const StabilityFailure& f) {
  const auto name_or_null = [](const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); };
  return {{"kind", "stability"},           {"check", f.check},
          {"step", f.step},                {"time", f.time},
          {"particles", f.particles},      {"wall", name_or_null(f.wall)},
          {"plugin", name_or_null(f.plugin)}, {"suggested_dt", f.suggested_dt},
          {"dt", f.dt}};
}

void RunOutput::flush() {
  if (timeseries_) std::fflush(timeseries_);
  if (contacts_) std::fflush(contacts_);
}

}  // namespace granula::kernel
