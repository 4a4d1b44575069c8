// SPDX-License-Identifier: MIT
// run_simulation: scene, output folder, time loop, progress, run record.
#include "sim/run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io/run_folder.hpp"
#include "io/run_output.hpp"
#include "plugin_host/plugin_registry.hpp"
#include "sim/checkpoints.hpp"
#include "sim/plugin_accounting.hpp"
#include "sim/run_signals.hpp"
#include "sim/scene_builder.hpp"
#include "sim/stability_guard.hpp"

namespace granula::kernel {

namespace {

using Clock = std::chrono::steady_clock;

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const auto total = static_cast<long long>(s + 0.5);
  return fmt::format("{:02d}:{:02d}:{:02d}", total / 3600, (total / 60) % 60, total % 60);
}

nlohmann::json make_summary(Simulation& sim, const Accounting& accounting, double wall, double timed_wall,
                            std::uint64_t timed_particle_steps, std::uint64_t warmup, int threads, std::size_t n_initial) {
  nlohmann::json s;
  s["status"] = "completed";
  s["steps"] = sim.step_index();
  s["simulated_time"] = sim.time();
  s["wall_time_s"] = wall;
  s["threads"] = threads;
  s["n_particles"] = sim.store().size();
  s["n_particles_initial"] = n_initial;
  s["particles_lost"] = sim.particles_lost();
  s["warmup_steps"] = warmup;
  s["timed_steps"] = sim.step_index() > warmup ? sim.step_index() - warmup : 0;
  s["timed_wall_time_s"] = timed_wall;
  s["particle_steps_per_s"] = timed_wall > 0 ? static_cast<double>(timed_particle_steps) / timed_wall : 0.0;
  s["neighbor_rebuilds"] = sim.neighbors().rebuild_count();
  s["inner_list_rebuilds"] = sim.neighbors().inner_rebuild_count();
  s["wall_candidate_rebuilds"] = sim.walls().rebuild_count();
  // List sizes at the end: entries per particle say what each step's scans cost.
  const double n_now = std::max<double>(1.0, static_cast<double>(sim.store().size()));
  s["neighbor_entries_per_particle"] = static_cast<double>(sim.neighbors().size()) / n_now;
  s["inner_entries_per_particle"] = static_cast<double>(sim.neighbors().inner_neighbors().size()) / n_now;
  s["wall_candidates_per_particle"] = static_cast<double>(sim.walls().candidate_stats().entries) / n_now;
  // Batch sizes over the run: the pairs and wall contacts the force plugins saw.
  const double p_steps = std::max<double>(1.0, static_cast<double>(sim.particle_steps()));
  s["pair_batch_per_particle"] = static_cast<double>(sim.pair_batch_total()) / p_steps;
  s["wall_batch_per_particle"] = static_cast<double>(sim.wall_batch_total()) / p_steps;
  const auto& st = sim.stage_times();
  s["stages_s"] = {{"sources", st.sources},       {"integration", st.integration},     {"neighbor", st.neighbor},
                   {"pair_geometry", st.pair_geometry}, {"wall_contacts", st.wall_contacts}, {"scatter", st.scatter},
                   {"processes", st.processes},   {"output", st.output},
                   {"stability_guard", st.stability_guard}};
  s["plugins"] = plugins_json(accounting);
  s["accounting"] = accounting_json(accounting);
  nlohmann::json ts = nlohmann::json::array();
  for (const auto& f : sim.time_step_findings())
    ts.push_back({{"source", f.source}, {"what", f.what}, {f.is_limit ? "dt_limit_s" : "time_scale_s", f.dt_limit}});
  s["time_step"] = ts;
  // The last row of timeseries.csv, by name: what plugins counted over the run
  // (droplets lost, gas samples clamped to a grid, ...) without reading the CSV.
  nlohmann::json final_values = nlohmann::json::object();
  const ObservableTable& obs = sim.observe();
  for (std::size_t k = 0; k < obs.names.size(); ++k) final_values[obs.names[k]] = obs.values[k];
  s["observables"] = final_values;
  return s;
}

}  // namespace

namespace {

int resolve_threads(const LoadedConfig& config, const RunOptions& options) {
  const int requested = options.threads >= 0 ? options.threads : config.doc.at("run").at("threads").get<int>();
  return requested > 0 ? requested : omp_get_num_procs();
}

}  // namespace

int run_simulation(const LoadedConfig& config, const RunOptions& options, PluginRegistry& registry) {
  const int threads = resolve_threads(config, options);
  omp_set_num_threads(threads);
  const bool restart = !options.restart_dir.empty();
  if (restart && !options.out_dir.empty() &&
      std::filesystem::weakly_canonical(options.out_dir) != std::filesystem::weakly_canonical(options.restart_dir))
    throw std::runtime_error(fmt::format("--restart {} continues the run in that folder; --out {} names another",
                                         options.restart_dir.string(), options.out_dir.string()));
  const std::filesystem::path out_dir =
      restart ? options.restart_dir
      : options.out_dir.empty() ? config.base_dir / config.doc.at("output").at("dir").get<std::string>() : options.out_dir;
  const FolderPolicy policy = restart ? FolderPolicy::kRestart : options.overwrite ? FolderPolicy::kOverwrite : FolderPolicy::kNew;
  // A folder with an earlier run is refused before the scene is built.
  if (policy == FolderPolicy::kNew && !earlier_run_files(out_dir).empty()) prepare_run_folder(out_dir, policy);
  const std::uint64_t warmup = config.doc.at("run").at("warmup_steps").get<std::uint64_t>();
  const CheckpointSettings checkpoints = read_checkpoint_settings(config.doc);
  const std::uint64_t config_hash = config_identity(config.doc);
  LoadedCheckpoint resumed;
  if (restart) resumed = load_newest_checkpoint(out_dir, config_hash);

  SceneOptions scene;
  scene.threads = threads;
  scene.progress = options.progress;
  scene.output_dir = out_dir.string();
  const auto build_start = Clock::now();
  std::unique_ptr<Simulation> sim = build_scene(config, registry, scene);
  const std::size_t n_initial = sim->store().size();
  spdlog::info("scene ready: {} particles, {} walls ({} elements), {} plugins, {} threads, set up in {:.2f} s", n_initial,
               sim->walls().wall_count(), sim->walls().element_count(), sim->plugins().size(), threads,
               std::chrono::duration<double>(Clock::now() - build_start).count());
  const SimulationSettings& s = sim->settings();
  ObservableMeans means;  // the dimensionless numbers' time means, for the accounting
  std::int32_t frame = 0;
  if (restart) {
    try {
      sim->restore_state(resumed.data);
      restore_run_state(resumed, means);
    } catch (const CheckpointError&) {
      throw;
    } catch (const std::exception& e) {
      throw CheckpointError(fmt::format("{}: does not fit this scene: {}", resumed.file.string(), e.what()));
    }
    if (sim->step_index() > s.steps)
      throw CheckpointError(fmt::format("{}: taken at step {}, past this run's end at step {}", resumed.file.string(),
                                        sim->step_index(), s.steps));
    if (resumed.counters.threads != threads)
      spdlog::warn("the checkpoint was written by a run on {} threads, this one has {}: it continues correctly but not "
                   "bitwise identical to an uninterrupted run",
                   resumed.counters.threads, threads);
    frame = resumed.counters.frame;
    spdlog::info("continuing from {} at step {} (t = {:.6g} s)", resumed.file.string(), sim->step_index(), sim->time());
  }

  // Everything is validated and built: only now does the output folder appear.
  RunOutput out(out_dir, config.doc, s.contact_log, policy, restart ? &resumed.counters.files : nullptr);
  if (!restart) {
    const ObservableTable& initial = sim->observe();
    out.write_timeseries_header(initial.names);
    out.write_timeseries_row(sim->step_index(), sim->time(), initial.values);
    means.add(initial.values);
    sim->write_outputs(frame++, false);
    out.flush();
  }

  InterruptGuard interrupts;
  const auto start = Clock::now();
  auto last_progress = start;
  auto last_checkpoint = start;
  const std::uint64_t first_step = sim->step_index();
  const std::uint64_t first_particle_steps = sim->particle_steps();
  Clock::time_point timed_start = start;  // moved to the end of the warm-up
  std::uint64_t timed_ps_start = sim->particle_steps();
  // Steps between outputs (the schema keeps output.interval > 0).
  const std::uint64_t output_every =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(s.output_interval / s.dt)));
  // A failure in the loop (the stability guard, or any error) leaves what was
  // written valid and writes the failing state: its time-series row, the
  // ended contacts, the writers' last frame, particles_failed.csv. A guard
  // trip asks for it before its diagnosis (docs/stability.md).
  bool failed_state_written = false;
  const auto attempt = [](const char* what, auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      spdlog::error("writing {} of the failed run failed: {}", what, e.what());
    }
  };
  const auto write_failed_state = [&](std::uint64_t step, double time) {
    failed_state_written = true;
    attempt("the time-series row", [&] {
      if (out.last_row_step() != static_cast<std::int64_t>(step))
        out.write_timeseries_row(step, time, sim->observe().values);
    });
    attempt("contacts.csv", [&] { out.write_contacts(sim->take_ended_contacts()); });
    attempt("the writers' last frame", [&] { sim->write_outputs(frame, true); });
    attempt("particles_failed.csv", [&] { out.write_particles_failed(*sim); });
    attempt("timeseries.csv and contacts.csv", [&] { out.flush(); });
  };
  sim->on_stability_trip([&](const StabilityFailure& f) { write_failed_state(f.step, f.time); });
  std::exception_ptr failure;
  int interrupted_by = 0;
  std::filesystem::path last_checkpoint_file;
  const auto checkpoint = [&] {
    out.flush();
    last_checkpoint_file =
        write_checkpoint(out_dir, *sim, {frame, out.resume_point(), threads}, means, config_hash, checkpoints.keep);
    last_checkpoint = Clock::now();
    spdlog::debug("checkpoint {} written", last_checkpoint_file.string());
  };
  try {
    while (sim->step_index() < s.steps) {
      sim->step();
      const std::uint64_t k = sim->step_index();
      if (k == warmup) {
        timed_start = Clock::now();
        timed_ps_start = sim->particle_steps();
      }
      if (k % output_every == 0 || k == s.steps) {
        const ObservableTable& row = sim->observe();
        out.write_timeseries_row(k, sim->time(), row.values);
        means.add(row.values);
        out.write_contacts(sim->take_ended_contacts());
        if (k % output_every == 0) sim->write_outputs(frame++, false);
        out.flush();
      }
      interrupted_by = InterruptGuard::received();
      if (k < s.steps) {
        const bool by_steps = checkpoints.every_steps > 0 && k % checkpoints.every_steps == 0;
        const bool by_time = checkpoints.every_seconds > 0 &&
                             std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= checkpoints.every_seconds;
        if (by_steps || by_time || interrupted_by) checkpoint();
        if (interrupted_by) break;
      }
      if (s.progress && s.progress_interval_s > 0) {
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() >= s.progress_interval_s) {
          last_progress = now;
          const double elapsed = std::chrono::duration<double>(now - start).count();
          const double rate = static_cast<double>(k - first_step) / elapsed;
          spdlog::info("step {}/{} ({:.1f}%)  t = {:.6g} s  {:.4g} steps/s  {:.3g} M particle-steps/s  left {}", k,
                       s.steps, 100.0 * static_cast<double>(k) / static_cast<double>(s.steps), sim->time(), rate,
                       static_cast<double>(sim->particle_steps() - first_particle_steps) / elapsed / 1e6,
                       format_duration(static_cast<double>(s.steps - k) / rate));
        }
      }
    }
    // The end of the run: a signal on the last step changes nothing.
    if (sim->step_index() >= s.steps) interrupted_by = 0;
    if (interrupted_by) {
      // The writers close their series (a .pvd stays valid); the checkpoint
      // holds their state from before, so a restart writes this frame again.
      sim->write_outputs(frame, true);
      out.write_contacts(sim->take_ended_contacts());
    } else {
      sim->write_outputs(frame, true);
      out.write_contacts(sim->take_ended_contacts());
      out.write_particles_final(*sim);
    }
    out.close();
  } catch (const StabilityError& e) {
    failure = std::current_exception();
    out.set_failure(e.what(), failure_record(e.failure()), sim->step_index(), sim->time());
  } catch (const std::exception& e) {
    failure = std::current_exception();
    if (!failed_state_written) write_failed_state(sim->step_index(), sim->time());
    out.set_failure(e.what(), {{"kind", "error"}, {"step", sim->step_index()}, {"time", sim->time()}},
                    sim->step_index(), sim->time());
  }
  const auto end = Clock::now();
  const double wall = std::chrono::duration<double>(end - start).count();
  const double timed_wall = std::chrono::duration<double>(end - timed_start).count();
  const Accounting accounting = account(*sim, wall, sim->settings().min_force_share, means);
  nlohmann::json summary =
      make_summary(*sim, accounting, wall, timed_wall, sim->particle_steps() - timed_ps_start, warmup, threads, n_initial);
  if (restart) summary["restarted_from"] = {{"checkpoint", resumed.file.string()}, {"step", resumed.data.step}};
  // Without a config name the run was the default scene: `granula run --restart DIR`.
  const std::string how_to_continue =
      options.config_name.empty() ? fmt::format("granula run --restart {}", out_dir.string())
                                  : fmt::format("granula run {} --restart {}", options.config_name, out_dir.string());
  if (interrupted_by && !failure) {
    summary["status"] = "interrupted";
    summary["signal"] = interrupted_by == SIGINT ? "SIGINT" : interrupted_by == SIGTERM ? "SIGTERM" : std::to_string(interrupted_by);
    summary["checkpoint"] = last_checkpoint_file.string();
    summary["continue_with"] = how_to_continue;
  }
  out.write_summary(summary);
  log_accounting(accounting);
  if (failure) {
    spdlog::warn("run failed at step {}; the output so far and the failing state (particles_failed.csv) are in {}",
                 sim->step_index(), out_dir.string());
    std::rethrow_exception(failure);
  }
  if (interrupted_by) {
    spdlog::error("interrupted by {} at step {} (t = {:.6g} s); checkpoint {} written; continue with: {}",
                  summary["signal"].get<std::string>(), sim->step_index(), sim->time(), last_checkpoint_file.string(),
                  how_to_continue);
    return kExitInterrupted;
  }
  spdlog::info("done: {} steps, {:.6g} s simulated in {:.2f} s wall; output in {}", sim->step_index(), sim->time(), wall,
               out_dir.string());
  return 0;
}

}  // namespace granula::kernel
