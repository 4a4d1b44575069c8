// SPDX-License-Identifier: MIT
// The plugin registry over temporary folders: discovery, the ABI check before
// loading, the id check after, duplicates, non-plugins, creation and errors.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/config.hpp"
#include "plugin_host/plugin_registry.hpp"

namespace granula::kernel {
namespace {

namespace fs = std::filesystem;

const fs::path kLibs = PLUGIN_HOST_TEST_LIBS;

// Collects what a plugin logs through the kernel's sink.
struct CapturedLog {
  std::vector<std::string> lines;
  LogSink sink{this, &CapturedLog::write, 0};
  static void write(void* self, int, const char* text, std::size_t n) {
    static_cast<CapturedLog*>(self)->lines.emplace_back(text, n);
  }
};

class Registry : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(GRANULA_TEST_BINARY_DIR) / "registry" / info->name();
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  // `dir/name` as a copy of the built library `library`.
  fs::path put(const std::string& dir, const std::string& library, const std::string& name) {
    fs::create_directories(root_ / dir);
    const fs::path to = root_ / dir / name;
    fs::copy_file(kLibs / library, to, fs::copy_options::overwrite_existing);
    return to;
  }
  fs::path dir(const std::string& d) const { return root_ / d; }
  fs::path root_;
};

TEST_F(Registry, ValidPluginIsListedLoadedAndCreated) {
  const fs::path file = put("a", "test_dummy.so", "test_dummy.so");
  PluginRegistry registry({dir("a")});
  ASSERT_EQ(registry.files().size(), 1u);
  EXPECT_EQ(registry.files()[0].id, "test.dummy");
  EXPECT_EQ(registry.files()[0].path, file);
  EXPECT_EQ(registry.files()[0].abi_version, GRANULA_ABI_VERSION);
  EXPECT_TRUE(registry.has("test.dummy"));
  EXPECT_FALSE(registry.has("test.other"));

  const auto plugin = registry.load("test.dummy");
  EXPECT_EQ(plugin->id(), "test.dummy");
  EXPECT_STREQ(plugin->descriptor().version, "1.2.3");
  EXPECT_EQ(role_names(plugin->descriptor().roles), (std::vector<std::string>{"body_force", "writer"}));
  EXPECT_EQ(plugin->schema()["properties"]["range"]["default"], 0.001);
  EXPECT_EQ(registry.load("test.dummy"), plugin);  // loaded once

  CapturedLog log;
  {
    auto instance = registry.instantiate("test.dummy", "probe", R"({"range": 0.25})", &log.sink);
    EXPECT_EQ(instance->name(), "probe");
    EXPECT_EQ(instance->roles(), plugin->descriptor().roles);
    EXPECT_EQ(instance->plugin().interaction_range(), 0.25);  // the params arrived
  }
  EXPECT_EQ(log.lines, (std::vector<std::string>{"created probe", "destroyed"}));
}

TEST_F(Registry, ExceptionFromCreateIsReportedWithTheInstanceName) {
  put("a", "test_dummy.so", "test_dummy.so");
  PluginRegistry registry({dir("a")});
  try {
    registry.instantiate("test.dummy", "sprayer", R"({"fail": true, "message": "no nozzle"})", nullptr);
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), "plugin sprayer (test.dummy): asked to fail: no nozzle");
  }
  try {
    registry.instantiate("test.dummy", "test.dummy", R"({})", nullptr);  // "range" missing: param<> throws
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), "plugin test.dummy: missing parameter 'range'");
  }
}

TEST_F(Registry, LibraryOutlivesTheRegistry) {
  put("a", "test_dummy.so", "test_dummy.so");
  CapturedLog log;
  auto registry = std::make_unique<PluginRegistry>(std::vector<fs::path>{dir("a")});
  auto instance = registry->instantiate("test.dummy", "kept", R"({"range": 0.5})", &log.sink);
  registry.reset();
  // Calls into the library's code: it must still be mapped.
  EXPECT_EQ(instance->plugin().interaction_range(), 0.5);
  instance.reset();
  EXPECT_EQ(log.lines.back(), "destroyed");
}

TEST_F(Registry, LibraryForAnotherAbiIsRefusedBeforeLoading) {
  fs::remove(GRANULA_TEST_LOAD_MARKER);
  const fs::path file = put("a", "test_fake_abi0.so", "test_old_abi.so");
  PluginRegistry registry({dir("a")});
  ASSERT_EQ(registry.files().size(), 1u);  // listed: it is a granula plugin, just a stale one
  EXPECT_EQ(registry.files()[0].abi_version, 0);
  try {
    registry.load("test.old_abi");
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": built for plugin ABI 0, this granula has ABI " +
                                         std::to_string(GRANULA_ABI_VERSION) +
                                         ": rebuild it against this SDK (find_package(granula) and granula_add_plugin(...))");
  }
  // Had it been loaded, its initializer would have aborted this process after writing the marker.
  EXPECT_FALSE(fs::exists(GRANULA_TEST_LOAD_MARKER));
}

TEST_F(Registry, DescriptorIdMustMatchTheFileName) {
  const fs::path file = put("a", "test_dummy.so", "test_renamed.so");
  PluginRegistry registry({dir("a")});
  ASSERT_TRUE(registry.has("test.renamed"));
  try {
    registry.load("test.renamed");
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + " holds plugin \"test.dummy\", which does not match its file name "
                                                     "test_renamed.so: a plugin's file is named after its id with "
                                                     "'.' -> '_' (test_dummy.so)");
  }
}

TEST_F(Registry, DuplicateIdOnThePathNamesBothFiles) {
  const fs::path first = put("a", "test_dummy.so", "test_dummy.so");
  const fs::path second = put("b", "test_dummy.so", "test_dummy.so");
  try {
    PluginRegistry registry({dir("a"), dir("b")});
    FAIL() << "no error";
  } catch (const PluginError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find(first.string()), std::string::npos) << text;
    EXPECT_NE(text.find(second.string()), std::string::npos) << text;
    EXPECT_NE(text.find("\"test.dummy\" is on the plugin path twice"), std::string::npos) << text;
  }
  // The same folder twice (or reached through a link) is not a duplicate.
  fs::create_directory_symlink(dir("a"), dir("a_link"));
  PluginRegistry registry({dir("a"), dir("a"), dir("a_link")});
  EXPECT_EQ(registry.files().size(), 1u);
}

TEST_F(Registry, NonPluginLibrariesAreSkippedButNamedWhenAskedFor) {
  put("a", "test_not_a_plugin.so", "test_plain.so");
  std::ofstream(dir("a") / "junk.so") << "not an ELF file";
  std::ofstream(dir("a") / "notes.txt") << "ignored: not a .so";
  PluginRegistry registry({dir("a")});
  EXPECT_TRUE(registry.files().empty());
  EXPECT_EQ(registry.ignored_files().size(), 2u);
  EXPECT_FALSE(registry.has("test.plain"));
  try {
    registry.load("test.plain");
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir("a") / "test_plain.so").string() + " is not a granula plugin: it exports no "
                                          "granula_plugin_abi<N> symbol in section \"granula\"", 0), 0u) << e.what();
  }
}

TEST_F(Registry, UnknownIdSuggestsAndNamesThePath) {
  put("a", "test_dummy.so", "test_dummy.so");
  PluginRegistry registry({dir("a"), dir("missing")});
  EXPECT_EQ(registry.suggestions("test.dumy"), std::vector<std::string>{"test.dummy"});
  try {
    registry.load("test.dumy");
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_EQ(std::string(e.what()), "no plugin \"test.dumy\" (file test_dumy.so) on the plugin path (" +
                                         dir("a").string() + ", " + dir("missing").string() +
                                         "); did you mean \"test.dummy\"?");
  }
}

TEST_F(Registry, DefaultSearchPathOrder) {
  ::setenv("GRANULA_PLUGIN_PATH", "/env/one::/env/two", 1);
  const auto path = PluginRegistry::default_search_path({"/cli/first"});
  ::unsetenv("GRANULA_PLUGIN_PATH");
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(path, (std::vector<fs::path>{"/cli/first", "/env/one", "/env/two",
                                         (exe.parent_path() / ".." / "lib/granula/plugins").lexically_normal()}));
}

// The config loader reports a plugin the registry refuses at the pipeline entry naming it.
TEST_F(Registry, ConfigReportsARefusedPluginAtItsPipelineEntry) {
  fs::remove(GRANULA_TEST_LOAD_MARKER);
  put("a", "test_fake_abi0.so", "test_old_abi.so");
  put("a", "test_dummy.so", "test_dummy.so");
  put("a", "test_not_a_plugin.so", "test_plain.so");
  PluginRegistry registry({dir("a")});
  nlohmann::json doc = nlohmann::json::parse(R"({
    "time": { "dt": 1e-5, "steps": 10 }, "domain": { "min": [0, 0, 0], "max": [1, 1, 1] },
    "output": { "interval": 1e-3 }, "materials": [ { "name": "m", "density": 1000 } ],
    "species": [ { "name": "s", "material": "m", "radius": 0.01 } ],
    "pipeline": [ { "plugin": "test.dummy", "params": { "rnge": 1 } }, { "plugin": "test.old_abi" },
                  { "plugin": "test.plain" } ] })");
  try {
    load_config_json(doc, "scene.json", ".", {}, registry);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 3u) << e.what();
    EXPECT_EQ(e.problems()[0].pointer, "/pipeline/0/params/rnge");
    EXPECT_EQ(e.problems()[0].message, "unknown key for test.dummy; did you mean \"range\"?");
    EXPECT_EQ(e.problems()[1].pointer, "/pipeline/1/plugin");
    EXPECT_NE(e.problems()[1].message.find("built for plugin ABI 0"), std::string::npos) << e.what();
    EXPECT_EQ(e.problems()[2].pointer, "/pipeline/2/plugin");
    EXPECT_NE(e.problems()[2].message.find("test_plain.so is not a granula plugin"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(GRANULA_TEST_LOAD_MARKER));
}

}  // namespace
}  // namespace granula::kernel
