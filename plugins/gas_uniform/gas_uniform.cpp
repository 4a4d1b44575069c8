// SPDX-License-Identifier: MIT
// gas.uniform: the same gas everywhere (velocity, pressure gradient, density,
// viscosity), for still-gas and uniform-stream cases and as the simplest gas
// field a drag model can be tested against.
#include <vector>

#include <granula/granula.hpp>

namespace {

granula::Vec3 vec3_param(const nlohmann::json& params, const char* key) {
  const auto v = granula::param<std::vector<double>>(params, key);
  return {v.at(0), v.at(1), v.at(2)};
}

class GasUniform final : public granula::Plugin {
 public:
  explicit GasUniform(const granula::CreateArgs& args) {
    const auto params = granula::parse_params(args);
    gas_.velocity = vec3_param(params, "velocity");
    gas_.pressure_gradient = vec3_param(params, "pressure_gradient");
    gas_.density = granula::param<double>(params, "density");
    gas_.viscosity = granula::param<double>(params, "viscosity");
  }

  void sample_gas(const granula::Vec3* /*positions*/, std::size_t n, granula::GasSample* out) const override {
    for (std::size_t k = 0; k < n; ++k) out[k] = gas_;
  }

 private:
  granula::GasSample gas_{};
};

}  // namespace

GRANULA_PLUGIN(GasUniform, "gas.uniform", "1.0.0", granula::kRoleGasField,
               "Uniform, steady gas: one velocity, pressure gradient, density and viscosity everywhere")
