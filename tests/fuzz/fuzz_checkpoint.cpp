// SPDX-License-Identifier: MIT
// Fuzz target checkpoint: any bytes as a checkpoint file through
// parse_checkpoint (kernel/io/checkpoint_file.hpp), the function
// read_checkpoint_file hands a file's bytes to.
//
// The file ends in a CRC-32 of everything before it, which random bytes
// almost never match, so the sections behind it would go unfuzzed. The first
// input byte therefore picks one of two modes:
//   odd:  the rest is a checkpoint without its checksum; the harness appends
//         the right one, so the fuzzer reaches the header and section parser;
//   even: the rest is the file as it is (the checksum and size checks).
// A checkpoint that parses must serialize back to exactly the bytes it came
// from (the format has one encoding of each value), and parse again to the
// same data.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <boost/crc.hpp>

#include "fuzz_support.hpp"
#include "io/checkpoint_file.hpp"

using namespace granula::kernel;

namespace {

bool same(const CheckpointData& a, const CheckpointData& b) {
  if (a.format_version != b.format_version || a.abi != b.abi || a.config_hash != b.config_hash ||
      a.step != b.step || std::memcmp(&a.time, &b.time, sizeof a.time) != 0 || a.sections.size() != b.sections.size())
    return false;
  for (std::size_t k = 0; k < a.sections.size(); ++k) {
    const auto &x = a.sections[k], &y = b.sections[k];
    if (x.name != y.name || x.version != y.version || x.payload != y.payload) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    boost::crc_32_type crc;  // the format's checksum (checkpoint_file.cpp)
    crc.process_bytes(bytes.data(), bytes.size());
    const std::uint32_t sum = crc.checksum();
    char tail[4];
    std::memcpy(tail, &sum, 4);  // little endian, as the format
    bytes.append(tail, 4);
  }
  CheckpointData parsed;
  if (!granula::fuzz::refuses_or_returns([&] { parsed = parse_checkpoint(bytes, "fuzz.gck"); })) return 0;
  const std::string again = serialize_checkpoint(parsed);
  granula::fuzz::check(again == bytes, "serialize_checkpoint(parse_checkpoint(bytes)) differs from bytes");
  CheckpointData reparsed;
  granula::fuzz::check(granula::fuzz::refuses_or_returns([&] { reparsed = parse_checkpoint(again, "again.gck"); }),
                       "a serialized checkpoint is refused");
  granula::fuzz::check(same(parsed, reparsed), "a serialized checkpoint parses to other data");
  return 0;
}
