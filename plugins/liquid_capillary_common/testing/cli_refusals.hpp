// SPDX-License-Identifier: MIT
#pragma once
// Runs the real `granula` executable on a small scene with a capillary plugin,
// for the refusals a user meets: a contact angle out of the schema's range, and
// a pipeline without liquid.bridges (which provides the liquid the plugin
// requires). Needs the test-target definitions of tests/CMakeLists.txt.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace granula::liquid::testing {

struct CliResult {
  int exit_code;
  std::string err;
  bool wrote_output;
};

// A few pellets on a plane, dry contact, and `capillary` as pipeline entry 2.
inline nlohmann::json scene_with(const nlohmann::json& capillary) {
  nlohmann::json scene = nlohmann::json::parse(R"({
    "time": { "dt": 2e-6, "steps": 20 },
    "domain": { "min": [-0.05, -0.05, -0.01], "max": [0.05, 0.05, 0.1] },
    "output": { "interval": 1e-4 },
    "materials": [ { "name": "m", "density": 2922, "youngs_modulus": 1.68e9, "poisson_ratio": 0.25 } ],
    "species": [ { "name": "p", "material": "m", "radius": 2.1e-3 } ],
    "walls": [ { "name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m" } ],
    "particles": [ { "type": "fill", "species": "p", "count": 8, "arrangement": "lattice",
                     "region": { "type": "box", "min": [-0.02, -0.02, 0.0], "max": [0.02, 0.02, 0.04] } } ],
    "pipeline": [
      { "plugin": "body.gravity" },
      { "plugin": "contact.hertz_mindlin", "params": { "restitution": 0.73, "friction": 0.456 } }
    ]
  })");
  scene["pipeline"].push_back(capillary);
  return scene;
}

// Writes the scene to <scratch>/<name>/scene.json and runs `granula run` on it.
inline CliResult run_granula(const std::string& name, const nlohmann::json& scene) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << scene.dump(2);
  const std::string cmd = std::string(GRANULA_EXECUTABLE) + " run " + (dir / "scene.json").string() + " --out " +
                          (dir / "out").string() + " >" + (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(dir / "stderr");
  std::stringstream err;
  err << in.rdbuf();
  return {WEXITSTATUS(status), err.str(), fs::exists(dir / "out")};
}

}  // namespace granula::liquid::testing
