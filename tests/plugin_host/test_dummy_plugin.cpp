// SPDX-License-Identifier: MIT
// test.dummy: reports its params back (interaction_range), logs its creation
// and destruction through the kernel's sink, and throws from its constructor
// on request, so the registry tests can see each step of a plugin's life.
#include <stdexcept>
#include <string>

#include "granula/granula.hpp"

namespace {

class TestDummy : public granula::Plugin {
 public:
  explicit TestDummy(const granula::CreateArgs& args) : log_(args.log) {
    const nlohmann::json params = granula::parse_params(args);
    if (params.value("fail", false)) throw std::runtime_error("asked to fail: " + params.value("message", std::string()));
    range_ = granula::param<double>(params, "range");
    log_.info("created {}", args.instance_name);
  }
  ~TestDummy() override { log_.info("destroyed"); }
  double interaction_range() const override { return range_; }

 private:
  granula::Log log_;
  double range_ = 0.0;
};

}  // namespace

GRANULA_PLUGIN(TestDummy, "test.dummy", "1.2.3", granula::kRoleBodyForce | granula::kRoleWriter,
               "Test plugin of the registry tests")
