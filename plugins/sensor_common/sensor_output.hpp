// SPDX-License-Identifier: MIT
#pragma once
// What the sensor plugins (plugins/sensor_*/) share: their output file names,
// checked to stay inside the run's output folder and off the kernel's own
// files; the time window [start, stop] they sample in; and number formatting.
// The files are written whole, under a temporary name renamed onto the final
// one (writer_vtk/atomic_file.hpp), so a crash never leaves a truncated file.
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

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
    return open_ended() ? fmt::format("[{:.17g}, end of run]", start) : fmt::format("[{:.17g}, {:.17g}]", start, stop);
  }
};

// start (default 0 from the schema) and the optional stop; stop < start refused.
inline TimeWindow window_from(const nlohmann::json& params) {
  TimeWindow w;
  w.start = params.value("start", 0.0);
  const auto stop = params.find("stop");
  if (stop != params.end()) w.stop = stop->get<double>();
  if (!(w.stop >= w.start)) {
    throw std::invalid_argument(
        fmt::format("params/stop: must be >= start ({:.17g} s), got {:.17g} s", w.start, w.stop));
  }
  return w;
}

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
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) suffix += c;
    else if (c >= 'A' && c <= 'Z') suffix += static_cast<char>(c - 'A' + 'a');
    else suffix += '_';
  }
  return suffix;
}

// A CSV cell: 17 significant digits (every double reads back exactly);
// "inf" and "nan" as numpy and pandas read them.
inline void put_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
  } else {
    fmt::format_to(std::back_inserter(out), "{:.17g}", v);
  }
}

}  // namespace granula::sensor
