// SPDX-License-Identifier: MIT
#pragma once
// What a fuzz target accepts as the answer to an input
// (docs/sanitizers-and-fuzzing.md): the reader returns, or it refuses the
// input with its own error, a std::runtime_error (the reader's error types all
// derive from it) with a message. Anything else is a finding and aborts, so
// that libFuzzer keeps the input as a crash and the replay test fails on it:
//   - another exception escaping: a raw nlohmann::json::exception,
//     std::out_of_range or std::invalid_argument from std::stoi and friends,
//     std::length_error, std::bad_alloc, anything not from std::exception;
//   - a refusal with an empty message (the user would learn nothing);
//   - a property of the target's own (e.g. a parse/serialize round trip) that
//     fails: check() below.
// Crashes, sanitizer reports and hangs need nothing here: the sanitizers and
// libFuzzer (-timeout) report them themselves.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace granula::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

// GRANULA_FUZZ_VERBOSE=1 prints each refusal's message: to see why a seed
// is refused, e.g. fuzz_stl_reader_replay tests/fuzz/corpus/stl_reader.
inline bool verbose() {
  static const bool on = std::getenv("GRANULA_FUZZ_VERBOSE") != nullptr;
  return on;
}

// Runs body(); returns true if it returned, false if it refused the input
// with a std::runtime_error carrying a message. Anything else is a finding.
template <class Body>
bool refuses_or_returns(Body&& body) {
  try {
    body();
    if (verbose()) std::fprintf(stderr, "accepted\n");
    return true;
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty())
      finding(std::string("a refusal (") + typeid(e).name() + ") with an empty message");
    if (verbose()) std::fprintf(stderr, "refused: %s\n", e.what());
    return false;
  } catch (const std::exception& e) {
    finding(std::string("unexpected exception ") + typeid(e).name() + " (not the reader's own error): " + e.what());
  } catch (...) {
    finding("an exception not derived from std::exception");
  }
}

}  // namespace granula::fuzz
