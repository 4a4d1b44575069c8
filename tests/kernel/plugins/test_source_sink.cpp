// SPDX-License-Identifier: MIT
// test.source_sink: inserts one particle every `every` steps at `position`
// (with a per-particle tag field) and deletes particles below `sink_z`.
#include <granula/granula.hpp>

namespace {

class SourceSink final : public granula::Plugin {
 public:
  explicit SourceSink(const granula::CreateArgs& args) {
    const auto p = granula::parse_params(args);
    every_ = p.at("every").get<int>();
    const auto x = p.at("position").get<std::vector<double>>();
    position_ = {x.at(0), x.at(1), x.at(2)};
    sink_z_ = p.at("sink_z").get<double>();
  }
  void declare(granula::Declarations& d) override {
    tag_ = d.particle_scalar("source_tag", granula::FieldUse::kProvide, -1.0, "1");
  }
  void sources(const granula::StepContext& ctx, granula::ParticleEditor& editor) override {
    const auto& p = ctx.particles;
    for (std::size_t i = 0; i < p.size; ++i)
      if (p.position[i].z < sink_z_) editor.remove(i);
    if (ctx.step % static_cast<std::uint64_t>(every_) == 0) {
      granula::NewParticle n;
      n.position = position_;
      n.velocity = {0.0, 0.0, -1.0};
      const auto ticket = editor.insert(n);
      editor.set_scalar(ticket, tag_, static_cast<double>(ctx.step));
    }
  }

 private:
  int every_ = 1;
  granula::Vec3 position_;
  double sink_z_ = 0.0;
  granula::ParticleScalarId tag_;
};

}  // namespace

GRANULA_PLUGIN(SourceSink, "test.source_sink", "1.0.0", granula::kRoleSource, "test: insert and delete particles")
