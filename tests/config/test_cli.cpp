// SPDX-License-Identifier: MIT
// The granula executable: exit codes, `check`, `plugins`. Skipped while the
// executable is not built (it links the simulation, written elsewhere).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>

#include "config_test_util.hpp"

namespace granula::kernel::test {
namespace {

using nlohmann::json;

struct Result {
  int code = -1;
  std::string out;  // stdout, then stderr after a "--stderr--" line
};

// Runs granula with `args` (shell words), GRANULA_PLUGIN_PATH unset, and the
// test plugin folder first on the path.
Result granula(const std::string& args) {
  const std::string dir = std::string(GRANULA_TEST_BINARY_DIR) + "/cli";
  std::filesystem::create_directories(dir);
  const std::string err = dir + "/stderr.txt";
  const std::string command = "env -u GRANULA_PLUGIN_PATH '" + std::string(GRANULA_EXECUTABLE) + "' " + args +
                              " 2>'" + err + "'";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.out += buffer.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  r.out += "--stderr--\n" + std::string(std::istreambuf_iterator<char>(in), {});
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(GRANULA_EXECUTABLE)) GTEST_SKIP() << "granula not built: " << GRANULA_EXECUTABLE;
  }
  static std::string write(const std::string& name, const json& doc) {
    const std::string path = std::string(GRANULA_TEST_BINARY_DIR) + "/cli/" + name;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << doc.dump(2);
    return path;
  }
  const std::string plugins_ = std::string(" --plugin-path '") + CONFIG_TEST_PLUGIN_DIR + "'";
};

TEST_F(Cli, VersionAndHelp) {
  const auto v = granula("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind(std::string("granula ") + GRANULA_VERSION_STRING + " (plugin ABI " +
                            std::to_string(GRANULA_ABI_VERSION) + ")\n", 0), 0u) << v.out;
  EXPECT_EQ(granula("--help").code, 0);
  EXPECT_EQ(granula("run --help").code, 0);
}

TEST_F(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(granula("").code, 2);
  EXPECT_EQ(granula("frobnicate").code, 2);
  EXPECT_EQ(granula("check").code, 2);                 // CONFIG missing
  EXPECT_EQ(granula("run --no-such-option").code, 2);
  EXPECT_EQ(granula("run --set /time/dt").code, 2);    // no '='
  EXPECT_EQ(granula("run --threads -3").code, 2);
  const auto r = granula("check a.json b.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("error: "), std::string::npos) << r.out;
}

TEST_F(Cli, CheckGoodAndBadConfigs) {
  // check builds the scene: without the files valid_config() names (the
  // mesh, the particle files), which tests/setup_checks covers.
  json scene = valid_config();
  scene["walls"].erase(3);
  scene["particles"].erase(3);
  scene["particles"].erase(2);
  const auto good = write("good.json", scene);
  auto r = granula("check '" + good + "'" + plugins_);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.rfind("ok: " + good + "\n", 0), 0u) << r.out;

  r = granula("check '" + good + "' --set /pipeline/0/params/restitution=1.4" + plugins_);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("error: " + good + ": 1 problem\n  /pipeline/0/params/restitution: must be > 0 and <= 1, got 1.4"),
            std::string::npos) << r.out;

  r = granula("check '" + std::string(GRANULA_TEST_BINARY_DIR) + "/cli/missing.json'" + plugins_);
  EXPECT_EQ(r.code, 1) << r.out;
}

TEST_F(Cli, PluginsListAndShow) {
  auto r = granula("plugins --json" + plugins_);
  const auto split = r.out.find("--stderr--");
  const json list = json::parse(r.out.substr(0, split));
  bool found = false;
  ASSERT_TRUE(list.is_array()) << r.out;
  for (const auto& p : list) {
    if (p["id"] == "test.contact") {
      found = true;
      EXPECT_EQ(p["roles"], json({"pair_force", "wall_force"}));
      EXPECT_EQ(p["version"], "0.0.1");
      EXPECT_TRUE(p["schema"]["properties"].contains("restitution"));
    }
  }
  EXPECT_TRUE(found) << r.out;
  EXPECT_EQ(list[0]["file"], std::string(CONFIG_TEST_PLUGIN_DIR) + "/test_contact.so");  // --plugin-path comes first

  r = granula("plugins" + plugins_);
  EXPECT_EQ(r.out.rfind(std::string("plugin path: ") + CONFIG_TEST_PLUGIN_DIR + ":", 0), 0u) << r.out;
  const auto row = r.out.find("\ntest.contact ");  // a table row: id, version, roles, file
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  EXPECT_NE(line.find(" 0.0.1 "), std::string::npos) << line;
  EXPECT_NE(line.find(" pair_force,wall_force "), std::string::npos) << line;

  r = granula("plugins show test.contact" + plugins_);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("restitution"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(0, 1]"), std::string::npos) << r.out;

  r = granula("plugins show test.contcat" + plugins_);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("did you mean \"test.contact\"?"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace granula::kernel::test
