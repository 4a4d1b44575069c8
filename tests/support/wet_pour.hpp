// SPDX-License-Identifier: MIT
#pragma once
// A closed wet test scene shared by the liquid tests: 300 pellets poured at
// 1 m/s onto a floor mesh of 128 triangles (wall cells that can hold a film)
// inside a cylinder, 7000 steps of 2e-6 s (the bed lands, bounces and partly
// settles: hundreds of bridges form and break). The caller adds the pipeline.
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/scene.hpp"

namespace granula::test {

inline constexpr int kWetPourSteps = 7000;

// A 6 cm square of 8 x 8 x 2 triangles at z = 0, facing +z.
inline void write_square_floor(const std::filesystem::path& file) {
  std::ofstream stl(file);
  stl << "solid floor\n";
  const int m = 8;
  const double h = 0.06 / m, o = -0.03;
  auto tri = [&](double ax, double ay, double bx, double by, double cx, double cy) {
    stl << "facet normal 0 0 1\nouter loop\nvertex " << ax << ' ' << ay << " 0\nvertex " << bx << ' ' << by
        << " 0\nvertex " << cx << ' ' << cy << " 0\nendloop\nendfacet\n";
  };
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const double x0 = o + a * h, y0 = o + b * h;
      tri(x0, y0, x0 + h, y0, x0 + h, y0 + h);
      tri(x0, y0, x0 + h, y0 + h, x0, y0 + h);
    }
  stl << "endsolid floor\n";
}

// The scene without its pipeline; writes floor.stl into `dir`.
inline nlohmann::json wet_pour_scene(const std::filesystem::path& dir) {
  using nlohmann::json;
  write_square_floor(dir / "floor.stl");
  json doc = pellet_scene(2e-6, kWetPourSteps);
  doc["domain"] = {{"min", {-0.04, -0.04, -0.01}}, {"max", {0.04, 0.04, 0.1}}};
  doc["walls"] = json::array(
      {{{"name", "floor"}, {"type", "mesh"}, {"file", "floor.stl"}, {"material", "pellet"}},
       {{"name", "side"}, {"type", "cylinder"}, {"base", {0, 0, -0.01}}, {"axis", {0, 0, 1}}, {"radius", 0.03},
        {"length", 0.11}, {"side", "inside"}, {"material", "pellet"}},
       {{"name", "lid"}, {"type", "plane"}, {"point", {0, 0, 0.09}}, {"normal", {0, 0, -1}}, {"material", "pellet"}}});
  doc["particles"] = json::array({{{"type", "fill"},
                                   {"species", "p"},
                                   {"count", 300},
                                   {"region", {{"type", "cylinder"}, {"base", {0, 0, 0.003}}, {"axis", {0, 0, 1}},
                                               {"radius", 0.026}, {"length", 0.02}}},
                                   {"velocity", {0, 0, -1.0}}}});
  return doc;
}

}  // namespace granula::test
