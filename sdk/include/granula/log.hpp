// SPDX-License-Identifier: MIT
#pragma once
// Logging across the plugin boundary. The kernel owns one spdlog logger per
// plugin instance and hands the plugin a plain C sink for it; the plugin formats
// with fmt and never touches global logging state. The hot path must not log.
#include <cstddef>
#include <string>

#include <fmt/format.h>

namespace granula {

enum class LogLevel : int { kTrace = 0, kDebug = 1, kInfo = 2, kWarn = 3, kError = 4 };

struct LogSink {
  void* context;
  void (*write)(void* context, int level, const char* message, std::size_t length);
  int min_level;  // messages below this level are dropped before formatting
};

class Log {
 public:
  Log() = default;
  explicit Log(const LogSink* sink) : sink_(sink) {}

  bool enabled(LogLevel level) const { return sink_ && static_cast<int>(level) >= sink_->min_level; }

  template <class... Args>
  void log(LogLevel level, fmt::format_string<Args...> format, Args&&... args) const {
    if (!enabled(level)) return;
    const std::string text = fmt::format(format, std::forward<Args>(args)...);
    sink_->write(sink_->context, static_cast<int>(level), text.data(), text.size());
  }
  template <class... Args>
  void debug(fmt::format_string<Args...> f, Args&&... a) const { log(LogLevel::kDebug, f, std::forward<Args>(a)...); }
  template <class... Args>
  void info(fmt::format_string<Args...> f, Args&&... a) const { log(LogLevel::kInfo, f, std::forward<Args>(a)...); }
  template <class... Args>
  void warn(fmt::format_string<Args...> f, Args&&... a) const { log(LogLevel::kWarn, f, std::forward<Args>(a)...); }
  template <class... Args>
  void error(fmt::format_string<Args...> f, Args&&... a) const { log(LogLevel::kError, f, std::forward<Args>(a)...); }

 private:
  const LogSink* sink_ = nullptr;
};

}  // namespace granula
