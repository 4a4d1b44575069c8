// SPDX-License-Identifier: MIT
// sensor.film_distribution: the cumulative distribution of the liquid-layer
// thickness over the particles at chosen times (the seed paper's CDFs of h0).
// Eq. 13: h0 = cbrt(3 (V_liq + V_dry) / (4 pi)) - r, V_dry = 4/3 pi r^3 from
// the particle's current (dry) radius, evaluated without cancellation by
// liquid_common/film.hpp. A writer: each requested time is sampled at the
// first output time at or after it (the end of the run counts as one); the
// file is written after the last one, or at the end of the run.
#include <granula/granula.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "liquid_bridges/bridge_state.hpp"
#include "liquid_common/film.hpp"
#include "sensor_common/sensor_output.hpp"

namespace {

using namespace granula;

struct Sample {
  double requested = 0.0, time = 0.0;
  std::vector<double> h0;  // sorted
};

class FilmDistributionSensor final : public Plugin {
 public:
  explicit FilmDistributionSensor(const CreateArgs& args) : log_(args.log) {
    const auto p = parse_params(args);
    file_ = sensor::checked_output_file(param<std::string>(p, "file"), "file");
    times_ = param<std::vector<double>>(p, "times");
    if (times_.empty()) throw std::invalid_argument("params/times: give at least one time");
    for (std::size_t k = 0; k < times_.size(); ++k) {
      if (!(times_[k] >= 0.0))
        throw std::invalid_argument(fmt::format("params/times/{}: must be >= 0, got {}", k, times_[k]));
      if (k > 0 && !(times_[k] > times_[k - 1]))
        throw std::invalid_argument(
            fmt::format("params/times/{}: times must increase: {} after {}", k, times_[k], times_[k - 1]));
    }
  }

  void declare(Declarations& d) override {
    writer::declare_atomic_output(d, "", file_, "file");  // written whole (sensor::write_atomically)
    liquid_ = d.particle_scalar(liquid::kLiquidVolumeField, FieldUse::kRequire, 0.0, "m^3");
  }

  void setup(const SetupContext& ctx) override { slack_ = 0.5 * ctx.dt(); }

  void write(const OutputContext& out) override {
    if (written_) return;
    // Every requested time this output time is the first one at or after.
    while (next_ < times_.size() && out.time >= times_[next_] - slack_) {
      samples_.push_back(sample(out, times_[next_]));
      ++next_;
    }
    if (next_ == times_.size()) write_file(out);
  }

  // The end state is the last output time (timeseries.csv has a row for it):
  // requested times up to it are sampled there.
  void finish(const OutputContext& out) override {
    if (written_) return;
    while (next_ < times_.size() && out.time >= times_[next_] - slack_) {
      samples_.push_back(sample(out, times_[next_]));
      ++next_;
    }
    write_file(out);
  }

  // Checkpoints: which requested times are sampled, and their samples.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    out.write<std::uint64_t>(next_), out.write(written_);
    out.write<std::uint64_t>(samples_.size());
    for (const Sample& s : samples_) out.write(s.requested), out.write(s.time), out.write_vector(s.h0);
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    next_ = static_cast<std::size_t>(in.read<std::uint64_t>()), written_ = in.read<bool>();
    const auto n = in.read<std::uint64_t>();
    if (next_ > times_.size() || n > times_.size())
      throw std::runtime_error(fmt::format("{} samples and {} requested times sampled, this config requests {}", n,
                                           next_, times_.size()));
    samples_.assign(static_cast<std::size_t>(n), Sample{});
    for (Sample& s : samples_) s.requested = in.read<double>(), s.time = in.read<double>(), in.read_vector(s.h0);
  }

 private:
  Sample sample(const OutputContext& out, double requested) const {
    const ParticleView& p = out.particles;
    const double* v_liq = p.scalar(liquid_);
    Sample s;
    s.requested = requested;
    s.time = out.time;
    s.h0.resize(p.size);
    for (std::size_t i = 0; i < p.size; ++i)
      s.h0[i] = liquid::particle_film_thickness(v_liq[i], p.radius[i]);  // Eq. 13
    std::sort(s.h0.begin(), s.h0.end());
    return s;
  }

  void write_file(const OutputContext& out) {
    written_ = true;
    std::string text =
        "# sensor.film_distribution: h0 = cbrt(3 (V_liq + V_dry) / (4 pi)) - r (Eq. 13), V_dry = 4/3 pi r^3 from the "
        "current radius; per requested time the particles' h0 sorted, cdf = rank / N (rank 1..N);";
    for (const Sample& s : samples_)
      text += fmt::format(" requested {} s sampled at {} s ({} particles);", s.requested, s.time, s.h0.size());
    for (std::size_t k = next_; k < times_.size(); ++k) text += fmt::format(" requested {} s not reached;", times_[k]);
    text.back() = '\n';
    text += "requested_time,time,h0,cdf\n";
    for (const Sample& s : samples_) {
      const double n = static_cast<double>(s.h0.size());
      for (std::size_t r = 0; r < s.h0.size(); ++r) {
        sensor::put_number(text, s.requested);
        text += ',';
        sensor::put_number(text, s.time);
        text += ',';
        sensor::put_number(text, s.h0[r]);
        text += ',';
        sensor::put_number(text, static_cast<double>(r + 1) / n);
        text += '\n';
      }
    }
    sensor::write_atomically(sensor::output_root(out.output_dir), file_, text);
    log_.info("film thickness distributions at {} of {} requested times written to {}", samples_.size(), times_.size(),
              file_);
    samples_.clear();
    samples_.shrink_to_fit();
  }

  Log log_;
  std::string file_;
  std::vector<double> times_;
  ParticleScalarId liquid_;
  double slack_ = 0.0;
  std::size_t next_ = 0;  // the first requested time not yet sampled
  std::vector<Sample> samples_;
  bool written_ = false;
};

}  // namespace

GRANULA_PLUGIN(FilmDistributionSensor, "sensor.film_distribution", "1.0.0", granula::kRoleWriter,
               "Cumulative distribution of the liquid-layer thickness h0 (Eq. 13) at chosen times; "
               "film_thickness_cdf.csv")
