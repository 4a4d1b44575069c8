// SPDX-License-Identifier: MIT
#include "sim/plugin_slot.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace granula::kernel {

PluginLog::PluginLog(const std::string& name) {
  // Share the default logger's sinks so plugin messages land where the kernel's do.
  auto base = spdlog::default_logger();
  logger_ = std::make_shared<spdlog::logger>(name, base->sinks().begin(), base->sinks().end());
  logger_->set_level(base->level());
  sink_.context = this;
  sink_.write = &PluginLog::write;
  sink_.min_level = static_cast<int>(logger_->level());
}

void PluginLog::write(void* context, int level, const char* message, std::size_t length) {
  auto* self = static_cast<PluginLog*>(context);
  self->logger_->log(static_cast<spdlog::level::level_enum>(level), "[{}] {}", self->logger_->name(),
                     std::string_view(message, length));
}

}  // namespace granula::kernel
