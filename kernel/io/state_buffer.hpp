// SPDX-License-Identifier: MIT
#pragma once
// The kernel's StateWriter and StateReader (granula/state.hpp): bytes into a
// string, and bounds-checked reading back from one, for checkpoint sections.
#include <cstring>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "granula/state.hpp"

namespace granula::kernel {

class BufferWriter final : public StateWriter {
 public:
  void write_bytes(const void* data, std::size_t size) override {
    if (size) bytes_.append(static_cast<const char*>(data), size);
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class BufferReader final : public StateReader {
 public:
  // what: the section's name, for messages ("kernel", "plugin:nozzle").
  BufferReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  void read_bytes(void* data, std::size_t size) override {
    if (size > bytes_.size() - pos_)
      throw std::runtime_error(fmt::format("checkpoint section {} ends early: {} bytes wanted at byte {}, {} left",
                                           what_, size, pos_, bytes_.size() - pos_));
    if (size) std::memcpy(data, bytes_.data() + pos_, size);
    pos_ += size;
  }
  std::size_t remaining() const override { return bytes_.size() - pos_; }

 private:
  const std::string& bytes_;
  std::string what_;
  std::size_t pos_ = 0;
};

}  // namespace granula::kernel
