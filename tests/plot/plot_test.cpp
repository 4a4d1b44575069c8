// SPDX-License-Identifier: MIT
// `granula plot` end to end: a short real run of the default scene, then its
// figures through the real executable, checked as images (PNG signature,
// decoded by matplotlib, not blank); several runs overlaid; and the clear
// refusals (no matplotlib, a folder that is no run's output).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_plot.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A figure must decode and show data. grey_std is the spread of the grey level
// (0 .. 1): exactly 0 for a blank page, 0.10 to 0.11 for a page of empty axes
// with their titles and labels, 0.11 to 0.20 for the figures of this script;
// above 0.02 the page is not blank. `colored` is the fraction of pixels whose
// colour channels differ by more than 0.1: the frame, ticks and text are black
// or grey and give 0, the data (tab10 lines, viridis and plasma maps) give
// more. The thinnest figure here, one 1.6 pt line per 4.2 x 2.9 in panel at
// 150 dpi, colours about 3 px x 500 px = 1500 px of ~230000 px per panel
// (0.6 %); the least measured on the runs of this test is 0.3 %. Above 0.1 %
// something was drawn in colour on the page.
constexpr double kMinGreyStd = 0.02;
constexpr double kMinColored = 0.001;

struct Result {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch folder per test case: CTest runs the cases of one executable in parallel.
fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(GRANULA_TEST_BINARY_DIR) / "scratch" / (std::string(info->test_suite_name()) + "." +
                                                                         info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A path as one shell word (the paths here hold no quote).
std::string quoted(const fs::path& p) {
  std::string word = "'";
  word += p.string();
  word += '\'';
  return word;
}

Result shell(const std::string& command, const fs::path& dir) {
  const std::string cmd = command + " >" + quoted(dir / "stdout") + " 2>" + quoted(dir / "stderr");
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "stdout"), slurp(dir / "stderr")};
}

Result run_granula(const std::string& args, const fs::path& dir) {
  return shell("env -u GRANULA_PLUGIN_PATH " + quoted(GRANULA_EXECUTABLE) + " " + args, dir);
}

// The default scene for 3 ms with every pellet thrown down at 2 m/s: the lowest
// ones reach the rotor after about 2 ms and bounce, so contacts.csv holds ended
// particle-wall and particle-particle contacts; 16 rows of timeseries.csv.
fs::path short_run(const fs::path& dir, const std::string& name) {
  const fs::path out = dir / name;
  const Result r = run_granula("run " + quoted(fs::path(GRANULA_SOURCE_DIR) / "configs" / "default.json") +
                               " --out " + quoted(out) +
                               " --set /time/duration=0.003 --set /output/interval=2e-4"
                               " --set '/particles/0/velocity=[0,0,-2]' --set /pipeline/2/params/every=1000"
                               " --threads 2 --quiet",
                           dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

// The sensors' files in the formats their READMEs document
// (plugins/sensor_speed_histogram, plugins/sensor_film_distribution), with
// made-up values: an overflow row [2.5, inf) in the histogram, and a film time
// requested at 2.5 ms that the 3 ms output time sampled.
void write_sensor_files(const fs::path& run) {
  std::ofstream speed(run / "speed_histogram.csv");
  speed << "# sensor.speed_histogram: samples=2050 (particle speeds); the last row (bin_high=inf) counts speeds >= "
           "2.5 m/s (overflow)\nbin_low,bin_high,count,fraction,probability_density\n";
  const int counts[] = {100, 300, 1000, 500, 100};
  for (int k = 0; k < 5; ++k)
    speed << 0.5 * k << "," << 0.5 * (k + 1) << "," << counts[k] << "," << counts[k] / 2050.0 << ","
          << counts[k] / 2050.0 / 0.5 << "\n";
  speed << "2.5,inf,50," << 50 / 2050.0 << ",nan\n";
  std::ofstream cdf(run / "film_thickness_cdf.csv");
  cdf << "# sensor.film_distribution: per requested time the particles' h0 sorted, cdf = rank / N\n"
         "requested_time,time,h0,cdf\n";
  const double blocks[][2] = {{0.001, 0.001}, {0.002, 0.002}, {0.0025, 0.003}};
  for (const auto& b : blocks)
    for (int k = 1; k <= 20; ++k) {
      cdf << b[0] << "," << b[1] << "," << 1e-6 * k * b[1] / 0.001 << "," << k / 20.0 << "\n";
    }
  std::ofstream phi(run / "solid_fraction_rz.csv");
  phi << "r_low,r_high,z_low,z_high,solid_fraction\n";
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 10; ++j)
      phi << 0.01 * i << "," << 0.01 * (i + 1) << "," << 0.01 * j << "," << 0.01 * (j + 1) << ","
          << 0.6 / (1 + j) << "\n";
}

// Decodes the files with the Python `granula plot` uses (png_stats.py beside
// this source) and returns its JSON: file -> {width, height, grey_std, colored}.
json png_stats(const std::vector<fs::path>& files, const fs::path& dir) {
  std::string command = "/usr/bin/python3 ";
  command += quoted(fs::path(GRANULA_SOURCE_DIR) / "tests" / "plot" / "png_stats.py");
  for (const auto& f : files) {
    command += ' ';
    command += quoted(f);
  }
  const Result r = shell(command, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out) : json::object();
}

void expect_drawn_pngs(const std::vector<fs::path>& files, const fs::path& dir) {
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(slurp(f).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f << " has no PNG signature";
  }
  const json stats = png_stats(files, dir);
  for (const auto& f : files) {
    ASSERT_TRUE(stats.contains(f.string())) << f;
    const json& s = stats[f.string()];
    ASSERT_FALSE(s.contains("error")) << f << ": " << s.dump();
    EXPECT_GT(s["width"].get<int>(), 300) << f;
    EXPECT_GT(s["height"].get<int>(), 300) << f;
    EXPECT_GT(s["grey_std"].get<double>(), kMinGreyStd) << f << " is blank: " << s.dump();
    EXPECT_GT(s["colored"].get<double>(), kMinColored) << f << " shows no data: " << s.dump();
  }
}

bool has_matplotlib() { return granula::cli::python_has_matplotlib("/usr/bin/python3"); }

std::vector<std::string> csv_header(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream s(line);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  return names;
}

// The manifest's panel of `quantity` in `figure`, or null.
json panel(const json& manifest, const std::string& figure, const std::string& quantity) {
  for (const auto& f : manifest["figures"]) {
    if (f["file"] != figure) continue;
    for (const auto& p : f["panels"])
      if (p["quantity"] == quantity) return p;
  }
  return nullptr;
}

}  // namespace

TEST(Plot, OneRunGetsEveryFigureItsFilesAllow) {
  if (!has_matplotlib()) GTEST_SKIP() << "no matplotlib for /usr/bin/python3 (scripts/install_deps.sh --tests)";
  const fs::path dir = scratch();
  const fs::path run = short_run(dir, "dry");

  // The kernel's files only: the sensors' figures are skipped, and said so.
  Result r = run_granula("plot " + quoted(run), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const fs::path plots = run / "plots";
  for (const char* f : {"speed_histogram", "film_thickness_cdf", "solid_fraction_rz"})
    EXPECT_NE(r.out.find(std::string("skipped ") + f + " for dry: no " + f + ".csv"), std::string::npos) << r.out;
  std::vector<fs::path> expected;
  for (const char* f : {"timeseries_motion.png", "timeseries_contacts.png", "timeseries_other.png",
                        "contact_durations.png", "snapshot.png"}) {
    expected.push_back(plots / f);
    EXPECT_NE(r.out.find("wrote " + (plots / f).string()), std::string::npos) << "printed: " << r.out;
  }
  expect_drawn_pngs(expected, dir);

  // Every column of timeseries.csv is on some page.
  json manifest = json::parse(slurp(plots / "manifest.json"));
  std::set<std::string> drawn;
  for (const auto& f : manifest["figures"])
    if (f["kind"] == "timeseries")
      for (const auto& p : f["panels"]) drawn.insert(p["quantity"].get<std::string>());
  for (const auto& column : csv_header(run / "timeseries.csv")) {
    if (column != "time") {
      EXPECT_TRUE(drawn.count(column)) << column << " is on no page";
    }
  }
  EXPECT_EQ(panel(manifest, "timeseries_motion.png", "kinetic_energy")["series"], json::array({"dry"}));
  const json durations = panel(manifest, "contact_durations.png", "duration_wall");
  ASSERT_FALSE(durations.is_null()) << manifest.dump(2);

  // With the sensors' files, their figures too.
  write_sensor_files(run);
  r = run_granula("plot " + quoted(run) + " --out " + quoted(dir / "all"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("skipped"), std::string::npos) << r.out;
  std::vector<fs::path> sensors;
  for (const char* f : {"speed_histogram.png", "film_thickness_cdf.png", "solid_fraction_rz.png"})
    sensors.push_back(dir / "all" / f);
  expect_drawn_pngs(sensors, dir);
  manifest = json::parse(slurp(dir / "all" / "manifest.json"));
  EXPECT_EQ(panel(manifest, "film_thickness_cdf.png", "film_thickness_cdf")["series"],
            json::array({"t = 1 ms", "t = 2 ms", "t = 2.5 ms (sampled at 3 ms)"}));
  EXPECT_EQ(panel(manifest, "speed_histogram.png", "speed")["series"], json::array({"dry (2.4% ≥ 2.5 m/s)"}));
}

TEST(Plot, SeveralRunsOverlayOneChartPerQuantity) {
  if (!has_matplotlib()) GTEST_SKIP() << "no matplotlib for /usr/bin/python3 (scripts/install_deps.sh --tests)";
  const fs::path dir = scratch();
  const fs::path dry = short_run(dir, "dry");
  // "wet": the same run with one more column, which only it has.
  const fs::path wet = dir / "wet";
  fs::copy(dry, wet, fs::copy_options::recursive);
  {
    std::ifstream in(dry / "timeseries.csv");
    std::ofstream out(wet / "timeseries.csv");
    std::string line;
    for (int row = 0; std::getline(in, line); ++row)
      out << line << "," << (row == 0 ? std::string("liquid_on_particles") : std::to_string(1e-9 * row)) << "\n";
  }
  Result r = run_granula("plot " + quoted(dry) + " " + quoted(wet), dir);
  EXPECT_EQ(r.exit_code, 2) << "several folders need --out: " << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;

  const fs::path plots = dir / "plots";
  r = run_granula("plot " + quoted(dry) + " " + quoted(wet) + " --out " + quoted(plots), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json manifest = json::parse(slurp(plots / "manifest.json"));
  ASSERT_EQ(manifest["runs"].size(), 2u);
  EXPECT_EQ(manifest["runs"][0]["label"], "dry");
  EXPECT_EQ(manifest["runs"][1]["label"], "wet");
  for (const char* q : {"kinetic_energy", "mean_speed", "n_particles"})
    EXPECT_EQ(panel(manifest, "timeseries_motion.png", q)["series"], json::array({"dry", "wet"})) << q;
  EXPECT_EQ(panel(manifest, "timeseries_contacts.png", "n_wall_contacts")["series"], json::array({"dry", "wet"}));
  EXPECT_EQ(panel(manifest, "timeseries_liquid.png", "liquid_on_particles")["series"], json::array({"wet"}));
  EXPECT_EQ(panel(manifest, "contact_durations.png", "duration_wall")["series"], json::array({"dry", "wet"}));
  std::vector<fs::path> expected;
  for (const char* f : {"timeseries_motion.png", "timeseries_contacts.png", "timeseries_liquid.png",
                        "contact_durations.png", "snapshot_dry.png", "snapshot_wet.png"}) {
    expected.push_back(plots / f);
    EXPECT_NE(r.out.find("wrote " + (plots / f).string()), std::string::npos) << r.out;
  }
  expect_drawn_pngs(expected, dir);
}

TEST(Plot, MissingMatplotlibNamesTheDebianPackage) {
  const fs::path dir = scratch();
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "timeseries.csv") << "step,time,n_particles\n0,0,1\n";
  // A "python" that cannot import matplotlib (nor anything else).
  const fs::path python = dir / "python_without_matplotlib";
  std::ofstream(python) << "#!/bin/sh\necho \"ModuleNotFoundError: No module named 'matplotlib'\" >&2\nexit 1\n";
  fs::permissions(python, fs::perms::owner_all);
  const Result r = run_granula("plot " + quoted(dir / "run") + " --python " + quoted(python), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(python.string()), std::string::npos) << "names the Python tried: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "plots"));

  // The same through the library call, without a process of granula.
  EXPECT_EQ(granula::cli::python_candidates(python.string()), std::vector<std::string>{python.string()});
  EXPECT_EQ(granula::cli::python_candidates(""), (std::vector<std::string>{"/usr/bin/python3", "python3"}));
  try {
    granula::cli::find_python((dir / "no_such_python").string());
    ADD_FAILURE() << "a Python that does not exist was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("python3-matplotlib"), std::string::npos) << e.what();
  }
}

TEST(Plot, AFolderWithoutTimeseriesIsAClearError) {
  const fs::path dir = scratch();
  fs::create_directories(dir / "not_a_run");
  std::ofstream(dir / "not_a_run" / "notes.txt") << "hello\n";
  Result r = run_granula("plot " + quoted(dir / "not_a_run"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error: " + (dir / "not_a_run").string() + ": no timeseries.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "not_a_run" / "plots"));
  // Every bad folder at once; a missing one said so.
  r = run_granula("plot " + quoted(dir / "not_a_run") + " " + quoted(dir / "gone") + " --out " + quoted(dir / "p"),
                  dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no timeseries.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir / "gone").string() + ": no such folder"), std::string::npos) << r.err;
  r = run_granula("plot", dir);
  EXPECT_EQ(r.exit_code, 2) << "no folder is a usage error: " << r.err;
}

TEST(Plot, TheScriptIsFoundBesideTheExecutable) {
  const fs::path script = granula::cli::find_plot_script();
  EXPECT_EQ(script.filename(), "granula_plot.py");
  EXPECT_TRUE(fs::is_regular_file(script)) << script;
  // The build tree's copy (<bin>/../share/granula) comes before the source tree's.
  const fs::path beside = fs::path(GRANULA_EXECUTABLE).parent_path().parent_path() / "share" / "granula" /
                          "granula_plot.py";
  if (fs::exists(beside)) {
    EXPECT_EQ(fs::weakly_canonical(script), fs::weakly_canonical(beside));
  }
  for (const char* file : {"granula_plot.py", "granula_plot_data.py"}) {
    EXPECT_EQ(slurp(script.parent_path() / file), slurp(fs::path(GRANULA_SOURCE_DIR) / "tools" / file))
        << file << ": the copy beside the executable is missing or stale";
  }
}
