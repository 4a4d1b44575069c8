// SPDX-License-Identifier: MIT
#include "io/run_output.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "granula/particle_csv.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

RunOutput::RunOutput(const std::filesystem::path& dir, const nlohmann::json& resolved_config, bool contact_log,
                     FolderPolicy policy, const ResumePoint* resume)
    : dir_(dir) {
  prepare_run_folder(dir_, policy);
  write_file_atomically(dir_ / "resolved_config.json", resolved_config.dump(2) + "\n");
  if (resume) {
    timeseries_ = OutputFile::resume(dir_ / "timeseries.csv", resume->timeseries_bytes);
    last_row_step_ = resume->last_row_step;
    if (contact_log) contacts_ = OutputFile::resume(dir_ / "contacts.csv", resume->contacts_bytes);
    return;
  }
  timeseries_ = OutputFile::create(dir_ / "timeseries.csv");
  if (contact_log) {
    contacts_ = OutputFile::create(dir_ / "contacts.csv");
    contacts_.append("i,j,partner,t_start,t_end,duration,max_overlap,max_normal_force\n");
    contacts_.flush();
  }
}

void RunOutput::write_timeseries_header(const std::vector<std::string>& names) {
  std::string line = "step,time";
  for (const auto& n : names) line += "," + n;
  line += '\n';
  timeseries_.append(line);
}

void RunOutput::write_timeseries_row(std::uint64_t step, double time, const std::vector<double>& values) {
  last_row_step_ = static_cast<std::int64_t>(step);
  std::string line = fmt::format("{},{:.17g}", step, time);
  for (double v : values) fmt::format_to(std::back_inserter(line), ",{:.17g}", v);
  line += '\n';
  timeseries_.append(line);
}

void RunOutput::write_contacts(const std::vector<EndedContact>& contacts) {
  if (!contacts_.is_open()) return;
  std::string text;
  for (const auto& c : contacts)
    fmt::format_to(std::back_inserter(text), "{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c.i, c.j,
                   c.wall ? "wall" : "particle", c.t_start, c.t_end, c.t_end - c.t_start, c.max_overlap,
                   c.max_normal_force);
  contacts_.append(text);
}

void RunOutput::write_particles_final(Simulation& sim) { write_particles(sim, "particles_final.csv"); }

void RunOutput::write_particles_failed(Simulation& sim) { write_particles(sim, "particles_failed.csv"); }

void RunOutput::write_particles(Simulation& sim, const char* name) {
  const std::filesystem::path path = dir_ / name;
  // Formatted into memory first (the SDK's writer takes a FILE*), then written
  // with the checked atomic write.
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* f = ::open_memstream(&buffer, &size);
  if (!f) throw WriteError(fmt::format("cannot write {}: out of memory", path.string()));
  std::string text;
  try {
    sim.with_output_context(0, true, [&](const OutputContext& ctx) { write_particle_csv(f, ctx); });
    std::fclose(f);
    f = nullptr;
    text.assign(buffer, size);
  } catch (...) {
    if (f) std::fclose(f);
    std::free(buffer);
    throw;
  }
  std::free(buffer);
  write_file_atomically(path, text);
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
  timeseries_.flush();
  contacts_.flush();
}

ResumePoint RunOutput::resume_point() const {
  return {timeseries_.size(), contacts_.is_open() ? contacts_.size() : 0, last_row_step_};
}

void RunOutput::close() {
  timeseries_.close();
  contacts_.close();
}

}  // namespace granula::kernel
