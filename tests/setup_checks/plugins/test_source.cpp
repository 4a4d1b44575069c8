// SPDX-License-Identifier: MIT
// test.source: a source plugin that inserts nothing, standing for one that
// fills a scene built to start empty (an inlet, a hopper), which the set-up
// checks must accept without initial particles.
#include <granula/granula.hpp>

namespace {

class Source final : public granula::Plugin {
 public:
  explicit Source(const granula::CreateArgs& /*args*/) {}
};

}  // namespace

GRANULA_PLUGIN(Source, "test.source", "1.0.0", granula::kRoleSource, "test: a source that inserts nothing")
