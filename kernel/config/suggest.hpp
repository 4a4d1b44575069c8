// SPDX-License-Identifier: MIT
#pragma once
// "Did you mean" for misspelled keys, enum values and plugin ids.
#include <cstddef>
#include <string>
#include <vector>

namespace granula::kernel {

// Optimal string alignment distance (Levenshtein plus adjacent transposition,
// so "rmp" is one edit from "rpm").
std::size_t edit_distance(const std::string& a, const std::string& b);

// Up to `max_count` candidates close to `word`, best first (ties by name). A
// candidate counts as close when at most about a third of `word` differs.
std::vector<std::string> suggest(const std::string& word, const std::vector<std::string>& candidates,
                                 std::size_t max_count = 3);

// `did you mean "a"?` / `did you mean "a" or "b"?`; empty when there is none.
std::string did_you_mean(const std::vector<std::string>& suggestions);

// `"a", "b", "c"` (quoted, comma separated).
std::string quoted_list(const std::vector<std::string>& words);

}  // namespace granula::kernel
