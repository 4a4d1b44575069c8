// SPDX-License-Identifier: MIT
// Default options of the sanitizer runtimes, compiled into every executable
// of a GRANULA_SANITIZE build (cmake/Sanitizers.cmake). The runtimes call
// these functions at start-up; options in the environment (ASAN_OPTIONS,
// UBSAN_OPTIONS, LSAN_OPTIONS) are parsed after them and win.
//
// Why here and not in CTest's ENVIRONMENT: they then hold for every way a
// binary starts: ctest, the tests that spawn the granula executable,
// gtest_discover_tests listing a test binary at build time, a developer
// running one by hand. docs/sanitizers-and-fuzzing.md lists them.

extern "C" {

// detect_leaks: LeakSanitizer at exit (on by default on x86_64 Linux; said so
//   that a build elsewhere does not silently lose it).
// check_initialization_order, strict_init_order: a static initializer that
//   reads a global of another translation unit before it is initialized.
// detect_stack_use_after_return: a pointer or reference to a returned
//   function's local used later (fake stack frames; a little slower).
// strict_string_checks: the whole string argument of strlen/strcmp/... must
//   be addressable, not only the bytes read.
__attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "detect_leaks=1:check_initialization_order=1:strict_init_order=1:"
         "detect_stack_use_after_return=1:strict_string_checks=1";
}

// A full stack trace for each report; with -fno-sanitize-recover=undefined
// the first report ends the process anyway.
__attribute__((visibility("default"), used)) const char* __ubsan_default_options() {
  return "print_stacktrace=1:halt_on_error=1";
}

}  // extern "C"
