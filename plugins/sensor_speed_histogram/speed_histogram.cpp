// SPDX-License-Identifier: MIT
// sensor.speed_histogram: the distribution of particle speeds |v| over the
// output times in a window [start, stop] (histogram.hpp). A writer: every
// output time in the window adds each particle's speed once; the file is
// written when the window closes, or at the end of the run.
#include <granula/granula.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sensor_common/sensor_output.hpp"
#include "sensor_speed_histogram/histogram.hpp"

namespace {

using namespace granula;

class SpeedHistogramSensor final : public Plugin {
 public:
  explicit SpeedHistogramSensor(const CreateArgs& args) : log_(args.log) {
    const auto p = parse_params(args);
    file_ = sensor::checked_output_file(param<std::string>(p, "file"), "file");
    sampling_ = sensor::WindowedSampling(sensor::window_from(p));
    const bool has_edges = p.contains("edges"), has_bins = p.contains("bins"), has_max = p.contains("max_speed");
    if (has_edges && (has_bins || has_max)) {
      throw std::invalid_argument(fmt::format(
          "params: give either edges or bins and max_speed, not both; found edges and {}", has_bins && has_max
                                                                                               ? "bins and max_speed"
                                                                                           : has_bins ? "bins"
                                                                                                      : "max_speed"));
    }
    std::vector<double> edges;
    if (has_edges) {
      edges = param<std::vector<double>>(p, "edges");
      sensor::Histogram::check_edges(edges, "edges");
    } else {
      if (!has_bins || !has_max) {
        throw std::invalid_argument(
            fmt::format("params: give bins and max_speed (equal bins on [0, max_speed)), or edges; "
                        "found {}",
                        has_bins  ? "bins without max_speed"
                        : has_max ? "max_speed without bins"
                                  : "neither"));
      }
      edges = sensor::Histogram::equal_edges(param<std::int64_t>(p, "bins"), param<double>(p, "max_speed"));
    }
    histogram_ = sensor::Histogram(std::move(edges));
  }

  // The file, written whole under a temporary name (sensor::write_atomically).
  void declare(Declarations& d) override { writer::declare_atomic_output(d, "", file_, "file"); }

  void setup(const SetupContext& ctx) override { sampling_.set_slack(0.5 * ctx.dt()); }

  void write(const OutputContext& out) override {
    switch (sampling_.on_write(out)) {
      case sensor::WindowedSampling::Action::kSample:
        for (std::size_t i = 0; i < out.particles.size; ++i) histogram_.add(norm(out.particles.velocity[i]));
        break;
      case sensor::WindowedSampling::Action::kClose:
        write_file(out);
        break;
      case sensor::WindowedSampling::Action::kSkip:
        break;
    }
  }

  void finish(const OutputContext& out) override {
    if (sampling_.on_finish()) write_file(out);
  }

  // Checkpoints: the sampling window's progress and the counts so far.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override { sampling_.save(out), histogram_.save(out); }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    sampling_.restore(in);
    histogram_.restore(in);
  }

 private:
  void write_file(const OutputContext& out) {
    const sensor::Histogram& h = histogram_;
    const double n = static_cast<double>(h.total());
    std::string text = fmt::format(
        "# sensor.speed_histogram: samples={} (particle speeds) {}; bins [bin_low, bin_high); the last row "
        "(bin_high=inf) counts speeds >= {} m/s (overflow){}\n",
        h.total(), sampling_.summary(), h.edges().back(),
        h.edges().front() > 0.0 ? fmt::format(", the first (bin_low=0) those below {} m/s", h.edges().front()) : "");
    text += "bin_low,bin_high,count,fraction,probability_density\n";
    const auto row = [&](double lo, double hi, std::uint64_t count) {
      const double c = static_cast<double>(count);
      sensor::put_number(text, lo);
      text += ',';
      sensor::put_number(text, hi);
      text += fmt::format(",{},", count);
      sensor::put_number(text, n > 0 ? c / n : 0.0);
      text += ',';
      sensor::put_number(text, std::isinf(hi) ? std::nan("") : n > 0 ? c / (n * (hi - lo)) : 0.0);
      text += '\n';
    };
    if (h.edges().front() > 0.0) row(0.0, h.edges().front(), h.underflow());
    for (std::size_t k = 0; k < h.bins(); ++k) row(h.edges()[k], h.edges()[k + 1], h.bin(k));
    row(h.edges().back(), std::numeric_limits<double>::infinity(), h.overflow());
    sensor::write_atomically(sensor::output_root(out.output_dir), file_, text);
    log_.info("{} speeds from {} output times in {} s written to {}", h.total(), sampling_.samples(),
              sampling_.window().text(), file_);
  }

  Log log_;
  std::string file_;
  sensor::WindowedSampling sampling_;
  sensor::Histogram histogram_;
};

}  // namespace

GRANULA_PLUGIN(SpeedHistogramSensor, "sensor.speed_histogram", "1.0.0", granula::kRoleWriter,
               "Particle speed distribution over the output times of a time window; speed_histogram.csv")
