// SPDX-License-Identifier: MIT
// The checkpoint file format (kernel/io/checkpoint_file.hpp): a round trip
// keeps every byte, and anything that is not a whole checkpoint of this
// version (another version, a flipped bit, a cut file, bogus lengths) is
// refused with a CheckpointError naming the file and what is wrong.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include <boost/crc.hpp>

#include "io/checkpoint_file.hpp"
#include "io/state_buffer.hpp"

namespace {

using granula::kernel::CheckpointData;
using granula::kernel::CheckpointError;
using granula::kernel::parse_checkpoint;
using granula::kernel::serialize_checkpoint;

CheckpointData sample() {
  CheckpointData d;
  d.abi = 4;
  d.config_hash = 0x0123456789abcdefull;
  d.step = 12345;
  d.time = 0.024690000000000001;
  d.sections.push_back({"run", 1, std::string("\x01\x02\x00\x03", 4)});
  d.sections.push_back({"kernel", 1, std::string(1000, '\x7f')});
  d.sections.push_back({"plugin:nozzle", 3, ""});
  return d;
}

// The message of the error parse_checkpoint throws, or "" if it accepts.
std::string refusal(const std::string& bytes) {
  try {
    parse_checkpoint(bytes, "ck.gck");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CheckpointFormat, RoundTripKeepsEverything) {
  const CheckpointData d = sample();
  const CheckpointData back = parse_checkpoint(serialize_checkpoint(d), "ck.gck");
  EXPECT_EQ(back.format_version, granula::kernel::kCheckpointFormatVersion);
  EXPECT_EQ(back.abi, d.abi);
  EXPECT_EQ(back.config_hash, d.config_hash);
  EXPECT_EQ(back.step, d.step);
  EXPECT_EQ(std::memcmp(&back.time, &d.time, sizeof(double)), 0);
  ASSERT_EQ(back.sections.size(), d.sections.size());
  for (std::size_t k = 0; k < d.sections.size(); ++k) {
    EXPECT_EQ(back.sections[k].name, d.sections[k].name);
    EXPECT_EQ(back.sections[k].version, d.sections[k].version);
    EXPECT_EQ(back.sections[k].payload, d.sections[k].payload);
  }
  ASSERT_NE(back.find("plugin:nozzle"), nullptr);
  EXPECT_EQ(back.find("plugin:nozzle")->version, 3);
  EXPECT_EQ(back.find("absent"), nullptr);
}

TEST(CheckpointFormat, AnotherFormatVersionIsRefusedByName) {
  CheckpointData d = sample();
  d.format_version = granula::kernel::kCheckpointFormatVersion + 1;
  const std::string why = refusal(serialize_checkpoint(d));
  EXPECT_NE(why.find("ck.gck"), std::string::npos) << why;
  EXPECT_NE(why.find("format version " + std::to_string(d.format_version)), std::string::npos) << why;
  EXPECT_NE(why.find("reads version " + std::to_string(granula::kernel::kCheckpointFormatVersion)), std::string::npos)
      << why;
}

TEST(CheckpointFormat, EveryFlippedByteIsCaught) {
  const std::string good = serialize_checkpoint(sample());
  for (std::size_t k = 0; k < good.size(); ++k) {
    std::string bad = good;
    bad[k] = static_cast<char>(bad[k] ^ 0x10);
    const std::string why = refusal(bad);
    ASSERT_FALSE(why.empty()) << "byte " << k << " flipped and still accepted";
    EXPECT_NE(why.find("ck.gck"), std::string::npos) << why;
  }
  std::string bad = good;
  bad[200] = static_cast<char>(bad[200] ^ 1);  // inside the kernel section's payload
  EXPECT_NE(refusal(bad).find("checksum"), std::string::npos) << refusal(bad);
}

TEST(CheckpointFormat, EveryTruncationIsRefused) {
  const std::string good = serialize_checkpoint(sample());
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::string why = refusal(good.substr(0, n));
    ASSERT_FALSE(why.empty()) << "cut to " << n << " bytes and still accepted";
  }
  EXPECT_NE(refusal(good.substr(0, 10)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal("not a checkpoint at all, but long enough to have a header").find("not a granula checkpoint"),
            std::string::npos);
  EXPECT_TRUE(refusal(good).empty());
  EXPECT_FALSE(refusal(good + "x").empty()) << "a trailing byte breaks the checksum";
}

// A section length beyond the file, with a checksum that matches: the bounds
// checks, not the checksum, must stop it.
TEST(CheckpointFormat, LengthsPastTheEndAreRefusedEvenWithAValidChecksum) {
  CheckpointData d;
  d.sections.push_back({"kernel", 1, "abc"});
  std::string bytes = serialize_checkpoint(d);
  bytes.resize(bytes.size() - 4);  // drop the checksum
  // The payload length field sits 8 bytes before the 3-byte payload.
  const std::uint64_t huge = 1ull << 60;
  std::memcpy(&bytes[bytes.size() - 3 - 8], &huge, sizeof(huge));
  boost::crc_32_type crc;  // the format's checksum (checkpoint_file.hpp)
  crc.process_bytes(bytes.data(), bytes.size());
  const std::uint32_t sum = crc.checksum();
  bytes.append(reinterpret_cast<const char*>(&sum), 4);
  const std::string why = refusal(bytes);
  EXPECT_NE(why.find("only 3 left"), std::string::npos) << why;
}

TEST(CheckpointFormat, StateReaderRefusesToReadPastItsSection) {
  granula::kernel::BufferWriter w;
  w.write<std::uint64_t>(5);
  w.write<double>(1.5);
  const std::string bytes = w.bytes();
  granula::kernel::BufferReader r(bytes, "plugin:x");
  EXPECT_EQ(r.read<std::uint64_t>(), 5u);
  EXPECT_EQ(r.read<double>(), 1.5);
  try {
    r.read<double>();
    FAIL() << "read past the end";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plugin:x"), std::string::npos) << e.what();
  }
  // A vector whose count exceeds what is left is refused before allocating.
  granula::kernel::BufferWriter w2;
  w2.write<std::uint64_t>(1ull << 40);
  const std::string b2 = w2.bytes();
  granula::kernel::BufferReader r2(b2, "kernel");
  EXPECT_THROW(r2.read_vector<double>(), std::runtime_error);
}
