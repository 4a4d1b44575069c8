// SPDX-License-Identifier: MIT
#include "sim/checkpoints.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "granula/abi.hpp"
#include "io/run_folder.hpp"
#include "io/state_buffer.hpp"
#include "sim/plugin_accounting.hpp"
#include "sim/simulation.hpp"

namespace granula::kernel {

// simulation_state.cpp (StateAccess reaches ObservableMeans' members).
void save_means(StateWriter& w, const ObservableMeans& m);
void restore_means(StateReader& r, ObservableMeans& m);

namespace {

constexpr const char* kPrefix = "checkpoint_";
constexpr const char* kSuffix = ".gck";

// Checkpoints by step, newest first (the step is in the name, zero-padded).
std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_checkpoints(const std::filesystem::path& folder) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t p = std::string(kPrefix).size(), s = std::string(kSuffix).size();
    if (name.size() <= p + s || name.rfind(kPrefix, 0) != 0 || name.compare(name.size() - s, s, kSuffix) != 0) continue;
    const std::string digits = name.substr(p, name.size() - p - s);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    out.emplace_back(std::stoull(digits), e.path());
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return out;
}

}  // namespace

CheckpointSettings read_checkpoint_settings(const nlohmann::json& doc) {
  CheckpointSettings s;
  const nlohmann::json& c = doc.at("run").at("checkpoint");
  s.every_steps = c.at("every_steps").get<std::uint64_t>();
  s.every_seconds = c.at("every_seconds").get<double>();
  s.keep = c.at("keep").get<int>();
  return s;
}

std::uint64_t config_identity(const nlohmann::json& doc) {
  nlohmann::json d = doc;
  const auto erase = [&](const char* section, const char* key) {
    if (d.contains(section) && d[section].is_object()) d[section].erase(key);
  };
  erase("output", "dir");
  erase("output", "progress_interval_s");
  erase("run", "threads");
  erase("run", "checkpoint");
  erase("time", "duration");
  erase("time", "steps");
  // nlohmann::json keeps object keys sorted: dump() is canonical.
  return checkpoint_config_hash(d.dump());
}

std::filesystem::path checkpoint_folder(const std::filesystem::path& out_dir) { return out_dir / kCheckpointFolder; }

std::filesystem::path write_checkpoint(const std::filesystem::path& out_dir, const Simulation& sim,
                                       const RunCounters& counters, const ObservableMeans& means,
                                       std::uint64_t config_hash, int keep) {
  CheckpointData data;
  data.abi = GRANULA_ABI_VERSION;
  data.config_hash = config_hash;
  data.step = sim.step_index();
  data.time = sim.time();
  BufferWriter run;
  run.write(counters.frame);
  run.write(counters.files);
  run.write(counters.threads);
  save_means(run, means);
  data.sections.push_back({"run", 1, std::move(run.bytes())});
  sim.save_state(data);
  const std::filesystem::path folder = checkpoint_folder(out_dir);
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw WriteError(fmt::format("cannot create {}: {}", folder.string(), ec.message()));
  const std::filesystem::path file = folder / fmt::format("{}{:012d}{}", kPrefix, data.step, kSuffix);
  write_file_atomically(file, serialize_checkpoint(data));
  const auto all = list_checkpoints(folder);
  for (std::size_t k = static_cast<std::size_t>(std::max(keep, 1)); k < all.size(); ++k)
    std::filesystem::remove(all[k].second, ec);  // an old one left behind costs disk, not correctness
  return file;
}

LoadedCheckpoint load_newest_checkpoint(const std::filesystem::path& out_dir, std::uint64_t config_hash) {
  const std::filesystem::path folder = checkpoint_folder(out_dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw CheckpointError(fmt::format("{}: no checkpoints folder; the run in {} wrote no checkpoint to continue from",
                                      folder.string(), out_dir.string()));
  const auto all = list_checkpoints(folder);
  std::size_t refused = 0;
  for (const auto& [step, path] : all) {
    LoadedCheckpoint c;
    try {
      c.data = read_checkpoint_file(path.string());
      if (c.data.abi != GRANULA_ABI_VERSION)
        throw CheckpointError(fmt::format("{}: written by a granula with plugin ABI {}, this one has ABI {}",
                                          path.string(), c.data.abi, GRANULA_ABI_VERSION));
      if (c.data.step != step)
        throw CheckpointError(fmt::format("{}: holds step {}, its name says {}", path.string(), c.data.step, step));
      const CheckpointSection* run = c.data.find("run");
      if (!run || run->version != 1)
        throw CheckpointError(fmt::format("{}: no run section of version 1", path.string()));
      BufferReader r(run->payload, "run");
      c.counters.frame = r.read<std::int32_t>();
      c.counters.files = r.read<ResumePoint>();
      c.counters.threads = r.read<std::int32_t>();
    } catch (const CheckpointError& e) {
      spdlog::warn("refusing checkpoint {}: {}", path.string(), e.what());
      ++refused;
      continue;
    } catch (const std::exception& e) {
      spdlog::warn("refusing checkpoint {}: {}", path.string(), e.what());
      ++refused;
      continue;
    }
    if (c.data.config_hash != config_hash)
      throw CheckpointError(fmt::format(
          "{}: written for another config (resolved-config hash {:016x}, this config's {:016x}); a restart needs the "
          "config of the run it continues, changed at most in /time/duration or /time/steps, /run/threads, "
          "/run/checkpoint, /output/dir and /output/progress_interval_s",
          path.string(), c.data.config_hash, config_hash));
    if (refused > 0) spdlog::warn("continuing from the older checkpoint {}", path.string());
    c.file = path;
    return c;
  }
  throw CheckpointError(all.empty() ? fmt::format("{}: no checkpoint files (checkpoint_<step>.gck)", folder.string())
                                    : fmt::format("{}: none of its {} checkpoints is valid (see the warnings above)",
                                                  folder.string(), all.size()));
}

void restore_run_state(const LoadedCheckpoint& c, ObservableMeans& means) {
  const CheckpointSection* run = c.data.find("run");
  BufferReader r(run->payload, "run");
  r.read<std::int32_t>();
  r.read<ResumePoint>();
  r.read<std::int32_t>();
  restore_means(r, means);
  if (r.remaining() != 0) throw CheckpointError(fmt::format("{}: {} bytes after the run section", c.file.string(), r.remaining()));
}

}  // namespace granula::kernel
