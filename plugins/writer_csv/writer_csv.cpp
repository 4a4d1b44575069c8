// SPDX-License-Identifier: MIT
// writer.csv: plain CSV output, in one of two modes.
//   particles:   one particles_<frame>.csv per written frame (granula/particle_csv.hpp)
//   observables: one time series, a row per written frame: step,time,<observables>
// Numbers carry 17 significant digits, so every double reads back exactly.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "atomic_file.hpp"  // this and the other two: shared with writer.vtk (see CMakeLists.txt)
#include "frame_schedule.hpp"
#include "granula/granula.hpp"
#include "granula/particle_csv.hpp"
#include "output_path.hpp"

namespace {

class WriterCsv final : public granula::Plugin {
 public:
  explicit WriterCsv(const granula::CreateArgs& args) : log_(args.log) {
    const nlohmann::json params = granula::parse_params(args);
    const auto mode = granula::param<std::string>(params, "mode");
    const auto every = granula::param<std::int64_t>(params, "every");
    subdirectory_ = granula::writer::checked_relative_path(granula::param<std::string>(params, "subdirectory"),
                                                            "subdirectory", true);
    file_name_ = granula::writer::checked_relative_path(granula::param<std::string>(params, "file"), "file", false);
    columns_ = granula::param<std::vector<std::string>>(params, "columns");
    if (every < 1) throw std::invalid_argument(fmt::format("params/every: expected an integer >= 1, got {}", every));
    schedule_ = granula::writer::FrameSchedule(every);
    if (mode == "particles") {
      observables_mode_ = false;
    } else if (mode == "observables") {
      observables_mode_ = true;
    } else {
      throw std::invalid_argument(fmt::format("params/mode: expected \"particles\" or \"observables\", got \"{}\"", mode));
    }
    // A column list in particles mode would be silently ignored: refuse it.
    if (!observables_mode_ && !columns_.empty()) {
      throw std::invalid_argument(fmt::format(
          "params/columns: only used with mode \"observables\", got {} names with mode \"particles\"", columns_.size()));
    }
  }

  ~WriterCsv() override { close(); }

  // The files this instance writes, so the kernel can refuse a name that
  // another writer or the kernel itself writes too.
  void declare(granula::Declarations& d) override {
    if (observables_mode_) {
      d.output_file(file_name_.c_str(), "file");  // one file, appended row by row
    } else {
      granula::writer::declare_atomic_output(d, subdirectory_, "particles_*.csv", "subdirectory");
    }
  }

  void write(const granula::OutputContext& out) override {
    const std::int32_t frame = schedule_.on_write(out);
    if (frame != granula::writer::FrameSchedule::kSkip) write_frame(out, frame);
  }

  // The end state, unless it is already written (see frame_schedule.hpp).
  void finish(const granula::OutputContext& out) override {
    const std::int32_t frame = schedule_.on_finish(out);
    if (frame != granula::writer::FrameSchedule::kSkip) write_frame(out, frame);
    close();
  }

  // Checkpoints: the schedule and, in observables mode, the series' length,
  // so a continued run cuts the file there and appends (no gap, no duplicate).
  int state_version() const override { return 1; }
  void save_state(granula::StateWriter& out) const override {
    schedule_.save(out);
    out.write(created_);
    out.write<std::int64_t>(series_ ? std::ftell(series_) : -1);
  }
  void restore_state(granula::StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error(fmt::format("state version {}, this build reads 1", version));
    schedule_.restore(in);
    created_ = in.read<bool>();
    resume_at_ = in.read<std::int64_t>();
  }

 private:
  void write_frame(const granula::OutputContext& out, std::int32_t frame) {
    const std::filesystem::path root(out.output_dir ? out.output_dir : ".");
    if (observables_mode_) {
      write_observables(out, root);
    } else {
      write_particles(out, root, frame);
    }
  }

  void write_particles(const granula::OutputContext& out, const std::filesystem::path& root, std::int32_t frame) {
    const std::filesystem::path dir = root / subdirectory_;
    if (!created_) {
      std::filesystem::create_directories(dir);
      created_ = true;
      log_.info("writing particle CSV files to {}", dir.string());
    }
    granula::writer::AtomicFile file(dir / fmt::format("particles_{:06d}.csv", frame));
    try {
      granula::write_particle_csv(file.get(), out);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file.path().string() + ": " + e.what());
    }
    file.commit();
  }

  // Picks the columns on the first row: the kernel fixes the observables during
  // declare(), before any output.
  void open_series(const granula::OutputContext& out, const std::filesystem::path& root) {
    std::vector<std::string> available(out.observable_names, out.observable_names + out.n_observables);
    const std::vector<std::string> wanted = columns_.empty() ? available : columns_;
    indices_.clear();
    for (std::size_t c = 0; c < wanted.size(); ++c) {
      const auto it = std::find(available.begin(), available.end(), wanted[c]);
      if (it == available.end()) {
        std::string list;
        for (const std::string& name : available) list += (list.empty() ? "" : ", ") + name;
        throw std::invalid_argument(fmt::format("params/columns/{}: unknown observable \"{}\"; available: {}", c,
                                                wanted[c], list.empty() ? "(none)" : list));
      }
      indices_.push_back(static_cast<std::int32_t>(it - available.begin()));
    }
    n_observables_ = out.n_observables;
    path_ = root / file_name_;
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    if (resume_at_ >= 0) {
      // A restart: the series so far stays, cut where the checkpoint was taken.
      std::error_code ec;
      const auto size = std::filesystem::file_size(path_, ec);
      if (ec || size < static_cast<std::uintmax_t>(resume_at_))
        throw std::runtime_error(fmt::format("cannot continue {}: it is shorter than the {} bytes it had at the checkpoint",
                                             path_.string(), resume_at_));
      std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(resume_at_));
      series_ = std::fopen(path_.c_str(), "ab");
      if (!series_) throw std::runtime_error(fmt::format("cannot open {} for appending", path_.string()));
      resume_at_ = -1;
      return;
    }
    series_ = std::fopen(path_.c_str(), "wb");
    if (!series_) throw std::runtime_error(fmt::format("cannot open {} for writing", path_.string()));
    log_.info("writing observables ({} columns) to {}", wanted.size(), path_.string());
    row_ = "step,time";
    for (const std::string& name : wanted) row_ += "," + name;
    row_ += "\n";
    put_row();
  }

  void write_observables(const granula::OutputContext& out, const std::filesystem::path& root) {
    if (!series_) open_series(out, root);
    if (out.n_observables != n_observables_) {
      throw std::runtime_error(fmt::format("writer.csv: the run had {} observables at the first output and {} now",
                                           n_observables_, out.n_observables));
    }
    row_.clear();
    auto it = std::back_inserter(row_);
    fmt::format_to(it, "{},{:.17g}", out.step, out.time);
    for (const std::int32_t k : indices_) fmt::format_to(it, ",{:.17g}", out.observable_values[k]);
    row_ += '\n';
    put_row();
  }

  // One fwrite and a flush per row: a run that stops leaves every finished row.
  void put_row() {
    if (std::fwrite(row_.data(), 1, row_.size(), series_) != row_.size() || std::fflush(series_) != 0) {
      throw std::runtime_error(fmt::format("cannot write {}", path_.string()));
    }
  }

  void close() {
    if (series_) std::fclose(series_);
    series_ = nullptr;
  }

  granula::Log log_;
  bool observables_mode_ = false;
  granula::writer::FrameSchedule schedule_{1};
  std::string subdirectory_;
  std::string file_name_;
  std::vector<std::string> columns_;
  bool created_ = false;
  // Observables mode.
  std::filesystem::path path_;
  std::FILE* series_ = nullptr;
  std::int64_t resume_at_ = -1;  // a restart: the series' length at the checkpoint, until it is reopened
  std::vector<std::int32_t> indices_;
  std::int32_t n_observables_ = 0;
  std::string row_;
};

}  // namespace

GRANULA_PLUGIN(WriterCsv, "writer.csv", "1.0.0", granula::kRoleWriter,
               "CSV output: particle tables per frame, or a time series of observables")
