// SPDX-License-Identifier: MIT
#pragma once
// What a plugin saves into a checkpoint and reads back on a restart
// (Plugin::save_state, Plugin::restore_state; docs/checkpoints.md).
//
// The kernel saves the store, every particle and wall field, the per-pair and
// per-wall-contact history and the walls: a plugin saves only what it keeps in
// its own members and changes during the run (a random generator, droplets in
// flight, counters, accumulators, a writer's frame number). Bytes are written
// in the machine's order and read back by the same granula build family; a
// plugin changes its state_version() whenever what it writes changes, and
// restore_state gets the version the checkpoint was written with.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "granula/plugin.hpp"

namespace granula {

class GRANULA_VISIBLE StateWriter {
 public:
  virtual void write_bytes(const void* data, std::size_t size) = 0;

  // A trivially copyable value (numbers, Vec3, plain structs of them).
  template <class T>
  void write(const T& value) {
    static_assert(std::is_trivially_copyable<T>::value, "write() takes trivially copyable values");
    write_bytes(&value, sizeof(T));
  }
  template <class T>
  void write_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "write_vector() takes vectors of trivially copyable values");
    write<std::uint64_t>(v.size());
    if (!v.empty()) write_bytes(v.data(), v.size() * sizeof(T));
  }
  void write_string(const std::string& s) {
    write<std::uint64_t>(s.size());
    write_bytes(s.data(), s.size());
  }

 protected:
  ~StateWriter() = default;
};

class GRANULA_VISIBLE StateReader {
 public:
  // Throws std::runtime_error when fewer than `size` bytes are left (a
  // checkpoint that does not match what the plugin expects); reads nothing then.
  virtual void read_bytes(void* data, std::size_t size) = 0;
  virtual std::size_t remaining() const = 0;

  template <class T>
  T read() {
    static_assert(std::is_trivially_copyable<T>::value, "read() takes trivially copyable values");
    T value;
    read_bytes(&value, sizeof(T));
    return value;
  }
  template <class T>
  void read_vector(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "read_vector() takes vectors of trivially copyable values");
    const std::uint64_t n = read<std::uint64_t>();
    check_count(n, sizeof(T));
    v.resize(static_cast<std::size_t>(n));
    if (n) read_bytes(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  std::vector<T> read_vector() {
    std::vector<T> v;
    read_vector(v);
    return v;
  }
  std::string read_string() {
    const std::uint64_t n = read<std::uint64_t>();
    check_count(n, 1);
    std::string s(static_cast<std::size_t>(n), '\0');
    if (n) read_bytes(&s[0], s.size());
    return s;
  }

 private:
  // A count larger than what is left is corrupt: refuse it before allocating.
  void check_count(std::uint64_t n, std::size_t item) {
    if (n > remaining() / item)
      throw std::runtime_error("checkpoint state: a count of " + std::to_string(n) + " items of " +
                               std::to_string(item) + " bytes, only " + std::to_string(remaining()) + " bytes left");
  }

 protected:
  ~StateReader() = default;
};

}  // namespace granula
