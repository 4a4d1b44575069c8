// SPDX-License-Identifier: MIT
// test.setup_error: a plugin whose setup() throws, as a plugin does that finds
// its inputs unusable only once it sees the scene (a missing liquid, a field
// file that does not cover the domain). `granula check` must report it as
// `granula run` does.
#include <stdexcept>
#include <string>

#include <granula/granula.hpp>

namespace {

class SetupError final : public granula::Plugin {
 public:
  explicit SetupError(const granula::CreateArgs& args) {
    reason_ = granula::parse_params(args).at("reason").get<std::string>();
  }
  void setup(const granula::SetupContext& /*ctx*/) override { throw std::runtime_error(reason_); }

 private:
  std::string reason_;
};

}  // namespace

GRANULA_PLUGIN(SetupError, "test.setup_error", "1.0.0", granula::kRoleProcess, "test: throws in setup()")
