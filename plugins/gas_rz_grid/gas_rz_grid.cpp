// SPDX-License-Identifier: MIT
// gas.rz_grid: a steady axisymmetric gas field read from an (r, z) grid file
// (format: README.md, reader: gas_common/rz_grid.hpp), interpolated
// bilinearly in (r, z) and rotated into x, y, z about a given axis
// (gas_common/rz_field.hpp). Plumbing only.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <granula/granula.hpp>

#include "gas_common/rz_field.hpp"
#include "gas_common/rz_grid.hpp"

namespace {

using granula::Vec3;

Vec3 vec3_param(const nlohmann::json& params, const char* key) {
  const auto v = granula::param<std::vector<double>>(params, key);
  return {v.at(0), v.at(1), v.at(2)};
}

// Through the kernel a relative path arrives made absolute against the
// config's folder (the schema marks it x-path); created directly (tests), a
// relative path is taken from the working directory.
std::string resolve(const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::current_path() / p).lexically_normal().string();
}

class GasRzGrid final : public granula::Plugin {
 public:
  explicit GasRzGrid(const granula::CreateArgs& args) : log_(args.log) {
    const auto params = granula::parse_params(args);
    const std::string file = resolve(granula::param<std::string>(params, "file"));
    granula::gas::AxisFrame frame;
    try {
      frame = granula::gas::AxisFrame::make(vec3_param(params, "axis_origin"), vec3_param(params, "axis"));
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("params/axis: ") + e.what());
    }
    field_ = std::make_unique<granula::gas::RzGasField>(granula::gas::RzGrid::read(file), frame,
                                                        granula::param<double>(params, "density"),
                                                        granula::param<double>(params, "viscosity"));
    const auto& g = field_->grid();
    log_.info("{}: {} x {} (r x z) nodes, r in [{}, {}] m, z in [{}, {}] m{}", file, g.nr(), g.nz(), g.r().front(),
              g.r().back(), g.z().front(), g.z().back(),
              g.case_hash().empty() ? std::string() : ", case_hash " + g.case_hash());
  }

  void declare(granula::Declarations& d) override { clamped_id_ = d.observable("gas_samples_clamped", "1"); }

  void sample_gas(const Vec3* positions, std::size_t n, granula::GasSample* out) const override {
    field_->sample(positions, n, out);
  }

  void observe(const granula::StepContext& /*ctx*/, granula::ObservableSink& sink) override {
    sink.set(clamped_id_, static_cast<double>(field_->clamped()));
  }

  // Checkpoints: the count of samples clamped to the grid (an observable).
  int state_version() const override { return 1; }
  void save_state(granula::StateWriter& out) const override { out.write(field_->clamped()); }
  void restore_state(granula::StateReader& in, int version) override {
    if (version != 1) throw std::runtime_error("state version " + std::to_string(version) + ", this build reads 1");
    field_->set_clamped(in.read<std::uint64_t>());
  }

 private:
  granula::Log log_;
  std::unique_ptr<granula::gas::RzGasField> field_;
  granula::ObservableId clamped_id_;
};

}  // namespace

GRANULA_PLUGIN(GasRzGrid, "gas.rz_grid", "1.0.0", granula::kRoleGasField,
               "Steady axisymmetric gas field from an (r, z) grid file, bilinear in (r, z)")
