// SPDX-License-Identifier: MIT
// sensor.solid_fraction_rz: the time-averaged solid volume fraction on an
// (r, z) grid about an axis (rz_grid.hpp), as the seed paper maps the bed of
// the rotor granulator. A writer: every output time in [start, stop] adds the
// particles' volumes to their cells; the file is written when the window
// closes, or at the end of the run.
#include <granula/granula.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sensor_common/sensor_output.hpp"
#include "sensor_solid_fraction_rz/rz_grid.hpp"

namespace {

using namespace granula;

Vec3 vec3_param(const nlohmann::json& p, const char* key) {
  const auto v = param<std::array<double, 3>>(p, key);
  return {v[0], v[1], v[2]};
}

class SolidFractionRzSensor final : public Plugin {
 public:
  explicit SolidFractionRzSensor(const CreateArgs& args) : log_(args.log) {
    const auto p = parse_params(args);
    file_ = sensor::checked_output_file(param<std::string>(p, "file"), "file");
    sampling_ = sensor::WindowedSampling(sensor::window_from(p));
    grid_.origin = vec3_param(p, "axis_origin");
    const Vec3 axis = vec3_param(p, "axis");
    const double length = norm(axis);
    if (!(length > 0.0) || !std::isfinite(length))
      throw std::invalid_argument(
          fmt::format("params/axis: must be a non-zero direction, got [{}, {}, {}]", axis.x, axis.y, axis.z));
    grid_.axis = axis / length;
    grid_.r_max = param<double>(p, "r_max");
    grid_.z_min = param<double>(p, "z_min");
    grid_.z_max = param<double>(p, "z_max");
    if (!(grid_.z_max > grid_.z_min))
      throw std::invalid_argument(
          fmt::format("params/z_max: must be > z_min ({} m), got {} m", grid_.z_min, grid_.z_max));
    grid_.nr = param<std::int32_t>(p, "nr");
    grid_.nz = param<std::int32_t>(p, "nz");
    assignment_ = param<std::string>(p, "assignment");
    if (assignment_ == "subsample") {
      resolution_ = param<int>(p, "subsample_resolution");
      points_ = sensor::sphere_points(resolution_);
    } else if (assignment_ != "centre") {
      throw std::invalid_argument(
          fmt::format("params/assignment: expected \"centre\" or \"subsample\", got \"{}\"", assignment_));
    }
    volume_.assign(grid_.cells(), 0.0);
  }

  // The file, written whole under a temporary name (sensor::write_atomically).
  void declare(Declarations& d) override { writer::declare_atomic_output(d, "", file_, "file"); }

  void setup(const SetupContext& ctx) override { sampling_.set_slack(0.5 * ctx.dt()); }

  void write(const OutputContext& out) override {
    switch (sampling_.on_write(out)) {
      case sensor::WindowedSampling::Action::kSample:
        outside_ += sensor::add_particle_volumes(grid_, out.particles.position, out.particles.radius,
                                                 out.particles.size, points_, volume_.data());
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

  // Checkpoints: the sampling window's progress and the volumes summed so far.
  int state_version() const override { return 1; }
  void save_state(StateWriter& out) const override {
    sampling_.save(out);
    out.write_vector(volume_);
    out.write(outside_);
  }
  void restore_state(StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    sampling_.restore(in);
    std::vector<double> volume = in.read_vector<double>();
    if (volume.size() != volume_.size())
      throw std::runtime_error("the checkpoint's grid has " + std::to_string(volume.size()) + " cells, this one " +
                               std::to_string(volume_.size()));
    volume_ = std::move(volume);
    outside_ = in.read<double>();
  }

 private:
  void write_file(const OutputContext& out) {
    const double s = static_cast<double>(sampling_.samples());
    const Vec3 o = grid_.origin, a = grid_.axis;
    std::string text = fmt::format(
        "# sensor.solid_fraction_rz: samples={} {}; axis_origin=[{}, {}, {}] m axis=[{}, {}, {}]; assignment={}{}; "
        "solid_fraction = time-averaged solid volume in the cell / (pi (r_high^2 - r_low^2) (z_high - z_low)); "
        "particle volume outside the grid per sample {} m^3\n",
        sampling_.samples(), sampling_.summary(), o.x, o.y, o.z, a.x, a.y, a.z, assignment_,
        points_.empty() ? std::string() : fmt::format(" ({} points per particle)", points_.size()),
        s > 0 ? outside_ / s : 0.0);
    text += "r_low,r_high,z_low,z_high,solid_fraction\n";
    for (std::int32_t i = 0; i < grid_.nr; ++i) {
      for (std::int32_t k = 0; k < grid_.nz; ++k) {
        const double v =
            volume_[static_cast<std::size_t>(i) * static_cast<std::size_t>(grid_.nz) + static_cast<std::size_t>(k)];
        for (const double e : {grid_.r_edge(i), grid_.r_edge(i + 1), grid_.z_edge(k), grid_.z_edge(k + 1)}) {
          sensor::put_number(text, e);
          text += ',';
        }
        sensor::put_number(text, s > 0 ? v / (s * grid_.cell_volume(i, k)) : 0.0);  // Eq. (2)
        text += '\n';
      }
    }
    sensor::write_atomically(sensor::output_root(out.output_dir), file_, text);
    log_.info("solid fraction on {} x {} cells over {} output times in {} s written to {}", grid_.nr, grid_.nz,
              sampling_.samples(), sampling_.window().text(), file_);
  }

  Log log_;
  std::string file_;
  sensor::WindowedSampling sampling_;
  sensor::RzGrid grid_;
  std::string assignment_;
  int resolution_ = 0;
  std::vector<Vec3> points_;    // Eq. (3b)'s unit-sphere points; empty: centre assignment
  std::vector<double> volume_;  // per cell, summed over samples, m^3
  double outside_ = 0.0;        // m^3, summed over samples
};

}  // namespace

GRANULA_PLUGIN(SolidFractionRzSensor, "sensor.solid_fraction_rz", "1.0.0", granula::kRoleWriter,
               "Time-averaged solid volume fraction on an (r, z) grid about an axis; solid_fraction_rz.csv")
