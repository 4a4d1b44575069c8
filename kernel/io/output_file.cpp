// SPDX-License-Identifier: MIT
#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

namespace granula::kernel {

namespace {

std::string error_text(int err) { return std::strerror(err); }

// GRANULA_FAULT_WRITE=NAME:BYTES (see output_file.hpp).
std::int64_t fault_for(const std::filesystem::path& path) {
  const char* spec = std::getenv("GRANULA_FAULT_WRITE");
  if (!spec) return -1;
  const std::string s(spec);
  const auto colon = s.rfind(':');
  if (colon == std::string::npos) return -1;
  const std::string name = s.substr(0, colon);
  std::string file = path.filename().string();
  if (file.size() > 4 && file.compare(file.size() - 4, 4, ".tmp") == 0) file.resize(file.size() - 4);
  if (file != name) return -1;
  return std::strtoll(s.c_str() + colon + 1, nullptr, 10);
}

}  // namespace

OutputFile OutputFile::create(const std::filesystem::path& path) {
  OutputFile f;
  f.path_ = path;
  f.fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (f.fd_ < 0) throw WriteError(fmt::format("cannot create {}: {}", path.string(), error_text(errno)));
  f.fault_after_ = fault_for(path);
  return f;
}

OutputFile OutputFile::resume(const std::filesystem::path& path, std::uint64_t size) {
  OutputFile f;
  f.path_ = path;
  f.fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (f.fd_ < 0) throw WriteError(fmt::format("cannot open {} to continue it: {}", path.string(), error_text(errno)));
  const off_t end = ::lseek(f.fd_, 0, SEEK_END);
  if (end < 0 || static_cast<std::uint64_t>(end) < size)
    throw WriteError(fmt::format("cannot continue {}: it has {} bytes, the checkpoint was taken at {}", path.string(),
                                 end < 0 ? 0 : static_cast<long long>(end), size));
  if (::ftruncate(f.fd_, static_cast<off_t>(size)) != 0 || ::lseek(f.fd_, static_cast<off_t>(size), SEEK_SET) < 0)
    throw WriteError(fmt::format("cannot cut {} to {} bytes: {}", path.string(), size, error_text(errno)));
  f.written_ = size;
  f.fault_after_ = fault_for(path);
  return f;
}

OutputFile::OutputFile(OutputFile&& o) noexcept { *this = std::move(o); }

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    pending_ = std::move(o.pending_);
    written_ = o.written_;
    fault_after_ = o.fault_after_;
    o.fd_ = -1;
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);  // an error here has nobody to go to: close() reports it
}

void OutputFile::write_all(const char* data, std::size_t n) {
  while (n > 0) {
    std::size_t chunk = n;
    if (fault_after_ >= 0) {
      const auto limit = static_cast<std::uint64_t>(fault_after_);
      const std::uint64_t room = limit > written_ ? limit - written_ : 0;
      if (room == 0) throw WriteError(fmt::format("cannot write {}: {}", path_.string(), error_text(ENOSPC)));
      chunk = std::min<std::size_t>(chunk, static_cast<std::size_t>(room));
    }
    const ssize_t w = ::write(fd_, data, chunk);
    if (w < 0) {
      if (errno == EINTR) continue;  // a signal (SIGINT) arrived: the write goes on
      throw WriteError(fmt::format("cannot write {}: {}", path_.string(), error_text(errno)));
    }
    data += w;
    n -= static_cast<std::size_t>(w);
    written_ += static_cast<std::uint64_t>(w);
  }
}

void OutputFile::flush() {
  if (fd_ < 0 || pending_.empty()) return;
  // The pending text is cleared even on an error: the run stops, and a later
  // attempt (the failure record) must not write half of it again.
  std::string text;
  text.swap(pending_);
  const std::uint64_t before = written_;
  try {
    write_all(text.data(), text.size());
  } catch (const WriteError&) {
    // A full disk may have taken part of the rows: cut them off again, so
    // the file still ends after a whole row.
    if (::ftruncate(fd_, static_cast<off_t>(before)) == 0 && ::lseek(fd_, static_cast<off_t>(before), SEEK_SET) >= 0)
      written_ = before;
    throw;
  }
}

void OutputFile::sync() {
  flush();
  if (fd_ >= 0 && ::fsync(fd_) != 0)
    throw WriteError(fmt::format("cannot write {} to disk (fsync): {}", path_.string(), error_text(errno)));
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw WriteError(fmt::format("cannot write {} (close): {}", path_.string(), error_text(errno)));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    OutputFile f = OutputFile::create(tmp);
    f.append(text);
    f.sync();
    f.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw WriteError(fmt::format("cannot rename {} to {}: {}", tmp.string(), path.filename().string(), ec.message()));
  // The rename itself lasts only once the folder is on the disk.
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems refuse fsync on folders
    ::close(dfd);
  }
}

}  // namespace granula::kernel
