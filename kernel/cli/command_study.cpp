// SPDX-License-Identifier: MIT
// `granula study`: validates the study file with the kernel's schema checker,
// finds a Python (with matplotlib for the charts) and the engine script, and
// hands it the validated study and this executable's path. The engine itself
// is tools/granula_study.py and its package tools/granula_study/.
#include "cli/command_study.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "cli/cli_common.hpp"
#include "cli/command_plot.hpp"
#include "config/study_file.hpp"

namespace granula::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kChartsHint =
    "  granula study draws its charts with matplotlib; on Debian and Ubuntu install the package python3-matplotlib:\n"
    "    sudo apt-get install python3-matplotlib\n"
    "  or name a Python that has matplotlib with --python PATH";

fs::path executable_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the granula executable (/proc/self/exe): " + ec.message());
  return exe;
}

// The validated study, written for the engine to read; removed when done.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "granula-study-XXXXXX").string();
    const int fd = mkstemp(pattern.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + fs::temp_directory_path().string());
    close(fd);
    path_ = pattern;
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TemporaryFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Like system(): while the engine runs, Ctrl-C is the engine's to handle (it
// stops its runs and exits 130); this process waits for it, then cleans up.
class IgnoreInterrupts {
 public:
  IgnoreInterrupts() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGINT, &ignore, &old_int_);
    sigaction(SIGQUIT, &ignore, &old_quit_);
  }
  ~IgnoreInterrupts() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGQUIT, &old_quit_, nullptr);
  }
  IgnoreInterrupts(const IgnoreInterrupts&) = delete;
  IgnoreInterrupts& operator=(const IgnoreInterrupts&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_quit_ {};
};

}  // namespace

fs::path default_study_out(const fs::path& study_file) { return fs::path(study_file.stem().string() + "-out"); }

fs::path find_study_script() {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back((exe.parent_path() / ".." / "share" / "granula" / "granula_study.py").lexically_normal());
  }
#ifdef GRANULA_STUDY_SOURCE_SCRIPT
  candidates.emplace_back(GRANULA_STUDY_SOURCE_SCRIPT);
#endif
  std::vector<std::string> tried;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c;
    tried.push_back(c.string());
  }
  throw std::runtime_error("granula_study.py not found (looked for " + joined(tried, ", ") + ")");
}

int run_study(const StudyRequest& request) {
  const kernel::LoadedStudy study = kernel::load_study(request.study_file, request.study_file.string());
  const fs::path script = find_study_script();

  // A Python with matplotlib draws the charts; without one the engine still
  // runs the variants and writes study.csv, and the command fails after.
  std::string python;
  bool charts = true;
  try {
    python = find_python(request.python);
  } catch (const std::runtime_error&) {
    charts = false;
    for (const auto& candidate : python_candidates(request.python)) {
      if (spawn_and_wait({candidate, "-c", "pass"}, true) == 0) {
        python = candidate;
        break;
      }
    }
    if (python.empty()) {
      throw std::runtime_error(request.python.empty() ? "no Python found (tried " +
                                                            joined(python_candidates(request.python), ", ") + ")"
                                                      : "--python " + request.python + " cannot be run");
    }
  }

  const json input{{"study_file", request.study_file.string()},
                   {"study_path", study.file.string()},
                   {"base_path", study.base_file.string()},
                   {"study", study.doc}};
  const TemporaryFile input_file(input.dump(2) + "\n");
  const fs::path out = request.out_dir.empty() ? default_study_out(request.study_file) : request.out_dir;
  std::vector<std::string> argv{python, script.string(), "--input", input_file.path().string(),
                                "--granula", executable_path().string(), "--out", out.string()};
  if (request.jobs >= 0) argv.insert(argv.end(), {"--jobs", std::to_string(request.jobs)});
  if (request.threads >= 0) argv.insert(argv.end(), {"--threads", std::to_string(request.threads)});
  if (request.rerun) argv.push_back("--rerun");
  if (request.dry_run) argv.push_back("--dry-run");
  if (!charts) argv.push_back("--no-charts");
  int status = 0;
  {
    const IgnoreInterrupts waiting;
    status = spawn_and_wait(argv, false);
  }
  if (status == 127) throw std::runtime_error("cannot run " + python + " " + script.string());
  if (status != 0) return status;
  if (!charts && !request.dry_run) {
    std::cerr << "error: no charts drawn: "
              << (request.python.empty() ? "no Python with matplotlib found (tried " +
                                               joined(python_candidates(request.python), ", ") + ")"
                                         : "--python " + request.python + " cannot import matplotlib")
              << "\n" << kChartsHint << "\n";
    return 1;
  }
  return 0;
}

int command_study(const std::vector<std::string>& args) {
  po::options_description options = command_options("study options");
  options.add_options()("out,o", po::value<std::string>(), "output folder (default ./<study file stem>-out)");
  options.add_options()("jobs,j", po::value<int>(), "variants run at once (0: cores / threads); overrides /runner/jobs");
  options.add_options()("threads,t", po::value<int>(), "OpenMP threads per run (0: all cores); overrides /runner/threads");
  options.add_options()("rerun", "run every variant again, reusing no earlier result");
  options.add_options()("python", po::value<std::string>(),
                        "Python interpreter with matplotlib (default /usr/bin/python3, then python3 on PATH)");
  options.add_options()("dry-run", "validate the study and every variant's config, list what would run, run nothing");
  const Parsed p = parse(args, options, 1);
  if (p.vars.count("help")) {
    print_command_help("granula study STUDY.json [options]", options);
    return 0;
  }
  if (p.positional.empty()) throw UsageError("study needs a STUDY.json file");
  StudyRequest request;
  request.study_file = p.positional[0];
  if (p.vars.count("out")) request.out_dir = p.vars["out"].as<std::string>();
  if (p.vars.count("jobs")) request.jobs = p.vars["jobs"].as<int>();
  if (p.vars.count("threads")) request.threads = p.vars["threads"].as<int>();
  if (p.vars.count("jobs") && request.jobs < 0) throw UsageError("--jobs must be >= 0");
  if (p.vars.count("threads") && request.threads < 0) throw UsageError("--threads must be >= 0");
  request.rerun = p.vars.count("rerun") > 0;
  request.dry_run = p.vars.count("dry-run") > 0;
  if (p.vars.count("python")) request.python = p.vars["python"].as<std::string>();
  return run_study(request);
}

}  // namespace granula::cli
