// SPDX-License-Identifier: MIT
#include "io/checkpoint_file.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <boost/crc.hpp>
#include <fmt/format.h>

#include "granula/abi.hpp"

namespace granula::kernel {

static_assert(std::endian::native == std::endian::little,
              "the checkpoint format is little endian; a big-endian build needs byte swaps in checkpoint_file.cpp");

namespace {

constexpr char kMagic[8] = {'G', 'R', 'A', 'N', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderSize = 8 + 4 + 4 + 8 + 8 + 8 + 4;
constexpr std::size_t kCrcSize = 4;

template <class T>
void put(std::string& out, T value) {
  char buf[sizeof(T)];
  std::memcpy(buf, &value, sizeof(T));
  out.append(buf, sizeof(T));
}

std::uint32_t crc_of(const char* data, std::size_t n) {
  boost::crc_32_type crc;
  crc.process_bytes(data, n);
  return crc.checksum();
}

// Bounds-checked reading of the file's bytes; every failure names the file and
// the offset.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t end, const std::string& source)
      : bytes_(bytes), end_(end), source_(source) {}
  template <class T>
  T get(const char* what) {
    if (end_ - pos_ < sizeof(T))
      throw CheckpointError(fmt::format("{}: truncated checkpoint: {} at byte {} needs {} bytes, {} left", source_, what,
                                        pos_, sizeof(T), end_ - pos_));
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::string take(std::uint64_t n, const char* what) {
    if (end_ - pos_ < n)
      throw CheckpointError(fmt::format("{}: corrupted checkpoint: {} at byte {} says {} bytes, only {} left", source_,
                                        what, pos_, n, end_ - pos_));
    std::string s = bytes_.substr(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return end_ - pos_; }

 private:
  const std::string& bytes_;
  std::size_t end_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

const CheckpointSection* CheckpointData::find(const std::string& name) const {
  for (const auto& s : sections)
    if (s.name == name) return &s;
  return nullptr;
}

std::string serialize_checkpoint(const CheckpointData& data) {
  std::string out;
  std::size_t size = kHeaderSize + kCrcSize;
  for (const auto& s : data.sections) size += 4 + s.name.size() + 4 + 8 + s.payload.size();
  out.reserve(size);
  out.append(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, data.format_version);
  put<std::uint32_t>(out, data.abi);
  put<std::uint64_t>(out, data.config_hash);
  put<std::uint64_t>(out, data.step);
  put<double>(out, data.time);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(data.sections.size()));
  for (const auto& s : data.sections) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(s.name.size()));
    out += s.name;
    put<std::int32_t>(out, s.version);
    put<std::uint64_t>(out, s.payload.size());
    out += s.payload;
  }
  put<std::uint32_t>(out, crc_of(out.data(), out.size()));
  return out;
}

CheckpointData parse_checkpoint(const std::string& bytes, const std::string& source) {
  if (bytes.size() < kHeaderSize + kCrcSize)
    throw CheckpointError(fmt::format("{}: truncated checkpoint: {} bytes, a checkpoint has at least {}", source,
                                      bytes.size(), kHeaderSize + kCrcSize));
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw CheckpointError(fmt::format("{}: not a granula checkpoint (the file does not start with \"GRANCKPT\")", source));
  const std::size_t body = bytes.size() - kCrcSize;
  std::uint32_t stored_crc;
  std::memcpy(&stored_crc, bytes.data() + body, kCrcSize);
  Cursor c(bytes, body, source);
  c.take(sizeof(kMagic), "magic");
  CheckpointData d;
  d.format_version = c.get<std::uint32_t>("format version");
  // The version before the checksum: a file of another version may lay out its
  // checksum differently, and "another version" is the useful message.
  if (d.format_version != kCheckpointFormatVersion)
    throw CheckpointError(fmt::format("{}: checkpoint format version {}, this granula reads version {}", source,
                                      d.format_version, kCheckpointFormatVersion));
  const std::uint32_t crc = crc_of(bytes.data(), body);
  if (crc != stored_crc)
    throw CheckpointError(fmt::format("{}: corrupted checkpoint: checksum {:08x} of its {} bytes, the file says {:08x}",
                                      source, crc, body, stored_crc));
  d.abi = c.get<std::uint32_t>("plugin ABI");
  d.config_hash = c.get<std::uint64_t>("config hash");
  d.step = c.get<std::uint64_t>("step");
  d.time = c.get<double>("time");
  const std::uint32_t n = c.get<std::uint32_t>("section count");
  // Each section needs at least 16 bytes: a count beyond that is corrupt, and
  // checking it first keeps a bogus count from reserving memory.
  if (n > c.left() / 16)
    throw CheckpointError(fmt::format("{}: corrupted checkpoint: {} sections in {} bytes", source, n, c.left()));
  d.sections.reserve(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    CheckpointSection s;
    const std::uint32_t len = c.get<std::uint32_t>("section name length");
    s.name = c.take(len, "section name length");
    s.version = c.get<std::int32_t>("section version");
    const std::uint64_t size = c.get<std::uint64_t>("section size");
    s.payload = c.take(size, "section size");
    d.sections.push_back(std::move(s));
  }
  if (c.left() != 0)
    throw CheckpointError(fmt::format("{}: corrupted checkpoint: {} bytes after the last section", source, c.left()));
  return d;
}

CheckpointData read_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot open the checkpoint", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CheckpointError(fmt::format("{}: cannot read the checkpoint", path));
  return parse_checkpoint(text.str(), path);
}

std::uint64_t checkpoint_config_hash(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace granula::kernel
