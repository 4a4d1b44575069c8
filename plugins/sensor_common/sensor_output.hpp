// SPDX-License-Identifier: MIT
#pragma once
// What the sensor plugins (plugins/sensor_*/) share: their output file names,
// checked to stay inside the run's output folder and off the kernel's own
// files; the time window [start, stop] they sample in; and number formatting.
// The files are written whole, under a temporary name renamed onto the final
// one (writer_vtk/atomic_file.hpp), so a crash never leaves a truncated file.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granula/plugin.hpp"
#include "granula/state.hpp"

#include "writer_vtk/atomic_file.hpp"
#include "writer_vtk/output_path.hpp"

namespace granula::sensor {

// The files the kernel writes into every output folder (kernel/io/run_output.cpp).
inline constexpr const char* kKernelFiles[] = {"summary.json", "timeseries.csv", "contacts.csv", "particles_final.csv",
                                               "resolved_config.json"};

// params/<key>: a relative path inside the output folder that is none of the
// kernel's files (the schema's pattern says the first part too; this check
// serves a host that skips validation).
inline std::string checked_output_file(const std::string& value, const char* key) {
  const std::string path = writer::checked_relative_path(value, key, false);
  for (const char* kernel_file : kKernelFiles) {
    if (path == kernel_file) {
      throw std::invalid_argument(fmt::format(
          "params/{}: \"{}\" is one of the kernel's own output files (summary.json, timeseries.csv, contacts.csv, "
          "particles_final.csv, resolved_config.json); choose another name",
          key, value));
    }
  }
  return path;
}

// The output folder a writer call names (the current folder if none).
inline std::filesystem::path output_root(const char* output_dir) {
  return std::filesystem::path(output_dir && *output_dir ? output_dir : ".");
}

// Writes `text` to root/file via a temporary file and a rename.
inline void write_atomically(const std::filesystem::path& root, const std::string& file, const std::string& text) {
  const std::filesystem::path path = root / file;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  writer::AtomicFile out(path);
  out.write(text);
  out.commit();
}

// A time window [start, stop] of simulated time. Output times are multiples of
// dt, computed as step * dt, so "at or after t" compares with half a step of
// slack: an output at 0.99999999999 s is the output at 1 s.
struct TimeWindow {
  double start = 0.0;
  double stop = std::numeric_limits<double>::infinity();
  double slack = 0.0;  // s; half the time step, from setup()

  bool reached(double t, double at) const { return t >= at - slack; }
  bool contains(double t) const { return reached(t, start) && t <= stop + slack; }
  bool closed(double t) const { return t > stop + slack; }
  bool open_ended() const { return std::isinf(stop); }
  std::string text() const {
    return open_ended() ? fmt::format("[{}, end of run]", start) : fmt::format("[{}, {}]", start, stop);
  }
};

// start (default 0 from the schema) and the optional stop; stop < start refused.
inline TimeWindow window_from(const nlohmann::json& params) {
  TimeWindow w;
  w.start = params.value("start", 0.0);
  const auto stop = params.find("stop");
  if (stop != params.end()) w.stop = stop->get<double>();
  if (!(w.stop >= w.start)) {
    throw std::invalid_argument(fmt::format("params/stop: must be >= start ({} s), got {} s", w.start, w.stop));
  }
  return w;
}

// Which output calls a windowed writer samples: write() calls whose time is in
// the window, each step once (the kernel calls write() at t = 0 and at every
// output time). The first call past the window closes it: the writer then
// writes its file, once. finish() closes it too if that has not happened; the
// end state is not sampled there (it is an output time only if the run's
// length is a multiple of output.interval, and then write() saw it already).
class WindowedSampling {
 public:
  enum class Action { kSkip, kSample, kClose };

  explicit WindowedSampling(TimeWindow window = {}) : window_(window) {}
  const TimeWindow& window() const { return window_; }
  void set_slack(double slack) { window_.slack = slack; }

  Action on_write(const OutputContext& out) {
    if (closed_) return Action::kSkip;
    if (window_.closed(out.time)) {
      closed_ = true;
      return Action::kClose;
    }
    if (!window_.contains(out.time) || (samples_ > 0 && out.step == last_step_)) return Action::kSkip;
    if (samples_ == 0) first_time_ = out.time;
    last_time_ = out.time;
    last_step_ = out.step;
    ++samples_;
    return Action::kSample;
  }
  // True if the file is still to be written.
  bool on_finish() {
    if (closed_) return false;
    closed_ = true;
    return true;
  }

  std::uint64_t samples() const { return samples_; }
  // Checkpoints (the sensors' save_state / restore_state); the window is config.
  void save(StateWriter& out) const {
    out.write(closed_), out.write(samples_), out.write(last_step_), out.write(first_time_), out.write(last_time_);
  }
  void restore(StateReader& in) {
    closed_ = in.read<bool>(), samples_ = in.read<std::uint64_t>(), last_step_ = in.read<std::uint64_t>();
    first_time_ = in.read<double>(), last_time_ = in.read<double>();
  }
  // "output_times=N window=[a, b] s sampled=[first, last] s" for a '#' line.
  std::string summary() const {
    std::string s = fmt::format("output_times={} window={} s", samples_, window_.text());
    if (samples_ > 0) s += fmt::format(" sampled=[{}, {}] s", first_time_, last_time_);
    return s;
  }

 private:
  TimeWindow window_;
  bool closed_ = false;
  std::uint64_t samples_ = 0;
  std::uint64_t last_step_ = 0;
  double first_time_ = 0.0, last_time_ = 0.0;
};

// The suffix of an instance's observable and history names: empty for an
// instance under its plugin id (the default name), else "_" and its name in
// lower snake case, so that two instances (two windows, say) report separate
// columns of timeseries.csv: "mean_contact_duration" and
// "mean_contact_duration_late" for an instance named "late".
inline std::string instance_suffix(const char* instance_name, const char* plugin_id) {
  const std::string name = instance_name ? instance_name : "";
  if (name.empty() || name == plugin_id) return "";
  std::string suffix = "_";
  for (const char c : name) {
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))
      suffix += c;
    else if (c >= 'A' && c <= 'Z')
      suffix += static_cast<char>(c - 'A' + 'a');
    else
      suffix += '_';
  }
  return suffix;
}

// A CSV cell: the shortest text that reads back as the same double (fmt's {});
// "inf" and "nan" as numpy and pandas read them.
inline void put_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
  } else {
    fmt::format_to(std::back_inserter(out), "{}", v);
  }
}

}  // namespace granula::sensor
