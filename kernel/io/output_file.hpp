// SPDX-License-Identifier: MIT
#pragma once
// A file the kernel writes row by row (timeseries.csv, contacts.csv): rows
// are collected in memory and written whole at flush(), the run's safe
// points, so the file never ends in the middle of a row, whatever stops the
// process. Every write is checked: a failure (a full disk) throws WriteError
// naming the file.
//
// Test hook: GRANULA_FAULT_WRITE=NAME:BYTES makes every kernel write to a file
// called NAME (the file name, or the temporary of an atomically written file
// NAME) fail with "No space left on device" once BYTES bytes have gone into
// it, so tests reach each output file's error path without a full disk.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace granula::kernel {

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  OutputFile() = default;
  // Creates (truncates) path; throws WriteError naming it.
  static OutputFile create(const std::filesystem::path& path);
  // Opens an existing file and cuts it to `size` bytes (a restart continues
  // from a checkpoint's offset); throws WriteError if it is shorter.
  static OutputFile resume(const std::filesystem::path& path, std::uint64_t size);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  bool is_open() const { return fd_ >= 0; }
  const std::filesystem::path& path() const { return path_; }
  void append(std::string_view text) { pending_.append(text); }
  // Writes what was appended since the last flush; throws WriteError.
  void flush();
  // Also asks the system to put the bytes on the disk (fsync).
  void sync();
  // Bytes in the file (what flush() has written).
  std::uint64_t size() const { return written_; }
  // Flushes and closes; throws WriteError.
  void close();

 private:
  void write_all(const char* data, std::size_t n);
  int fd_ = -1;
  std::filesystem::path path_;
  std::string pending_;
  std::uint64_t written_ = 0;
  std::int64_t fault_after_ = -1;  // GRANULA_FAULT_WRITE for this file, else -1
};

// Writes text to path through path.tmp: written, fsync'ed, renamed over path,
// and the folder fsync'ed, so path holds the old or the new content, never a
// part. Throws WriteError naming the file.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace granula::kernel
