// SPDX-License-Identifier: MIT
// gas.openfoam: the steady gas field of an OpenFOAM case, computed by the
// case's export script when the cached (r, z) grid file is missing or was made
// from another version of the case (case_cache.hpp), then served exactly as
// gas.rz_grid serves a grid file (gas_common/rz_field.hpp). Plumbing only.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <granula/granula.hpp>
#include <memory>
#include <string>
#include <vector>

#include "case_cache.hpp"
#include "gas_common/rz_field.hpp"
#include "gas_common/rz_grid.hpp"

namespace {

namespace fs = std::filesystem;
using granula::Vec3;
using granula::gas::RzGrid;

Vec3 vec3_param(const nlohmann::json& params, const char* key) {
  const auto v = granula::param<std::vector<double>>(params, key);
  return {v.at(0), v.at(1), v.at(2)};
}

// Through the kernel a relative path arrives made absolute against the
// config's folder (the schema marks it x-path); created directly (tests), a
// relative path is taken from the working directory.
fs::path resolve(const std::string& file) {
  const fs::path p(file);
  return p.is_absolute() ? p : (fs::current_path() / p).lexically_normal();
}

class GasOpenFoam final : public granula::Plugin {
 public:
  explicit GasOpenFoam(const granula::CreateArgs& args) : log_(args.log) {
    const auto params = granula::parse_params(args);
    case_dir_ = resolve(granula::param<std::string>(params, "case"));
    field_file_ = resolve(granula::param<std::string>(params, "field_file"));
    script_ = params.contains("script") ? resolve(params.at("script").get<std::string>()) : case_dir_ / "run_case.sh";
    granula::gas::AxisFrame frame;
    try {
      frame = granula::gas::AxisFrame::make(vec3_param(params, "axis_origin"), vec3_param(params, "axis"));
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("params/axis: ") + e.what());
    }
    const double density = granula::param<double>(params, "density");
    const double viscosity = granula::param<double>(params, "viscosity");

    RzGrid grid = cached_or_computed();
    check_property(grid, "density", density, "kg/m^3");
    check_property(grid, "viscosity", viscosity, "Pa s");
    log_.info("{}: {} x {} (r x z) nodes, r in [{}, {}] m, z in [{}, {}] m, case_hash {}", field_file_.string(),
              grid.nr(), grid.nz(), grid.r().front(), grid.r().back(), grid.z().front(), grid.z().back(),
              grid.case_hash());
    field_ = std::make_unique<granula::gas::RzGasField>(std::move(grid), frame, density, viscosity);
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
  // The cached grid if its case_hash is the case's; otherwise the script's.
  RzGrid cached_or_computed() {
    namespace of = granula::gas_openfoam;
    std::error_code ec;
    if (!fs::is_directory(case_dir_ / "system", ec))
      throw std::runtime_error("params/case: " + case_dir_.string() + " is not an OpenFOAM case (no system/ folder)");
    const std::string hash = of::case_hash(case_dir_);
    std::string why;
    if (fs::exists(field_file_, ec)) {
      try {
        RzGrid grid = RzGrid::read(field_file_.string());
        if (grid.case_hash() == hash) {
          log_.info("{}: cached field of {} (case_hash {})", field_file_.string(), case_dir_.string(), hash);
          return grid;
        }
        why = grid.case_hash().empty() ? "has no '# case_hash:' line"
                                       : "was made from another version of the case (its case_hash " +
                                             grid.case_hash() + ", the case's now " + hash + ")";
      } catch (const granula::gas::RzGridError& e) {
        why = std::string("cannot be read (") + e.what() + ")";
      }
    } else {
      why = "does not exist yet";
    }

    const std::string what = "the gas field " + field_file_.string() + " " + why +
                             ", so it must be computed from the OpenFOAM case " + case_dir_.string();
    if (of::find_executable("simpleFoam", std::getenv("PATH")).empty())
      throw std::runtime_error(what + ", but OpenFOAM is not installed (no simpleFoam on PATH): install Debian's " +
                               "package '" + of::kDebianPackage + "' (apt-get install " + of::kDebianPackage + ")");
    if (::access(script_.c_str(), X_OK) != 0)
      throw std::runtime_error(what + ", but its script " + script_.string() +
                               " is missing or not executable (params/script; chmod +x it)");

    fs::create_directories(field_file_.parent_path(), ec);
    const fs::path log_file = field_file_.string() + ".log";
    const fs::path work_dir = field_file_.string() + ".work";
    log_.info("{}; running {} (log: {})", what, script_.string(), log_file.string());
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::string> argv = {script_.string(), field_file_.string(), work_dir.string(), "--case",
                                           case_dir_.string()};
    const int status = of::run_logged(argv, log_file);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (status != 0)
      throw std::runtime_error(script_.string() + " failed (exit status " + std::to_string(status) + ") after " +
                               std::to_string(static_cast<int>(seconds)) + " s; the end of " + log_file.string() +
                               ":\n" + of::tail_lines(log_file, 8));
    RzGrid grid = RzGrid::read(field_file_.string());
    if (grid.case_hash() != hash)
      throw std::runtime_error(script_.string() + " wrote " + field_file_.string() + " with case_hash '" +
                               grid.case_hash() + "', but the case's hash is " + hash +
                               " (did the case change during the run, or does the script hash differently?)");
    log_.info("{}: computed in {:.0f} s", field_file_.string(), seconds);
    return grid;
  }

  // The field's pressure gradient was scaled with the case's density, and its
  // flow computed with the case's viscosity: params that differ are an error.
  // `key` is both the param and the field file's metadata name.
  void check_property(const RzGrid& grid, const char* key, double value, const char* unit) const {
    using granula::gas::detail::number_text;
    const auto recorded = granula::gas_openfoam::metadata_number(grid.comments(), key);
    if (!recorded) return;
    if (std::fabs(*recorded - value) > 1e-6 * std::fabs(*recorded))
      throw std::runtime_error(std::string("params/") + key + " is " + number_text(value) + " " + unit +
                               ", but the case computed its field with " + number_text(*recorded) + " " + unit + " (" +
                               field_file_.string() +
                               "): set the same value, or change the case's constant/transportProperties");
  }

  granula::Log log_;
  fs::path case_dir_, field_file_, script_;
  std::unique_ptr<granula::gas::RzGasField> field_;
  granula::ObservableId clamped_id_;
};

}  // namespace

GRANULA_PLUGIN(GasOpenFoam, "gas.openfoam", "1.0.0", granula::kRoleGasField,
               "Steady axisymmetric gas field of an OpenFOAM case (run when its cached (r, z) export is stale)")
