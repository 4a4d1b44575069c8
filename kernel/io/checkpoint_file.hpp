// SPDX-License-Identifier: MIT
#pragma once
// The checkpoint file format (docs/checkpoints.md): one binary file per
// checkpoint, `checkpoint_<step>.gck` in the run's output folder.
//
//   offset  size  field
//   0       8     magic "GRANCKPT"
//   8       4     format version (kCheckpointFormatVersion), little endian
//   12      4     plugin ABI of the granula that wrote it
//   16      8     hash of the resolved config (checkpoint_config_hash)
//   24      8     step
//   32      8     time (IEEE double)
//   40      4     section count S
//   then S sections, each:
//           4     name length L, then L bytes of name ("kernel", "plugin:<instance>")
//           4     the section's own version (a plugin's state_version())
//           8     payload length P, then P bytes of payload
//   last    4     CRC-32 (boost::crc_32_type) of every byte before it
//
// Everything little endian (the only byte order granula builds for; checked at
// compile time in the .cpp). A file is valid only as a whole: parse_checkpoint
// checks the size, magic, version and checksum before it reads any section, so
// a truncated or corrupted file is refused, never half-read.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace granula::kernel {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

// A checkpoint that cannot be used: the message names the file and what is
// wrong with it (what was expected, what was found).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointSection {
  std::string name;
  std::int32_t version = 0;
  std::string payload;
};

struct CheckpointData {
  std::uint32_t format_version = kCheckpointFormatVersion;
  std::uint32_t abi = 0;
  std::uint64_t config_hash = 0;
  std::uint64_t step = 0;
  double time = 0.0;
  std::vector<CheckpointSection> sections;

  // The section of that name, or nullptr.
  const CheckpointSection* find(const std::string& name) const;
};

// The file's bytes (checksum appended).
std::string serialize_checkpoint(const CheckpointData& data);

// Parses a whole file's bytes. Throws CheckpointError naming source_name for
// anything that is not a complete checkpoint of this format version: too
// short, wrong magic, another version, a checksum mismatch, a section running
// past the end, trailing bytes. Never reads out of bounds, whatever the input.
CheckpointData parse_checkpoint(const std::string& bytes, const std::string& source_name);

// Reads and parses a file (CheckpointError if it cannot be read).
CheckpointData read_checkpoint_file(const std::string& path);

// FNV-1a 64 of the text: the config identity a restart compares.
std::uint64_t checkpoint_config_hash(const std::string& canonical_config_text);

}  // namespace granula::kernel
