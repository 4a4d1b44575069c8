// SPDX-License-Identifier: MIT
#pragma once
// A file written under a temporary name and renamed onto its final name only
// when complete, so that a crash never leaves a half-written file with the name
// ParaView (or a script) would read. rename() within one folder is atomic on
// POSIX: a reader sees either the old file or the new one.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace granula::writer {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
    temp_ = path_;
    temp_ += ".tmp";
    file_ = std::fopen(temp_.c_str(), "wb");
    if (!file_) fail("cannot open");
    // Large stdio buffer: the ascii path issues many small writes.
    std::setvbuf(file_, nullptr, _IOFBF, std::size_t{1} << 20);
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    // Not committed (an exception on the way): drop the temporary file.
    if (file_) {
      std::fclose(file_);
      std::error_code ignored;
      std::filesystem::remove(temp_, ignored);
    }
  }

  std::FILE* get() const { return file_; }
  const std::filesystem::path& path() const { return path_; }

  void write(const void* data, std::size_t bytes) {
    if (bytes > 0 && std::fwrite(data, 1, bytes, file_) != bytes) fail("cannot write");
  }
  void write(const std::string& text) { write(text.data(), text.size()); }

  // Closes the temporary file and renames it onto the final name.
  void commit() {
    const bool failed = std::ferror(file_) != 0;
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (failed || closed != 0) {
      std::error_code ignored;
      std::filesystem::remove(temp_, ignored);
      fail("cannot write");
    }
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec) {
      std::error_code ignored;
      std::filesystem::remove(temp_, ignored);
      throw std::runtime_error("cannot rename " + temp_.string() + " to " + path_.string() + ": " + ec.message());
    }
  }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(std::string(what) + " " + temp_.string() + ": " + std::strerror(errno));
  }

  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
};

}  // namespace granula::writer
