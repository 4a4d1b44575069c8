// SPDX-License-Identifier: MIT
// sensor.contact_duration: how long particle-particle contacts last, solid
// (overlap) and, for wet contacts, until the liquid bridge ruptures
// (contact_tracker.hpp). A process (after_forces) that follows each
// overlapping pair in its own pair history and holds the pair in the batch
// while it does, so that it sees the end; and a writer, for the file: ended
// contacts are streamed to <file>.part at output times and the whole file is
// written under its final name at finish().
//
// The bridge is read from liquid.bridges' own pair history: declaring a pair
// history of the same name and layout returns the same field
// (kernel/core/history_store.cpp, add_field), so the two plugins share it
// without knowing each other. Without liquid.bridges the field stays zero.
#include <granula/granula.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "liquid_bridges/bridge_state.hpp"
#include "sensor_common/sensor_output.hpp"
#include "sensor_contact_duration/contact_tracker.hpp"

namespace {

using namespace granula;
using sensor::ContactRecordLayout;

// A followed pair may open by what its partners travel in a few steps before
// the sensor sees it apart and lets it go: the lists must still hold it then.
constexpr double kMotionSteps = 4.0;
// Rows kept in memory before they are appended to the .part file anyway.
constexpr std::size_t kFlushRows = std::size_t{1} << 16;
constexpr const char* kId = "sensor.contact_duration";

struct Row {
  std::uint64_t i = 0, j = 0;  // particle ids
  sensor::EndedInteraction e;
};

class ContactDurationSensor final : public Plugin {
 public:
  explicit ContactDurationSensor(const CreateArgs& args)
      : log_(args.log), suffix_(sensor::instance_suffix(args.instance_name, kId)) {
    const auto p = parse_params(args);
    file_ = sensor::checked_output_file(param<std::string>(p, "file"), "file");
    window_ = sensor::window_from(p);
    read_bridges_ = param<bool>(p, "bridges");
  }

  ~ContactDurationSensor() override {
    if (part_) std::fclose(part_);
  }

  void declare(Declarations& d) override {
    // The rows gather in <file>.part while the run goes on; finish() writes
    // the file whole (with its header) under a temporary name.
    writer::declare_atomic_output(d, "", file_, "file");
    d.output_file((file_ + ".part").c_str(), "file");
    // One record field per instance (two instances: two windows).
    record_ = d.pair_history(("contact_duration" + suffix_).c_str(), ContactRecordLayout::kWidth,
                             /*antisymmetric=*/false);
    static_assert(ContactRecordLayout::kState == 0, "the hold reads the first value of the record");
    d.hold_pairs(record_);
    if (read_bridges_) {
      bridge_ = d.pair_history(liquid::kBridgeHistory, liquid::BridgeLayout::kWidth, /*antisymmetric=*/false);
    }
    obs_solid_ = d.observable(("mean_contact_duration" + suffix_).c_str(), "s");
    obs_interaction_ = d.observable(("mean_interaction_duration" + suffix_).c_str(), "s");
    obs_ended_ = d.observable(("contacts_ended" + suffix_).c_str(), "1");
    obs_impact_ = d.observable(("mean_impact_speed" + suffix_).c_str(), "m/s");
  }

  void setup(const SetupContext& ctx) override {
    window_.slack = 0.5 * ctx.dt();
    output_dir_ = sensor::output_root(ctx.output_dir());
    rows_.reserve(1024);
  }

  double held_range() const override { return held_range_; }

  void after_forces(const StepContext& ctx, const PairBatch& pairs, const WallBatch& /*walls*/,
                    ParticleEditor& /*editor*/) override {
    using L = ContactRecordLayout;
    // Contacts present at the start begin at t = 0, not a step before it.
    const double dt = ctx.step == 0 ? 0.0 : ctx.dt;
    std::size_t seen = 0, following = 0;
    double reach = 0.0;
    for (std::size_t k = 0; k < pairs.size; ++k) {
      const std::int32_t s = pairs.slot[k];
      double* rec = pairs.history.slot(record_, s);
      const double gap = pairs.gap[k];
      // Most entries: not followed and not overlapping.
      if (rec[L::kState] == 0.0 && !(gap < 0.0)) continue;
      seen += rec[L::kState] != 0.0;
      const double v_n = dot(pairs.v_rel[k], pairs.normal[k]);
      sensor::BridgeView bridge;
      if (bridge_.valid()) {
        const double* b = pairs.history.slot(bridge_, s);
        bridge = {b[liquid::BridgeLayout::kVolume], b[liquid::BridgeLayout::kRuptureDistance]};
      }
      Row row;
      if (sensor::track_pair(rec, gap, v_n, bridge, ctx.time, dt, row.e)) {
        row.i = ctx.particles.id[pairs.i[k]];
        row.j = ctx.particles.id[pairs.j[k]];
        add(row);
      } else if (rec[L::kState] != 0.0) {
        ++following;
        reach = std::max(reach, std::max(gap, 0.0) + kMotionSteps * ctx.dt * norm(pairs.v_rel[k]));
      }
    }
    // Followed pairs the kernel no longer hands over: a partner left the
    // domain, or the pair left the lists in one step. Their records are gone.
    if (seen < following_) {
      lost_ += following_ - seen;
      if (!warned_lost_) {
        log_.warn(
            "{} followed contacts vanished from the batch without ending (a partner left the domain?); they are "
            "counted as lost and not reported",
            following_ - seen);
        warned_lost_ = true;
      }
    }
    following_ = following;
    held_range_ = reach;
    if (rows_.size() >= kFlushRows) flush(output_dir_);
  }

  void observe(const StepContext& /*ctx*/, ObservableSink& sink) override {
    const double n = static_cast<double>(ended_);
    sink.set(obs_solid_, ended_ > 0 ? solid_sum_ / n : 0.0);
    sink.set(obs_interaction_, ended_ > 0 ? interaction_sum_ / n : 0.0);
    sink.set(obs_ended_, n);
    sink.set(obs_impact_, ended_ > 0 ? impact_sum_ / n : 0.0);
  }

  // The output folder is the one setup() named (SetupContext::output_dir).
  void write(const OutputContext& /*out*/) override { flush(output_dir_); }

  void finish(const OutputContext& /*out*/) override {
    flush(output_dir_);
    const std::filesystem::path part = part_path(output_dir_);
    if (part_) {
      std::fclose(part_);
      part_ = nullptr;
    }
    std::string head = fmt::format(
        "# sensor.contact_duration: particle-particle contacts that started in {} s; ended {} (wet {}); still "
        "followed at the end of the run (not listed) {}; lost {}\n",
        window_.text(), ended_, wet_, following_, lost_);
    head +=
        "i,j,t_start,t_end_solid,t_end_interaction,solid_duration,interaction_duration,wet,overlaps,impact_speed\n";
    const std::filesystem::path path = output_dir_ / file_;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    writer::AtomicFile file(path);
    file.write(head);
    if (std::FILE* in = std::fopen(part.c_str(), "rb")) {
      std::vector<char> buffer(std::size_t{1} << 20);
      std::size_t got = 0;
      while ((got = std::fread(buffer.data(), 1, buffer.size(), in)) > 0) file.write(buffer.data(), got);
      std::fclose(in);
    }
    file.commit();
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    log_.info("{} contacts ended in the window (wet {}), mean solid duration {:.4g} s, mean interaction {:.4g} s; {}",
              ended_, wet_, ended_ ? solid_sum_ / static_cast<double>(ended_) : 0.0,
              ended_ ? interaction_sum_ / static_cast<double>(ended_) : 0.0, path.string());
  }

  // Checkpoints: the followed pairs' reach (it sizes the lists), the counts
  // and sums, the rows not yet in <file>.part and the .part's length.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    static_assert(std::is_trivially_copyable_v<Row>);
    out.write(held_range_), out.write<std::uint64_t>(following_), out.write(lost_), out.write(warned_lost_);
    out.write(ended_), out.write(wet_), out.write(solid_sum_), out.write(interaction_sum_), out.write(impact_sum_);
    out.write_vector(rows_);
    out.write<std::int64_t>(part_ ? std::ftell(part_) : (resume_part_ >= 0 ? resume_part_ : -1));
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    held_range_ = in.read<double>(), following_ = static_cast<std::size_t>(in.read<std::uint64_t>());
    lost_ = in.read<std::uint64_t>(), warned_lost_ = in.read<bool>();
    ended_ = in.read<std::uint64_t>(), wet_ = in.read<std::uint64_t>();
    solid_sum_ = in.read<double>(), interaction_sum_ = in.read<double>(), impact_sum_ = in.read<double>();
    in.read_vector(rows_);
    resume_part_ = in.read<std::int64_t>();
  }

 private:
  // A restart whose checkpoint had rows in <file>.part: the .part cut to that
  // length, or rebuilt from <file> if the interrupted run's finish() merged it
  // there (everything after its two header lines).
  void reopen_part(const std::filesystem::path& part, const std::filesystem::path& root) {
    std::error_code ec;
    const auto need = static_cast<std::uintmax_t>(resume_part_);
    if (!std::filesystem::exists(part, ec)) {
      const std::filesystem::path merged = root / file_;
      std::FILE* in = std::fopen(merged.c_str(), "rb");
      if (!in) throw std::runtime_error(fmt::format("cannot continue {}: neither it nor {} exists", part.string(), merged.string()));
      std::string text;
      std::vector<char> buffer(std::size_t{1} << 16);
      std::size_t got = 0;
      while ((got = std::fread(buffer.data(), 1, buffer.size(), in)) > 0) text.append(buffer.data(), got);
      std::fclose(in);
      std::size_t body = 0;
      for (int line = 0; line < 2 && body != std::string::npos; ++line) {
        body = text.find('\n', body);
        if (body != std::string::npos) ++body;
      }
      if (body == std::string::npos) body = text.size();
      std::FILE* out = std::fopen(part.c_str(), "wb");
      if (!out || std::fwrite(text.data() + body, 1, text.size() - body, out) != text.size() - body || std::fclose(out) != 0)
        throw std::runtime_error(fmt::format("cannot write {}", part.string()));
    }
    if (std::filesystem::file_size(part, ec) < need || ec)
      throw std::runtime_error(fmt::format("cannot continue {}: shorter than the {} bytes it had at the checkpoint",
                                           part.string(), need));
    std::filesystem::resize_file(part, need);
    part_ = std::fopen(part.c_str(), "ab");
    if (!part_) throw std::runtime_error(fmt::format("cannot open {} for appending", part.string()));
    resume_part_ = -1;
  }

  void add(const Row& row) {
    if (!window_.contains(row.e.t_start)) return;
    ++ended_;
    wet_ += row.e.wet;
    solid_sum_ += row.e.t_end_solid - row.e.t_start;
    interaction_sum_ += row.e.t_end_interaction - row.e.t_start;
    impact_sum_ += row.e.impact_speed;
    rows_.push_back(row);
  }

  std::filesystem::path part_path(const std::filesystem::path& root) const {
    std::filesystem::path p = root / file_;
    p += ".part";
    return p;
  }

  // Appends the rows kept so far to <file>.part.
  void flush(const std::filesystem::path& root) {
    if (rows_.empty()) return;
    if (!part_ && resume_part_ >= 0) reopen_part(part_path(root), root);
    if (!part_) {
      const std::filesystem::path part = part_path(root);
      if (part.has_parent_path()) std::filesystem::create_directories(part.parent_path());
      part_ = std::fopen(part.c_str(), "wb");
      if (!part_) throw std::runtime_error(fmt::format("cannot open {} for writing", part.string()));
    }
    text_.clear();
    for (const Row& r : rows_) {
      fmt::format_to(std::back_inserter(text_), "{},{},", r.i, r.j);
      for (const double v : {r.e.t_start, r.e.t_end_solid, r.e.t_end_interaction, r.e.t_end_solid - r.e.t_start,
                             r.e.t_end_interaction - r.e.t_start}) {
        sensor::put_number(text_, v);
        text_ += ',';
      }
      fmt::format_to(std::back_inserter(text_), "{},{},", r.e.wet ? 1 : 0, r.e.overlaps);
      sensor::put_number(text_, r.e.impact_speed);
      text_ += '\n';
    }
    if (std::fwrite(text_.data(), 1, text_.size(), part_) != text_.size() || std::fflush(part_) != 0)
      throw std::runtime_error(fmt::format("cannot write {}", part_path(root).string()));
    rows_.clear();
  }

  Log log_;
  std::string suffix_;  // of the observables and the record (sensor_output.hpp)
  std::string file_;
  sensor::TimeWindow window_;
  bool read_bridges_ = true;
  PairHistoryId record_, bridge_;
  ObservableId obs_solid_, obs_interaction_, obs_ended_, obs_impact_;
  double held_range_ = 0.0;
  std::size_t following_ = 0;  // pairs followed after the last step
  std::uint64_t lost_ = 0;
  bool warned_lost_ = false;
  std::uint64_t ended_ = 0, wet_ = 0;  // in the window
  double solid_sum_ = 0.0, interaction_sum_ = 0.0, impact_sum_ = 0.0;
  std::vector<Row> rows_;  // ended, not yet in the .part file
  std::filesystem::path output_dir_;
  std::FILE* part_ = nullptr;
  std::int64_t resume_part_ = -1;  // a restart: the .part's length at the checkpoint, until it is reopened
  std::string text_;
};

}  // namespace

GRANULA_PLUGIN(ContactDurationSensor, kId, "1.0.0", granula::kRoleProcess | granula::kRoleWriter,
               "Solid and interaction (until bridge rupture) durations of particle-particle contacts; "
               "contact_durations.csv")
