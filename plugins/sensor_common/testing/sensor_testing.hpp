// SPDX-License-Identifier: MIT
#pragma once
// Shared by the sensor plugins' tests: refusals of bad params through the real
// loader, and the sensors' CSV files read back (comment lines, columns, rows).
// Include after the -Wrestrict pragma of contact_common/testing/schema_checks.hpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/scene.hpp"

namespace granula::sensor::testing {

// A scene of one pellet with `entry` as the whole pipeline must be refused,
// and the message must name every one of `parts` (a JSON pointer, a key).
inline void expect_refused(const nlohmann::json& entry, const std::filesystem::path& dir,
                           std::initializer_list<std::string> parts) {
  nlohmann::json doc = granula::test::pellet_scene(1e-6, 10);
  granula::test::write_particles_csv(dir / "one.csv", {{{0, 0, 0}, {}, {}, 2.1e-3}});
  doc["particles"] = nlohmann::json::array({{{"type", "csv"}, {"file", "one.csv"}, {"species", "p"}}});
  doc["pipeline"] = nlohmann::json::array({entry});
  try {
    granula::test::build(doc, dir);
    ADD_FAILURE() << "accepted " << entry.dump();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    for (const std::string& part : parts) EXPECT_NE(what.find(part), std::string::npos) << part << " not in: " << what;
  }
}

struct CsvFile {
  std::vector<std::string> comments;  // lines starting with '#', without it
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

// '#' lines, then the header row, then rows of numbers (strtod: "inf", "nan").
inline CsvFile read_csv(const std::filesystem::path& path) {
  CsvFile f;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      f.comments.push_back(line.substr(1));
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!header) {
      f.columns = cells;
      header = true;
      continue;
    }
    std::vector<double> row;
    for (const std::string& c : cells) {
      char* end = nullptr;
      row.push_back(std::strtod(c.c_str(), &end));
      EXPECT_EQ(*end, '\0') << "not a number: " << c << " in " << path;
    }
    EXPECT_EQ(row.size(), f.columns.size()) << line;
    f.rows.push_back(row);
  }
  return f;
}

// No temporary file left in the output folder (the files are renamed into place).
inline void expect_no_temporary_files(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << e.path();
    EXPECT_EQ(name.find(".part"), std::string::npos) << e.path();
  }
}

}  // namespace granula::sensor::testing
