// SPDX-License-Identifier: MIT
// Time-step safety at start: the kernel's Rayleigh and Hertz estimates, and
// every plugin's own limits, with the limiting one named in the log.
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "sim/simulation.hpp"
#include "sim/simulation_interfaces.hpp"

namespace granula::kernel {

namespace {

// Rayleigh wave time step (Li et al. 2005 form used by EDEM and LIGGGHTS):
// t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleigh_time_step(double radius, double density, double youngs, double poisson) {
  const double shear = youngs / (2.0 * (1.0 + poisson));
  return M_PI * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

// Elastic Hertz contact duration of two equal spheres at impact speed v
// (Johnson 1985): t_c = 2.8683 (m*^2 / (R* E*^2 v))^(1/5).
double hertz_contact_time(double radius, double density, double youngs, double poisson, double v) {
  const double m = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const double m_eff = 0.5 * m, r_eff = 0.5 * radius;
  const double e_eff = youngs / (2.0 * (1.0 - poisson * poisson));
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}

class Report final : public TimeStepReport {
 public:
  Report(std::vector<Simulation::TimeStepFinding>& out, std::string source) : out_(out), source_(std::move(source)) {}
  void limit(double dt_critical, const char* what) override { out_.push_back({source_, what, dt_critical, true}); }
  void time_scale(double seconds, const char* what) override { out_.push_back({source_, what, seconds, false}); }

 private:
  std::vector<Simulation::TimeStepFinding>& out_;
  std::string source_;
};

}  // namespace

void Simulation::collect_time_steps() {
  time_step_findings_.clear();
  const double dt = settings_.dt;
  for (const Species& sp : materials_.species) {
    const Material& mat = materials_.materials[static_cast<std::size_t>(sp.material)];
    const auto youngs = mat.property("youngs_modulus");
    const auto poisson = mat.property("poisson_ratio");
    if (!youngs || !poisson) continue;
    const double t_r = rayleigh_time_step(sp.min_radius, mat.density, *youngs, *poisson);
    time_step_findings_.push_back({"kernel", fmt::format("0.3 x Rayleigh time step of species '{}'", sp.name), 0.3 * t_r, true});
    const double t_c = hertz_contact_time(sp.min_radius, mat.density, *youngs, *poisson, settings_.expected_impact_speed);
    time_step_findings_.push_back({"kernel",
                                   fmt::format("Hertz contact time of species '{}' at {} m/s", sp.name, settings_.expected_impact_speed),
                                   t_c, false});
  }
  Setup ctx(*this);
  for (auto& slot : plugins_) {
    Report report(time_step_findings_, slot.name());
    call_plugin(slot, "report_time_step", [&](Plugin& p) { p.report_time_step(ctx, report); });
  }
  const TimeStepFinding* limiting = nullptr;
  for (const auto& f : time_step_findings_) {
    if (f.is_limit) {
      spdlog::info("time step: {} allows dt <= {:.4g} s ({})", f.source, f.dt_limit, f.what);
      if (!limiting || f.dt_limit < limiting->dt_limit) limiting = &f;
    } else {
      spdlog::info("time step: {} reports a time scale of {:.4g} s ({}), resolved by {:.1f} steps", f.source, f.dt_limit,
                   f.what, f.dt_limit / dt);
      if (f.dt_limit < 10.0 * dt)
        spdlog::warn("time step: dt = {:.4g} s resolves {} ({}) with only {:.1f} steps", dt, f.what, f.source, f.dt_limit / dt);
    }
  }
  if (limiting) {
    spdlog::info("time step: dt = {:.4g} s is {:.3g} of the tightest limit, set by {} ({})", dt, dt / limiting->dt_limit,
                 limiting->source, limiting->what);
    for (const auto& f : time_step_findings_)
      if (f.is_limit && dt > f.dt_limit)
        spdlog::warn("time step: dt = {:.4g} s exceeds {:.4g} s, the limit of {} ({})", dt, f.dt_limit, f.source, f.what);
  }
}

}  // namespace granula::kernel
