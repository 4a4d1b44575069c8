// SPDX-License-Identifier: MIT
#pragma once
// Small, locale-independent text helpers for the particle file readers.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace granula::kernel::text {

std::string_view trim(std::string_view s);
// Fields between separators, each trimmed ("a, b,,c" -> "a" "b" "" "c").
std::vector<std::string_view> split(std::string_view line, char separator);
// Runs of non-whitespace.
std::vector<std::string_view> split_whitespace(std::string_view line);

// The whole of s as a number (std::from_chars: no locale, exact rounding);
// "nan" and "inf" parse, so check std::isfinite. A leading '+' is accepted.
std::optional<double> parse_double(std::string_view s);
std::optional<std::uint64_t> parse_uint(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

// Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to `name` if it is close enough to be a likely typo
// (distance <= max(2, |name| / 3)), else empty.
std::string closest(std::string_view name, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");
// "'x'" quoted and shortened to at most 40 characters for error messages.
std::string quote(std::string_view s);

}  // namespace granula::kernel::text
